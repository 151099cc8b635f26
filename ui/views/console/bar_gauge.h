// BarGauge: one large, readable instrument of the driller's console — a title, the value in big
// digits with its unit, and a bar on a fixed scale with coloured bands (normal / caution /
// alarm), an optional setpoint mark with its tolerance band, and an optional reference mark (e.g.
// the true bit load next to the rig's WOB indicator). Vertical (loads) or horizontal (stroke,
// zero in the middle). Shows what it is given; holds no physics. Thread: UI thread only.
#pragma once

#include <QColor>
#include <QString>
#include <QWidget>

#include <cmath>
#include <vector>

namespace heavelab::ui {

class BarGauge : public QWidget {
    Q_OBJECT
public:
    struct Band {
        double from = 0, to = 0;  // display units
        QColor colour;
    };

    BarGauge(QString title, QString unit, Qt::Orientation orientation, QWidget* parent = nullptr);

    void setRange(double min, double max);
    void setBands(std::vector<Band> bands);
    void setDecimals(int d);
    int decimals() const { return decimals_; }
    void setUnit(const QString& unit);
    void setValue(double v);              // display units; NaN shows "—"
    void setSetpoint(double v, double halfBand);  // NaN = none
    void setReference(double v, const QString& label);  // NaN = none
    void setCaption(const QString& text);  // a small second line (e.g. "rig: zeroed off bottom")
    void setUnavailableText(const QString& text);  // shown instead of the value while NaN

    double value() const { return value_; }
    QString valueText() const;
    QString title() const { return title_; }
    double rangeMin() const { return min_; }
    double rangeMax() const { return max_; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* e) override;

private:
    double frac(double v) const;

    QString title_, unit_, caption_, unavailable_;
    Qt::Orientation orientation_;
    double min_ = 0, max_ = 1;
    int decimals_ = 0;
    double value_ = std::nan("");
    double setpoint_ = std::nan(""), halfBand_ = 0;
    double reference_ = std::nan("");
    QString referenceLabel_;
    std::vector<Band> bands_;
};

}  // namespace heavelab::ui
