#include "ui/views/report/report_document.h"

#include <QBuffer>
#include <QFile>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include <algorithm>
#include <exception>
#include <filesystem>

#include "model/util/output_file.h"
#include "ui/views/report/table_widths.h"

namespace heavelab::ui {
namespace {

constexpr double kMmPerInch = 25.4;
constexpr double kBodyPt = 9.0;
constexpr double kTablePt = 7.5;
constexpr double kSmallPt = 7.0;
constexpr double kHeadingPt[] = {16.0, 12.5, 10.5};

double mm(double v) { return v * ReportDocument::kResolutionDpi / kMmPerInch; }

QFont font(double pt, bool bold = false) {
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(pt);
    f.setBold(bold);
    // no ligatures ("ff" in off_bottom_frac): the PDF's text reads exactly as the CLI prints it
    f.setStyleStrategy(QFont::PreferNoShaping);
    return f;
}

// Lays the blocks out page by page. The first pass (painter == nullptr) only measures, to
// know the page count for the footers; the second paints the same layout.
class Layout {
public:
    Layout(const ReportDocument& doc, QPdfWriter& pdf, QPainter* painter, int totalPages)
        : doc_(doc), pdf_(pdf), p_(painter), total_(totalPages) {
        const double w = pdf.width(), h = pdf.height();
        header_ = QRectF(0, 0, w, mm(6));
        footer_ = QRectF(0, h - mm(6), w, mm(6));
        body_ = QRectF(0, mm(9), w, h - mm(18));
        y_ = body_.top();
        decorate();
    }

    int pages() const { return page_; }

