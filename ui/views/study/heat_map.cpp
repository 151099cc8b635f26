#include "ui/views/study/heat_map.h"

#include <QFontMetricsF>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <array>
#include <cmath>

#include "ui/views/axis_scaler.h"

namespace heavelab::ui {
namespace {

constexpr double kTop = 16;     // px above the grid
constexpr double kTitle = 20;   // px for a rotated or horizontal axis title
constexpr double kGap = 6;      // px between a tick label and its neighbour or the grid
constexpr double kBar = 14;     // px, the colour bar's width

// viridis, 9 stops (matplotlib's table sampled evenly): perceptually uniform, colour-blind safe
constexpr std::array<std::array<int, 3>, 9> kViridis{{{68, 1, 84},
                                                      {71, 44, 122},
                                                      {59, 81, 139},
                                                      {44, 113, 142},
                                                      {33, 144, 141},
                                                      {39, 173, 129},
                                                      {92, 200, 99},
                                                      {170, 220, 50},
                                                      {253, 231, 37}}};

QColor viridis(double u) {
    u = std::clamp(u, 0.0, 1.0) * (kViridis.size() - 1);
    const auto i = std::min<std::size_t>(static_cast<std::size_t>(u), kViridis.size() - 2);
    const double f = u - static_cast<double>(i);
    auto mix = [&](int c) {
        return static_cast<int>(std::lround(kViridis[i][static_cast<std::size_t>(c)] * (1 - f) +
                                            kViridis[i + 1][static_cast<std::size_t>(c)] * f));
    };
    return {mix(0), mix(1), mix(2)};
}

QFont labelFont(QFont f) {
    f.setPointSizeF(8);
    return f;
}

}  // namespace

QString HeatMap::displayLabel(const QString& text) {
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) return text;
    QString t = QString::number(v, 'g', 4);  // "5792.09318664975" -> "5792", 1219013.5 -> "1.219e+06"
    t.replace(QLatin1String("e+0"), QLatin1String("e")).replace(QLatin1String("e+"), QLatin1String("e"));
    t.replace(QLatin1String("e-0"), QLatin1String("e-"));
    return t;
}

HeatMap::Margins HeatMap::margins() const {
    const QFontMetricsF fm(labelFont(font()));
    double yw = 0, bar = 0;
    for (const QString& l : yLabels_) yw = std::max(yw, fm.horizontalAdvance(displayLabel(l)));
    for (const QString& t : barTicks()) bar = std::max(bar, fm.horizontalAdvance(t));
    Margins m;
    m.left = kTitle + yw + kGap;
    m.right = 14 + kBar + 4 + kGap + bar + kGap + kTitle;
    m.bottom = 2 + fm.height() + kGap + fm.height() + kGap;
    return m;
}

int HeatMap::xLabelStep() const {
    if (columns() == 0) return 1;
    const QFontMetricsF fm(labelFont(font()));
    double w = 0;
    for (const QString& l : xLabels_) w = std::max(w, fm.horizontalAdvance(displayLabel(l)));
    const double cell = gridRect(QSizeF(size())).width() / columns();
    return std::max(1, static_cast<int>(std::ceil((w + kGap) / std::max(cell, 1.0))));
}

int HeatMap::yLabelStep() const {
    if (rows() == 0) return 1;
    const QFontMetricsF fm(labelFont(font()));
    const double cell = gridRect(QSizeF(size())).height() / rows();
    return std::max(1, static_cast<int>(std::ceil((fm.height() + 2) / std::max(cell, 1.0))));
}

QStringList HeatMap::barTicks() const {
    QStringList out;
    const NiceRange nr = niceRange(lo_, hi_, 6, 0.0);
    const int dec = decimalsForStep(nr.step);
    for (double t = nr.lo; t <= nr.hi + 1e-9 * nr.step; t += nr.step) {
        if (t < lo_ - 1e-12 * std::max(1.0, std::abs(lo_)) || t > hi_ + 1e-12 * std::max(1.0, std::abs(hi_))) continue;
        out << QString::number(std::abs(t) < 1e-12 * nr.step ? 0.0 : t, 'f', dec);
    }
    return out;
}

