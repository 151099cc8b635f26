// WheelGuard: the mouse wheel over a slider, spin box or combo box that does not have the
// keyboard focus scrolls the surrounding panel instead of changing the value (a wheel passing
// over the Parameters dock must never edit — let alone restart — the run). A control takes
// wheel input once it has focus (clicked or tabbed to). Install once per panel with
// WheelGuard::protect(panel, scrollArea): every such control below panel is covered.
// Thread: UI thread only.
#pragma once

#include <QObject>
#include <QPointer>

class QAbstractScrollArea;
class QWidget;

namespace heavelab::ui {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    // scroll: where the wheel goes instead (nullptr: the event is just ignored).
    static void protect(QWidget* root, QAbstractScrollArea* scroll);
    // A control created after protect(): guard it too.
    static void guard(QWidget* control, QAbstractScrollArea* scroll);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    explicit WheelGuard(QAbstractScrollArea* scroll, QObject* parent);
    QPointer<QAbstractScrollArea> scroll_;
};

}  // namespace heavelab::ui
