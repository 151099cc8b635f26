#include "ui/views/study/sweep_plot.h"

#include <QBuffer>
#include <QImage>
#include <QObject>
#include <QPainter>
#include <QSet>
#include <QStackedWidget>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "ui/session/messages.h"
#include "ui/views/axis_scaler.h"
#include "ui/views/chart_export.h"
#include "ui/views/charts/axis_ticks.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/kpi_catalog.h"
#include "ui/views/study/heat_map.h"
#include "ui/views/unit_system.h"

namespace heavelab::ui {
namespace {

QString axisTitle(const study::SweepAxis& a) { return QStringLiteral("%1 [%2]").arg(qstr(a.spec->key), qstr(a.spec->unit)); }

}  // namespace

QStringList axisValueTexts(const study::SweepAxis& axis) {
    QStringList texts;
    const bool numeric = axis.spec->kind != ParamKind::kChoice && axis.spec->kind != ParamKind::kBool;
    std::vector<double> v;
    const std::vector<std::string> all = axis.texts();
    for (const std::string& t : all) {
        char* end = nullptr;
        const double x = std::strtod(t.c_str(), &end);
        if (!numeric || end == t.c_str() || *end != '\0') {
            for (const std::string& u : all) texts << qstr(u);
            return texts;
        }
        v.push_back(x);
    }
    for (int digits = 4; digits <= 6; ++digits) {
        texts.clear();
        for (double x : v) {
            // an input value, not a measurement: no trailing zeros ("0.5", "1e+06", "77250")
            QString t = significantText(x, digits);
            const qsizetype e = t.indexOf(QLatin1Char('e'));
            QString mantissa = e < 0 ? t : t.left(e);
            if (mantissa.contains(QLatin1Char('.'))) {
                while (mantissa.endsWith(QLatin1Char('0'))) mantissa.chop(1);
                if (mantissa.endsWith(QLatin1Char('.'))) mantissa.chop(1);
            }
            texts << mantissa + (e < 0 ? QString() : t.mid(e));
        }
        if (static_cast<qsizetype>(QSet<QString>(texts.begin(), texts.end()).size()) == texts.size()) break;
    }
    return texts;
}

QString caseValuesText(const study::Sweep& sweep, std::size_t index) {
    const std::vector<std::size_t> c = sweep.coordinates(index);
    QStringList parts;
    for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
        const study::SweepAxis& a = sweep.axes[k];
        const QString unit = a.spec->unit.empty() || a.spec->unit == "-" ? QString() : QLatin1Char(' ') + qstr(a.spec->unit);
        parts << QStringLiteral("%1 = %2%3").arg(qstr(a.spec->key), axisValueTexts(a).value(static_cast<qsizetype>(c[k])), unit);
    }
    return parts.join(QStringLiteral(", "));
}

SweepPlot::SweepPlot(QWidget* owner)
    : stack_(new QStackedWidget(owner)), line_(new ChartWidget(owner)), heat_(new HeatMap(owner)) {
    stack_->addWidget(line_);
    stack_->addWidget(heat_);
}

void SweepPlot::rebuild(const study::Sweep& sweep, bool logX, const QString& kpi) {
    if (sweep.axes.size() == 2) {
        heat_->setAxes(axisTitle(sweep.axes[1]), axisValueTexts(sweep.axes[1]), axisTitle(sweep.axes[0]),
                       axisValueTexts(sweep.axes[0]));
        stack_->setCurrentWidget(heat_);
    } else if (!sweep.axes.empty()) {
        nameSeries(kpi);
        const study::SweepAxis& x = sweep.axes[0];
        const double a = std::stod(x.text(0)), b = std::stod(x.text(x.size() - 1));
        double lo = std::min(a, b), hi = std::max(a, b);
        const bool log = logX && lo > 0.0;
        // the first and last cases' dots inside the frame
        charts::padRange(lo, hi, log);
        line_->setTimeAxisLog(log);
        line_->setTimeRange(lo, hi);
        line_->setTimeAxisLabels(true, axisTitle(sweep.axes[0]));
        stack_->setCurrentWidget(line_);
    }
}

