#include "ui/views/console/bar_gauge.h"

#include <QFontMetrics>
#include <QPaintEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace heavelab::ui {
namespace {

const QColor kBackground(0x1e, 0x24, 0x2b);
const QColor kTrack(0x35, 0x3d, 0x47);
const QColor kFill(0x4f, 0xa3, 0xe0);
const QColor kText(0xf2, 0xf4, 0xf6);
const QColor kDim(0xa9, 0xb4, 0xc0);
const QColor kSetpoint(0xff, 0xd1, 0x4a);
const QColor kReference(0xff, 0xff, 0xff);

// "nice" tick step for about n ticks over span
double tickStep(double span, int n) {
    const double raw = span / std::max(1, n);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10 * p;
}

}  // namespace

BarGauge::BarGauge(QString title, QString unit, Qt::Orientation orientation, QWidget* parent)
    : QWidget(parent), title_(std::move(title)), unit_(std::move(unit)), orientation_(orientation) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    unavailable_ = QStringLiteral("\u2014");
}

void BarGauge::setRange(double min, double max) {
    if (!(max > min)) max = min + 1;
    if (min == min_ && max == max_) return;
    min_ = min;
    max_ = max;
    update();
}

void BarGauge::setBands(std::vector<Band> bands) {
    bands_ = std::move(bands);
    update();
}

void BarGauge::setUnit(const QString& unit) {
    unit_ = unit;
    update();
}

void BarGauge::setDecimals(int d) { decimals_ = d; }

void BarGauge::setValue(double v) {
    if (v == value_ || (std::isnan(v) && std::isnan(value_))) return;
    value_ = v;
    update();
}

void BarGauge::setSetpoint(double v, double halfBand) {
    setpoint_ = v;
    halfBand_ = halfBand;
    update();
}

void BarGauge::setReference(double v, const QString& label) {
    reference_ = v;
    referenceLabel_ = label;
    update();
}

void BarGauge::setCaption(const QString& text) {
    caption_ = text;
    update();
}

void BarGauge::setUnavailableText(const QString& text) {
    unavailable_ = text;
    update();
}

QString BarGauge::valueText() const {
    if (!std::isfinite(value_)) return unavailable_;
    return QString::number(value_, 'f', decimals_);
}

QSize BarGauge::sizeHint() const {
    return orientation_ == Qt::Vertical ? QSize(170, 300) : QSize(600, 120);
}

QSize BarGauge::minimumSizeHint() const {
    return orientation_ == Qt::Vertical ? QSize(130, 200) : QSize(360, 96);
}

double BarGauge::frac(double v) const { return std::clamp((v - min_) / (max_ - min_), 0.0, 1.0); }

