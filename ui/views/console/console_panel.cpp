#include "ui/views/console/console_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "ui/views/console/alarm_lamp.h"
#include "ui/views/console/bar_gauge.h"
#include "ui/views/console/score_panel.h"
#include "ui/views/unit_choice.h"

namespace heavelab::ui {
namespace {

const QColor kAmber(0xe0, 0x9a, 0x1f);
const QColor kRed(0xd6, 0x2b, 0x2b);
const double kSteps[] = {1e3, 2e3, 5e3, 10e3, 20e3};  // N

// A round gauge scale step near `shown`: 1, 2 or 5 times a power of ten.
double roundStep(double shown) {
    const double p = std::pow(10.0, std::floor(std::log10(shown)));
    const double m = shown / p;
    return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

// Gauge top: at least `floorN`, `needN` rounded up to a round step near `stepN` (all N), shown.
double gaugeTop(const UnitScale& u, double floorN, double needN, double stepN) {
    const double step = roundStep(u.toShown(stepN));
    return std::max(roundStep(u.toShown(floorN)), std::ceil(u.toShown(needN) / step) * step);
}

QPushButton* bigButton(const QString& text, QWidget* parent) {
    auto* b = new QPushButton(text, parent);
    QFont f = b->font();
    f.setPixelSize(16);
    f.setBold(true);
    b->setFont(f);
    b->setMinimumHeight(40);
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    return b;
}

}  // namespace

ConsolePanel::ConsolePanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("consolePanel"));
    setAutoFillBackground(true);
    QPalette pal = palette();
    pal.setColor(QPalette::Window, QColor(0x14, 0x18, 0x1d));
    pal.setColor(QPalette::WindowText, QColor(0xe8, 0xec, 0xf0));
    setPalette(pal);

    hook_ = new BarGauge(tr("Hook load"), QString(), Qt::Vertical, this);
    hook_->setObjectName(QStringLiteral("hookGauge"));
    hook_->setCaption(tr("hook-load cell"));
    wob_ = new BarGauge(tr("WOB indicator"), QString(), Qt::Vertical, this);
    wob_->setObjectName(QStringLiteral("wobGauge"));
    wob_->setCaption(tr("rig: off-bottom zero \u2212 hook load"));
    bit_ = new BarGauge(tr("True bit load"), QString(), Qt::Vertical, this);
    bit_->setObjectName(QStringLiteral("bitGauge"));
    bit_->setCaption(tr("simulator truth"));
    sensor_ = new BarGauge(tr("String load sensor"), QString(), Qt::Vertical, this);
    sensor_->setObjectName(QStringLiteral("sensorGauge"));
    sensor_->setCaption(tr("below the impedance sub"));
    sensor_->setUnavailableText(tr("no sub"));
    stroke_ = new BarGauge(tr("Compensator stroke"), QString(), Qt::Horizontal, this);
    stroke_->setObjectName(QStringLiteral("strokeGauge"));

    badge_ = new QLabel(this);
    badge_->setObjectName(QStringLiteral("replayBadge"));
    badge_->setStyleSheet(QStringLiteral("QLabel { background: #7a4fd0; color: white; font-weight: bold; padding: 2px 8px; }"));
    badge_->hide();
    difference_ = new QLabel(this);
    difference_->setObjectName(QStringLiteral("wobDifference"));
    difference_->setStyleSheet(QStringLiteral("color: #e8ecf0;"));
    difference_->setToolTip(tr("WOB indicator minus the true bit load: what the rig's reading gets wrong"));

    briefing_ = new QLabel(this);
    briefing_->setObjectName(QStringLiteral("briefingLabel"));
    briefing_->setWordWrap(true);
    briefing_->setStyleSheet(QStringLiteral("color: #e8ecf0; background: #1f2630; padding: 3px 6px;"));
    briefing_->hide();

    auto* gauges = new QHBoxLayout;
    gauges->setSpacing(6);
    for (BarGauge* g : {hook_, wob_, bit_, sensor_}) gauges->addWidget(g, 1);

