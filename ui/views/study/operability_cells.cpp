// The cells of the operability tables: colours by margin, text, the selection frame and the
// operable fraction line (formulas in model/study/operable_fraction.h).
#include "ui/views/study/operability_cells.h"

#include <QEvent>
#include <QFontMetrics>
#include <QHeaderView>
#include <QPainter>
#include <QTableWidget>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/views/study/operability_view.h"

namespace heavelab::ui {
namespace {

QColor mix(const QColor& a, const QColor& b, double f) {
    f = std::clamp(f, 0.0, 1.0);
    return QColor::fromRgbF(static_cast<float>(a.redF() * (1 - f) + b.redF() * f),
                            static_cast<float>(a.greenF() * (1 - f) + b.greenF() * f),
                            static_cast<float>(a.blueF() * (1 - f) + b.blueF() * f));
}

}  // namespace

QString studyG4(double v) { return QString::number(v, 'g', 4); }

namespace {

constexpr int kCellPadX = 8, kCellPadY = 4;  // the item view's margins around the text

// The width and height the cell's text needs in font f: its widest line, its line count.
QSize textSize(const QString& text, const QFont& f) {
    const QFontMetrics fm(f);
    int w = 0;
    const QStringList lines = text.split(QLatin1Char('\n'));
    for (const QString& line : lines) w = std::max(w, fm.horizontalAdvance(line));
    return {w + kCellPadX, static_cast<int>(lines.size()) * fm.lineSpacing() + kCellPadY};
}

}  // namespace

void CellTextFitter::setTables(const std::vector<QTableWidget*>& tables) {
    tables_.assign(tables.begin(), tables.end());
    if (!tables.empty()) largest_ = tables.front()->font();
    for (QTableWidget* t : tables) t->viewport()->installEventFilter(this);
}

bool CellTextFitter::eventFilter(QObject* watched, QEvent* event) {
    // after the header has stretched its sections to the new size
    if (event->type() == QEvent::Resize && !pending_) {
        pending_ = true;
        QTimer::singleShot(0, this, [this] {
            pending_ = false;
            fit();
        });
    }
    return QObject::eventFilter(watched, event);
}

bool CellTextFitter::fits(const QTableWidget& table, const QFont& font) {
    const int w = table.viewport()->width() / std::max(1, table.columnCount());
    const int h = table.viewport()->height() / std::max(1, table.rowCount());
    for (int r = 0; r < table.rowCount(); ++r)
        for (int c = 0; c < table.columnCount(); ++c)
            if (const QTableWidgetItem* it = table.item(r, c)) {
                const QSize need = textSize(it->text(), font);
                if (need.width() > w || need.height() > h) return false;
            }
    return true;
}

void CellTextFitter::fit() {
    std::vector<QTableWidget*> tables;
    for (const QPointer<QTableWidget>& t : tables_)
        if (t) tables.push_back(t);
    const auto fitsAll = [&tables](const QFont& f) {
        return std::all_of(tables.begin(), tables.end(), [&f](const QTableWidget* t) { return fits(*t, f); });
    };
    QFont f = largest_;
    while (!fitsAll(f) && f.pointSizeF() - 0.5 >= kMinPointSize) f.setPointSizeF(f.pointSizeF() - 0.5);
    for (QTableWidget* t : tables) {
        if (f != t->font()) t->setFont(f);
        // too large even at the smallest size: the sections keep the text's size, the table scrolls
        QSize need(0, 0);
        for (int r = 0; r < t->rowCount(); ++r)
            for (int c = 0; c < t->columnCount(); ++c)
                if (const QTableWidgetItem* it = t->item(r, c)) need = need.expandedTo(textSize(it->text(), f));
        t->horizontalHeader()->setMinimumSectionSize(need.width());
        t->verticalHeader()->setMinimumSectionSize(need.height());
    }
}

void FrameSelectionDelegate::paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const {
    QStyleOptionViewItem o(option);
    const bool selected = o.state.testFlag(QStyle::State_Selected);
    o.state &= ~(QStyle::State_Selected | QStyle::State_HasFocus);
    QStyledItemDelegate::paint(p, o, index);
    if (!selected) return;
    p->save();
    p->setPen(QPen(QColor(20, 20, 20), 3));
    p->setBrush(Qt::NoBrush);
    p->drawRect(QRectF(option.rect).adjusted(1.5, 1.5, -1.5, -1.5));
    p->restore();
}

QColor OperabilityView::marginColor(const study::CellSummary& cell, const study::Criterion& c) {
    if (!cell.margin) return kNotRunColor;
    const double scale = std::max(std::abs(c.value), 1e-9);
    const double m = *cell.margin / scale;  // fraction of the limit
    if (!cell.pass) return mix(kJustFailsColor, kFailColor, -m / 0.5);
    return mix(kLimitColor, kPassColor, m / 0.5);
}

QString OperabilityView::cellText(const study::CellSummary& cell) {
    if (!cell.mean || !cell.worst) return cell.failedRuns > 0 ? tr("FAIL: %1 failed").arg(cell.failedRuns) : QStringLiteral("\u2013");
    // %.4g, as the table of heavelab-cli operability
    char mean[32], worst[32];
    std::snprintf(mean, sizeof mean, "%.4g", *cell.mean);
    std::snprintf(worst, sizeof worst, "%.4g", *cell.worst);
    QString t = QStringLiteral("%1\n%2 / %3").arg(cell.pass ? tr("PASS") : tr("FAIL"), QLatin1String(mean), QLatin1String(worst));
    if (cell.failedRuns > 0) t += tr(" (%1 failed)").arg(cell.failedRuns);
    return t;
}

study::OperableFraction OperabilityView::fraction(int lane) const {
    return study::operableFraction(study(lane), cells(lane));
}

QString OperabilityView::fractionText(int lane) const {
    const study::OperabilityStudy& st = study(lane);
    if (!st.fromScatter()) return {};
    const study::OperableFraction f = fraction(lane);
    const auto pct = [](double v) { return QString::number(100.0 * v, 'f', 1); };
    const auto days = [](double v) { return QString::number(v * study::kDaysPerYear, 'f', 1); };
    if (f.exact()) return tr("Operable %1 % of the time: %2 days a year").arg(pct(f.fraction), days(f.fraction));
    return tr("Operable %1 to %2 % of the time: %3 to %4 days a year (cells not run or not finished: p = %5)")
        .arg(pct(f.fraction), pct(f.upper()), days(f.fraction), days(f.upper()))
        .arg(f.notRun + f.undecided, 0, 'f', 3);
}

}  // namespace heavelab::ui
