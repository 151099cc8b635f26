#include "ui/session/record_directory.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace heavelab::ui {

QString RecordDirectory::defaultBase() {
    return QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + QStringLiteral("/runs");
}

QString RecordDirectory::prepare(const QString& base) {
    const QString root = base.isEmpty() ? defaultBase() : base;
    QDir().mkpath(root);
    // remove what dead processes left: "<pid>-XXXXXX" whose /proc/<pid> is gone
    const QDir d(root);
    for (const QFileInfo& fi : d.entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        bool ok = false;
        const qint64 pid = fi.fileName().section(QLatin1Char('-'), 0, 0).toLongLong(&ok);
        if (ok && pid > 0 && pid != QCoreApplication::applicationPid() &&
            !QFileInfo::exists(QStringLiteral("/proc/%1").arg(pid)))
            QDir(fi.absoluteFilePath()).removeRecursively();
    }
    return root + QStringLiteral("/%1-XXXXXX").arg(QCoreApplication::applicationPid());
}

RecordDirectory::RecordDirectory(const QString& base) : dir_(prepare(base)) {}

}  // namespace heavelab::ui
