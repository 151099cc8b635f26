#include "ui/session/console_feed.h"

#include <cmath>
#include <limits>

#include <algorithm>

#include "model/physics/model_setup.h"
#include "model/training/rig_instruments.h"
#include "model/training/scoring.h"
#include "model/physics/signal_table.h"
#include "model/physics/state.h"
#include "model/training/wob_setpoint.h"

namespace heavelab::ui {

struct ConsoleFeed::Impl {
    Params params;
    ModelConstants c;
    std::unique_ptr<RigInstruments> inst;
    std::unique_ptr<Scorer> scorer;
    double wobBand = 0;
    InstrumentReading last;
    bool any = false;
    unsigned raised = 0;
};

namespace {

unsigned alarmBits(const RigAlarms& a) {
    return (a.strokeLimit ? kAlarmStrokeLimit : 0u) | (a.bitOffBottom ? kAlarmBitOffBottom : 0u) |
           (a.ropeOverload ? kAlarmRopeOverload : 0u);
}

}  // namespace

ConsoleFeed::ConsoleFeed(const Scenario& scenario) : d_(std::make_unique<Impl>()) {
    d_->params = scenario.params;
    d_->c = buildModelConstants(d_->params);
    d_->inst = std::make_unique<RigInstruments>(d_->params, d_->c);
    // as heavelab-cli run --score: a scenario without a "scoring" section gets the default rules
    const ScoringConfig cfg = scenario.scoring.value_or(ScoringConfig{});
    d_->scorer = std::make_unique<Scorer>(cfg, d_->params, scenario.events);
    for (const RuleConfig& r : cfg.rules)
        if (r.kind == RuleKind::kWobBand) d_->wobBand = r.limit;
}

ConsoleFeed::~ConsoleFeed() = default;

std::unique_ptr<ConsoleFeed> ConsoleFeed::clone() const {
    std::unique_ptr<ConsoleFeed> c(new ConsoleFeed);
    c->d_ = std::make_unique<Impl>();
    c->d_->params = d_->params;
    c->d_->c = d_->c;
    c->d_->inst = std::make_unique<RigInstruments>(*d_->inst);
    c->d_->scorer = std::make_unique<Scorer>(*d_->scorer);
    c->d_->wobBand = d_->wobBand;
    c->d_->last = d_->last;
    c->d_->any = d_->any;
    c->d_->raised = d_->raised;
    c->samples_ = samples_;
    return c;
}

void ConsoleFeed::onSample(const Sample& s) {
    d_->last = d_->inst->update(s);
    d_->any = true;
    d_->raised |= alarmBits(d_->last.alarms);
    d_->scorer->onSample(s);
    ++samples_;
}

void ConsoleFeed::onEvent(const ScenarioEvent& e, double t, const Params& params) {
    d_->params = params;
    d_->c = buildModelConstants(params);
    d_->inst->setParams(params, d_->c);
    d_->scorer->onEvent(e, t);
}

ConsoleReading ConsoleFeed::reading() const {
    ConsoleReading r;
    const InstrumentReading& m = d_->last;
    r.t = m.t;
    r.hookLoad = m.hookLoad;
    r.wobIndicator = m.wobIndicator;
    r.bitLoad = m.bitLoad;
    r.stringSensor = d_->params.flag(P::sub_on) ? m.stringLoadWob : std::numeric_limits<double>::quiet_NaN();
    r.stroke = m.stroke;
    r.ropeLoad = m.ropeLoad;
    r.alarms = alarmBits(m.alarms);
    return r;
}

ConsoleSetup ConsoleFeed::setup() const {
    ConsoleSetup u;
    const InstrumentReading& m = d_->last;
    u.wobSetpoint = d_->any ? m.wobSetpoint : wobSetpoint(d_->params, d_->c);
    u.wobBand = d_->wobBand;
    u.strokeMax = 0.5 * d_->params[P::stroke_max];
    u.strokeWarn = m.strokeWarn;
    u.strokeAlarm = m.strokeLimit;
    u.ropeLimit = m.ropeOverloadLimit;
    // full scale: the off-bottom hook load with a third to spare, in 250 kN steps
    u.hookLoadMax = std::max(250e3, std::ceil(1.35 * m.hookLoadZero / 250e3) * 250e3);
    u.activeOn = d_->params.flag(P::active_on);
    u.subFitted = d_->params.flag(P::sub_on);
    return u;
}

unsigned ConsoleFeed::takeRaised() {
    const unsigned r = d_->raised;
    d_->raised = 0;
    return r;
}

ScoreSnapshot ConsoleFeed::score(bool final) const {
    ScoreSnapshot out;
    const ScoreReport rep = d_->scorer->report();
    out.valid = true;
    out.t = d_->last.t;
    out.score = rep.score;
    out.final = final;
    for (const RuleScore& r : rep.rules)
        out.rules.push_back({QString::fromStdString(r.name), r.value, QString::fromStdString(r.unit == "-" ? std::string() : r.unit),
                             r.points, r.maxPoints});
    return out;
}

std::string ConsoleFeed::scoreJson() const { return scoreReportToJson(d_->scorer->report()); }

ScoreReport ConsoleFeed::scoreReport() const { return d_->scorer->report(); }

InstrumentReading ConsoleFeed::instruments() const { return d_->last; }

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