    // alarms
    auto* alarms = new QHBoxLayout;
    const QString names[kConsoleAlarmCount] = {tr("Stroke limit"), tr("Bit off bottom"), tr("Rope overload")};
    for (int i = 0; i < kConsoleAlarmCount; ++i) {
        lamps_[static_cast<std::size_t>(i)] = new AlarmLamp(names[i], this);
        lamps_[static_cast<std::size_t>(i)]->setObjectName(QStringLiteral("alarmLamp%1").arg(i));
        alarms->addWidget(lamps_[static_cast<std::size_t>(i)], 2);
    }
    ack_ = bigButton(tr("Acknowledge"), this);
    ack_->setObjectName(QStringLiteral("acknowledgeButton"));
    ack_->setShortcut(QKeySequence(Qt::Key_Space));
    ack_->setToolTip(tr("Acknowledge the flashing alarms (Space)"));
    connect(ack_, &QPushButton::clicked, this, &ConsolePanel::acknowledge);
    alarms->addWidget(ack_, 1);

    // trainee controls
    auto* controls = new QGroupBox(tr("Driller's controls"), this);
    controls->setStyleSheet(QStringLiteral("QGroupBox { color: #e8ecf0; font-weight: bold; }"));
    auto* cg = new QGridLayout(controls);
    cg->setContentsMargins(6, 10, 6, 6);
    cg->setVerticalSpacing(6);
    auto* spTitle = new QLabel(tr("WOB setpoint"), controls);
    spTitle->setStyleSheet(QStringLiteral("color: #a9b4c0; font-weight: bold;"));
    setpoint_ = new QLabel(controls);
    setpoint_->setObjectName(QStringLiteral("setpointLabel"));
    setpoint_->setStyleSheet(QStringLiteral("color: #ffd14a; font-weight: bold; font-size: 26px;"));
    step_ = new QComboBox(controls);
    step_->setObjectName(QStringLiteral("stepBox"));
    for (std::size_t i = 0; i < std::size(kSteps); ++i) step_->addItem(QString());
    step_->setCurrentIndex(2);
    slackOff_ = bigButton(tr("\u25bc Slack off"), controls);
    slackOff_->setObjectName(QStringLiteral("slackOffButton"));
    slackOff_->setToolTip(tr("Lower the string: more weight on bit (setpoint + step)"));
    pickUp_ = bigButton(tr("\u25b2 Pick up"), controls);
    pickUp_->setObjectName(QStringLiteral("pickUpButton"));
    pickUp_->setToolTip(tr("Raise the string: less weight on bit (setpoint \u2212 step)"));
    active_ = bigButton(tr("Active compensation"), controls);
    active_->setObjectName(QStringLiteral("activeButton"));
    active_->setCheckable(true);
    active_->setToolTip(tr("Switch the active heave compensation on or off"));
    retune_ = bigButton(tr("Retune"), controls);
    retune_->setObjectName(QStringLiteral("retuneButton"));
    retune_->setToolTip(tr("Retune the feed-forward gains ks2, ks3 for the present delay and sea "
                           "(the design rule of the parameter panel's Retune)"));
    cg->addWidget(spTitle, 0, 0);
    cg->addWidget(setpoint_, 0, 1);
    cg->addWidget(step_, 0, 2);
    cg->addWidget(pickUp_, 1, 0, 1, 1);
    cg->addWidget(slackOff_, 1, 1, 1, 2);
    cg->addWidget(active_, 2, 0, 1, 2);
    cg->addWidget(retune_, 2, 2);
    cg->setColumnStretch(0, 1);
    cg->setColumnStretch(1, 1);
    cg->setColumnStretch(2, 1);
    connect(slackOff_, &QPushButton::clicked, this, [this] {
        emit actionRequested({ConsoleActionKind::kSetWobSetpoint, last_.setup.wobSetpoint + stepSize()});
    });
    connect(pickUp_, &QPushButton::clicked, this, [this] {
        emit actionRequested({ConsoleActionKind::kSetWobSetpoint, std::max(0.0, last_.setup.wobSetpoint - stepSize())});
    });
    connect(active_, &QPushButton::clicked, this, [this](bool on) {
        active_->setChecked(last_.setup.activeOn);  // shows the model's state until it answers
        emit actionRequested({ConsoleActionKind::kSetActive, on ? 1.0 : 0.0});
    });
    connect(retune_, &QPushButton::clicked, this, [this] { emit actionRequested({ConsoleActionKind::kRetune, 0.0}); });

