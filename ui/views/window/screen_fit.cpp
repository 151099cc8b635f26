#include "ui/views/window/screen_fit.h"

#include <QScreen>
#include <QWidget>

#include <algorithm>

namespace heavelab::ui {

QRect fittedClientGeometry(const QRect& client, const QMargins& frame, const QRect& available) {
    const int extraW = frame.left() + frame.right(), extraH = frame.top() + frame.bottom();
    const QSize size(std::min(client.width(), available.width() - extraW),
                     std::min(client.height(), available.height() - extraH));
    // the frame's top-left: as it is, unless the frame would cross the right/bottom or left/top edge
    QPoint corner = client.topLeft() - QPoint(frame.left(), frame.top());
    corner.setX(std::clamp(corner.x(), available.left(), available.left() + available.width() - (size.width() + extraW)));
    corner.setY(std::clamp(corner.y(), available.top(), available.top() + available.height() - (size.height() + extraH)));
    return {corner + QPoint(frame.left(), frame.top()), size};
}

bool fitToAvailableGeometry(QWidget& window) {
    const QScreen* screen = window.screen();
    if (screen == nullptr || window.isMaximized() || window.isFullScreen()) return false;
    QRect client = window.geometry();
    const QRect framed = window.frameGeometry(), available = screen->availableGeometry();
    QMargins frame(client.left() - framed.left(), client.top() - framed.top(), framed.right() - client.right(),
                   framed.bottom() - client.bottom());
    if (frame.isNull()) frame = kTypicalFrame;
    // never placed yet: centred on the work area, frame included
    if (!window.testAttribute(Qt::WA_Moved))
        client.moveCenter(available.center() + QPoint((frame.left() - frame.right()) / 2, (frame.top() - frame.bottom()) / 2));
    const QRect fitted = fittedClientGeometry(client, frame, available);
    if (fitted == client) return false;
    window.setGeometry(fitted);
    return true;
}

}  // namespace heavelab::ui
