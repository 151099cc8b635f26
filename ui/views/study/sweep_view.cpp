#include "ui/views/study/sweep_view.h"

#include <QComboBox>
#include <QCursor>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "model/analysis/metrics.h"
#include "model/run/lanes.h"
#include "model/study/study_file.h"
#include "ui/session/messages.h"
#include "ui/views/chart_export.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/message_label.h"
#include "ui/views/kpi_catalog.h"
#include "ui/views/study/heat_map.h"
#include "ui/views/study/study_job.h"
#include "ui/views/study/sweep_plot.h"
#include "ui/views/unit_choice.h"

namespace heavelab::ui {

SweepView::SweepView(Source source, QWidget* parent)
    : QWidget(parent), source_(std::move(source)), jobs_(StudyJob::defaultJobs()) {
    job_ = new StudyJob(this);
    auto* col = new QVBoxLayout(this);
    form_ = new SweepAxesForm(this, source_.baseScenario);
    col->addLayout(form_->grid());

    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("KPI"), this));
    kpiBox_ = new QComboBox(this);
    for (const auto& n : metricNames(true)) {
        kpiBox_->addItem(kpiTitle(n), qstr(n));
        kpiBox_->setItemData(kpiBox_->count() - 1, qstr(n), Qt::ToolTipRole);
    }
    kpiBox_->setCurrentIndex(kpiBox_->findData(kpi_));
    connect(kpiBox_, &QComboBox::currentIndexChanged, this, [this](int i) {
        kpi_ = kpiBox_->itemData(i).toString();
        updatePlot();
    });
    row->addWidget(kpiBox_);
    runButton_ = new QPushButton(tr("Run sweep"), this);
    cancelButton_ = new QPushButton(tr("Cancel"), this);
    cancelButton_->setEnabled(false);
    connect(runButton_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancelButton_, &QPushButton::clicked, this, &SweepView::cancel);
    row->addWidget(runButton_);
    row->addWidget(cancelButton_);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("not run yet"));  // "%v/%m" once a run starts
    row->addWidget(progress_, 1);
    col->addLayout(row);
    status_ = new QLabel(tr("Sweeps run on top of lane A's scenario, on %1 of the cores.").arg(jobs_), this);
    makeMessageLabel(*status_);
    col->addWidget(status_);

    plot_ = std::make_unique<SweepPlot>(this);
    col->addWidget(plot_->widget(), 1);
    auto* out = new QHBoxLayout;
    out->addWidget(new QLabel(tr("Hover a case to read it; click it to load it as a new lane."), this), 1);
    for (const char* kind : {"CSV", "PNG", "SVG"}) {
        auto* b = new QPushButton(tr("Export %1\u2026").arg(QLatin1String(kind)), this);
        const QString k = QLatin1String(kind);
        connect(b, &QPushButton::clicked, this, [this, k] {
            const QString path = QFileDialog::getSaveFileName(this, tr("Export sweep"),
                                                              QStringLiteral("sweep.") + k.toLower(),
                                                              QStringLiteral("%1 (*.%2)").arg(k, k.toLower()));
            if (path.isEmpty()) return;
            const QString err = k == QLatin1String("CSV")   ? exportCsv(path)
                                : k == QLatin1String("PNG") ? exportPng(path)
                                                            : exportSvg(path);
            setStatus(err.isEmpty() ? tr("Saved %1").arg(path) : err);
        });
        out->addWidget(b);
    }
    col->addLayout(out);

    connect(job_, &StudyJob::progressed, this, [this](std::size_t done, std::size_t) {
        progress_->setValue(static_cast<int>(done));
        setStatus(progressText(*job_));
    });
    connect(job_, &StudyJob::finished, this, &SweepView::onFinished);
    ChartWidget* line = plot_->line();
    connect(line, &ChartWidget::hovered, this, [this, line](double x) {
        if (const auto i = caseOfHover(x)) {
            setStatus(caseText(*i));
            QToolTip::showText(QCursor::pos(), caseText(*i), line);
        }
    });
    connect(line, &ChartWidget::pressed, this, [this, line](double px) {
        if (const auto i = caseOfHover(line->timeAtX(px))) loadCase(*i);
    });
    connect(plot_->heat(), &HeatMap::hovered, this, [this](int r, int c) {
        if (r < 0 || sweep_.axes.size() < 2) return;
        setStatus(caseText(static_cast<std::size_t>(r) * sweep_.axes[1].size() + static_cast<std::size_t>(c)));
    });
    connect(plot_->heat(), &HeatMap::clicked, this, [this](int r, int c) {
        if (sweep_.axes.size() == 2)
            loadCase(static_cast<std::size_t>(r) * sweep_.axes[1].size() + static_cast<std::size_t>(c));
    });
    connect(&UnitChoice::instance(), &UnitChoice::changed, this, [this] {
        if (!results_.empty()) updatePlot();
    });
}

