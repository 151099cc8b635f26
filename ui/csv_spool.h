// Whole-run CSV spool: every output sample of the current run, written with the model's
// writeCsvHeader/writeCsvRow (the exact heavelab-cli format) into a temporary file, so the run
// is never held in memory. The CSV export copies the spool into the target file atomically.
//
// Thread: owned and used only by the SimWorker (worker thread).
#pragma once

#include <QString>
#include <QTemporaryFile>

#include <cstdint>
#include <sstream>

#include "model/signals.h"

namespace heavelab::ui {

class CsvSpool {
public:
    // Spool size cap: about 10 h of simulated time at 200 Hz. Past it, rows are dropped and
    // full() reports it (the export then holds the run up to that point).
    static constexpr std::int64_t kDefaultLimitBytes = std::int64_t{2} << 30;

    explicit CsvSpool(std::int64_t limitBytes = kDefaultLimitBytes);

    bool isOpen() const { return open_; }
    QString errorString() const { return error_; }

    // Drops everything (a new run starts at t = 0) and writes the header again.
    void truncate();
    void write(const Sample& sample);
    bool full() const { return full_; }
    std::int64_t rows() const { return rows_; }
    std::int64_t bytes() const;

    // Flushes, then copies the spool to path through a QSaveFile (atomic replace).
    // Returns an empty string on success, else a message naming the file and the cause.
    QString copyTo(const QString& path);

private:
    void flushBuffer();

    QTemporaryFile file_;
    mutable std::ostringstream buffer_;  // mutable: tellp() is not const
    std::int64_t limit_;
    std::int64_t written_ = 0;  // bytes already in file_
    std::int64_t rows_ = 0;
    bool open_ = false;
    bool full_ = false;
    QString error_;
};

}  // namespace heavelab::ui
