// BodeChart: one chart of a Bode plot — curves against log frequency (Qt Charts, confined to
// ui/views/charts/ with ChartWidget). Left and optional right y axis (linear: dB or degrees; or
// the left one logarithmic: a power spectral density), labelled vertical markers (natural
// frequencies, one set per lane in the lane's dash) and a shaded frequency band (the waves). The
// legend draws each curve's line with its dash, so the lanes (A solid, B dashed, C dotted) are
// told apart there too.
// Thread: UI thread only.
#pragma once

#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <memory>
#include <utility>
#include <vector>

namespace heavelab::ui {

class BodeChart : public QWidget {
    Q_OBJECT
public:
    struct Curve {
        QString name;
        QColor color;
        int axis = 0;
        Qt::PenStyle style = Qt::SolidLine;
    };

    explicit BodeChart(QWidget* parent = nullptr);
    ~BodeChart() override;

    void setFrequencyRange(double f0, double f1);
    void setCurves(const std::vector<Curve>& curves);
    void setCurvePoints(int curve, const QList<QPointF>& points);  // (f Hz, value)
    QList<QPointF> curvePoints(int curve) const;
    // axis 0 left, 1 right: range and title (empty title hides the axis)
    // fixedStep > 0: ticks at multiples of it (phase: 90 degrees); else a 1/2/2.5/5 step
    void setYAxis(int axis, double lo, double hi, const QString& title, double fixedStep = 0);
    // The left axis logarithmic (base 10, whole decades around [lo, hi], lo > 0) from now on.
    void setLogYAxis(double lo, double hi, const QString& title);
    QString axisTitle(int axis) const;  // 2 = frequency
    // Vertical lines of one lane (0..2), drawn in that lane's dash; empty labels: lines only.
    void setMarkers(const std::vector<std::pair<double, QString>>& markers, int lane = 0);
    std::vector<std::pair<double, QString>> markers(int lane) const;
    bool legendDrawsLines() const;  // the legend shows each curve's line (dash included)
    void setBand(double f0, double f1, const QString& label);                // f1 <= f0: none
    void setFrequencyLabels(bool visible);
    void renderTo(class QPainter& painter, const QRectF& target);

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace heavelab::ui
