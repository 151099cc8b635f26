#include "ui/views/study/sweep_view.h"

#include <QBuffer>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QSvgGenerator>
#include <QToolTip>
#include <QCursor>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "model/run/lanes.h"
#include "model/analysis/metrics.h"
#include "model/util/output_file.h"
#include "model/study/study_file.h"
#include "ui/session/messages.h"
#include "ui/views/axis_scaler.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/study/heat_map.h"
#include "ui/views/chart_export.h"
#include "ui/views/study/study_job.h"

namespace heavelab::ui {
namespace {

QString writeBytes(const QByteArray& bytes, const QString& path) { return writeExportBytes(bytes, path); }

double parseNumber(const QLineEdit* e, bool* ok) { return e->text().trimmed().toDouble(ok); }

}  // namespace

QString metricUnit(const QString& metric) {
    const QString last = metric.section(QLatin1Char('_'), -1);
    if (last == QLatin1String("kN") || last == QLatin1String("m") || last == QLatin1String("mm")) return last;
    if (last == QLatin1String("frac")) return QStringLiteral("-");
    return {};
}

SweepView::SweepView(Source source, QWidget* parent)
    : QWidget(parent), source_(std::move(source)), jobs_(StudyJob::defaultJobs()) {
    job_ = new StudyJob(this);
    auto* col = new QVBoxLayout(this);
    auto* grid = new QGridLayout;
    grid->addWidget(new QLabel(tr("key"), this), 0, 1);
    grid->addWidget(new QLabel(tr("from"), this), 0, 2);
    grid->addWidget(new QLabel(tr("to"), this), 0, 3);
    grid->addWidget(new QLabel(tr("n"), this), 0, 4);
    axis_[0] = makeAxisRow(grid, 1, tr("Parameter 1"));
    second_ = new QCheckBox(tr("Parameter 2"), this);
    grid->addWidget(second_, 2, 0);
    axis_[1] = makeAxisRow(grid, 2, QString());
    for (QWidget* w : {static_cast<QWidget*>(axis_[1].key), static_cast<QWidget*>(axis_[1].from),
                       static_cast<QWidget*>(axis_[1].to), static_cast<QWidget*>(axis_[1].n),
                       static_cast<QWidget*>(axis_[1].log)}) {
        connect(second_, &QCheckBox::toggled, w, &QWidget::setEnabled);
        w->setEnabled(false);
    }
    col->addLayout(grid);
    axis_[0].key->setCurrentIndex(axis_[0].key->findData(QStringLiteral("k6")));
    axis_[1].key->setCurrentIndex(axis_[1].key->findData(QStringLiteral("k_bs")));
    fillDefaults(axis_[0]);
    fillDefaults(axis_[1]);

    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("KPI"), this));
    kpiBox_ = new QComboBox(this);
    for (const auto& n : metricNames(true)) kpiBox_->addItem(qstr(n));
    kpiBox_->setCurrentText(kpi_);
    connect(kpiBox_, &QComboBox::currentTextChanged, this, [this](const QString& k) {
        kpi_ = k;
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
    status_->setWordWrap(true);
    col->addWidget(status_);

    stack_ = new QStackedWidget(this);
    line_ = new ChartWidget(this);
    heat_ = new HeatMap(this);
    stack_->addWidget(line_);
    stack_->addWidget(heat_);
    col->addWidget(stack_, 1);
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
    connect(line_, &ChartWidget::hovered, this, [this](double x) {
        if (const auto i = caseOfHover(x)) {
            setStatus(caseText(*i));
            QToolTip::showText(QCursor::pos(), caseText(*i), line_);
        }
    });
    connect(line_, &ChartWidget::pressed, this, [this](double px) {
        if (const auto i = caseOfHover(line_->timeAtX(px))) loadCase(*i);
    });
    connect(heat_, &HeatMap::hovered, this, [this](int r, int c) {
        if (r < 0 || sweep_.axes.size() < 2) return;
        setStatus(caseText(static_cast<std::size_t>(r) * sweep_.axes[1].values.size() + static_cast<std::size_t>(c)));
    });
    connect(heat_, &HeatMap::clicked, this, [this](int r, int c) {
        if (sweep_.axes.size() == 2)
            loadCase(static_cast<std::size_t>(r) * sweep_.axes[1].values.size() + static_cast<std::size_t>(c));
    });
}

SweepView::~SweepView() = default;

SweepView::AxisRow SweepView::makeAxisRow(QGridLayout* grid, int row, const QString& label) {
    AxisRow r;
    if (!label.isEmpty()) grid->addWidget(new QLabel(label, this), row, 0);
    r.key = new QComboBox(this);
    for (const ParamSpec& s : paramTable())
        if (s.kind == ParamKind::kReal || s.kind == ParamKind::kInt)
            r.key->addItem(QStringLiteral("%1 [%2]").arg(qstr(s.key), qstr(s.unit)), qstr(s.key));
    r.from = new QLineEdit(this);
    r.to = new QLineEdit(this);
    r.n = new QSpinBox(this);
    r.n->setRange(1, 1000);
    r.n->setValue(5);
    r.log = new QCheckBox(tr("log"), this);
    grid->addWidget(r.key, row, 1);
    grid->addWidget(r.from, row, 2);
    grid->addWidget(r.to, row, 3);
    grid->addWidget(r.n, row, 4);
    grid->addWidget(r.log, row, 5);
    connect(r.key, &QComboBox::currentIndexChanged, this, [this, key = r.key] {
        for (AxisRow& a : axis_)
            if (a.key == key) fillDefaults(a);
    });
    return r;
}

void SweepView::fillDefaults(AxisRow& r) {
    const ParamSpec* spec = findParam(r.key->currentData().toString().toStdString());
    if (spec == nullptr) return;
    const Params p = source_.baseScenario ? source_.baseScenario().params : Params();
    double lo = spec->sliderMin, hi = spec->sliderMax;
    if (lo == 0 && hi == 0) {
        const double v = p[spec->id];
        lo = v != 0 ? 0.5 * v : spec->min;
        hi = v != 0 ? 1.5 * v : std::min(spec->max, 1.0);
    }
    r.from->setText(qstr(formatValue(lo)));
    r.to->setText(qstr(formatValue(hi)));
}

void SweepView::setAxes(const AxisInput& first, const std::optional<AxisInput>& second) {
    auto set = [](AxisRow& r, const AxisInput& in) {
        r.key->setCurrentIndex(r.key->findData(in.key));
        r.from->setText(qstr(formatValue(in.from)));
        r.to->setText(qstr(formatValue(in.to)));
        r.n->setValue(in.n);
        r.log->setChecked(in.log);
    };
    set(axis_[0], first);
    second_->setChecked(second.has_value());
    if (second) set(axis_[1], *second);
}

void SweepView::setKpi(const QString& metric) { kpiBox_->setCurrentText(metric); }

bool SweepView::running() const { return job_->running(); }

bool SweepView::start() {
    if (job_->running()) return false;
    error_.clear();
    try {
        base_ = source_.baseScenario ? source_.baseScenario() : Scenario{};
        std::vector<study::SweepAxis> axes;
        for (int k = 0; k < (second_->isChecked() ? 2 : 1); ++k) {
            const AxisRow& r = axis_[k];
            const QString key = r.key->currentData().toString();
            const ParamSpec* spec = findParam(key.toStdString());
            bool ok1 = false, ok2 = false;
            const double a = parseNumber(r.from, &ok1), b = parseNumber(r.to, &ok2);
            if (spec == nullptr) throw std::invalid_argument("sweep: unknown parameter " + key.toStdString());
            if (!ok1 || !ok2)
                throw std::invalid_argument("sweep " + key.toStdString() + ": from and to must be numbers");
            axes.push_back(study::rangeAxis(*spec, a, b, r.n->value(), r.log->isChecked()));
        }
        study::Sweep s;
        s.base = base_.params;
        s.events = base_.events;
        s.axes = std::move(axes);
        study::checkSweep(s, "sweep");
        sweep_ = std::move(s);
        logX_ = axis_[0].log->isChecked();  // the line plot's x axis, as this run was spaced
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
    rebuildPlot();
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

void SweepView::rebuildPlot() {
    if (sweep_.axes.size() == 2) {
        QStringList x, y;
        for (const auto& v : sweep_.axes[1].values) x << qstr(v);
        for (const auto& v : sweep_.axes[0].values) y << qstr(v);
        heat_->setAxes(QStringLiteral("%1 [%2]").arg(qstr(sweep_.axes[1].spec->key), qstr(sweep_.axes[1].spec->unit)), x,
                       QStringLiteral("%1 [%2]").arg(qstr(sweep_.axes[0].spec->key), qstr(sweep_.axes[0].spec->unit)), y);
        stack_->setCurrentWidget(heat_);
    } else if (!sweep_.axes.empty()) {
        line_->setSeries({{kpi_, QColor(31, 119, 180), 0, Qt::SolidLine}},
                         {{tr("cases"), QColor(31, 119, 180), ChartWidget::Shape::kCircle, 6, 0}});
        const auto& vals = sweep_.axes[0].values;
        const double a = std::stod(vals.front()), b = std::stod(vals.back());
        const double lo = std::min(a, b), hi = std::max(a, b);
        line_->setTimeAxisLog(logX_ && lo > 0.0);
        line_->setTimeRange(lo, hi > lo ? hi : (logX_ && lo > 0.0 ? 10.0 * lo : lo + 1));
        line_->setTimeAxisLabels(true, QStringLiteral("%1 [%2]").arg(qstr(sweep_.axes[0].spec->key), qstr(sweep_.axes[0].spec->unit)));
        stack_->setCurrentWidget(line_);
    }
    updatePlot();
}

void SweepView::updatePlot() {
    const QString unit = metricUnit(kpi_);
    const QString title = unit.isEmpty() ? kpi_ : QStringLiteral("%1 [%2]").arg(kpi_, unit);
    if (sweep_.axes.size() == 2) {
        std::vector<double> v(results_.size());
        for (std::size_t i = 0; i < results_.size(); ++i) v[i] = kpiOf(i);
        heat_->setValueTitle(title);
        heat_->setValues(v);
        return;
    }
    if (sweep_.axes.empty()) return;
    QList<QPointF> pts;
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < results_.size(); ++i) {
        const double k = kpiOf(i);
        if (!std::isfinite(k)) continue;
        pts.append(QPointF(std::stod(sweep_.axes[0].values[i]), k));
        lo = std::min(lo, k);
        hi = std::max(hi, k);
    }
    std::sort(pts.begin(), pts.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
    line_->setLinePoints(0, pts);
    line_->setScatterPoints(0, pts);
    if (lo > hi) lo = 0, hi = 1;
    if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) {  // one case, or a flat KPI: a span to draw in
        const double pad = std::max(0.05 * std::abs(hi), 1e-3);
        lo -= pad;
        hi += pad;
    }
    line_->setYAxis(0, niceRange(lo, hi), title);
}

std::optional<std::size_t> SweepView::caseOfHover(double x) const {
    if (sweep_.axes.size() != 1 || results_.empty()) return std::nullopt;
    std::size_t best = 0;
    double d = 1e300;
    const bool logDistance = logX_ && x > 0.0;  // nearest as the axis shows it
    for (std::size_t i = 0; i < sweep_.axes[0].values.size(); ++i) {
        const double v = std::stod(sweep_.axes[0].values[i]);
        const double di = logDistance && v > 0.0 ? std::abs(std::log(v / x)) : std::abs(v - x);
        if (di < d) d = di, best = i;
    }
    return best;
}

QString SweepView::caseText(std::size_t index) const {
    if (index >= results_.size()) return {};
    const QString label = qstr(sweep_.label(index));
    if (!results_[index]) return tr("case %1: %2 (not run)").arg(index).arg(label);
    if (!results_[index]->result.ok())
        return tr("case %1: %2 failed: %3").arg(index).arg(label, shortMessage(results_[index]->result.error));
    const QString unit = metricUnit(kpi_);
    return tr("case %1: %2: %3 = %4 %5").arg(index).arg(label, kpi_, QString::number(kpiOf(index), 'g', 7), unit);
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
    return writeBytes(csvText().toUtf8(), path);
}

QString SweepView::plotRender(const QString& path, bool svg) {
    QWidget* w = stack_->currentWidget();
    const QSize size = w->size().isEmpty() ? QSize(900, 600) : w->size();
    auto paint = [&](QPainter& p) {
        const QRectF r(QPointF(0, 0), QSizeF(size));
        p.fillRect(r, Qt::white);
        if (w == heat_) heat_->render(p, r);
        else line_->renderTo(p, r);
    };
    QBuffer buf;
    buf.open(QIODevice::WriteOnly);
    if (svg) {
        QSvgGenerator gen;
        gen.setOutputDevice(&buf);
        gen.setSize(size);
        gen.setViewBox(QRect(QPoint(0, 0), size));
        gen.setTitle(tr("HeaveLab sweep"));
        QPainter p;
        if (!p.begin(&gen)) return tr("cannot start the SVG painter for %1").arg(path);
        paint(p);
    } else {
        QImage image(size * 2, QImage::Format_ARGB32_Premultiplied);
        image.setDevicePixelRatio(2);
        {
            QPainter p(&image);
            p.setRenderHint(QPainter::Antialiasing);
            paint(p);
        }
        if (!image.save(&buf, "PNG")) return tr("cannot encode %1 as PNG").arg(path);
    }
    return writeBytes(buf.data(), path);
}

QString SweepView::exportPng(const QString& path) { return plotRender(path, false); }
QString SweepView::exportSvg(const QString& path) { return plotRender(path, true); }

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
