// The built heavelab-cli (HEAVELAB_CLI_PATH), started as a user would start it, for the UI tests
// that compare what the window writes with what the command line writes.
#pragma once

#include <QByteArray>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace heavelab::ui::test {

struct CliResult {
    int exitCode = -1;  // -1: did not start, crashed or timed out
    QByteArray out;
    QByteArray err;
};

inline CliResult runHeavelabCli(const QStringList& args, int timeoutMs = 120000) {
    QProcess p;
    p.start(QStringLiteral(HEAVELAB_CLI_PATH), args);
    CliResult r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    if (p.exitStatus() == QProcess::NormalExit) r.exitCode = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

// `heavelab-cli run <args> --csv <csvPath> --quiet`: the CSV it wrote, empty if the run failed
inline QByteArray heavelabCliCsv(QStringList args, const QString& csvPath) {
    args.prepend(QStringLiteral("run"));
    args << QStringLiteral("--csv") << csvPath << QStringLiteral("--quiet");
    if (runHeavelabCli(args).exitCode != 0) return {};
    QFile f(csvPath);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace heavelab::ui::test
