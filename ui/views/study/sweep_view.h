// SweepView (the "Sweep" tab): one or two parameters of the parameter table swept over ranges
// (from / to / n, linear or log: SweepAxesForm) on top of lane A's current scenario, the cases
// run in the background by the model's sweep engine (model/study/sweep.h; StudyJob: max(1,
// cores - 1) jobs) with progress (done/total, time left) and Cancel. Result (SweepPlot): a KPI
// against the parameter (line plot) or over both (heat map with colour bar). Hovering reads the
// case's values; clicking a case loads that configuration as a new lane (lane A's scenario with
// the case's values) — or into lane A when a swept key is one lane A gives every lane (the sea,
// t_end, the metric window: model/run/lanes.h), since a new lane would run on A's value instead.
// Exports: CSV (the columns and rows of `heavelab-cli sweep`, via the model's writer and the
// atomic OutputFile), PNG and SVG of the plot.
// Thread: UI thread only.
#pragma once

#include <QString>
#include <QWidget>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "model/io/scenario.h"
#include "model/study/sweep.h"
#include "ui/views/study/sweep_form.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace heavelab::ui {

class ChartWidget;
class HeatMap;
class StudyJob;
class SweepPlot;

class SweepView : public QWidget {
    Q_OBJECT
public:
    struct Source {
        std::function<Scenario()> baseScenario;              // lane A's scenario now
        std::function<bool(const Scenario&)> loadIntoLane;   // a case as a new lane
        std::function<void(const Params&)> loadIntoLaneA;    // a case whose swept key is the sea's
    };
    using AxisInput = SweepAxisInput;

    explicit SweepView(Source source, QWidget* parent = nullptr);
    ~SweepView() override;

    // Programmatic set-up (the form shows it): axis 0, and axis 1 when `second` is given.
    void setAxes(const AxisInput& first, const std::optional<AxisInput>& second = std::nullopt);
    void setKpi(const QString& metric);
    const QString& kpi() const { return kpi_; }  // the metric the plot shows
    void setJobs(unsigned jobs) { jobs_ = jobs; }
    // Builds the sweep from the form and starts it; false (lastError()) for a bad range or key.
    bool start();
    void cancel();
    bool running() const;

    const study::Sweep& sweep() const { return sweep_; }
    const Scenario& baseScenario() const { return base_; }  // lane A's scenario when the sweep started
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
    HeatMap* heatMap() const;
    ChartWidget* lineChart() const;
    QProgressBar* progressBar() const { return progress_; }
    QPushButton* cancelButton() const { return cancelButton_; }

signals:
    void sweepFinished(bool cancelled);

private:
    void onCase(study::SweepCaseResult r);
    void onFinished(bool cancelled, const QString& error);
    void updatePlot();
    void setStatus(const QString& text);
    std::optional<std::size_t> caseOfHover(double x) const;

    Source source_;
    Scenario base_;
    study::Sweep sweep_;
    bool logX_ = false;  // parameter 1 log-spaced: the line plot has a log x axis
    std::vector<std::optional<study::SweepCaseResult>> results_;
    QString kpi_ = QStringLiteral("bit_pp_kN");
    unsigned jobs_;
    double wallSeconds_ = 0;
    QString error_;

    SweepAxesForm* form_ = nullptr;
    QComboBox* kpiBox_ = nullptr;
    QPushButton* runButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    std::unique_ptr<SweepPlot> plot_;
    StudyJob* job_ = nullptr;
};

}  // namespace heavelab::ui
