// SweepView (the "Sweep" tab, issue 9): one or two parameters of the parameter table swept over
// ranges (from / to / n, linear or log) on top of lane A's current scenario, the cases run in the
// background by the model's sweep engine (model/study/sweep.h; StudyJob: max(1, cores - 1) jobs)
// with progress (done/total, time left) and Cancel. Result: a KPI against the parameter (line
// plot, ChartWidget) or over both (heat map with colour bar). Hovering reads the case's values;
// clicking a case loads that configuration as a new lane (lane A's scenario with the case's
// values) — or into lane A when a swept key is one lane A gives every lane (the sea, t_end, the
// metric window: model/lanes.h), since a new lane would run on A's value instead. Exports: CSV (the columns and rows of `heavelab-cli sweep`, via the model's writer
// and the atomic OutputFile), PNG and SVG of the plot.
// Thread: UI thread only.
#pragma once

#include <QString>
#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

#include "model/io/scenario.h"
#include "model/study/sweep.h"

class QCheckBox;
class QComboBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QStackedWidget;

namespace heavelab::ui {

class ChartWidget;
class HeatMap;
class StudyJob;

class SweepView : public QWidget {
    Q_OBJECT
public:
    struct Source {
        std::function<Scenario()> baseScenario;              // lane A's scenario now
        std::function<bool(const Scenario&)> loadIntoLane;   // a case as a new lane
        std::function<void(const Params&)> loadIntoLaneA;    // a case whose swept key is the sea's
    };
    struct AxisInput {
        QString key;
        double from = 0, to = 1;
        int n = 5;
        bool log = false;
    };

    explicit SweepView(Source source, QWidget* parent = nullptr);
    ~SweepView() override;

    // Programmatic set-up (the form shows it): axis 0, and axis 1 when `second` is given.
    void setAxes(const AxisInput& first, const std::optional<AxisInput>& second = std::nullopt);
    void setKpi(const QString& metric);
    void setJobs(unsigned jobs) { jobs_ = jobs; }
    // Builds the sweep from the form and starts it; false (lastError()) for a bad range or key.
    bool start();
    void cancel();
    bool running() const;

    const study::Sweep& sweep() const { return sweep_; }
    // Finished cases by case index (empty = not run, or cancelled before it started).
    const std::vector<std::optional<study::SweepCaseResult>>& results() const { return results_; }
    std::size_t finishedCount() const;
    double lastWallSeconds() const { return wallSeconds_; }
    // The KPI of a finished case (NaN if it failed or did not run).
    double kpiOf(std::size_t index) const;

    QString csvText() const;  // what exportCsv writes: the CLI's sweep table of the finished cases
    QString exportCsv(const QString& path) const;  // "" or a one-line error
    QString exportPng(const QString& path);
    QString exportSvg(const QString& path);
    bool loadCase(std::size_t index);
    // The text shown for case `index` on hover (also in the status line).
    QString caseText(std::size_t index) const;

    QString lastError() const { return error_; }
    QString statusText() const;
    HeatMap* heatMap() const { return heat_; }
    ChartWidget* lineChart() const { return line_; }
    QProgressBar* progressBar() const { return progress_; }
    QPushButton* cancelButton() const { return cancelButton_; }

signals:
    void sweepFinished(bool cancelled);

private:
    struct AxisRow {
        QComboBox* key = nullptr;
        QLineEdit* from = nullptr;
        QLineEdit* to = nullptr;
        QSpinBox* n = nullptr;
        QCheckBox* log = nullptr;
    };
    AxisRow makeAxisRow(QGridLayout* grid, int row, const QString& label);
    void fillDefaults(AxisRow& r);
    void onCase(study::SweepCaseResult r);
    void onFinished(bool cancelled, const QString& error);
    void rebuildPlot();
    void updatePlot();
    void setStatus(const QString& text);
    std::optional<std::size_t> caseOfHover(double x) const;
    QString plotRender(const QString& path, bool svg);

    Source source_;
    Scenario base_;
    study::Sweep sweep_;
    bool logX_ = false;  // parameter 1 log-spaced: the line plot has a log x axis
    std::vector<std::optional<study::SweepCaseResult>> results_;
    QString kpi_ = QStringLiteral("bit_pp_kN");
    unsigned jobs_;
    double wallSeconds_ = 0;
    QString error_;

    AxisRow axis_[2];
    QCheckBox* second_ = nullptr;
    QComboBox* kpiBox_ = nullptr;
    QPushButton* runButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QStackedWidget* stack_ = nullptr;
    ChartWidget* line_ = nullptr;
    HeatMap* heat_ = nullptr;
    StudyJob* job_ = nullptr;
};

// The report/GUI unit text of a spec 12.3 metric name: "bit_pp_kN" -> "kN", "liftoffs" -> "".
QString metricUnit(const QString& metric);

}  // namespace heavelab::ui