void SweepPlot::show(const study::Sweep& sweep, const std::vector<double>& kpis, const QString& kpi) {
    const std::string metric = kpi.toStdString();
    const QString title = kpiTitle(metric);
    std::vector<double> shown(kpis.size());
    std::transform(kpis.begin(), kpis.end(), shown.begin(), [&](double k) { return kpiShown(metric, k); });
    if (sweep.axes.size() == 2) {
        heat_->setValueTitle(title);
        heat_->setValues(shown);
        return;
    }
    if (sweep.axes.empty()) return;
    if (kpi != seriesKpi_) nameSeries(kpi);
    QList<QPointF> pts;
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < shown.size(); ++i) {
        const double k = shown[i];
        if (!std::isfinite(k)) continue;
        pts.append(QPointF(std::stod(sweep.axes[0].text(i)), k));
        lo = std::min(lo, k);
        hi = std::max(hi, k);
    }
    std::sort(pts.begin(), pts.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
    line_->setLinePoints(0, pts);
    line_->setScatterPoints(0, pts);
    if (lo > hi) lo = 0, hi = 1;
    if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) {  // one case, or a flat KPI: a span to draw in
        const double pad = std::max(0.05 * std::abs(hi), 1e-3);
        lo -= pad;
        hi += pad;
    }
    line_->setYAxis(0, niceRange(lo, hi), title);
}

void SweepPlot::nameSeries(const QString& kpi) {
    const KpiDef* def = findKpi(kpi.toStdString());
    line_->setSeries({{def != nullptr ? QString::fromUtf8(def->label) : kpi, QColor(31, 119, 180), 0, Qt::SolidLine}},
                     {{QObject::tr("cases"), QColor(31, 119, 180), ChartWidget::Shape::kCircle, 6, 0}});
    seriesKpi_ = kpi;
}

std::optional<std::size_t> SweepPlot::caseNear(const study::Sweep& sweep, bool logX, double x) const {
    if (sweep.axes.size() != 1) return std::nullopt;
    std::size_t best = 0;
    double d = 1e300;
    const bool logDistance = logX && x > 0.0;  // nearest as the axis shows it
    for (std::size_t i = 0; i < sweep.axes[0].size(); ++i) {
        const double v = std::stod(sweep.axes[0].text(i));
        const double di = logDistance && v > 0.0 ? std::abs(std::log(v / x)) : std::abs(v - x);
        if (di < d) d = di, best = i;
    }
    return best;
}

QString SweepPlot::exportPicture(const QString& path, bool svg) {
    QWidget* w = stack_->currentWidget();
    const QSize size = w->size().isEmpty() ? QSize(900, 600) : w->size();
    auto paint = [&](QPainter& p) {
        const QRectF r(QPointF(0, 0), QSizeF(size));
        p.fillRect(r, Qt::white);
        if (w == heat_) heat_->render(p, r);
        else line_->renderTo(p, r);
    };
    QBuffer buf;
    buf.open(QIODevice::WriteOnly);
    if (svg) {
        QSvgGenerator gen;
        gen.setOutputDevice(&buf);
        gen.setSize(size);
        gen.setViewBox(QRect(QPoint(0, 0), size));
        gen.setTitle(QObject::tr("HeaveLab sweep"));
        QPainter p;
        if (!p.begin(&gen)) return QObject::tr("cannot start the SVG painter for %1").arg(path);
        paint(p);
    } else {
        QImage image(size * 2, QImage::Format_ARGB32_Premultiplied);
        image.setDevicePixelRatio(2);
        {
            QPainter p(&image);
            p.setRenderHint(QPainter::Antialiasing);
            paint(p);
        }
        if (!image.save(&buf, "PNG")) return QObject::tr("cannot encode %1 as PNG").arg(path);
    }
    return writeExportBytes(buf.data(), path);
}

}  // namespace heavelab::ui
