// The re-run of a session with its snapshots and backtracks (session_rerun.h).
#include "ui/session/session_rerun.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "model/physics/signal_table.h"

namespace heavelab::ui {
namespace {

// Passes on the first `rows` samples only.
struct FirstRows : SampleSink {
    SampleSink& to;
    long rows, n = 0;
    FirstRows(SampleSink& t, long r) : to(t), rows(r) {}
    void onSample(const Sample& s) override {
        if (n++ < rows) to.onSample(s);
    }
    void onEvent(const ContactEvent& e) override { to.onEvent(e); }
    void onScheduledEvent(const ScenarioEvent& e, double t) override { to.onScheduledEvent(e, t); }
};

}  // namespace

void rerunSession(const SessionData& s, SampleSink& sink) {
    if (s.rows <= 0) return;
    const Scenario& sc = s.scenario;
    validateEvents(sc.params, sc.events);
    // the sample index of each snapshot (the recorded times are k * dt) and how many backtracks
    // went back to it
    std::map<long, int> restarts;
    for (const SessionEdit& e : s.edits)
        if (e.isSnapshot()) restarts.emplace(std::lround(e.t / s.dt), 0);
    for (const SessionBacktrack& b : s.backtracks) {
        const auto it = restarts.find(std::lround(b.t / s.dt));
        if (it == restarts.end())
            throw std::invalid_argument("session: a backtrack to t = " + formatValue(b.t) + " s, where no snapshot was taken");
        ++it->second;
    }
    FirstRows out(sink, s.rows);
    Simulation sim(sc.params);
    if (!sc.events.empty()) sim.setEventSchedule(EventSchedule(sc.events));
    for (const auto& [k, backtracks] : restarts) {
        if (k >= s.rows) break;
        if (k >= 0) sim.advanceTo(static_cast<double>(k) * s.dt, out);
        const SimulationSnapshot snap = sim.snapshot();
        // a backtrack continues from the snapshot's copy of the state, not from the run that
        // went on past it
        for (int i = 0; i < backtracks; ++i) sim.restore(snap);
    }
    sim.advanceTo(static_cast<double>(s.rows - 1) * s.dt, out);
}

std::vector<double> rerunSessionRecord(const SessionData& s) {
    struct Rows : SampleSink {
        std::vector<double>& v;
        explicit Rows(std::vector<double>& o) : v(o) {}
        void onSample(const Sample& smp) override {
            for (const SignalSpec& sp : signalTable()) v.push_back(sp.read(smp));
        }
    };
    std::vector<double> v;
    v.reserve(static_cast<std::size_t>(std::max(0L, s.rows)) * kSignalCount);
    Rows rows(v);
    rerunSession(s, rows);
    return v;
}

}  // namespace heavelab::ui
