// Where the run records of this process live: <CacheLocation>/runs/<pid>-XXXXXX (for example
// ~/.cache/HeaveLab/heavelab/runs/4711-a8Zq2b), created at start and removed with everything in
// it when the process ends normally. Directories left by a process that died (its pid no longer
// runs) are removed at the next start, so a crash never leaves the cache growing.
// Thread: created and destroyed on the UI thread; path() may be read from any thread.
#pragma once

#include <QString>
#include <QTemporaryDir>

namespace heavelab::ui {

class RecordDirectory {
public:
    // base: parent directory; empty = the user's cache location.
    explicit RecordDirectory(const QString& base = QString());
    bool isValid() const { return dir_.isValid(); }
    QString path() const { return dir_.path(); }
    QString errorString() const { return dir_.errorString(); }
    static QString defaultBase();

private:
    static QString prepare(const QString& base);
    QTemporaryDir dir_;
};

}  // namespace heavelab::ui