void BarGauge::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF all = rect();
    p.fillRect(all, kBackground);
    const double pad = 8;
    QRectF r = all.adjusted(pad, pad, -pad, -pad);

    QFont titleFont = font();
    titleFont.setBold(true);
    titleFont.setPixelSize(std::clamp(static_cast<int>(height() / 18), 12, 16));
    QFont valueFont = font();
    valueFont.setBold(true);
    valueFont.setPixelSize(std::clamp(static_cast<int>(std::min(height() / 6.5, width() / 4.5)), 20, 44));
    QFont smallFont = font();
    smallFont.setPixelSize(std::clamp(static_cast<int>(height() / 24), 10, 13));
    const QFontMetricsF tfm(titleFont), vfm(valueFont), sfm(smallFont);

    // header: title, value + unit, caption
    p.setPen(kDim);
    p.setFont(titleFont);
    const QString title = tfm.elidedText(title_.toUpper(), Qt::ElideRight, r.width());
    p.drawText(QRectF(r.left(), r.top(), r.width(), tfm.height()), Qt::AlignLeft | Qt::AlignVCenter, title);
    double y = r.top() + tfm.height() + 2;
    p.setPen(kText);
    p.setFont(valueFont);
    const QString v = valueText();
    p.drawText(QRectF(r.left(), y, r.width(), vfm.height()), Qt::AlignLeft | Qt::AlignVCenter, v);
    if (std::isfinite(value_)) {
        const double vw = vfm.horizontalAdvance(v);
        p.setFont(titleFont);
        p.setPen(kDim);
        p.drawText(QRectF(r.left() + vw + 6, y, r.width() - vw - 6, vfm.height()), Qt::AlignLeft | Qt::AlignBottom, unit_);
    }
    y += vfm.height();
    if (!caption_.isEmpty()) {
        p.setFont(smallFont);
        p.setPen(kDim);
        p.drawText(QRectF(r.left(), y, r.width(), sfm.height()), Qt::AlignLeft | Qt::AlignVCenter,
                   sfm.elidedText(caption_, Qt::ElideRight, r.width()));
        y += sfm.height();
    }
    y += 4;

    // the bar with its scale
    p.setFont(smallFont);
    const double step = tickStep(max_ - min_, orientation_ == Qt::Vertical ? 5 : 8);
    QRectF bar;
    if (orientation_ == Qt::Vertical) {
        const double labelW = std::max(sfm.horizontalAdvance(QString::number(max_, 'f', 0)),
                                       sfm.horizontalAdvance(QString::number(min_, 'f', 0))) + 6;
        const double barW = std::clamp(r.width() - labelW - 40, 24.0, 64.0);
        bar = QRectF(r.left() + labelW, y + sfm.height() / 2, barW, std::max(10.0, r.bottom() - y - sfm.height()));
    } else {
        bar = QRectF(r.left(), y, r.width(), std::max(10.0, r.bottom() - y - sfm.height() - 4));
    }
    auto pos = [&](double val) {
        const double f = frac(val);
        return orientation_ == Qt::Vertical ? bar.bottom() - f * bar.height() : bar.left() + f * bar.width();
    };
    auto span = [&](double a, double b) {
        const double pa = pos(a), pb = pos(b);
        return orientation_ == Qt::Vertical ? QRectF(bar.left(), std::min(pa, pb), bar.width(), std::abs(pa - pb))
                                            : QRectF(std::min(pa, pb), bar.top(), std::abs(pa - pb), bar.height());
    };
    p.fillRect(bar, kTrack);
    for (const Band& b : bands_) {
        QColor c = b.colour;
        c.setAlpha(110);
        p.fillRect(span(b.from, b.to), c);
    }
    if (std::isfinite(setpoint_) && halfBand_ > 0) {
        QColor c = kSetpoint;
        c.setAlpha(60);
        p.fillRect(span(setpoint_ - halfBand_, setpoint_ + halfBand_), c);
    }
    if (std::isfinite(value_)) {
        // the fill: from the bottom (vertical) or from zero (horizontal, zero in the middle)
        const double base = orientation_ == Qt::Vertical ? std::max(min_, std::min(0.0, max_)) : std::clamp(0.0, min_, max_);
        QColor fill = kFill;
        for (const Band& b : bands_)
            if (value_ >= b.from && value_ <= b.to) fill = b.colour;
        const QRectF f = span(base, value_);
        p.fillRect(orientation_ == Qt::Vertical ? f.adjusted(4, 0, -4, 0) : f.adjusted(0, 4, 0, -4), fill);
        // a needle at the value, readable at a glance
        p.setPen(QPen(kText, 3));
        const double pv = pos(value_);
        if (orientation_ == Qt::Vertical)
            p.drawLine(QPointF(bar.left() - 4, pv), QPointF(bar.right() + 4, pv));
        else
            p.drawLine(QPointF(pv, bar.top() - 4), QPointF(pv, bar.bottom() + 4));
    }
    if (std::isfinite(setpoint_)) {
        p.setPen(Qt::NoPen);
        p.setBrush(kSetpoint);
        const double ps = pos(setpoint_);
        QPainterPath tri;
        if (orientation_ == Qt::Vertical) {
            tri.moveTo(bar.right() + 2, ps);
            tri.lineTo(bar.right() + 14, ps - 7);
            tri.lineTo(bar.right() + 14, ps + 7);
        } else {
            tri.moveTo(ps, bar.top() - 1);
            tri.lineTo(ps - 7, bar.top() - 12);
            tri.lineTo(ps + 7, bar.top() - 12);
        }
        tri.closeSubpath();
        p.drawPath(tri);
        p.setBrush(Qt::NoBrush);
    }
    if (std::isfinite(reference_)) {
        p.setPen(QPen(kReference, 2, Qt::DashLine));
        const double pr = pos(reference_);
        if (orientation_ == Qt::Vertical) {
            p.drawLine(QPointF(bar.left(), pr), QPointF(bar.right(), pr));
            p.setPen(kReference);
            p.drawText(QRectF(bar.right() + 16, pr - sfm.height() / 2, r.right() - bar.right() - 16, sfm.height()),
                       Qt::AlignLeft | Qt::AlignVCenter, referenceLabel_);
        } else {
            p.drawLine(QPointF(pr, bar.top()), QPointF(pr, bar.bottom()));
        }
    }
    // scale
    p.setPen(kDim);
    for (double tv = std::ceil(min_ / step) * step; tv <= max_ + 1e-9 * step; tv += step) {
        const double pt = pos(tv);
        const QString lab = QString::number(tv, 'f', step < 1 ? (step < 0.1 ? 2 : 1) : 0);
        if (orientation_ == Qt::Vertical) {
            p.drawLine(QPointF(bar.left() - 5, pt), QPointF(bar.left(), pt));
            p.drawText(QRectF(r.left(), pt - sfm.height() / 2, bar.left() - r.left() - 6, sfm.height()),
                       Qt::AlignRight | Qt::AlignVCenter, lab);
        } else {
            p.drawLine(QPointF(pt, bar.bottom()), QPointF(pt, bar.bottom() + 4));
            const double w = sfm.horizontalAdvance(lab);
            const double x = std::clamp(pt - w / 2, r.left(), r.right() - w);
            p.drawText(QRectF(x, bar.bottom() + 4, w + 1, sfm.height()), Qt::AlignCenter, lab);
        }
    }
}

}  // namespace heavelab::ui