    score_ = new ScorePanel(this);

    auto* bottom = new QHBoxLayout;
    bottom->addWidget(controls, 3);
    bottom->addWidget(score_, 2);

    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(8, 6, 8, 8);
    v->setSpacing(6);
    auto* head = new QHBoxLayout;
    head->addWidget(difference_, 1);
    head->addWidget(badge_);
    v->addWidget(briefing_);
    v->addLayout(head);
    v->addLayout(gauges, 5);
    v->addWidget(stroke_, 2);
    v->addLayout(alarms);
    v->addLayout(bottom, 3);

    blinkTimer_ = new QTimer(this);
    blinkTimer_->setInterval(kBlinkMs);
    connect(blinkTimer_, &QTimer::timeout, this, [this] {
        blink_ = !blink_;
        for (AlarmLamp* l : lamps_) l->setBlinkPhase(blink_);
    });
    blinkTimer_->start();
    applyUnits();
    connect(&UnitChoice::instance(), &UnitChoice::changed, this, &ConsolePanel::applyUnits);
    clear();
}

double ConsolePanel::stepSize() const {
    const int i = std::clamp(step_->currentIndex(), 0, static_cast<int>(std::size(kSteps)) - 1);
    return kSteps[i];
}

void ConsolePanel::clear() {
    last_ = ConsoleReport{};
    latch_.clear();
    for (BarGauge* g : {hook_, wob_, bit_, sensor_, stroke_}) g->setValue(std::nan(""));
    score_->clear();
    difference_->clear();
    updateLamps();
    updateControls();
    updateBriefing();
}

void ConsolePanel::setReplay(bool replay) {
    replay_ = replay;
    badge_->setText(tr("REPLAY"));
    badge_->setVisible(replay);
    updateControls();
}

void ConsolePanel::setBriefing(const QString& objective, const QString& watch, double tEnd) {
    objective_ = objective;
    watch_ = watch;
    tEnd_ = tEnd;
    briefing_->setVisible(!objective.isEmpty() || !watch.isEmpty());
    updateBriefing();
}

void ConsolePanel::updateBriefing() {
    if (objective_.isEmpty() && watch_.isEmpty()) return;
    const double left = std::max(0.0, tEnd_ - last_.now.t);
    briefing_->setText(tr("<b>Objective:</b> %1 &nbsp; <b>Watch:</b> %2 &nbsp; <b>Time left:</b> %3 s")
                           .arg(objective_.toHtmlEscaped(), watch_.toHtmlEscaped())
                           .arg(left, 0, 'f', 0));
}

void ConsolePanel::acknowledge() {
    latch_.acknowledge();
    updateLamps();
}

void ConsolePanel::setReport(const ConsoleReport& r) {
    if (r.runId != last_.runId) latch_.clear();
    last_ = r;
    latch_.update(r.now.alarms, r.raised);
    drawReadings();
    updateLamps();
    score_->setScore(r.score);
    updateControls();
    updateBriefing();
}

void ConsolePanel::applyUnits() {
    const UnitScale kn = unitScale(UnitSystem::kSi, Quantity::kForce), f = shownScale(Quantity::kForce);
    for (BarGauge* g : {hook_, wob_, bit_, sensor_}) g->setUnit(f.unit);
    for (BarGauge* g : {wob_, bit_, sensor_}) g->setDecimals(decimalsIn(kn, f, 1));
    const UnitScale m = unitScale(UnitSystem::kSi, Quantity::kLength), len = shownScale(Quantity::kLength);
    stroke_->setUnit(len.unit);
    stroke_->setDecimals(decimalsIn(m, len, 2));
    for (int i = 0; i < step_->count(); ++i)
        step_->setItemText(i, tr("step %1 %2").arg(f.toShown(kSteps[i]), 0, 'g', 3).arg(f.unit));
    if (last_.runId == 0) return;  // nothing read yet: the gauges show "—"
    drawReadings();
    updateControls();
}

