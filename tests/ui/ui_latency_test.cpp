// Responsiveness: while the model runs as fast as possible (the worker thread saturated), the
// UI thread still answers within 50 ms. A probe thread posts an event to the UI thread every
// 20 ms for 3 s (as input would arrive) and we measure how long each waits until it runs,
// while the charts refresh at their normal rate.
#include <QElapsedTimer>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/session/sim_controller.h"
#include "ui_test_util.h"

using namespace heavelab::ui;

class UiLatencyTest : public QObject {
    Q_OBJECT
private slots:
    void uiAnswersWithin50msAtFullSpeed();
};

void UiLatencyTest::uiAnswersWithin50msAtFullSpeed() {
    MainWindow::Options o;
    o.useSettings = false;
    MainWindow w(o);
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.loadPreset(QStringLiteral("A3")));
    w.setSpeed(kAsFastAsPossible);
    w.start();
    QVERIFY(test::waitUntil([&] { return w.controller().status().simTime > 10.0; }));

    std::vector<double> latencies;  // UI thread only
    QElapsedTimer clock;
    clock.start();
    std::atomic<bool> stop{false};
    std::thread prober([&] {
        while (!stop) {
            const qint64 posted = clock.nsecsElapsed();
            QMetaObject::invokeMethod(&w, [&latencies, &clock, posted] {
                latencies.push_back(static_cast<double>(clock.nsecsElapsed() - posted) * 1e-6);
            }, Qt::QueuedConnection);
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    });
    const double t0 = w.controller().status().simTime;
    QTest::qWait(3000);
    stop = true;
    prober.join();
    QTest::qWait(100);
    const double simulated = w.controller().status().simTime - t0;
    QVERIFY(w.controller().isRunning());

    std::sort(latencies.begin(), latencies.end());
    QVERIFY(latencies.size() > 50);
    const double median = latencies[latencies.size() / 2];
    const double p95 = latencies[latencies.size() * 95 / 100];
    const double worst = latencies.back();
    qInfo("UI latency at full speed: median %.2f ms, p95 %.2f ms, max %.2f ms (%zu probes); "
          "simulated %.0f s in 3 s wall (%.0fx), %zu chart points",
          median, p95, worst, latencies.size(), simulated, simulated / 3.0,
          static_cast<std::size_t>(w.plotPanel()->pointCount()));
    QVERIFY(p95 < 50.0);
    QVERIFY(simulated > 300.0);  // it really ran fast meanwhile
}

QTEST_MAIN(UiLatencyTest)
#include "ui_latency_test.moc"
