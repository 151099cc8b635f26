#include "ui/views/study/operability_view.h"

#include <QBuffer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "model/analysis/metrics.h"
#include "model/util/output_file.h"
#include "model/study/scatter_diagram.h"
#include "model/study/study_file.h"
#include "ui/session/messages.h"
#include "ui/session/session_types.h"
#include "ui/views/chart_export.h"
#include "ui/views/message_label.h"
#include "ui/views/study/operability_cells.h"
#include "ui/views/study/study_job.h"
#include "ui/views/unit_choice.h"

namespace heavelab::ui {
namespace {

QString writeBytes(const QByteArray& bytes, const QString& path) { return writeExportBytes(bytes, path); }

}  // namespace

OperabilityView::OperabilityView(Source source, QWidget* parent)
    : QWidget(parent), source_(std::move(source)), jobs_(StudyJob::allCoresJobs()) {
    job_ = new StudyJob(this);
    fitter_ = new CellTextFitter(this);
    auto* col = new QVBoxLayout(this);
    auto* form = new QHBoxLayout;
    auto field = [&](const QString& label, QWidget* w, const QString& tip) {
        auto* l = new QLabel(label, this);
        l->setBuddy(w);
        w->setToolTip(tip);
        form->addWidget(l);
        form->addWidget(w);
    };
    hs_ = new QLineEdit(QStringLiteral("0.5:3:6"), this);
    tp_ = new QLineEdit(QStringLiteral("6:14:5"), this);
    seeds_ = new QSpinBox(this);
    seeds_->setRange(1, 1000);
    seeds_->setValue(3);
    criterion_ = new QLineEdit(QStringLiteral("bit_pp_kN<=10"), this);
    tEnd_ = new QLineEdit(this);
    tEnd_->setPlaceholderText(tr("scenario's"));
    scatter_ = new QLineEdit(this);
    scatter_->setPlaceholderText(tr("none: the Hs x Tp grid above (a CSV file gives each lane's operable fraction)"));
    field(tr("Hs [m]"), hs_, tr("Significant wave heights: a:b:n (n values, linear) or v1,v2,..."));
    field(tr("Tp [s]"), tp_, tr("Peak periods: a:b:n or v1,v2,..."));
    field(tr("Seeds"), seeds_, tr("Random seas per cell: seed j = the scenario's seed + j (j = 0 is its own sea)"));
    field(tr("Criterion"), criterion_, tr("KPI<=VALUE or KPI>=VALUE, KPI one of the run metrics (the KPI list, e.g. bit_pp_kN)"));
    field(tr("t_end [s]"), tEnd_, tr("Run length of every case (empty: the scenario's t_end)"));
    // the scatter diagram on a row of its own: the form row is full at 1024 px
    auto* scatterRow = new QHBoxLayout;
    auto* scatterLabel = new QLabel(tr("Scatter diagram"), this);
    scatterLabel->setBuddy(scatter_);
    scatterRow->addWidget(scatterLabel);
    scatterRow->addWidget(scatter_, 1);
    scatter_->setToolTip(
          tr("A site's scatter diagram (CSV: Hs rows, Tp or Tz columns, occurrences). Its cells with p > 0 run instead "
             "of the Hs x Tp grid, and each lane shows its operable fraction, the share of the year it can drill"));
    auto* browse = new QPushButton(tr("Choose\u2026"), this);
    browse->setToolTip(tr("Choose a scatter diagram file"));
    scatterRow->addWidget(browse);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getOpenFileName(this, tr("Scatter diagram"), scatter_->text(), tr("CSV table (*.csv)"));
        if (!p.isEmpty()) setScatterFile(p);
    });
    connect(scatter_, &QLineEdit::textChanged, this, [this](const QString& t) {
        hs_->setEnabled(t.trimmed().isEmpty());
        tp_->setEnabled(t.trimmed().isEmpty());
    });
    runButton_ = new QPushButton(tr("Run study"), this);
    cancelButton_ = new QPushButton(tr("Cancel"), this);
    cancelButton_->setEnabled(false);
    form->addWidget(runButton_);
    form->addWidget(cancelButton_);
    col->addLayout(form);
    col->addLayout(scatterRow);
    auto* row = new QHBoxLayout;
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("not run yet"));  // "%v/%m" once a run starts
    row->addWidget(progress_, 1);
    status_ = new QLabel(tr("One table per lane; every lane runs on its own configuration."), this);
    makeMessageLabel(*status_);
    row->addWidget(status_, 2);
    col->addLayout(row);
    tables_ = new QWidget(this);
    tables_->setAutoFillBackground(true);
    tablesLayout_ = new QHBoxLayout(tables_);
    col->addWidget(tables_, 1);
    auto* bottom = new QHBoxLayout;
    auto* legend = new QLabel(this);
    legend->setTextFormat(Qt::RichText);
    legend->setText(tr("Cells: PASS or FAIL, then the KPI mean / worst over the seeds; the worst seed decides. "
                       "<span style='background:%1'>&nbsp;passes&nbsp;with&nbsp;room&nbsp;</span> "
                       "<span style='background:%2'>&nbsp;at&nbsp;the&nbsp;limit&nbsp;</span> "
                       "<span style='background:%3'>&nbsp;just&nbsp;fails&nbsp;</span> "
                       "<span style='background:%4;color:white'>&nbsp;fails&nbsp;</span> "
                       "<span style='background:%5'>&nbsp;not&nbsp;run&nbsp;</span> "
                       "(green and red at a margin of 50 % of the limit or more, shades between). Double-click a "
                       "cell to put every lane on that sea (its Hs and Tp, the scenario's own seed).")
                        .arg(kPassColor.name(), kLimitColor.name(), kJustFailsColor.name(), kFailColor.name(),
                             kNotRunColor.name()));
    legend->setWordWrap(true);
    bottom->addWidget(legend, 1);
    auto* csv = new QPushButton(tr("Export CSV\u2026"), this);
    auto* png = new QPushButton(tr("Export PNG\u2026"), this);
    bottom->addWidget(csv);
    bottom->addWidget(png);
    col->addLayout(bottom);

    connect(runButton_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancelButton_, &QPushButton::clicked, this, &OperabilityView::cancel);
    connect(csv, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Export operability CSV"), QStringLiteral("operability.csv"),
                                                       tr("CSV table (*.csv)"));
        if (!p.isEmpty()) {
            const QString err = exportCsv(p);
            setStatus(err.isEmpty() ? tr("Saved %1").arg(p) : err);
        }
    });
    connect(png, &QPushButton::clicked, this, [this] {
        const QString p = QFileDialog::getSaveFileName(this, tr("Export operability tables"), QStringLiteral("operability.png"),
                                                       tr("PNG image (*.png)"));
        if (!p.isEmpty()) {
            const QString err = exportPng(p);
            setStatus(err.isEmpty() ? tr("Saved %1").arg(p) : err);
        }
    });
    connect(job_, &StudyJob::progressed, this, [this](std::size_t done, std::size_t) {
        progress_->setValue(static_cast<int>(done));
        setStatus(progressText(*job_));
    });
    connect(job_, &StudyJob::finished, this, [this](bool cancelled, const QString& error) {
        wallSeconds_ = job_->elapsedSeconds();
        runButton_->setEnabled(true);
        cancelButton_->setEnabled(false);
        std::size_t n = 0, total = 0;
        for (int l = 0; l < studyCount(); ++l) {
            n += finishedCases(l);
            total += study(l).caseCount();
            updateTable(l);
        }
        if (!error.isEmpty()) setStatus(tr("Study failed: %1").arg(shortMessage(error)));
        else if (cancelled) setStatus(tr("Cancelled: %1 of %2 cases ran (shown).").arg(n).arg(total));
        else setStatus(tr("%1 cases in %2 s on %3 %4.").arg(n).arg(wallSeconds_, 0, 'f', 2).arg(jobs_).arg(jobs_ == 1 ? tr("job") : tr("jobs")));
        emit studyFinished(cancelled);
    });
    connect(&UnitChoice::instance(), &UnitChoice::changed, this, [this] {
        rebuildTables();
        for (int l = 0; l < studyCount(); ++l) updateTable(l);
    });
}

