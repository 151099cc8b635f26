// OperabilityView (the "Operability" tab): "up to which sea state can we drill within
// the criterion, with and without the sub?" — an operability study (model/study/operability.h:
// JONSWAP runs for every Hs x Tp x seed, seed j = the scenario's seed + j) of every lane, run in
// the background (StudyJob, on every core: QThread::idealThreadCount() jobs, as the CLI's default;
// the live run shares them) with progress and Cancel. One classic table
// per lane, side by side: rows Hs, columns Tp, each cell "mean / worst" of the KPI over the seeds,
// coloured by the margin to the criterion (green: passes with room, yellow: at the limit, orange:
// just fails, red: fails; grey: not run) and headed PASS or FAIL, its text sized to fit (the same
// in every lane; operability_tables.cpp); a selected cell keeps its colour inside a frame.
// With a scatter diagram the grid is the diagram's, only its cells with p > 0 run, and each lane
// shows its operable fraction (model/study/operable_fraction.h) above its table. Double-clicking a cell puts every lane on that cell's sea (seed j = 0):
// lane A takes its study's parameters of that cell, and lanes B, C take lane A's sea as always.
// Exports: CSV per lane (the rows of `heavelab-cli operability --out`, via the model's writer)
// and PNG of the tables.
// Thread: UI thread only.
#pragma once

#include <QColor>
#include <QString>
#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

#include "model/io/scenario.h"
#include "model/study/operability.h"
#include "model/study/operable_fraction.h"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QHBoxLayout;

namespace heavelab::ui {

class CellTextFitter;
class StudyJob;

class OperabilityView : public QWidget {
    Q_OBJECT
public:
    struct Source {
        std::function<int()> laneCount;
        std::function<Scenario(int lane)> laneScenario;
        std::function<void(const Params&)> loadIntoLaneA;  // lane A's parameters (every lane's sea)
    };

    explicit OperabilityView(Source source, QWidget* parent = nullptr);
    ~OperabilityView() override;

    // The form: Hs and Tp as "a:b:n" or "v1,v2,...", seeds, "KPI<=VALUE"; tEnd <= 0 keeps the
    // scenario's t_end (like the CLI's --t-end).
    void setRequest(const QString& hs, const QString& tp, int seeds, const QString& criterion, double tEnd = 0);
    // A scatter diagram CSV replaces the Hs and Tp fields; "" returns to the grid.
    void setScatterFile(const QString& path);
    void setJobs(unsigned jobs) { jobs_ = jobs; }
    bool start();  // false (lastError()) for a bad field
    void cancel();
    bool running() const;

    int studyCount() const { return static_cast<int>(lanes_.size()); }
    const study::OperabilityStudy& study(int lane) const { return lanes_[static_cast<std::size_t>(lane)].study; }
    // The lane's scenario when the study started (before the t_end field).
    const Scenario& scenario(int lane) const { return lanes_[static_cast<std::size_t>(lane)].scenario; }
    // Cells summarised from the cases finished so far (all of them once the study is done).
    std::vector<study::CellSummary> cells(int lane) const;
    std::size_t finishedCases(int lane) const;
    QTableWidget* table(int lane) const;
    QWidget* tablesWidget() const { return tables_; }
    // Colour of a cell (tests, legend): by margin / |criterion value|.
    static QColor marginColor(const study::CellSummary& cell, const study::Criterion& c);
    static QString cellText(const study::CellSummary& cell);  // "PASS\n8.75 / 9.1"
    // From a scatter diagram: the lane's operable fraction over the cells finished so far, and
    // its line above the table ("" without a scatter diagram).
    study::OperableFraction fraction(int lane) const;
    QString fractionText(int lane) const;

    QString csvText(int lane) const;
    // One lane: path; several: "-A", "-B" before the extension. "" or a one-line error.
    QString exportCsv(const QString& path) const;
    QString exportPng(const QString& path);
    bool loadCell(int lane, int row, int col);

    QString lastError() const { return error_; }
    QString statusText() const;
    double lastWallSeconds() const { return wallSeconds_; }
    QProgressBar* progressBar() const { return progress_; }

signals:
    void studyFinished(bool cancelled);

private:
    struct Lane {
        Scenario scenario;
        study::OperabilityStudy study;
        std::vector<std::optional<study::OperabilityCaseResult>> results;
        QTableWidget* table = nullptr;
        QLabel* title = nullptr;
        QLabel* fraction = nullptr;
    };
    void rebuildTables();
    void updateTable(int lane);
    void setStatus(const QString& text);

    Source source_;
    std::vector<Lane> lanes_;
    unsigned jobs_;
    double wallSeconds_ = 0;
    QString error_;

    QLineEdit* hs_ = nullptr;
    QLineEdit* tp_ = nullptr;
    QSpinBox* seeds_ = nullptr;
    QLineEdit* criterion_ = nullptr;
    QLineEdit* tEnd_ = nullptr;
    QLineEdit* scatter_ = nullptr;
    QPushButton* runButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QWidget* tables_ = nullptr;
    QHBoxLayout* tablesLayout_ = nullptr;
    StudyJob* job_ = nullptr;
    CellTextFitter* fitter_ = nullptr;
};

}  // namespace heavelab::ui
