// HeatMap: a two-parameter sweep's result — an nx x ny grid of cells coloured by a value (a
// perceptual blue-to-yellow scale, "viridis"), with a colour bar labelled in the value's unit,
// the two axes' names and units and the swept values as tick labels (4 significant digits,
// thinned so that neighbours never touch; the margins follow the widest label, so no label is
// cut and none runs under an axis title). Cells without a value (not
// run yet, failed) are grey. Hovering a cell shows its values (tooltip, hovered()), clicking one
// emits clicked(). Painted with QPainter only, so render() also draws it into SVG/PDF/PNG.
// Thread: UI thread only.
#pragma once

#include <QColor>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

namespace heavelab::ui {

class HeatMap : public QWidget {
    Q_OBJECT
public:
    explicit HeatMap(QWidget* parent = nullptr);

    // x: the second (inner) axis, columns; y: the first axis, rows (first value at the bottom).
    void setAxes(const QString& xTitle, const QStringList& xLabels, const QString& yTitle, const QStringList& yLabels);
    void setValueTitle(const QString& title);  // "bit_pp_kN [kN]"
    // values[row * nx + col]; NaN = no value
    void setValues(const std::vector<double>& values);
    void setValue(int row, int col, double value);
    double value(int row, int col) const;
    int columns() const { return static_cast<int>(xLabels_.size()); }
    int rows() const { return static_cast<int>(yLabels_.size()); }

    // The cell under a widget position, or false.
    bool cellAt(QPointF pos, int* row, int* col) const;
    QRectF cellRect(int row, int col) const;
    // The colour of v on the current value range (tests, legend).
    QColor colorOf(double v) const;
    double rangeLo() const { return lo_; }
    double rangeHi() const { return hi_; }

    void render(QPainter& painter, const QRectF& target);

    // A swept value as a tick label and in the tooltip: 4 significant digits ("5792", "1.219e6").
    static QString displayLabel(const QString& text);
    // Every n-th column (row) is labelled, n the smallest that keeps the labels apart.
    int xLabelStep() const;
    int yLabelStep() const;
    QStringList barTicks() const;         // the colour bar's tick labels
    QString hoverText(int row, int col) const;  // the tooltip of a cell

signals:
    void hovered(int row, int col);  // -1, -1 when leaving the grid
    void clicked(int row, int col);

protected:
    void paintEvent(QPaintEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void leaveEvent(QEvent* e) override;

private:
    struct Margins {
        double left = 0, right = 0, bottom = 0;
    };
    Margins margins() const;  // from the widest tick labels of the current font
    void updateRange();
    QRectF gridRect(const QSizeF& size) const;
    void paintInto(QPainter& p, const QSizeF& size) const;

    QString xTitle_, yTitle_, valueTitle_;
    QStringList xLabels_, yLabels_;
    std::vector<double> values_;
    double lo_ = 0, hi_ = 1;
};

}  // namespace heavelab::ui
