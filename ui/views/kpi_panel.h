// KpiPanel: live key figures over the last N heave periods, as computed by the worker with the
// model's computeMetrics() (so they match heavelab-cli on the same samples): bit-load mean,
// p-p and sigma, lift-offs and % of time off bottom, rope-load p-p and high-frequency RMS,
// stroke p-p, actuator-force p-p. The window is either the last N heave periods (adjustable)
// or the scenario's [t_win0, t_end), which is exactly what heavelab-cli run reports; the panel
// always says which samples it covers. clear() on every restart and scenario load.
// Thread: UI thread only.
#pragma once

#include <QWidget>

#include <array>
#include <string>

#include "ui/session/session_types.h"

class QComboBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace heavelab::ui {

class KpiPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kDefaultPeriods = 5;

    explicit KpiPanel(QWidget* parent = nullptr);

    void setResult(const KpiResult& r);       // lane A
    void setLaneResult(const KpiResult& r);   // any lane (r.lane)
    // Columns: one per lane (names: "A: A3", ...) plus the change of B, C against A. With three
    // lanes the table is compact: units in the KPI names, the change's % on a second line.
    void clear();  // a new run: nothing shown until its first result
    KpiMode mode() const;
    void setMode(KpiMode m);
    QComboBox* modeBox() const { return mode_; }
    const KpiResult& result() const { return result_; }
    int periods() const;
    void setPeriods(int n);
    QSpinBox* periodsBox() const { return periods_; }
    // The text shown for metric `name` (a metric name), empty if not shown.
    QString shownText(const std::string& name, int column = 1) const;
    void setLanes(const QStringList& names);
    int lanes() const { return lanes_; }
    bool compact() const { return lanes_ >= 3; }
    QTableWidget* table() const { return table_; }
    // Wide enough for every column (KPI, each lane, each change against A) without scrolling.
    QSize sizeHint() const override;

signals:
    void periodsChanged(int n);
    void modeChanged(heavelab::ui::KpiMode mode);
    // The panel needs this width (sizeHint) to show every column; sent when it grows.
    void widthWanted(int width);

private:
    void fillColumns();

    KpiResult result_;                                // lane A
    std::array<KpiResult, kMaxLanes> results_{};      // [1], [2]: lanes B, C
    int lanes_ = 1;
    int widthAsked_ = 0;
    QSpinBox* periods_ = nullptr;
    QComboBox* mode_ = nullptr;
    QLabel* window_ = nullptr;
    QTableWidget* table_ = nullptr;
};

}  // namespace heavelab::ui
