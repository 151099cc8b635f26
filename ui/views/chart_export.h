// Chart exports of the four live charts: PNG (raster, twice the panel's size), SVG (QSvgGenerator)
// and PDF (QPdfWriter, A4 landscape), both vector. Every file is rendered into memory and
// written by the model's atomic OutputFile, so a failed export never leaves a half-written file
// behind, and a symlink or a device is written, never replaced.
// Each function returns an empty string on success, else a message naming the file and cause.
// Thread: UI thread (renders widgets).
#pragma once

#include <QByteArray>
#include <QString>

namespace heavelab::ui {

class PlotPanel;

// Hands rendered bytes to the model's atomic writer; "" on success, else the message. The one
// path by which the views' exports (charts, sweep and operability tables and pictures) reach disk.
QString writeExportBytes(const QByteArray& bytes, const QString& path);

// The chart format a file name asks for by its extension (case-insensitive): "png", "svg",
// "pdf", or empty for any other name. The exports follow it, never the menu entry alone.
QString chartFormatOf(const QString& path);

QString exportChartsPng(PlotPanel& panel, const QString& path);
QString exportChartsSvg(PlotPanel& panel, const QString& path, const QString& title);
QString exportChartsPdf(PlotPanel& panel, const QString& path, const QString& title);

}  // namespace heavelab::ui
