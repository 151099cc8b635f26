// The running desktop application is interrupted at random moments (SIGTERM, SIGINT,
// QProcess::terminate) and must be gone within 2 s each time. Only the built `heavelab`
// executable is used (next to heavelab-cli), started as a user would start it:
// `heavelab --preset A3 --speed max --start` under QT_QPA_PLATFORM=offscreen. 20 rounds with a
// fixed seed, about 30 s in all. The app quits on SIGINT/SIGTERM as on File > Quit (worker
// stopped, run record removed); measured is the time from the signal to the process being gone,
// and that its record directory is gone too. Every fourth round interrupts the start-up (the
// record may not exist yet); the others first see the record made, then interrupt start-up,
// first chunks or full-speed running, so a record that is never made fails as one left behind
// does. Never SIGKILL, except to clean up after a round that already failed.
#include <QDir>
#include <QDirIterator>
#include <QTemporaryDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTest>

#include <signal.h>

#include <random>

class GuiKillTest : public QObject {
    Q_OBJECT
  private slots:
    void exitsWithin2sAfterSignalsAtRandomMoments();
};

void GuiKillTest::exitsWithin2sAfterSignalsAtRandomMoments() {
    const QString exe =
        QFileInfo(QStringLiteral(HEAVELAB_CLI_PATH)).dir().filePath(QStringLiteral("heavelab"));
    QVERIFY2(QFileInfo(exe).isExecutable(), qPrintable(exe));
    std::mt19937 rng(20261215u);  // fixed: the same moments on every run
    std::uniform_int_distribution<int> delayMs(50, 1200);
    constexpr int kRounds = 20;
    qint64 worstMs = 0;
    QTemporaryDir cacheDir;
    for (int round = 0; round < kRounds; ++round) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        const QString cache = cacheDir.path();
        env.insert(QStringLiteral("XDG_CACHE_HOME"), cache);
        p.setProcessEnvironment(env);
        p.start(exe, {QStringLiteral("--preset"), QStringLiteral("A3"), QStringLiteral("--speed"),
                      QStringLiteral("max"), QStringLiteral("--start")});
        QVERIFY2(p.waitForStarted(5000), qPrintable(p.errorString()));
        const qint64 pid = p.processId();
        // this process's run record: <cache>/.../runs/<pid>-XXXXXX
        const auto record = [&cache, pid] {
            QDirIterator it(cache, {QStringLiteral("%1-*").arg(pid)}, QDir::Dirs,
                            QDirIterator::Subdirectories);
            return it.hasNext() ? it.next() : QString();
        };
        const bool startUpRound = round % 4 == 0;
        if (!startUpRound) {
            QTRY_VERIFY2_WITH_TIMEOUT(
                !record().isEmpty(),
                qPrintable(QStringLiteral("round %1: no run record made").arg(round)), 10000);
        }
        const int wait = delayMs(rng);  // start-up, first chunks or full-speed running
        QTest::qWait(wait);
        QCOMPARE(p.state(), QProcess::Running);  // still up: it must not exit by itself
        const int action = round % 3;
        QElapsedTimer t;
        t.start();
        if (action == 0)
            ::kill(static_cast<pid_t>(p.processId()), SIGTERM);
        else if (action == 1)
            ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        else
            p.terminate();
        const bool gone = p.waitForFinished(2000);
        const qint64 ms = t.elapsed();
        if (!gone) {
            p.kill();  // cleanup only; the round has failed
            p.waitForFinished(2000);
        }
        worstMs = std::max(worstMs, ms);
        qInfo("round %2d: %s after %4d ms -> %s in %lld ms (%s)", round,
              action == 0   ? "SIGTERM"
              : action == 1 ? "SIGINT"
                            : "terminate()",
              wait, gone ? "exited" : "STILL RUNNING", static_cast<long long>(ms),
              p.exitStatus() == QProcess::NormalExit ? "normal exit" : "ended by the signal");
        QVERIFY2(gone,
                 qPrintable(QStringLiteral("round %1: not gone 2 s after the signal").arg(round)));
        // the run record went with it: no directory of this process left in the cache
        QVERIFY2(record().isEmpty(),
                 qPrintable(QStringLiteral("round %1: run record left behind").arg(round)));
    }
    qInfo("worst time to exit: %lld ms", static_cast<long long>(worstMs));
}

QTEST_GUILESS_MAIN(GuiKillTest)
#include "gui_kill_test.moc"
