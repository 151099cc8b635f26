#include "ui/views/window/status_line.h"

#include <QFontMetrics>
#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QStringList>
#include <QToolButton>

#include <algorithm>
#include <string>

#include "model/analysis/plausibility.h"
#include "ui/session/messages.h"
#include "ui/session/run_store.h"

namespace heavelab::ui {
namespace {

constexpr int kProgressSteps = 1000;

void showProgress(QProgressBar* bar, QToolButton* cancel, double fraction) {
    if (fraction < 0) {
        bar->setRange(0, 0);  // busy
    } else {
        bar->setRange(0, kProgressSteps);
        bar->setValue(static_cast<int>(kProgressSteps * std::min(1.0, fraction)));
    }
    bar->show();
    cancel->show();
}

}  // namespace

StatusLine::StatusLine(QStatusBar& bar) : QObject(&bar), bar_(bar) {
    warning_ = new QLabel(&bar_);
    warning_->setObjectName(QStringLiteral("plausibilityWarning"));
    warning_->setStyleSheet(QStringLiteral("color: #b03a2e;"));
    warning_->setToolTip(tr("Plausibility checks of the model, over the last 0.1 s"));
    // a long warning is cut at this width (the whole text in the tooltip), never widening the window
    warning_->setMaximumWidth(warning_->fontMetrics().horizontalAdvance(QLatin1Char('x')) * 60);
    bar_.addPermanentWidget(warning_);
    warning_->hide();
    state_ = new QLabel(&bar_);
    time_ = new QLabel(&bar_);
    rtf_ = new QLabel(&bar_);
    record_ = new QLabel(&bar_);
    record_->setToolTip(tr("Size of the run record (all signals, float32) in the cache directory"));
    // each read-out as wide as its widest text, so the others do not jump as the numbers change
    const QFontMetrics fm = bar_.fontMetrics();
    const auto reserve = [&fm](QLabel* l, const QString& widest) {
        l->setMinimumWidth(fm.horizontalAdvance(widest) + 8);
        l->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    };
    reserve(state_, tr("Solver failed"));
    reserve(time_, tr("t = %1 s").arg(99999.99, 0, 'f', 2));
    reserve(rtf_, tr("RTF %1\u00d7").arg(9999));
    reserve(record_, tr("record %1 MB, charts from t = %2 s").arg(9999).arg(99999));
    for (QLabel* l : {state_, time_, rtf_}) bar_.addPermanentWidget(l);
    bar_.insertPermanentWidget(0, record_);

    csvProgress_ = new QProgressBar(&bar_);
    csvProgress_->setMaximumWidth(160);
    csvProgress_->setFormat(tr("CSV %p%"));
    csvCancel_ = new QToolButton(&bar_);
    csvCancel_->setText(tr("Cancel"));
    csvCancel_->setToolTip(tr("Cancel the CSV export (nothing is written)"));
    connect(csvCancel_, &QToolButton::clicked, this, &StatusLine::csvCancelRequested);
    bar_.insertPermanentWidget(0, csvCancel_);
    bar_.insertPermanentWidget(0, csvProgress_);

    reportProgress_ = new QProgressBar(&bar_);
    reportProgress_->setObjectName(QStringLiteral("reportProgress"));
    reportProgress_->setMaximumWidth(160);
    reportProgress_->setFormat(tr("Report KPIs %p%"));
    reportCancel_ = new QToolButton(&bar_);
    reportCancel_->setObjectName(QStringLiteral("reportCancel"));
    reportCancel_->setText(tr("Cancel"));
    reportCancel_->setToolTip(tr("Cancel the report (nothing is written)"));
    connect(reportCancel_, &QToolButton::clicked, this, &StatusLine::reportCancelRequested);
    bar_.insertPermanentWidget(0, reportCancel_);
    bar_.insertPermanentWidget(0, reportProgress_);
    hideCsvProgress();
    hideReportProgress();
    time_->setToolTip(tr("Simulated time"));
    rtf_->setToolTip(tr("Real-time factor: simulated seconds per wall-clock second"));
}

void StatusLine::showReplay(double t, bool playing) {
    replay_ = true;
    state_->setText(playing ? tr("Replay playing") : tr("Replay paused"));
    time_->setText(tr("t = %1 s").arg(t, 0, 'f', 2));
    time_->setToolTip(tr("Time in the replayed session"));
    rtf_->setText(tr("RTF \u2013"));
}

void StatusLine::showStatus(const RunStatus& st, const RunStore& recordA) {
    if (!replay_) {
        time_->setText(tr("t = %1 s").arg(st.simTime, 0, 'f', 2));
        time_->setToolTip(tr("Simulated time. CVODE: %1 steps, %2 RHS evaluations, %3 Jacobians; "
                             "%4 bit lift-offs, %5 touch-downs")
                              .arg(st.stats.steps)
                              .arg(st.stats.rhsEvals)
                              .arg(st.stats.jacEvals)
                              .arg(st.stats.liftOffs)
                              .arg(st.stats.touchDowns));
    }
    // a warning shown while it persists (a running run reports every 0.1 s; keep it while paused)
    if (st.state == RunState::kRunning || st.warnings != 0) {
        QStringList w;
        for (const std::string& d : describePlausibility(st.warnings))
            w << QString::fromStdString(d);
        showWarning(w.join(QStringLiteral("; ")));
    }
    record_->setText(
        st.recordTrimmed
            ? tr("record %1 MB, charts from t = %2 s")
                  .arg(static_cast<double>(st.recordBytes) / 1e6, 0, 'f', 0)
                  .arg(recordA.firstTime(), 0, 'f', 0)
            : tr("record %1 MB").arg(static_cast<double>(st.recordBytes) / 1e6, 0, 'f', 1));
    if (st.recordTrimmed && !trimAnnounced_) {
        trimAnnounced_ = true;
        emit notice(
            tr("The run record reached its size cap: the charts now start at a later time; "
               "the CSV export still covers the whole run"));
    }
    if (!st.recordTrimmed) trimAnnounced_ = false;
    if (!st.recordError.isEmpty()) showWarning(shortMessage(st.recordError));
    if (replay_) return;  // the replay's time and state stay
    if (st.state == RunState::kRunning && st.realTimeFactor > 0)  // the last measured figure
        rtf_->setText(
            tr("RTF %1\u00d7").arg(st.realTimeFactor, 0, 'f', st.realTimeFactor < 10 ? 2 : 0));
    else
        rtf_->setText(tr("RTF \u2013"));
    switch (st.state) {
        case RunState::kRunning:
            state_->setText(tr("Running"));
            break;
        case RunState::kPaused:
            state_->setText(tr("Paused"));
            break;
        case RunState::kFailed:
            state_->setText(tr("<b>Solver failed</b>"));
            break;
    }
}

void StatusLine::showWarning(const QString& text) {
    warning_->setText(warning_->fontMetrics().elidedText(text, Qt::ElideRight, warning_->maximumWidth()));
    warning_->setToolTip(text);
    warning_->setVisible(!text.isEmpty());
}

void StatusLine::showCsvProgress(double fraction) {
    showProgress(csvProgress_, csvCancel_, fraction);
}

void StatusLine::hideCsvProgress() {
    csvProgress_->hide();
    csvCancel_->hide();
}

void StatusLine::showReportProgress(double fraction) {
    showProgress(reportProgress_, reportCancel_, fraction);
}

void StatusLine::hideReportProgress() {
    reportProgress_->hide();
    reportCancel_->hide();
}

}  // namespace heavelab::ui
