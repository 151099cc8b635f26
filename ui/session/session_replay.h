// SessionReplay: a saved session (session_file.h) played back without simulating — scrub to any
// time, play at 0.1x .. max. It owns:
//   * the session data (float64 record, events, actions, score);
//   * a float32 run record of it (RecordWriter.appendRow) and a RunStore over it, so the charts
//     draw a replay exactly as they draw a live run: the store's extent grows to the cursor;
//   * the console timeline: one ConsoleReport per 0.1 s (the console's rate), from a ConsoleFeed
//     fed the record's samples and the events at their times, as the worker does live.
// Thread: UI thread (Qt Core only). Playback is a 40 ms QTimer.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <memory>
#include <vector>

#include "ui/session/console_types.h"
#include "ui/session/run_store.h"
#include "ui/session/session_file.h"
#include "ui/session/session_types.h"

class QTimer;

namespace heavelab::ui {

class RecordWriter;

class SessionReplay : public QObject {
    Q_OBJECT
public:
    static constexpr int kFrameMs = 40;
    static constexpr double kConsoleInterval = 0.1;  // s of record per console report
    // "Max" playback: this many record seconds per second (the charts keep up; ~25 frames/s)
    static constexpr double kMaxSpeed = 200.0;
    static constexpr std::uint64_t kReplayRunId = 1;

    // recordDir: an empty directory for the float32 record (removed by its owner).
    SessionReplay(SessionData data, const QString& recordDir, QObject* parent = nullptr);
    ~SessionReplay() override;

    const SessionData& data() const { return data_; }
    const RunStore& store() const { return *store_; }
    double duration() const { return data_.time(data_.rows - 1); }
    double cursor() const { return cursor_; }
    long cursorRow() const;
    double speed() const { return speed_; }
    bool playing() const { return playing_; }
    const std::vector<ConsoleReport>& consoleTimeline() const { return timeline_; }
    const ConsoleReport& consoleAt(double t) const;
    QString error() const { return error_; }  // the float32 record could not be written

public slots:
    void seek(double t);
    void play();
    void pause();
    void setSpeed(double x);  // > 0; kAsFastAsPossible = kMaxSpeed

signals:
    void cursorChanged(double t);
    void batchReady(const heavelab::ui::SimBatch& batch);  // after the store has taken it
    void consoleReady(const heavelab::ui::ConsoleReport& report);
    void playingChanged(bool playing);

private:
    void publish();
    void frame();

    SessionData data_;
    std::unique_ptr<RecordWriter> writer_;
    std::unique_ptr<RunStore> store_;
    std::vector<ConsoleReport> timeline_;
    SignalRow static_{};
    std::vector<Marker> markers_;
    bool markersSent_ = false;
    double cursor_ = 0;
    double speed_ = 1.0;
    bool playing_ = false;
    QTimer* timer_ = nullptr;
    QElapsedTimer wall_;
    qint64 lastNs_ = 0;
    QString error_;
};

// The console timeline of a session: ConsoleReports every `interval` s of the record (the
// report at index i covers (i-1, i] * interval; the last one is final). Exposed for the tests.
std::vector<ConsoleReport> consoleTimeline(const SessionData& data, double interval);

}  // namespace heavelab::ui
