// Pieces of the operability tables shared by OperabilityView's files: the cell colours (by margin
// to the criterion), the delegate that frames a selected cell instead of filling it, and the
// display precision of Hs and Tp.
#pragma once

#include <QColor>
#include <QFont>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStyledItemDelegate>

#include <vector>

class QTableWidget;

namespace heavelab::ui {

// The scale runs green (passes with a margin of half the limit or more), yellow (at the limit),
// orange (just fails), red (fails by half the limit or more); grey: not run.
inline const QColor kPassColor{46, 160, 67}, kLimitColor{240, 220, 90}, kJustFailsColor{225, 117, 59},
    kFailColor{215, 48, 39}, kNotRunColor{215, 215, 215};

// Paints a cell in its own colour also when selected, with a dark frame for the selection, so
// the pass/fail colour stays readable (on screen and in the PNG export).
class FrameSelectionDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    void paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
};

// Hs and Tp as read: 4 significant digits (a:b:n spacing gives 1.2000000000000002).
QString studyG4(double v);

// Keeps every cell's text of a group of tables (the lanes side by side) whole, in one font: on
// each resize and text change the font steps down from the tables' own size (by 0.5 pt, to
// kMinPointSize) until each cell's lines fit its column and row in every table; where even that
// does not fit, the sections keep the text's size and the table scrolls.
class CellTextFitter : public QObject {
public:
    static constexpr double kMinPointSize = 6.5;
    using QObject::QObject;
    // The tables to fit from now on; their font now is the largest used.
    void setTables(const std::vector<QTableWidget*>& tables);
    void fit();
    bool eventFilter(QObject* watched, QEvent* event) override;
    // True if every cell's lines fit its column width and row height with this font.
    static bool fits(const QTableWidget& table, const QFont& font);

private:
    std::vector<QPointer<QTableWidget>> tables_;
    QFont largest_;
    bool pending_ = false;
};

}  // namespace heavelab::ui