void ConsolePanel::drawReadings() {
    const ConsoleSetup& su = last_.setup;
    const ConsoleReading& n = last_.now;
    const UnitScale f = shownScale(Quantity::kForce), len = shownScale(Quantity::kLength);

    const double hookMax = su.hookLoadMax > 0 ? f.toShown(su.hookLoadMax) : gaugeTop(f, 100e3, 1.5 * n.hookLoad, 50e3);
    hook_->setRange(0, hookMax);
    hook_->setValue(f.toShown(n.hookLoad));
    // one scale for the three WOB readings, so they compare at a glance
    const double wobMax = gaugeTop(f, 50e3, std::max(2.0 * su.wobSetpoint, 1.2 * n.bitLoad), 50e3);
    for (BarGauge* g : {wob_, bit_, sensor_}) {
        g->setRange(0, wobMax);
        g->setSetpoint(f.toShown(su.wobSetpoint), f.toShown(su.wobBand));
    }
    wob_->setValue(f.toShown(n.wobIndicator));
    bit_->setValue(f.toShown(n.bitLoad));
    wob_->setReference(f.toShown(n.bitLoad), tr("true"));
    sensor_->setValue(su.subFitted ? f.toShown(n.stringSensor) : std::nan(""));
    sensor_->setEnabled(su.subFitted);
    difference_->setText(tr("WOB indicator \u2212 true bit load: <b>%1 %2</b>")
                             .arg(f.toShown(n.wobIndicator - n.bitLoad), 0, 'f', wob_->decimals())
                             .arg(f.unit));

    const double sMax = len.toShown(su.strokeMax > 0 ? su.strokeMax : 1.0);
    stroke_->setRange(-sMax, sMax);
    const double alarmAt = su.strokeAlarm > 0 ? len.toShown(su.strokeAlarm) : 0.9 * sMax;
    const double warnAt = su.strokeWarn > 0 ? len.toShown(su.strokeWarn) : 0.8 * alarmAt;
    stroke_->setBands({{-sMax, -alarmAt, kRed}, {-alarmAt, -warnAt, kAmber}, {warnAt, alarmAt, kAmber}, {alarmAt, sMax, kRed}});
    stroke_->setValue(len.toShown(n.stroke));
    stroke_->setCaption(tr("amber beyond \u00b1%1 %4, limit \u00b1%2 %4, stroke \u00b1%3 %4")
                            .arg(warnAt, 0, 'f', 2)
                            .arg(alarmAt, 0, 'f', 2)
                            .arg(sMax, 0, 'f', 2)
                            .arg(len.unit));
}

void ConsolePanel::updateLamps() {
    for (int i = 0; i < kConsoleAlarmCount; ++i) lamps_[static_cast<std::size_t>(i)]->setState(latch_.state(i), latch_.count(i));
    ack_->setEnabled(latch_.anyUnacknowledged());
}

void ConsolePanel::updateControls() {
    // an exercise over takes no more actions: they would fall after its end
    const bool live = !replay_ && last_.runId != 0 && !last_.score.exerciseOver;
    const ConsoleSetup& su = last_.setup;
    const UnitScale f = shownScale(Quantity::kForce);
    setpoint_->setText(tr("%1 %2").arg(f.toShown(su.wobSetpoint), 0, 'f', wob_->decimals()).arg(f.unit));
    active_->setChecked(su.activeOn);
    active_->setText(su.activeOn ? tr("Active compensation: ON") : tr("Active compensation: OFF"));
    for (QWidget* w : std::initializer_list<QWidget*>{slackOff_, pickUp_, active_, step_}) w->setEnabled(live);
    retune_->setEnabled(live && su.activeOn);
}

}  // namespace heavelab::ui