SweepView::~SweepView() = default;

HeatMap* SweepView::heatMap() const { return plot_->heat(); }
ChartWidget* SweepView::lineChart() const { return plot_->line(); }

void SweepView::setAxes(const AxisInput& first, const std::optional<AxisInput>& second) { form_->set(first, second); }

void SweepView::setKpi(const QString& metric) { kpiBox_->setCurrentIndex(kpiBox_->findData(metric)); }

bool SweepView::running() const { return job_->running(); }

bool SweepView::start() {
    if (job_->running()) return false;
    error_.clear();
    try {
        base_ = source_.baseScenario ? source_.baseScenario() : Scenario{};
        std::vector<study::SweepAxis> axes = form_->axes();
        study::Sweep s;
        s.base = base_.params;
        s.events = base_.events;
        s.axes = std::move(axes);
        study::checkSweep(s, "sweep");
        sweep_ = std::move(s);
        logX_ = form_->firstIsLog();  // the line plot's x axis, as this run was spaced
    } catch (const std::exception& e) {
        error_ = shortMessage(e.what());
        setStatus(error_);
        return false;
    }
    const std::size_t total = sweep_.caseCount();
    results_.assign(total, std::nullopt);
    progress_->setRange(0, static_cast<int>(total));
    progress_->setFormat(QStringLiteral("%v/%m"));
    progress_->setValue(0);
    plot_->rebuild(sweep_, logX_, kpi_);
    updatePlot();
    runButton_->setEnabled(false);
    cancelButton_->setEnabled(true);
    setStatus(tr("0/%1 cases on %2 %3").arg(total).arg(jobs_).arg(jobs_ == 1 ? tr("job") : tr("jobs")));
    const study::Sweep sweep = sweep_;
    StudyJob* job = job_;
    job_->start(
        total,
        [this, sweep, job, total](const study::RunControl& control) {
            study::runSweep(sweep, control, study::CaseRange{0, total}, [this, job](const study::SweepCaseResult& r) {
                job->post([this, r] { onCase(r); });
            });
        },
        jobs_);
    return true;
}

void SweepView::cancel() { job_->cancel(); }

void SweepView::onCase(study::SweepCaseResult r) {
    if (r.index >= results_.size()) return;
    results_[r.index] = std::move(r);
    updatePlot();
}

void SweepView::onFinished(bool cancelled, const QString& error) {
    wallSeconds_ = job_->elapsedSeconds();
    runButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
    const std::size_t n = finishedCount();
    if (!error.isEmpty()) setStatus(tr("Sweep failed: %1").arg(shortMessage(error)));
    else if (cancelled) setStatus(tr("Cancelled: %1 of %2 cases ran (shown).").arg(n).arg(results_.size()));
    else setStatus(tr("%1 cases in %2 s on %3 %4.").arg(n).arg(wallSeconds_, 0, 'f', 2).arg(jobs_).arg(jobs_ == 1 ? tr("job") : tr("jobs")));
    updatePlot();
    emit sweepFinished(cancelled);
}

