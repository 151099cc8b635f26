#include "ui/session/session_replay.h"

#include <QDir>
#include <QTimer>

#include <algorithm>
#include <cmath>

#include "ui/session/console_feed.h"
#include "ui/session/run_record.h"

namespace heavelab::ui {

std::vector<ConsoleReport> consoleTimeline(const SessionData& d, double interval) {
    std::vector<ConsoleReport> out;
    if (d.rows <= 0) return out;
    ConsoleFeed feed(d.scenario);
    Params params = d.scenario.params;
    std::size_t nextEvent = 0;
    const auto& events = d.scenario.events;
    const long stride = std::max(1L, std::lround(interval / d.dt));
    for (long k = 0; k < d.rows; ++k) {
        const double t = d.time(k);
        // events at or before t apply before the sample at t, as the model applies them
        while (nextEvent < events.size() && events[nextEvent].t <= t + 1e-9 * d.dt) {
            params = applyEvent(params, events[nextEvent]);
            feed.onEvent(events[nextEvent], events[nextEvent].t, params);
            ++nextEvent;
        }
        feed.onSample(sampleFromRow(t, d.row(k)));
        const bool last = k == d.rows - 1;
        if (k % stride == 0 || last) out.push_back(feed.report(SessionReplay::kReplayRunId, last));
    }
    return out;
}

SessionReplay::SessionReplay(SessionData data, const QString& recordDir, QObject* parent)
    : QObject(parent), data_(std::move(data)) {
    QDir().mkpath(recordDir);
    writer_ = std::make_unique<RecordWriter>(recordDir);
    writer_->begin(kReplayRunId);
    for (long k = 0; k < data_.rows; ++k) writer_->appendRow(data_.row(k));
    if (!writer_->flush()) error_ = writer_->error();
    store_ = std::make_unique<RunStore>(recordDir);
    if (data_.rows > 0)
        for (std::size_t i = 0; i < kSignalCount; ++i) static_[i] = static_cast<float>(data_.row(0)[i]);
    for (std::size_t i = 0; i < data_.scenario.events.size(); ++i) {
        const ScenarioEvent& e = data_.scenario.events[i];
        markers_.push_back({e.t, 0.0, MarkerKind::kEvent, QString::fromStdString(e.label), {}});
    }
    timeline_ = ui::consoleTimeline(data_, kConsoleInterval);
    timer_ = new QTimer(this);
    timer_->setInterval(kFrameMs);
    timer_->setTimerType(Qt::PreciseTimer);
    connect(timer_, &QTimer::timeout, this, &SessionReplay::frame);
    wall_.start();
    cursor_ = 0;
    publish();
}

SessionReplay::~SessionReplay() = default;

long SessionReplay::cursorRow() const {
    if (data_.rows <= 0) return 0;
    return std::clamp(static_cast<long>(std::floor(cursor_ / data_.dt + 1e-6)), 0L, data_.rows - 1);
}

const ConsoleReport& SessionReplay::consoleAt(double t) const {
    static const ConsoleReport kNone;
    if (timeline_.empty()) return kNone;
    // report i was taken at sample i * stride (the last at the last sample)
    const long stride = std::max(1L, std::lround(kConsoleInterval / data_.dt));
    const long k = std::clamp(static_cast<long>(std::floor(t / data_.dt + 1e-6)), 0L, data_.rows - 1);
    const auto i = static_cast<std::size_t>(k == data_.rows - 1 ? static_cast<long>(timeline_.size()) - 1 : k / stride);
    return timeline_[std::min(i, timeline_.size() - 1)];
}

void SessionReplay::seek(double t) {
    cursor_ = std::clamp(t, 0.0, duration());
    publish();
}

void SessionReplay::play() {
    if (cursor_ >= duration()) cursor_ = 0;  // from the start again
    playing_ = true;
    lastNs_ = wall_.nsecsElapsed();
    timer_->start();
    emit playingChanged(true);
}

void SessionReplay::pause() {
    timer_->stop();
    if (playing_) {
        playing_ = false;
        emit playingChanged(false);
    }
}

void SessionReplay::setSpeed(double x) { speed_ = std::isinf(x) ? kMaxSpeed : (x > 0 ? x : 1.0); }

void SessionReplay::frame() {
    const qint64 now = wall_.nsecsElapsed();
    const double dtWall = std::min(static_cast<double>(now - lastNs_) * 1e-9, 0.25);
    lastNs_ = now;
    cursor_ = std::min(duration(), cursor_ + speed_ * dtWall);
    publish();
    if (cursor_ >= duration()) pause();
}

void SessionReplay::publish() {
    SimBatch b;
    b.runId = kReplayRunId;
    b.lane = 0;
    b.dt = data_.dt;
    b.firstRow = writer_->firstRow();
    b.rows = std::min(writer_->writtenRows(), cursorRow() + 1);
    b.staticRow = static_;
    if (!markersSent_) {
        b.markers = markers_;
        markersSent_ = true;
    }
    store_->apply(b);
    emit batchReady(b);
    emit consoleReady(consoleAt(cursor_));
    emit cursorChanged(cursor_);
}

}  // namespace heavelab::ui
