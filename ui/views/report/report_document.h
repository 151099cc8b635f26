// ReportDocument: a small, general PDF report writer — a content model (headings, paragraphs,
// tables, key/value tables, time charts, free vector drawings, page breaks) that is laid out
// on A4 portrait pages with a header (title, date) and a footer (text, "page i of n") and
// rendered with QPdfWriter + QPainter. Charts and drawings are painted as vector graphics (no
// embedded images). Used by the one-click run report (run_report.h) and the training debrief.
//
//   ReportDocument doc(QStringLiteral("HeaveLab run report"));
//   doc.addHeading(doc.title(), 0);
//   doc.addParagraph(QStringLiteral("..."));
//   doc.addKeyValueTable({{"Preset", "A3"}, {"t_end", "300 s"}});
//   doc.addChart(timeChartOfStore(store, {Sig::bit_load}, 100, 140), QStringLiteral("Bit load"));
//   doc.addPageBreak();
//   QString err = writeReportPdf(doc, path);   // atomic (model/output_file.h); "" = written
//
// Layout rules: a block that does not fit on the rest of the page starts a new page (a table
// breaks between rows and repeats its header row); text wraps at the body width.
// Thread: UI thread (the charts are rendered through off-screen widgets).
#pragma once

#include <QByteArray>
#include <QDateTime>
#include <QSizeF>
#include <QString>
#include <QStringList>

#include <functional>
#include <utility>
#include <vector>

#include "ui/views/charts/chart_render.h"

class QPainter;

namespace heavelab::ui {

class ReportDocument {
public:
    // Paints into target (device pixels of the page); vector output on the PDF device.
    using Painting = std::function<void(QPainter& painter, const QRectF& target)>;

    struct Table {
        QStringList header;               // empty: no header row (key/value tables)
        std::vector<QStringList> rows;
        std::vector<bool> rightAligned;   // per column (numbers); missing = left
        bool firstColumnBold = false;
    };

    enum class Kind { kHeading, kParagraph, kTable, kChart, kPainting, kPageBreak };
    struct Block {
        Kind kind = Kind::kParagraph;
        QString text;        // heading, paragraph, or the caption of a table/chart/painting
        int level = 1;       // heading: 0 title, 1 section, 2 subsection
        Table table;
        TimeChartSpec chart;
        Painting paint;
        double heightMm = 0;  // chart / painting height on the page
    };

    static constexpr double kPageMarginMm = 15.0;
    static constexpr int kResolutionDpi = 300;

    explicit ReportDocument(QString title = QString());

    const QString& title() const { return title_; }
    void setTitle(const QString& title) { title_ = title; }
    // Header line of every page: left (default: the title) and right (default: the date).
    void setHeader(const QString& left, const QString& right);
    // Footer text of every page, left; "page i of n" stands on the right.
    void setFooter(const QString& left) { footer_ = left; }
    const QString& headerLeft() const { return headerLeft_; }
    const QString& headerRight() const { return headerRight_; }
    const QString& footer() const { return footer_; }
    void setCreator(const QString& creator) { creator_ = creator; }
    void setDate(const QDateTime& date) { date_ = date; }
    const QDateTime& date() const { return date_; }

    void addHeading(const QString& text, int level = 1);
    void addParagraph(const QString& text);
    void addTable(Table table, const QString& caption = QString());
    void addTable(const QStringList& header, std::vector<QStringList> rows,
                  const QString& caption = QString(), std::vector<bool> rightAligned = {});
    void addKeyValueTable(const std::vector<std::pair<QString, QString>>& rows,
                          const QString& caption = QString());
    void addChart(TimeChartSpec chart, const QString& caption = QString(), double heightMm = 65);
    void addPainting(Painting paint, double heightMm, const QString& caption = QString());
    void addPageBreak();

    const std::vector<Block>& blocks() const { return blocks_; }
    // Every text of the content model (headings, paragraphs, captions, table cells separated by
    // tabs), one block per line: what the PDF says, for tests and search.
    QString plainText() const;

    struct Rendered {
        QByteArray pdf;
        int pages = 0;
        QString error;  // empty on success
    };
    Rendered renderPdf() const;

private:
    QString title_;
    QString headerLeft_, headerRight_;
    QString footer_;
    QString creator_ = QStringLiteral("HeaveLab");
    QDateTime date_ = QDateTime::currentDateTime();
    std::vector<Block> blocks_;
};

// Renders doc and writes the bytes through the model's atomic writer (a symlink's target gets
// the file, a failed write leaves an existing file as it was). Refuses a path naming one of
// the inputs (the scenario files the report was made from). Returns an empty string on
// success, else one line naming the file and the cause; *pages gets the page count.
QString writeReportPdf(const ReportDocument& doc, const QString& path, const QStringList& inputs = {},
                       int* pages = nullptr);
// Why path cannot take a report (no name, or one of the inputs), as writeReportPdf says it;
// empty if it can. Checked before any work is started for a report.
QString reportTargetError(const QString& path, const QStringList& inputs);

}  // namespace heavelab::ui
