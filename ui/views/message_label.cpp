#include "ui/views/message_label.h"

#include <QLabel>
#include <QSizePolicy>

namespace heavelab::ui {

void makeMessageLabel(QLabel& label) {
    label.setWordWrap(true);
    // Ignored: the layout gives the label its width; an unbreakable word (a path) is clipped at
    // the edge instead of growing the window
    QSizePolicy policy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    policy.setHeightForWidth(true);
    label.setSizePolicy(policy);
    label.setMinimumWidth(0);
}

void setMessage(QLabel& label, const QString& text) {
    label.setText(text);
    label.setToolTip(text);
}

}  // namespace heavelab::ui
