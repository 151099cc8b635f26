// Shared helpers of the UI tests.
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>

#include <QSize>
#include <QString>

#include <cmath>
#include <functional>
#include <memory>

#include "model/io/scenario.h"
#include "ui/session/run_store.h"
#include "ui/session/sim_controller.h"
#include "ui/views/main_window.h"

namespace heavelab::ui::test {

// Processes events until pred() holds or timeoutMs passes; returns pred().
inline bool waitUntil(const std::function<bool()>& pred, int timeoutMs = 10000) {
    QElapsedTimer t;
    t.start();
    while (!pred()) {
        if (t.elapsed() > timeoutMs) return false;
        QTest::qWait(2);
    }
    return true;
}

inline constexpr double kDt = 0.005;  // dt_out of the presets, s

// A shown window without remembered settings, handed out once its first run is reported (a
// later restart is then told apart from it by its run id).
inline std::unique_ptr<MainWindow> makeWindow(QSize size = QSize(1600, 1000), bool interactive = true,
                                              const QString& recordBase = QString()) {
    MainWindow::Options o;
    o.useSettings = false;
    o.interactive = interactive;
    o.recordBase = recordBase;
    auto w = std::make_unique<MainWindow>(o);
    w->resize(size);
    w->show();
    waitUntil([&] { return w->controller().status().runId > 0; });
    return w;
}

// Loads a preset and waits until the worker runs it (new run, its parameters applied).
inline bool loadAndWait(MainWindow& w, const char* id) {
    const auto before = w.controller().status().runId;
    if (!w.loadPreset(QString::fromLatin1(id))) return false;
    const Params want = presetById(id).params;
    return waitUntil([&] { return w.controller().status().runId > before && w.controller().params() == want; });
}

// Runs as fast as possible to t and waits until the run paused there in every lane.
inline bool runTo(MainWindow& w, double t, int timeoutMs = 60000) {
    w.setStopTime(t);
    w.setSpeed(kAsFastAsPossible);
    w.start();
    return waitUntil([&] {
        const RunStatus& st = w.controller().status();
        if (st.state != RunState::kPaused || std::abs(st.simTime - t) >= 0.5 * kDt) return false;
        for (int l = 0; l < w.controller().laneCount(); ++l)
            if (std::abs(w.controller().runStore(l).lastTime() - t) >= 0.5 * kDt) return false;
        return true;
    }, timeoutMs);
}

}  // namespace heavelab::ui::test
