// A label that shows messages (errors, progress, results) inside a layout: it wraps, and its
// text never sets the width of the layout it sits in, so a long message (an unknown key, a long
// path) never widens the window. The full text stays in the tooltip.
// Thread: UI thread only.
#pragma once

class QLabel;
class QString;
class QWidget;

namespace heavelab::ui {

// Makes `label` a message label (word wrap, width from the layout, not from the text).
void makeMessageLabel(QLabel& label);
// Sets a message label's text and tooltip.
void setMessage(QLabel& label, const QString& text);
// A panel's small note under its chooser (what is shown, from which samples): wrapped, 8 pt.
QLabel* makeInfoLabel(QWidget* parent);

}  // namespace heavelab::ui
