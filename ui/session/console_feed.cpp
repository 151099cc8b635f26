#include "ui/session/console_feed.h"

#include <cmath>
#include <limits>

#include "model/signal_table.h"
#include "model/state.h"

namespace heavelab::ui {

struct ConsoleFeed::Impl {
    Params params;
    Sample last;
    unsigned raised = 0;
};

ConsoleFeed::ConsoleFeed(const Scenario& scenario) : d_(std::make_unique<Impl>()) { d_->params = scenario.params; }
ConsoleFeed::~ConsoleFeed() = default;

void ConsoleFeed::onSample(const Sample& s) {
    d_->last = s;
    ++samples_;
}

void ConsoleFeed::onEvent(const ScenarioEvent&, double, const Params& params) { d_->params = params; }

ConsoleReading ConsoleFeed::reading() const {
    ConsoleReading r;
    const Sample& s = d_->last;
    r.t = s.t;
    r.hookLoad = s.s.hookLoad;
    r.bitLoad = s.s.bitLoad;
    r.wobIndicator = std::numeric_limits<double>::quiet_NaN();
    r.stroke = s.s.stroke;
    r.ropeLoad = s.s.ropeLoad;
    return r;
}

ConsoleSetup ConsoleFeed::setup() const {
    ConsoleSetup u;
    u.wobSetpoint = d_->params[P::W_bit];
    u.strokeMax = 0.5 * d_->params[P::stroke_max];
    u.activeOn = d_->params.flag(P::active_on);
    u.subFitted = d_->params.flag(P::sub_on);
    return u;
}

unsigned ConsoleFeed::takeRaised() {
    const unsigned r = d_->raised;
    d_->raised = 0;
    return r;
}

ScoreSnapshot ConsoleFeed::score(bool) const { return {}; }
std::string ConsoleFeed::scoreJson() const { return {}; }

ConsoleReport ConsoleFeed::report(std::uint64_t runId, bool final) {
    ConsoleReport r;
    r.runId = runId;
    r.now = reading();
    r.raised = takeRaised() | r.now.alarms;
    r.setup = setup();
    r.score = score(final);
    return r;
}

Sample sampleFromRow(double t, const double* row) {
    auto v = [&](Sig s) { return row[static_cast<std::size_t>(s)]; };
    Sample s;
    s.t = t;
    s.s.heave = v(Sig::heave);
    s.s.comp = v(Sig::comp);
    s.s.block = v(Sig::block);
    s.s.upper = v(Sig::upper);
    s.s.lower = v(Sig::lower);
    s.s.bitPos = v(Sig::bit_pos);
    s.s.bitVel = v(Sig::bit_vel);
    s.s.stroke = v(Sig::stroke);
    s.s.bitLoad = v(Sig::bit_load);
    s.s.ropeLoad = v(Sig::rope_load);
    s.s.actForce = v(Sig::act_force);
    s.s.hookLoad = v(Sig::hook_load);
    s.s.lowerTension = v(Sig::lower_tension);
    s.s.subZ = v(Sig::sub_z);
    s.s.subForce = v(Sig::sub_force);
    s.s.airForce = v(Sig::air_force);
    s.s.airPressure = v(Sig::air_pressure);
    s.s.sub = s.s.subZ != 0.0 ? s.s.lower + s.s.subZ : 0.0;
    s.x[kX1HeavePos] = s.s.heave;
    s.x[kX5ActPos] = v(Sig::act_ext);
    s.x[kX7CompPos] = s.s.comp;
    s.x[kX9BlockPos] = s.s.block;
    s.x[kX11UpperPos] = s.s.upper;
    s.x[kX13LowerPos] = s.s.lower;
    s.x[kX15SubPos] = s.s.sub;
    return s;
}

}  // namespace heavelab::ui
