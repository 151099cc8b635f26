// The run record: every output sample of a run, all signals of the model's signal table as
// float32 (72 bytes a row, 51.8 MB per simulated hour at the default 200 Hz), in segment files
// of kSegmentRows rows under the session's cache directory (QStandardPaths::CacheLocation,
// removed on exit; see RecordDirectory). Row k is the sample at t = k * dt_out.
//
// float32 is for the charts and the cursor read-out (7 significant digits: 0.1 um on a
// compensator position, 4 mN on the bit load). Exact numbers never come from here: the CSV
// export recomputes the run from its recipe (run_recipe.h), the KPIs use the worker's doubles.
//
// THREADING: one RecordWriter per run, owned by the SimWorker (worker thread); any number of
// RecordReaders on the UI thread map the same files read-only. The writer publishes how many
// rows are complete through the queued SimBatch; a reader touches only rows it was told about,
// so the files need no lock (the page cache keeps write() and MAP_SHARED coherent on Linux).
// When the record exceeds its cap the writer unlinks the oldest segment; a reader that still
// maps it keeps valid memory until it unmaps (POSIX unlink semantics).
#pragma once

#include <QString>

#include <cstdint>
#include <vector>

#include "model/physics/signal_table.h"

namespace heavelab::ui {

inline constexpr long kSegmentRows = 1L << 16;  // 327.68 s at 200 Hz, 4.7 MB
inline constexpr std::size_t kRowFloats = kSignalCount;
inline constexpr std::int64_t kRowBytes = static_cast<std::int64_t>(kRowFloats * sizeof(float));
// Default cap of the files of one run: ~20.7 simulated hours at 200 Hz; older segments go first.
// (Removing a 2 GiB record on exit took over a second of the 2 s a close may take.)
inline constexpr std::int64_t kDefaultRecordCapBytes = std::int64_t{1} << 30;

QString recordSegmentPath(const QString& dir, std::uint64_t runId, long segment);

class RecordWriter {
public:
    RecordWriter(QString dir, std::int64_t capBytes = kDefaultRecordCapBytes);
    ~RecordWriter();
    RecordWriter(const RecordWriter&) = delete;
    RecordWriter& operator=(const RecordWriter&) = delete;

    // Removes the files of the previous run and starts run runId at row 0.
    void begin(std::uint64_t runId);
    // Starts run runId with the current run's rows [firstRow, keepRows) (a backtrack): they are
    // copied into new files, the old run's files are removed (readers keep their maps).
    void restart(std::uint64_t runId, long keepRows);
    void append(const Sample& s);
    // One row of signal-table values (kRowFloats, SI), stored as float32: a session replay.
    void appendRow(const double* values);
    // Writes the buffered rows; false (and error()) on an I/O failure, after which appends are
    // dropped (the charts stop; the CSV export still recomputes the whole run).
    bool flush();
    long rows() const { return rows_ + static_cast<long>(buffer_.size() / kRowFloats); }
    long writtenRows() const { return rows_; }  // rows a reader may read
    long firstRow() const { return firstRow_; }
    bool failed() const { return !error_.isEmpty(); }
    QString error() const { return error_; }
    std::int64_t bytesOnDisk() const;
    const QString& dir() const { return dir_; }

private:
    bool openSegment(long seg);
    void closeSegment();
    void removeRun();

    QString dir_;
    long capSegments_;
    std::uint64_t runId_ = 0;
    long rows_ = 0;      // rows written to files
    long firstRow_ = 0;  // oldest row still on disk
    long openSeg_ = -1;
    int fd_ = -1;
    std::vector<float> buffer_;
    QString error_;
};

class RecordReader {
public:
    // At most this many segments stay mapped (~75 MB of address space and, at most, of RSS):
    // a long session touches every segment once while following live, and mapped pages count.
    static constexpr int kMaxMappedSegments = 16;
    RecordReader() = default;
    ~RecordReader();
    RecordReader(const RecordReader&) = delete;
    RecordReader& operator=(const RecordReader&) = delete;

    void open(const QString& dir, std::uint64_t runId);
    void close();
    // Rows [firstRow, rows) are complete on disk.
    void setExtent(long firstRow, long rows);
    long firstRow() const { return firstRow_; }
    long rows() const { return rows_; }
    // The row's kRowFloats values, or nullptr if k is outside the extent or unreadable.
    const float* row(long k) const;

private:
    const float* mapSegment(long seg) const;
    void unmapBelow(long seg);
    void unmapLeastRecent() const;

    QString dir_;
    std::uint64_t runId_ = 0;
    long firstRow_ = 0, rows_ = 0;
    mutable std::vector<void*> maps_;  // per segment, nullptr = not mapped
    mutable std::vector<std::uint64_t> used_;  // per segment: last use (for unmapping)
    mutable std::uint64_t clock_ = 0;
    mutable int mapped_ = 0;
};

}  // namespace heavelab::ui
