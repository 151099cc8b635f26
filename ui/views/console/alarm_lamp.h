// AlarmLamp: one annunciator lamp of the driller's console (off / flashing red until acknowledged
// / steady red while the acknowledged condition lasts), with its name in large letters and how
// many times it sounded. The latching lives in AlarmLatch (ui/session); this only paints.
// Thread: UI thread only.
#pragma once

#include <QString>
#include <QWidget>

#include "ui/session/alarm_latch.h"

namespace heavelab::ui {

class AlarmLamp : public QWidget {
    Q_OBJECT
public:
    explicit AlarmLamp(QString name, QWidget* parent = nullptr);
    void setState(LampState s, int count);
    void setBlinkPhase(bool on);  // the console's shared blink clock
    LampState state() const { return state_; }
    QString name() const { return name_; }
    QSize sizeHint() const override { return {200, 56}; }
    QSize minimumSizeHint() const override { return {150, 44}; }

protected:
    void paintEvent(QPaintEvent* e) override;

private:
    QString name_;
    LampState state_ = LampState::kOff;
    int count_ = 0;
    bool blinkOn_ = true;
};

}  // namespace heavelab::ui
