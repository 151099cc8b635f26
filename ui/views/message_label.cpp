#include "ui/views/message_label.h"

#include <QFont>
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

QLabel* makeInfoLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    QFont f = label->font();
    f.setPointSizeF(8);
    label->setFont(f);
    return label;
}

void setMessage(QLabel& label, const QString& text) {
    label.setText(text);
    label.setToolTip(text);
}

}  // namespace heavelab::ui