OperabilityView::~OperabilityView() = default;

void OperabilityView::setRequest(const QString& hs, const QString& tp, int seeds, const QString& criterion, double tEnd) {
    hs_->setText(hs);
    tp_->setText(tp);
    seeds_->setValue(seeds);
    criterion_->setText(criterion);
    tEnd_->setText(tEnd > 0 ? qstr(formatValue(tEnd)) : QString());
}

bool OperabilityView::running() const { return job_->running(); }
void OperabilityView::cancel() { job_->cancel(); }

bool OperabilityView::start() {
    if (job_->running()) return false;
    error_.clear();
    std::vector<Lane> lanes;
    const int n = source_.laneCount ? std::max(1, source_.laneCount()) : 1;
    try {
        study::OperabilityRequest req;
        req.hs = hs_->text().trimmed().toStdString();
        req.tp = tp_->text().trimmed().toStdString();
        req.seeds = seeds_->value();
        req.criterion = criterion_->text().trimmed().toStdString();
        const study::OperabilityFields fields{"Hs", "Tp", "Seeds", "Criterion", "Minimum probability", "Duration"};
        std::optional<study::ScatterDiagram> scatter;
        if (!scatter_->text().trimmed().isEmpty()) {
            scatter = study::loadScatterDiagram(scatter_->text().trimmed().toStdString());
            req.scatter = &*scatter;
            req.hs.clear();
            req.tp.clear();
        }
        for (int l = 0; l < n; ++l) {
            Lane lane;
            lane.scenario = source_.laneScenario ? source_.laneScenario(l) : Scenario{};
            Params base = lane.scenario.params;
            if (!tEnd_->text().trimmed().isEmpty()) {
                try {
                    base.setFromString("t_end", tEnd_->text().trimmed().toStdString());
                } catch (const std::invalid_argument& e) {
                    throw std::invalid_argument(std::string("t_end: ") + e.what());
                }
            }
            lane.study = study::makeOperabilityStudy(base, lane.scenario.events, req, fields);
            lane.results.assign(lane.study.caseCount(), std::nullopt);
            lanes.push_back(std::move(lane));
        }
    } catch (const std::exception& e) {
        error_ = (n > 1 ? tr("lane %1: ").arg(laneName(static_cast<int>(lanes.size()))) : QString()) + shortMessage(e.what());
        setStatus(error_);
        return false;
    }
    lanes_ = std::move(lanes);
    rebuildTables();
    std::size_t total = 0;
    std::vector<study::OperabilityStudy> studies;
    for (const Lane& l : lanes_) {
        total += l.study.caseCount();
        studies.push_back(l.study);
    }
    progress_->setRange(0, static_cast<int>(total));
    progress_->setFormat(QStringLiteral("%v/%m"));
    progress_->setValue(0);
    runButton_->setEnabled(false);
    cancelButton_->setEnabled(true);
    setStatus(tr("0/%1 cases on %2 %3").arg(total).arg(jobs_).arg(jobs_ == 1 ? tr("job") : tr("jobs")));
    StudyJob* job = job_;
    job_->start(
        total,
        [this, job, studies, total](const study::RunControl& control) {
            // the lanes one after another, each on every job; progress counts over all lanes
            std::size_t offset = 0;
            for (std::size_t l = 0; l < studies.size(); ++l) {
                if (control.cancel != nullptr && control.cancel->load()) break;
                study::RunControl c = control;
                c.progress = [&control, offset, total](const study::Progress& p) {
                    if (control.progress) control.progress({p.done + offset, total, p.index + offset});
                };
                const study::OperabilityStudy& s = studies[l];
                study::runOperability(s, c, study::CaseRange{0, s.caseCount()},
                                      [this, job, l](const study::OperabilityCaseResult& r) {
                                          job->post([this, l, r] {
                                              if (l >= lanes_.size() || r.c.index >= lanes_[l].results.size()) return;
                                              lanes_[l].results[r.c.index] = r;
                                              updateTable(static_cast<int>(l));
                                          });
                                      });
                offset += s.caseCount();
            }
        },
        jobs_);
    return true;
}

