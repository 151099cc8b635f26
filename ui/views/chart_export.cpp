#include "ui/views/chart_export.h"

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>

#include <exception>
#include <filesystem>

#include "model/util/output_file.h"
#include "ui/views/plot_panel.h"

namespace heavelab::ui {
namespace {

// Every export is rendered into memory first, then written by the model's one atomic writer
// (symlinks followed, devices in place): a failed export never leaves half a file.
QString commit(const QBuffer& data, const QString& path) { return writeExportBytes(data.data(), path); }

}  // namespace

QString writeExportBytes(const QByteArray& bytes, const QString& path) {
    try {
        writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()),
                            std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

QString chartFormatOf(const QString& path) {
    const QString ext = QFileInfo(path).suffix().toLower();
    for (const char* f : {"png", "svg", "pdf"})
        if (ext == QLatin1String(f)) return ext;
    return {};
}

QString exportChartsPng(PlotPanel& panel, const QString& path) {
    const QSize size = panel.chartsSize();
    if (size.isEmpty()) return QStringLiteral("the charts have no size yet");
    // twice the screen resolution: sharp in a report or a slide (the charts are vector graphics)
    constexpr int kScale = 2;
    QImage image(size * kScale, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(kScale);
    image.fill(Qt::white);
    {
        QPainter p(&image);
        p.setRenderHint(QPainter::Antialiasing);
        panel.renderCharts(p, QRectF(QPointF(0, 0), QSizeF(size)));
    }
    QBuffer f;
    f.open(QIODevice::WriteOnly);
    if (!image.save(&f, "PNG")) return QStringLiteral("cannot encode %1 as PNG").arg(path);
    return commit(f, path);
}

QString exportChartsSvg(PlotPanel& panel, const QString& path, const QString& title) {
    const QSize size = panel.chartsSize();
    if (size.isEmpty()) return QStringLiteral("the charts have no size yet");
    QBuffer f;
    f.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&f);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setResolution(96);  // CSS pixels: viewers show it at the on-screen size
    svg.setTitle(title);
    svg.setDescription(QStringLiteral("HeaveLab live charts"));
    {
        QPainter p;
        if (!p.begin(&svg)) return QStringLiteral("cannot start the SVG painter for %1").arg(path);
        p.fillRect(QRect(QPoint(0, 0), size), Qt::white);
        panel.renderCharts(p, QRectF(QPointF(0, 0), QSizeF(size)));
    }
    return commit(f, path);
}

QString exportChartsPdf(PlotPanel& panel, const QString& path, const QString& title) {
    const QSize size = panel.chartsSize();
    if (size.isEmpty()) return QStringLiteral("the charts have no size yet");
    QBuffer f;
    f.open(QIODevice::WriteOnly);
    {
        QPdfWriter pdf(&f);
        pdf.setTitle(title);
        pdf.setCreator(QStringLiteral("HeaveLab"));
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setPageOrientation(QPageLayout::Landscape);
        pdf.setPageMargins(QMarginsF(10, 10, 10, 10), QPageLayout::Millimeter);
        pdf.setResolution(300);
        QPainter p;
        if (!p.begin(&pdf)) return QStringLiteral("cannot start the PDF painter for %1").arg(path);
        // fit the charts into the page, keeping their aspect ratio
        const double pw = pdf.width(), ph = pdf.height();
        const double s = std::min(pw / size.width(), ph / size.height());
        const QRectF target(0, 0, size.width() * s, size.height() * s);
        panel.renderCharts(p, target);
    }
    return commit(f, path);
}

}  // namespace heavelab::ui