std::size_t SweepView::finishedCount() const {
    return static_cast<std::size_t>(std::count_if(results_.begin(), results_.end(), [](const auto& r) { return r.has_value(); }));
}

double SweepView::kpiOf(std::size_t index) const {
    if (index >= results_.size() || !results_[index] || !results_[index]->result.ok()) return std::nan("");
    for (const auto& [name, v] : results_[index]->result.metrics)
        if (qstr(name) == kpi_) return v;
    return std::nan("");
}

void SweepView::updatePlot() {
    std::vector<double> kpis(results_.size());
    for (std::size_t i = 0; i < results_.size(); ++i) kpis[i] = kpiOf(i);
    plot_->show(sweep_, kpis, kpi_);
}

std::optional<std::size_t> SweepView::caseOfHover(double x) const {
    if (results_.empty()) return std::nullopt;
    return plot_->caseNear(sweep_, logX_, x);
}

QString SweepView::caseText(std::size_t index) const {
    if (index >= results_.size()) return {};
    const QString label = caseValuesText(sweep_, index);
    if (!results_[index]) return tr("case %1: %2 (not run)").arg(index).arg(label);
    if (!results_[index]->result.ok())
        return tr("case %1: %2 failed: %3").arg(index).arg(label, shortMessage(results_[index]->result.error));
    const std::string metric = kpi_.toStdString();
    const KpiDef* def = findKpi(metric);
    const QString name = def != nullptr ? QString::fromUtf8(def->label) : kpi_;
    const QString u = kpiUnit(metric);
    const QString unit = u.isEmpty() ? QString() : QLatin1Char(' ') + u;
    return tr("case %1: %2: %3 = %4%5").arg(index).arg(label, name, significantText(kpiShown(metric, kpiOf(index)), 4), unit);
}

QString SweepView::csvText() const {
    std::string out = study::sweepColumnLine(sweep_);
    if (out.empty() || out.back() != '\n') out += '\n';
    for (const auto& r : results_)
        if (r) out += study::sweepCsvRow(sweep_, *r);
    return qstr(out);
}

QString SweepView::exportCsv(const QString& path) const {
    if (results_.empty()) return tr("no sweep to export");
    return writeExportBytes(csvText().toUtf8(), path);
}

QString SweepView::exportPng(const QString& path) { return plot_->exportPicture(path, false); }
QString SweepView::exportSvg(const QString& path) { return plot_->exportPicture(path, true); }

bool SweepView::loadCase(std::size_t index) {
    if (index >= results_.size() || !source_.loadIntoLane) return false;
    Scenario s = base_;
    try {
        s.params = sweep_.paramsFor(index);
    } catch (const std::exception& e) {
        setStatus(shortMessage(e.what()));
        return false;
    }
    const std::string label = sweep_.label(index);
    s.id = base_.id + " [" + label + "]";
    s.title = (base_.title.empty() ? base_.id : base_.title) + " \u2014 sweep case " + std::to_string(index) + ": " + label;
    const bool shared = std::any_of(sweep_.axes.begin(), sweep_.axes.end(),
                                    [](const study::SweepAxis& a) { return sharedWithLaneA(*a.spec); });
    if (shared && source_.loadIntoLaneA) {
        source_.loadIntoLaneA(s.params);
        setStatus(tr("Loaded case %1 (%2) into lane A (a swept key is shared by every lane)").arg(index).arg(qstr(label)));
        return true;
    }
    const bool ok = source_.loadIntoLane(s);
    setStatus(ok ? tr("Loaded case %1 (%2) as a new lane").arg(index).arg(qstr(label))
                 : tr("Case %1 not loaded (at most three lanes: remove one first)").arg(index));
    return ok;
}

void SweepView::setStatus(const QString& text) { status_->setText(text); }
QString SweepView::statusText() const { return status_->text(); }

}  // namespace heavelab::ui