void OperabilityView::setScatterFile(const QString& path) { scatter_->setText(path); }

QString OperabilityView::csvText(int lane) const {
    const Lane& l = lanes_[static_cast<std::size_t>(lane)];
    const study::CaseRange all{0, l.study.caseCount()};
    std::string out = study::operabilityCsvHeader(l.study, study::Shard{1, 1}, all);
    for (const auto& r : l.results)
        if (r) out += study::operabilityCsvRow(l.study, *r);
    return qstr(out);
}

QString OperabilityView::exportCsv(const QString& path) const {
    if (lanes_.empty()) return tr("no study to export");
    for (int l = 0; l < studyCount(); ++l) {
        QString p = path;
        if (studyCount() > 1) {
            const QFileInfo fi(path);
            const QString suffix = fi.suffix().isEmpty() ? QString() : QStringLiteral(".") + fi.suffix();
            p = fi.dir().filePath(fi.completeBaseName() + QStringLiteral("-") + laneName(l) + suffix);
        }
        const QString err = writeBytes(csvText(l).toUtf8(), p);
        if (!err.isEmpty()) return err;
    }
    return {};
}

QString OperabilityView::exportPng(const QString& path) {
    const QPixmap shot = tables_->grab();
    QBuffer buf;
    buf.open(QIODevice::WriteOnly);
    if (!shot.save(&buf, "PNG")) return tr("cannot encode %1 as PNG").arg(path);
    return writeBytes(buf.data(), path);
}

bool OperabilityView::loadCell(int lane, int row, int col) {
    if (lane < 0 || lane >= studyCount() || !source_.loadIntoLaneA) return false;
    // the sea is lane A's for every lane: lane A's study gives the cell's parameters
    const Lane& l = lanes_.front();
    if (row < 0 || col < 0 || row >= static_cast<int>(l.study.hs.size()) || col >= static_cast<int>(l.study.tp.size()))
        return false;
    // the cell's first case: seed j = 0, the scenario's own seed
    const study::StudyCase c{0, l.study.hs[static_cast<std::size_t>(row)], l.study.tp[static_cast<std::size_t>(col)],
                             l.study.baseSeed()};
    source_.loadIntoLaneA(l.study.paramsFor(c));
    setStatus(tr("Every lane now runs on Hs %1 m, Tp %2 s, seed %3").arg(studyG4(c.hs), studyG4(c.tp)).arg(c.seed));
    return true;
}

void OperabilityView::setStatus(const QString& text) { status_->setText(text); }
QString OperabilityView::statusText() const { return status_->text(); }

}  // namespace heavelab::ui
