#include "ui/views/wheel_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QScrollBar>
#include <QWheelEvent>

namespace heavelab::ui {

WheelGuard::WheelGuard(QAbstractScrollArea* scroll, QObject* parent) : QObject(parent), scroll_(scroll) {}

void WheelGuard::guard(QWidget* w, QAbstractScrollArea* scroll) {
    // StrongFocus: click or Tab gives focus, the wheel does not
    w->setFocusPolicy(Qt::StrongFocus);
    w->installEventFilter(new WheelGuard(scroll, w));
}

void WheelGuard::protect(QWidget* root, QAbstractScrollArea* scroll) {
    for (QWidget* w : root->findChildren<QWidget*>()) {
        if (qobject_cast<QAbstractSlider*>(w) != nullptr && qobject_cast<QScrollBar*>(w) != nullptr) continue;
        if (qobject_cast<QAbstractSlider*>(w) || qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w))
            guard(w, scroll);
    }
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::Wheel) return QObject::eventFilter(watched, event);
    auto* w = qobject_cast<QWidget*>(watched);
    if (w == nullptr || w->hasFocus()) return false;  // focused: the control takes the wheel
    if (scroll_ != nullptr) {
        // hand the wheel to the panel's scroll bar, as if the control were not there
        auto* we = static_cast<QWheelEvent*>(event);
        QWheelEvent copy(we->position(), we->globalPosition(), we->pixelDelta(), we->angleDelta(),
                         we->buttons(), we->modifiers(), we->phase(), we->inverted(), we->source());
        QApplication::sendEvent(scroll_->verticalScrollBar(), &copy);
    }
    return true;  // never to the control
}

}  // namespace heavelab::ui
