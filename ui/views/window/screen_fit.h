// Keeping a top-level window on its screen: the window's frame (title bar and borders included)
// inside the screen's available geometry (the work area without panels), moved back from an
// edge it crosses and shrunk only where it is larger than the work area.
// Thread: UI thread only.
#pragma once

#include <QMargins>
#include <QRect>

class QWidget;

namespace heavelab::ui {

// Borders and title bar assumed before the window manager has framed a window.
inline constexpr QMargins kTypicalFrame{4, 28, 4, 4};

// The client geometry that puts `client`, framed by `frame`, inside `available`: the same
// position and size when it fits, else moved (and, if larger, shrunk) by as little as needed.
QRect fittedClientGeometry(const QRect& client, const QMargins& frame, const QRect& available);

// Applies fittedClientGeometry to a top-level widget on its screen, with the frame the window
// manager reports (kTypicalFrame while it reports none); a window never placed is centred on
// the work area first. False if it already fitted.
bool fitToAvailableGeometry(QWidget& window);

}  // namespace heavelab::ui