    void run() {
        const auto& blocks = doc_.blocks();
        for (std::size_t i = 0; i < blocks.size(); ++i) {
            const auto& b = blocks[i];
            switch (b.kind) {
                case ReportDocument::Kind::kHeading: {
                    // a heading never stands alone at the bottom of a page: it keeps the start
                    // of the next block with it
                    const bool next = i + 1 < blocks.size() && blocks[i + 1].kind != ReportDocument::Kind::kPageBreak;
                    room(startHeight(b) + (next ? startHeight(blocks[i + 1]) : 0.0));
                    heading(b);
                    break;
                }
                case ReportDocument::Kind::kParagraph: paragraph(b.text, font(kBodyPt)); break;
                case ReportDocument::Kind::kTable:
                    room(startHeight(b));
                    table(b);
                    break;
                case ReportDocument::Kind::kChart:
                case ReportDocument::Kind::kPainting: picture(b); break;
                case ReportDocument::Kind::kPageBreak:
                    if (y_ > body_.top()) newPage();
                    break;
            }
        }
    }

private:
    double textHeight(const QString& text, const QFont& f, double width, int flags = Qt::TextWordWrap) const {
        const QFontMetricsF fm(f, &pdf_);
        return fm.boundingRect(QRectF(0, 0, width, 1e7), flags, text).height();
    }
    void drawText(const QRectF& r, const QString& text, const QFont& f, int flags) {
        if (p_ == nullptr) return;
        p_->setFont(f);
        p_->setPen(Qt::black);
        p_->drawText(r, flags, text);
    }
    void newPage() {
        if (p_ != nullptr) pdf_.newPage();
        ++page_;
        y_ = body_.top();
        decorate();
    }
    // ensures h fits below y (a new page unless the page is still empty)
    void room(double h) {
        if (y_ + h > body_.bottom() && y_ > body_.top()) newPage();
    }
    void decorate() {
        if (p_ == nullptr) return;
        const QFont f = font(kSmallPt);
        const QString left = doc_.headerLeft().isEmpty() ? doc_.title() : doc_.headerLeft();
        const QString right = doc_.headerRight().isEmpty()
                                  ? doc_.date().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                                  : doc_.headerRight();
        drawText(header_, left, f, Qt::AlignLeft | Qt::AlignVCenter);
        drawText(header_, right, f, Qt::AlignRight | Qt::AlignVCenter);
        drawText(footer_, doc_.footer(), f, Qt::AlignLeft | Qt::AlignVCenter);
        drawText(footer_, QStringLiteral("page %1 of %2").arg(page_).arg(total_), f,
                 Qt::AlignRight | Qt::AlignVCenter);
        p_->setPen(QPen(QColor(150, 150, 150), mm(0.2)));
        p_->drawLine(QPointF(0, header_.bottom()), QPointF(header_.width(), header_.bottom()));
        p_->drawLine(QPointF(0, footer_.top()), QPointF(footer_.width(), footer_.top()));
    }
    // The height a block needs on the page it starts on: a heading with its spacing, a
    // paragraph, a picture with its caption, a table's caption, header row and first row.
    double startHeight(const ReportDocument::Block& b) const {
        const double cap = b.text.isEmpty() ? 0.0 : textHeight(b.text, font(kBodyPt, true), body_.width()) + mm(1.5);
        switch (b.kind) {
            case ReportDocument::Kind::kHeading: {
                const int level = std::clamp(b.level, 0, 2);
                return textHeight(b.text, font(kHeadingPt[level], true), body_.width()) + mm(level == 1 ? 5.5 : 4);
            }
            case ReportDocument::Kind::kParagraph: return textHeight(b.text, font(kBodyPt), body_.width()) + mm(1.5);
            case ReportDocument::Kind::kTable: {
                const auto w = columnWidths(b.table);
                double h = cap;
                if (!b.table.header.isEmpty()) h += rowHeight(b.table.header, true, w);
                if (!b.table.rows.empty()) h += rowHeight(b.table.rows.front(), false, w);
                return h;
            }
            case ReportDocument::Kind::kChart:
            case ReportDocument::Kind::kPainting: return cap + mm(b.heightMm);
            case ReportDocument::Kind::kPageBreak: return 0.0;
        }
        return 0.0;
    }
    static constexpr double kPadMm = 1.2;
    // natural column widths; the wide ones narrowed (cells then wrap) when too wide
    std::vector<double> columnWidths(const ReportDocument::Table& t) const {
        std::size_t cols = static_cast<std::size_t>(t.header.size());
        for (const auto& r : t.rows) cols = std::max(cols, static_cast<std::size_t>(r.size()));
        std::vector<double> w(cols, 0.0);
        const QFontMetricsF fm(font(kTablePt), &pdf_), fmb(font(kTablePt, true), &pdf_);
        auto widen = [&](const QStringList& row, bool bold) {
            for (qsizetype c = 0; c < row.size(); ++c)
                w[static_cast<std::size_t>(c)] = std::max(
                    w[static_cast<std::size_t>(c)], (bold ? fmb : fm).horizontalAdvance(row[c]) + 2 * mm(kPadMm) + 1);
        };
        widen(t.header, true);
        for (const auto& r : t.rows) widen(r, t.firstColumnBold);
        fitColumnWidths(w, body_.width());
        return w;
    }
    double rowHeight(const QStringList& row, bool bold, const std::vector<double>& w) const {
        double h = 0;
        for (qsizetype c = 0; c < row.size() && static_cast<std::size_t>(c) < w.size(); ++c)
            h = std::max(h, textHeight(row[c], font(kTablePt, bold), w[static_cast<std::size_t>(c)] - 2 * mm(kPadMm)));
        return h + 2 * mm(kPadMm) * 0.6;
    }
    void heading(const ReportDocument::Block& b) {
        const int level = std::clamp(b.level, 0, 2);
        const QFont f = font(kHeadingPt[level], true);
        const double h = textHeight(b.text, f, body_.width());
        room(h);
        if (y_ > body_.top()) y_ += mm(level == 1 ? 4 : 2.5);
        drawText(QRectF(body_.left(), y_, body_.width(), h), b.text, f, Qt::TextWordWrap);
        y_ += h + mm(level == 0 ? 3 : 1.5);
    }
    void paragraph(const QString& text, const QFont& f) {
        const double h = textHeight(text, f, body_.width());
        room(h);
        drawText(QRectF(body_.left(), y_, body_.width(), h), text, f, Qt::TextWordWrap);
        y_ += h + mm(1.5);
    }
    void caption(const QString& text) {
        if (!text.isEmpty()) paragraph(text, font(kBodyPt, true));
    }
    void table(const ReportDocument::Block& b) {
        const ReportDocument::Table& t = b.table;
        const std::vector<double> w = columnWidths(t);
        const std::size_t cols = w.size();
        if (cols == 0) return;
        const QFont f = font(kTablePt), fb = font(kTablePt, true);
        const double pad = mm(kPadMm);
        double total = 0;
        for (double v : w) total += v;
        auto drawRow = [&](const QStringList& row, bool header, bool shade) {
            const double h = rowHeight(row, header || t.firstColumnBold, w);
            if (p_ != nullptr) {
                const QRectF band(body_.left(), y_, total, h);
                if (header) p_->fillRect(band, QColor(225, 230, 238));
                else if (shade) p_->fillRect(band, QColor(246, 247, 249));
            }
            double x = body_.left();
            for (std::size_t c = 0; c < cols; ++c) {
                const QString text = static_cast<qsizetype>(c) < row.size() ? row[static_cast<qsizetype>(c)] : QString();
                const bool right = c < t.rightAligned.size() && t.rightAligned[c] && !header;
                const bool bold = header || (c == 0 && t.firstColumnBold);
                drawText(QRectF(x + pad, y_ + pad * 0.6, w[c] - 2 * pad, h), text, bold ? fb : f,
                         Qt::TextWordWrap | (right ? Qt::AlignRight : Qt::AlignLeft));
                x += w[c];
            }
            y_ += h;
        };
        caption(b.text);
        const bool hasHeader = !t.header.isEmpty();
        if (hasHeader) drawRow(t.header, true, false);
        for (std::size_t i = 0; i < t.rows.size(); ++i) {
            const double h = rowHeight(t.rows[i], t.firstColumnBold, w);
            if (y_ + h > body_.bottom()) {
                newPage();
                if (hasHeader) drawRow(t.header, true, false);
            }
            drawRow(t.rows[i], false, i % 2 == 1);
        }
        y_ += mm(3);
    }
    void picture(const ReportDocument::Block& b) {
        const double h = mm(b.heightMm);
        const double capH = b.text.isEmpty() ? 0 : textHeight(b.text, font(kBodyPt, true), body_.width()) + mm(1.5);
        room(capH + h);
        caption(b.text);
        const QRectF target(body_.left(), y_, body_.width(), std::min(h, body_.bottom() - y_));
        if (p_ != nullptr) {
            p_->save();
            if (b.kind == ReportDocument::Kind::kChart) renderTimeChartVector(*p_, target, b.chart);
            else if (b.paint) b.paint(*p_, target);
            p_->restore();
        }
        y_ += target.height() + mm(3);
    }

