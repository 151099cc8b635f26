#include "ui/views/console/alarm_lamp.h"

#include <QPainter>

#include <algorithm>

namespace heavelab::ui {

AlarmLamp::AlarmLamp(QString name, QWidget* parent) : QWidget(parent), name_(std::move(name)) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setMinimumHeight(44);
}

void AlarmLamp::setState(LampState s, int count) {
    if (s == state_ && count == count_) return;
    state_ = s;
    count_ = count;
    setToolTip(tr("%1: %2, sounded %n time(s)", nullptr, count)
                   .arg(name_, s == LampState::kOff              ? tr("clear")
                               : s == LampState::kUnacknowledged ? tr("not acknowledged")
                                                                 : tr("acknowledged, still active")));
    update();
}

void AlarmLamp::setBlinkPhase(bool on) {
    if (on == blinkOn_) return;
    blinkOn_ = on;
    if (state_ == LampState::kUnacknowledged) update();
}

void AlarmLamp::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const bool lit = state_ == LampState::kAcknowledged || (state_ == LampState::kUnacknowledged && blinkOn_);
    const QColor face = lit ? QColor(0xd6, 0x2b, 0x2b) : QColor(0x3a, 0x21, 0x21);
    const QRectF r = QRectF(rect()).adjusted(2, 2, -2, -2);
    p.setPen(QPen(state_ == LampState::kUnacknowledged ? QColor(0xff, 0x8a, 0x8a) : QColor(0x55, 0x30, 0x30), 2));
    p.setBrush(face);
    p.drawRoundedRect(r, 6, 6);
    QFont f = font();
    f.setBold(true);
    f.setPixelSize(std::clamp(static_cast<int>(height() / 2.6), 13, 20));
    p.setFont(f);
    p.setPen(lit ? Qt::white : QColor(0xa0, 0x80, 0x80));
    const QString text = count_ > 0 ? QStringLiteral("%1  \u00d7%2").arg(name_.toUpper()).arg(count_) : name_.toUpper();
    p.drawText(r, Qt::AlignCenter, QFontMetrics(f).elidedText(text, Qt::ElideRight, static_cast<int>(r.width()) - 8));
}

}  // namespace heavelab::ui
