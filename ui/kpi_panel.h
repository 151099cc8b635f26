// KpiPanel: live key figures over the last N heave periods, as computed by the worker with the
// model's computeMetrics() (so they match heavelab-cli on the same samples): bit-load mean,
// p-p and sigma, lift-offs and % of time off bottom, rope-load p-p and high-frequency RMS,
// stroke p-p, actuator-force p-p. N is adjustable (periodsChanged()).
// Thread: UI thread only.
#pragma once

#include <QWidget>

#include <string>

#include "ui/sim_types.h"

class QLabel;
class QSpinBox;
class QTableWidget;

namespace heavelab::ui {

class KpiPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kDefaultPeriods = 5;

    explicit KpiPanel(QWidget* parent = nullptr);

    void setResult(const KpiResult& r);
    const KpiResult& result() const { return result_; }
    int periods() const;
    void setPeriods(int n);
    QSpinBox* periodsBox() const { return periods_; }
    // The text shown for metric `name` (spec 12.3 name), empty if not shown.
    QString shownText(const std::string& name) const;

signals:
    void periodsChanged(int n);

private:
    KpiResult result_;
    QSpinBox* periods_ = nullptr;
    QLabel* window_ = nullptr;
    QTableWidget* table_ = nullptr;
};

}  // namespace heavelab::ui