QString HeatMap::hoverText(int r, int c) const {
    const double v = value(r, c);
    return QStringLiteral("%1 = %2\n%3 = %4\n%5 = %6")
        .arg(yTitle_, displayLabel(yLabels_[r]), xTitle_, displayLabel(xLabels_[c]), valueTitle_,
             std::isfinite(v) ? QString::number(v, 'g', 4) : tr("no value"));
}

HeatMap::HeatMap(QWidget* parent) : QWidget(parent) {
    setMouseTracking(true);
    setMinimumSize(320, 240);
}

void HeatMap::setAxes(const QString& xTitle, const QStringList& xLabels, const QString& yTitle, const QStringList& yLabels) {
    xTitle_ = xTitle;
    yTitle_ = yTitle;
    xLabels_ = xLabels;
    yLabels_ = yLabels;
    values_.assign(static_cast<std::size_t>(xLabels.size() * yLabels.size()), std::nan(""));
    updateRange();
    update();
}

void HeatMap::setValueTitle(const QString& title) {
    valueTitle_ = title;
    update();
}

void HeatMap::setValues(const std::vector<double>& values) {
    values_ = values;
    values_.resize(static_cast<std::size_t>(columns() * rows()), std::nan(""));
    updateRange();
    update();
}

void HeatMap::setValue(int row, int col, double value) {
    if (row < 0 || col < 0 || row >= rows() || col >= columns()) return;
    values_[static_cast<std::size_t>(row * columns() + col)] = value;
    updateRange();
    update();
}

double HeatMap::value(int row, int col) const {
    if (row < 0 || col < 0 || row >= rows() || col >= columns()) return std::nan("");
    return values_[static_cast<std::size_t>(row * columns() + col)];
}

void HeatMap::updateRange() {
    double lo = 1e300, hi = -1e300;
    for (double v : values_)
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (lo > hi) lo = 0, hi = 1;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
        lo -= 0.5;
        hi += 0.5;
    }
    lo_ = lo;
    hi_ = hi;
}

QColor HeatMap::colorOf(double v) const {
    if (!std::isfinite(v)) return {200, 200, 200};
    return viridis((v - lo_) / (hi_ - lo_));
}

QRectF HeatMap::gridRect(const QSizeF& size) const {
    const Margins m = margins();
    return {m.left, kTop, std::max(10.0, size.width() - m.left - m.right), std::max(10.0, size.height() - kTop - m.bottom)};
}

QRectF HeatMap::cellRect(int row, int col) const {
    const QRectF g = gridRect(QSizeF(size()));
    const double w = g.width() / std::max(1, columns()), h = g.height() / std::max(1, rows());
    // first row at the bottom (values grow upwards, as on a plot)
    return {g.left() + col * w, g.bottom() - (row + 1) * h, w, h};
}

bool HeatMap::cellAt(QPointF pos, int* row, int* col) const {
    const QRectF g = gridRect(QSizeF(size()));
    if (!g.contains(pos) || columns() == 0 || rows() == 0) return false;
    const int c = std::clamp(static_cast<int>((pos.x() - g.left()) / g.width() * columns()), 0, columns() - 1);
    const int r = std::clamp(static_cast<int>((g.bottom() - pos.y()) / g.height() * rows()), 0, rows() - 1);
    *row = r;
    *col = c;
    return true;
}

