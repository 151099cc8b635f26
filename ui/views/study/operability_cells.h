// Pieces of the operability tables shared by OperabilityView's files: the cell colours (by margin
// to the criterion), the delegate that frames a selected cell instead of filling it, and the
// display precision of Hs and Tp.
#pragma once

#include <QColor>
#include <QString>
#include <QStyledItemDelegate>

namespace heavelab::ui {

inline const QColor kPassColor{46, 160, 67}, kLimitColor{240, 220, 90}, kFailColor{215, 48, 39},
    kNotRunColor{215, 215, 215};

// Paints a cell in its own colour also when selected, with a dark frame for the selection, so
// the pass/fail colour stays readable (on screen and in the PNG export).
class FrameSelectionDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    void paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
};

// Hs and Tp as read: 4 significant digits (a:b:n spacing gives 1.2000000000000002).
QString studyG4(double v);

}  // namespace heavelab::ui
