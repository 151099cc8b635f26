// heavelab_ui_perf: manual performance probe of the whole application (not part of ctest).
//   heavelab_ui_perf cpu [WALL_SECONDS=20] [LANES=1]
//                                              CPU use of the process at 1x (A3; lanes B = I1,
//                                              C = L1 on its sea), % of one core
//   heavelab_ui_perf memory [SIM_SECONDS=3600] [SPEED=10|max] [console]
//                                              RSS while running A3 for that long, sampled
//                                              every 300 simulated s (10x) or hour (max),
//                                              with the 1 h and 24 h figures marked;
//                                              "console": with the driller's console open
//                                              (one simulated day at Max: memory 86400 max console)
// Run it under Xvfb (xvfb-run -a -s "-screen 0 1600x1000x24") for a real X11 window, or with
// QT_QPA_PLATFORM=offscreen.
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QTimer>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/session/sim_controller.h"

using namespace heavelab::ui;

namespace {

double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

long rssKb() {
    QFile f(QStringLiteral("/proc/self/status"));
    if (!f.open(QIODevice::ReadOnly)) return -1;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:")) return line.mid(6).trimmed().split(' ').first().toLong();
    return -1;
}

int usage() {
    std::fprintf(stderr, "usage: heavelab_ui_perf cpu [WALL_SECONDS] | memory [SIM_SECONDS] [10|max] [console]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usage();
    const std::string mode = argv[1];
    QApplication app(argc, argv);
    MainWindow::Options o;
    o.useSettings = false;
    o.interactive = false;
    MainWindow w(o);
    w.resize(1600, 1000);
    w.show();
    w.loadPreset(QStringLiteral("A3"));
    const int lanes = mode == "cpu" && argc > 3 ? std::atoi(argv[3]) : 1;
    if (lanes >= 2) w.addLane(QStringLiteral("I1"));
    if (lanes >= 3) w.addLane(QStringLiteral("L1"));
    // experiments: HEAVELAB_PERF_HIDE=docks|charts|all hides parts of the window
    const QByteArray hide = qgetenv("HEAVELAB_PERF_HIDE");
    if (hide == "docks" || hide == "all")
        for (QDockWidget* d : w.findChildren<QDockWidget*>()) d->hide();
    if (hide == "charts" || hide == "all") w.plotPanel()->hide();

    QElapsedTimer wall;
    wall.start();
    if (mode == "cpu") {
        const double seconds = argc > 2 ? std::atof(argv[2]) : 20.0;
        w.setSpeed(1.0);
        w.start();
        double cpu0 = 0, wall0 = 0, sim0 = 0;
        // 2 s warm-up, then measure
        QTimer::singleShot(2000, &app, [&] {
            cpu0 = cpuSeconds();
            wall0 = static_cast<double>(wall.elapsed()) * 1e-3;
            sim0 = w.controller().status().simTime;
        });
        QTimer::singleShot(static_cast<int>((2.0 + seconds) * 1000), &app, [&] {
            const double cpu = cpuSeconds() - cpu0;
            const double dw = static_cast<double>(wall.elapsed()) * 1e-3 - wall0;
            const double ds = w.controller().status().simTime - sim0;
            std::printf("platform %s: 1x run, %.1f s wall, %.1f s simulated, CPU %.2f s = %.1f %% "
                        "of one core, RSS %ld kB\n",
                        qPrintable(QGuiApplication::platformName()), dw, ds, cpu, 100.0 * cpu / dw,
                        rssKb());
            app.quit();
        });
        return app.exec();
    }
    if (mode == "memory") {
        const double simSeconds = argc > 2 ? std::atof(argv[2]) : 3600.0;
        const bool max = argc > 3 && std::strcmp(argv[3], "max") == 0;
        if (argc > 4 && std::strcmp(argv[4], "console") == 0) w.showConsole();
        w.setStopTime(simSeconds);
        w.setSpeed(max ? kAsFastAsPossible : 10.0);
        w.start();
        // every 300 simulated s at 10x, every simulated hour at Max (a day runs in about two
        // minutes there); the first hour and the day are marked
        const double step = max ? 3600.0 : 300.0;
        double nextReport = 60.0;
        QTimer poll;
        QObject::connect(&poll, &QTimer::timeout, &app, [&] {
            const RunStatus& st = w.controller().status();
            if (st.simTime >= nextReport || st.state != RunState::kRunning) {
                const bool hour = nextReport == 3600.0, day = std::abs(st.simTime - 86400.0) < 1.0;
                std::printf("sim %7.0f s  wall %6.1f s  RSS %7ld kB  (%zu chart points)%s\n", st.simTime,
                            static_cast<double>(wall.elapsed()) * 1e-3, rssKb(),
                            static_cast<std::size_t>(w.plotPanel()->pointCount()),
                            day ? "  <- 24 h" : hour ? "  <- 1 h" : "");
                std::fflush(stdout);
                nextReport = std::max(nextReport + 1.0, (std::floor(st.simTime / step) + 1.0) * step);
            }
            if (st.state != RunState::kRunning && st.simTime >= simSeconds - 0.01) app.quit();
        });
        poll.start(200);
        return app.exec();
    }
    return usage();
}