void HeatMap::paintInto(QPainter& p, const QSizeF& size) const {
    p.fillRect(QRectF(QPointF(0, 0), size), Qt::white);
    const QRectF g = gridRect(size);
    const int nx = std::max(1, columns()), ny = std::max(1, rows());
    const double w = g.width() / nx, h = g.height() / ny;
    p.setFont(labelFont(font()));
    for (int r = 0; r < rows(); ++r)
        for (int c = 0; c < columns(); ++c) {
            const QRectF cell(g.left() + c * w, g.bottom() - (r + 1) * h, w, h);
            const double v = values_[static_cast<std::size_t>(r * columns() + c)];
            p.fillRect(cell, colorOf(v));
            p.setPen(QPen(Qt::white, 1));
            p.drawRect(cell);
        }
    p.setPen(Qt::black);
    // tick labels at 4 significant digits, thinned so that neighbours never touch
    const QFontMetricsF fm(p.font());
    const double lh = fm.height();
    const int sx = xLabelStep(), sy = yLabelStep();
    for (int c = 0; c < columns(); c += sx) {
        const double cx = g.left() + (c + 0.5) * w;
        p.drawText(QRectF(cx - sx * w / 2, g.bottom() + 2, sx * w, lh), Qt::AlignHCenter | Qt::AlignTop,
                   displayLabel(xLabels_[c]));
    }
    for (int r = 0; r < rows(); r += sy) {
        const double cy = g.bottom() - (r + 0.5) * h;
        p.drawText(QRectF(kTitle, cy - lh / 2, g.left() - kTitle - kGap, lh), Qt::AlignRight | Qt::AlignVCenter,
                   displayLabel(yLabels_[r]));
    }
    // the x title below its tick labels, the y title left of its tick labels
    p.drawText(QRectF(g.left(), g.bottom() + 2 + lh + kGap, g.width(), lh + 2), Qt::AlignHCenter | Qt::AlignTop, xTitle_);
    p.save();
    p.translate(kTitle / 2 + 2, g.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-g.height() / 2, -lh / 2 - 1, g.height(), lh + 2), Qt::AlignCenter, yTitle_);
    p.restore();
    // colour bar with nice ticks, in the value's unit
    const QRectF bar(g.right() + 14, g.top(), kBar, g.height());
    constexpr int kSteps = 64;
    for (int i = 0; i < kSteps; ++i) {
        const double u0 = static_cast<double>(i) / kSteps;
        p.fillRect(QRectF(bar.left(), bar.bottom() - (u0 + 1.0 / kSteps) * bar.height(), bar.width(),
                          bar.height() / kSteps + 0.5),
                   viridis(u0 + 0.5 / kSteps));
    }
    p.setPen(Qt::black);
    p.drawRect(bar);
    for (const QString& t : barTicks()) {
        const double y = bar.bottom() - (t.toDouble() - lo_) / (hi_ - lo_) * bar.height();
        p.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 4, y));
        p.drawText(QRectF(bar.right() + 4 + kGap, y - lh / 2, size.width() - bar.right() - 4 - kGap - kTitle, lh),
                   Qt::AlignLeft | Qt::AlignVCenter, t);
    }
    p.save();
    p.translate(size.width() - kTitle / 2 - 2, g.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-g.height() / 2, -lh / 2 - 1, g.height(), lh + 2), Qt::AlignCenter, valueTitle_);
    p.restore();
}

void HeatMap::render(QPainter& painter, const QRectF& target) {
    painter.save();
    painter.translate(target.topLeft());
    painter.scale(target.width() / width(), target.height() / height());
    paintInto(painter, QSizeF(size()));
    painter.restore();
}

void HeatMap::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, false);
    paintInto(p, QSizeF(size()));
}

void HeatMap::mouseMoveEvent(QMouseEvent* e) {
    int r = -1, c = -1;
    if (!cellAt(e->position(), &r, &c)) {
        QToolTip::hideText();
        emit hovered(-1, -1);
        return;
    }
    QToolTip::showText(e->globalPosition().toPoint(), hoverText(r, c), this);
    emit hovered(r, c);
}

void HeatMap::mousePressEvent(QMouseEvent* e) {
    int r = -1, c = -1;
    if (e->button() == Qt::LeftButton && cellAt(e->position(), &r, &c)) emit clicked(r, c);
}

void HeatMap::leaveEvent(QEvent*) { emit hovered(-1, -1); }

}  // namespace heavelab::ui
