#include "ui/views/charts/chart_axes.h"

#include <QtCharts/QCategoryAxis>
#include <QtCharts/QValueAxis>

#include <cmath>
#include <vector>

namespace heavelab::ui::charts {
namespace {

void styleAxis(QAbstractAxis* a, bool grid) {
    QFont tf = a->titleFont();
    tf.setPointSizeF(8);
    tf.setBold(false);
    a->setTitleFont(tf);
    QFont lf = a->labelsFont();
    lf.setPointSizeF(7.5);
    a->setLabelsFont(lf);
    a->setGridLineVisible(grid);
    a->setTruncateLabels(false);
    a->setMinorGridLineVisible(false);
}

}  // namespace

QValueAxis* makeValueAxis(bool grid) {
    auto* a = new QValueAxis;
    styleAxis(a, grid);
    a->setTickType(QValueAxis::TicksDynamic);
    a->setTickAnchor(0.0);
    return a;
}

QCategoryAxis* makeCategoryAxis(bool grid) {
    auto* a = new QCategoryAxis;
    styleAxis(a, grid);
    a->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    return a;
}

void setNiceAxis(QCategoryAxis* axis, const NiceRange& r) {
    for (const QString& label : axis->categoriesLabels()) axis->remove(label);
    const int n = static_cast<int>(std::lround((r.hi - r.lo) / r.step));
    const int decimals = decimalsForStep(r.step);
    axis->setStartValue(r.lo - r.step);
    for (int i = 0; i <= n; ++i) {
        double v = r.lo + i * r.step;
        if (std::abs(v) < 1e-9 * r.step) v = 0.0;
        axis->append(QString::number(v, 'f', decimals), v);
    }
    axis->setRange(r.lo, r.hi);
}

void setLogAxis(QCategoryAxis* axis, double t0, double t1) {
    for (const QString& label : axis->categoriesLabels()) axis->remove(label);
    const double decades = std::log10(t1 / t0);
    std::vector<double> ticks;
    const std::vector<double> mantissas = decades >= 3   ? std::vector<double>{1}
                                          : decades >= 1 ? std::vector<double>{1, 2, 5}
                                                         : std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9};
    for (int e = static_cast<int>(std::floor(std::log10(t0))); e <= static_cast<int>(std::ceil(std::log10(t1))); ++e)
        for (double m : mantissas) {
            const double v = m * std::pow(10.0, e);
            if (v >= t0 * (1 - 1e-12) && v <= t1 * (1 + 1e-12)) ticks.push_back(v);
        }
    if (ticks.size() < 3) {
        ticks.clear();
        const NiceRange r = niceRange(t0, t1, 6, 0.0);
        for (double v = r.lo; v <= r.hi + 1e-9 * r.step; v += r.step)
            if (v >= t0 * (1 - 1e-12) && v <= t1 * (1 + 1e-12)) ticks.push_back(v);
    }
    axis->setStartValue(std::log10(t0) - 1.0);
    // one notation for all labels: plain numbers within 1e-3 .. 1e5, else "2e6", "5e-5"
    const bool plain = ticks.front() >= 1e-3 && ticks.back() < 1e5;
    for (double v : ticks) {
        QString label;
        if (plain) {
            label = QString::number(v, 'g', 6);
        } else {
            const int e = static_cast<int>(std::floor(std::log10(v) + 1e-9));
            label = QStringLiteral("%1e%2").arg(QString::number(v / std::pow(10.0, e), 'g', 6)).arg(e);
        }
        axis->append(label, std::log10(v));
    }
    axis->setRange(std::log10(t0), std::log10(t1));
}

}  // namespace heavelab::ui::charts