    const ReportDocument& doc_;
    QPdfWriter& pdf_;
    QPainter* p_;
    int total_;
    int page_ = 1;
    double y_ = 0;
    QRectF header_, footer_, body_;
};

void setUp(QPdfWriter& pdf, const ReportDocument& doc, const QString& creator) {
    pdf.setTitle(doc.title());
    pdf.setCreator(creator);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageOrientation(QPageLayout::Portrait);
    pdf.setPageMargins(QMarginsF(ReportDocument::kPageMarginMm, ReportDocument::kPageMarginMm,
                                 ReportDocument::kPageMarginMm, ReportDocument::kPageMarginMm),
                       QPageLayout::Millimeter);
    pdf.setResolution(ReportDocument::kResolutionDpi);
}

}  // namespace

ReportDocument::ReportDocument(QString title) : title_(std::move(title)) {}

void ReportDocument::setHeader(const QString& left, const QString& right) {
    headerLeft_ = left;
    headerRight_ = right;
}

void ReportDocument::addHeading(const QString& text, int level) {
    Block b;
    b.kind = Kind::kHeading;
    b.text = text;
    b.level = level;
    blocks_.push_back(std::move(b));
}

void ReportDocument::addParagraph(const QString& text) {
    Block b;
    b.kind = Kind::kParagraph;
    b.text = text;
    blocks_.push_back(std::move(b));
}

void ReportDocument::addTable(Table table, const QString& caption) {
    Block b;
    b.kind = Kind::kTable;
    b.text = caption;
    b.table = std::move(table);
    blocks_.push_back(std::move(b));
}

void ReportDocument::addTable(const QStringList& header, std::vector<QStringList> rows, const QString& caption,
                              std::vector<bool> rightAligned) {
    Table t;
    t.header = header;
    t.rows = std::move(rows);
    t.rightAligned = std::move(rightAligned);
    addTable(std::move(t), caption);
}

void ReportDocument::addKeyValueTable(const std::vector<std::pair<QString, QString>>& rows, const QString& caption) {
    Table t;
    for (const auto& [k, v] : rows) t.rows.push_back({k, v});
    t.firstColumnBold = true;
    addTable(std::move(t), caption);
}

void ReportDocument::addChart(TimeChartSpec chart, const QString& caption, double heightMm) {
    Block b;
    b.kind = Kind::kChart;
    b.text = caption;
    b.chart = std::move(chart);
    b.heightMm = heightMm;
    blocks_.push_back(std::move(b));
}

void ReportDocument::addPainting(Painting paint, double heightMm, const QString& caption) {
    Block b;
    b.kind = Kind::kPainting;
    b.text = caption;
    b.paint = std::move(paint);
    b.heightMm = heightMm;
    blocks_.push_back(std::move(b));
}

void ReportDocument::addPageBreak() {
    Block b;
    b.kind = Kind::kPageBreak;
    blocks_.push_back(std::move(b));
}

QString ReportDocument::plainText() const {
    QStringList lines;
    for (const Block& b : blocks_) {
        if (!b.text.isEmpty()) lines << b.text;
        if (b.kind != Kind::kTable) continue;
        if (!b.table.header.isEmpty()) lines << b.table.header.join(QLatin1Char('\t'));
        for (const QStringList& r : b.table.rows) lines << r.join(QLatin1Char('\t'));
    }
    return lines.join(QLatin1Char('\n'));
}

ReportDocument::Rendered ReportDocument::renderPdf() const {
    Rendered out;
    int total = 1;
    {
        // pass 1: measure only (fonts measured on the same device), for "page i of n"
        QBuffer scratch;
        scratch.open(QIODevice::WriteOnly);
        QPdfWriter pdf(&scratch);
        setUp(pdf, *this, creator_);
        Layout layout(*this, pdf, nullptr, 0);
        layout.run();
        total = layout.pages();
    }
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter pdf(&buffer);
        setUp(pdf, *this, creator_);
        QPainter painter;
        if (!painter.begin(&pdf)) {
            out.error = QStringLiteral("cannot start the PDF painter");
            return out;
        }
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setRenderHint(QPainter::TextAntialiasing);
        Layout layout(*this, pdf, &painter, total);
        layout.run();
        out.pages = layout.pages();
        painter.end();
    }
    out.pdf = buffer.data();
    return out;
}

QString reportTargetError(const QString& path, const QStringList& inputs) {
    if (path.isEmpty()) return QStringLiteral("report: no file name given");
    const std::filesystem::path target(QFile::encodeName(path).toStdString());
    for (const QString& in : inputs)
        if (!in.isEmpty() && sameFile(target, std::filesystem::path(QFile::encodeName(in).toStdString())))
            return QStringLiteral("report %1: refusing to overwrite the input %2").arg(path, in);
    return {};
}

QString writeReportPdf(const ReportDocument& doc, const QString& path, const QStringList& inputs, int* pages) {
    if (QString refused = reportTargetError(path, inputs); !refused.isEmpty()) return refused;
    const std::filesystem::path target(QFile::encodeName(path).toStdString());
    const ReportDocument::Rendered r = doc.renderPdf();
    if (!r.error.isEmpty()) return QStringLiteral("report %1: %2").arg(path, r.error);
    if (pages != nullptr) *pages = r.pages;
    try {
        writeFileAtomically(target, std::string_view(r.pdf.constData(), static_cast<std::size_t>(r.pdf.size())));
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

}  // namespace heavelab::ui
