// ConsolePanel: the driller's console — what the driller sees, next to the truth:
//   * HOOK LOAD (the hook-load cell, kN);
//   * WOB INDICATOR as a rig computes it (hook load zeroed off bottom minus the hook load, with
//     the instrument's filtering) beside the TRUE BIT LOAD — the paper's point: the rope and hook
//     load spikes are not the WOB; with the impedance sub fitted only a STRING LOAD SENSOR (shown
//     only then) reads the true WOB;
//   * COMPENSATOR STROKE with its limit bands;
//   * alarm lamps (stroke limit, bit off bottom, rope overload), latching until acknowledged;
//   * the trainee's controls: WOB setpoint (slack off / pick up by a step), active compensation
//     on/off, retune the feed-forward;
//   * the live score and its breakdown;
//   * the exercise's briefing on top: objective, what is scored, the time left.
// Every number comes from a ConsoleReport (worker, ~10 Hz, or a replay); the panel computes no
// physics. Controls emit actionRequested(); in replay they are disabled. Readable at 1024x700.
// Thread: UI thread only.
#pragma once

#include <QWidget>

#include <array>

#include "ui/session/alarm_latch.h"
#include "ui/session/console_types.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTimer;

namespace heavelab::ui {

class AlarmLamp;
class BarGauge;
class ScorePanel;

class ConsolePanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kBlinkMs = 400;
    explicit ConsolePanel(QWidget* parent = nullptr);

    void setReport(const ConsoleReport& r);
    void clear();                    // a new run: lamps off, score cleared
    void setReplay(bool replay);     // controls disabled, a REPLAY badge
    // The briefing line (hidden when both texts are empty); tEnd (s) gives the time left.
    void setBriefing(const QString& objective, const QString& watch, double tEnd);
    QLabel* briefingLabel() const { return briefing_; }
    bool isReplay() const { return replay_; }
    const ConsoleReport& report() const { return last_; }
    double stepSize() const;         // N, slack-off / pick-up step

    BarGauge* hookGauge() const { return hook_; }
    BarGauge* wobGauge() const { return wob_; }
    BarGauge* bitGauge() const { return bit_; }
    BarGauge* sensorGauge() const { return sensor_; }
    BarGauge* strokeGauge() const { return stroke_; }
    AlarmLamp* lamp(int i) const { return lamps_[static_cast<std::size_t>(i)]; }
    QPushButton* acknowledgeButton() const { return ack_; }
    QPushButton* slackOffButton() const { return slackOff_; }
    QPushButton* pickUpButton() const { return pickUp_; }
    QPushButton* activeButton() const { return active_; }
    QPushButton* retuneButton() const { return retune_; }
    QComboBox* stepBox() const { return step_; }
    QLabel* setpointLabel() const { return setpoint_; }
    ScorePanel* scorePanel() const { return score_; }
    const AlarmLatch& latch() const { return latch_; }

public slots:
    void acknowledge();

signals:
    void actionRequested(const heavelab::ui::ConsoleAction& action);

private:
    void applyUnits();    // gauge units, decimals and step labels in the window's unit system
    void drawReadings();  // the gauges and read-outs of last_
    void updateLamps();
    void updateControls();
    void updateBriefing();

    ConsoleReport last_;
    AlarmLatch latch_;
    bool replay_ = false;
    bool blink_ = true;
    QTimer* blinkTimer_ = nullptr;
    BarGauge* hook_ = nullptr;
    BarGauge* wob_ = nullptr;
    BarGauge* bit_ = nullptr;
    BarGauge* sensor_ = nullptr;
    BarGauge* stroke_ = nullptr;
    std::array<AlarmLamp*, kConsoleAlarmCount> lamps_{};
    QPushButton* ack_ = nullptr;
    QPushButton* slackOff_ = nullptr;
    QPushButton* pickUp_ = nullptr;
    QPushButton* active_ = nullptr;
    QPushButton* retune_ = nullptr;
    QComboBox* step_ = nullptr;
    QLabel* briefing_ = nullptr;
    QString objective_, watch_;
    double tEnd_ = 0;
    QLabel* setpoint_ = nullptr;
    QLabel* badge_ = nullptr;
    QLabel* difference_ = nullptr;
    ScorePanel* score_ = nullptr;
};

}  // namespace heavelab::ui
