// OperabilityView's tables: one per lane, built for the study (rows Hs, columns Tp or Tz, in the
// window's length unit), and filled from the cases finished so far: each cell's verdict, mean /
// worst, its colour by margin and a tooltip with every figure.
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <optional>
#include <string>

#include "ui/session/messages.h"
#include "ui/session/session_types.h"
#include "ui/views/study/operability_cells.h"
#include "ui/views/study/operability_view.h"
#include "ui/views/unit_choice.h"

namespace heavelab::ui {
namespace {

QString seedsText(std::size_t n) {
    return n == 1 ? OperabilityView::tr("1 seed") : OperabilityView::tr("%1 seeds").arg(n);
}

}  // namespace

std::vector<study::CellSummary> OperabilityView::cells(int lane) const {
    const Lane& l = lanes_[static_cast<std::size_t>(lane)];
    std::vector<study::OperabilityCaseResult> done;
    for (const auto& r : l.results)
        if (r) done.push_back(*r);
    return study::summariseCells(study::caseKpis(done, l.study.criterion), l.study.criterion);
}

std::size_t OperabilityView::finishedCases(int lane) const {
    const Lane& l = lanes_[static_cast<std::size_t>(lane)];
    return static_cast<std::size_t>(std::count_if(l.results.begin(), l.results.end(), [](const auto& r) { return r.has_value(); }));
}

QTableWidget* OperabilityView::table(int lane) const { return lanes_[static_cast<std::size_t>(lane)].table; }

void OperabilityView::rebuildTables() {
    for (QWidget* w : tables_->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) delete w;
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        Lane& l = lanes_[i];
        auto* box = new QWidget(tables_);
        auto* v = new QVBoxLayout(box);
        v->setContentsMargins(0, 0, 0, 0);
        l.title = new QLabel(tr("<b>Lane %1</b>: %2<br>%3, mean / worst over %4; rows Hs [%5], columns %6 [s]")
                                 .arg(laneName(static_cast<int>(i)),
                                      qstr(l.scenario.title.empty() ? l.scenario.id : l.scenario.title).toHtmlEscaped(),
                                      qstr(l.study.criterion.text()).toHtmlEscaped(),
                                      seedsText(static_cast<std::size_t>(l.study.seeds)),
                                      shownScale(Quantity::kLength).unit,
                                      l.study.tz.empty() ? QStringLiteral("Tp") : QStringLiteral("Tz")),
                             box);
        l.title->setTextFormat(Qt::RichText);
        l.title->setWordWrap(true);
        v->addWidget(l.title);
        l.fraction = new QLabel(box);
        l.fraction->setWordWrap(true);
        l.fraction->setVisible(l.study.fromScatter());
        v->addWidget(l.fraction);
        l.table = new QTableWidget(static_cast<int>(l.study.hs.size()), static_cast<int>(l.study.tp.size()), box);
        l.table->setEditTriggers(QAbstractItemView::NoEditTriggers);
        l.table->setItemDelegate(new FrameSelectionDelegate(l.table));
        QStringList rows, cols;
        // 6 digits: a:b:n spacing gives 1.2000000000000002 (exact in the CSV, not in a header)
        // the numbers only, so ten columns fit side by side; the title names the axes
        const UnitScale len = shownScale(Quantity::kLength);
        for (double h : l.study.hs) rows << studyG4(len.toShown(h));
        for (std::size_t k = 0; k < l.study.tp.size(); ++k) cols << studyG4(l.study.tz.empty() ? l.study.tp[k] : l.study.tz[k]);
        l.table->setVerticalHeaderLabels(rows);
        l.table->setHorizontalHeaderLabels(cols);
        l.table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
        l.table->verticalHeader()->setSectionResizeMode(QHeaderView::Stretch);
        for (int r = 0; r < l.table->rowCount(); ++r)
            for (int c = 0; c < l.table->columnCount(); ++c) {
                auto* item = new QTableWidgetItem(QStringLiteral("\u2013"));
                item->setTextAlignment(Qt::AlignCenter);
                item->setBackground(kNotRunColor);
                if (l.study.fromScatter()) {
                    const double p = l.study.probability[static_cast<std::size_t>(r) * l.study.tp.size() + static_cast<std::size_t>(c)];
                    item->setText(p > 0 ? tr("p\n%1").arg(QString::number(p, 'g', 2)) : tr("p 0\nnot run"));
                    item->setToolTip(tr("Hs %1 m, Tp %2 s, p %3").arg(studyG4(l.study.hs[static_cast<std::size_t>(r)]),
                                                                   studyG4(l.study.tp[static_cast<std::size_t>(c)]), studyG4(p)));
                }
                l.table->setItem(r, c, item);
            }
        const int lane = static_cast<int>(i);
        connect(l.table, &QTableWidget::cellDoubleClicked, this, [this, lane](int r, int c) { loadCell(lane, r, c); });
        v->addWidget(l.table, 1);
        tablesLayout_->addWidget(box, 1);
    }
    // the text steps down to what the cells leave (a scatter diagram's ten columns at 1024 px, two
    // lanes at 1280 px), the same in every lane, never below 6.5 pt: there the tables scroll
    std::vector<QTableWidget*> tables;
    for (const Lane& l : lanes_) tables.push_back(l.table);
    fitter_->setTables(tables);
}

void OperabilityView::updateTable(int lane) {
    Lane& l = lanes_[static_cast<std::size_t>(lane)];
    if (l.table == nullptr) return;
    // the KPI (mean, worst, margin) and Hs in the window's units; the colour from the SI margin
    const std::string& kpi = l.study.criterion.kpi;
    const auto shown = [&kpi](std::optional<double> v) { return v ? std::optional(shownMetric(kpi, *v).value) : v; };
    const UnitScale len = shownScale(Quantity::kLength);
    const QString unit = metricUnit(kpi) ? shownMetric(kpi, 0).unit : qstr(kpi).section(QLatin1Char('_'), -1);
    for (const study::CellSummary& si : cells(lane)) {
        study::CellSummary cell = si;
        cell.mean = shown(si.mean);
        cell.worst = shown(si.worst);
        cell.margin = shown(si.margin);
        cell.spread = shown(si.spread);
        const auto r = std::find(l.study.hs.begin(), l.study.hs.end(), cell.hs) - l.study.hs.begin();
        const auto c = std::find(l.study.tp.begin(), l.study.tp.end(), cell.tp) - l.study.tp.begin();
        QTableWidgetItem* item = l.table->item(static_cast<int>(r), static_cast<int>(c));
        if (item == nullptr) continue;
        const bool complete = cell.seeds == static_cast<std::size_t>(l.study.seeds);
        item->setText(cellText(cell) + (complete ? QString() : tr(" (%1 of %2 seeds)").arg(cell.seeds).arg(l.study.seeds)));
        const QColor bg = marginColor(si, l.study.criterion);
        item->setBackground(bg);
        item->setForeground(bg.lightnessF() < 0.45 ? Qt::white : Qt::black);
        const QString p = l.study.fromScatter() ? tr(", p %1").arg(studyG4(l.study.cellProbability(cell.hs, cell.tp))) : QString();
        item->setToolTip(tr("Hs %1 %13, Tp %2 s%11: %3 over %4, mean %5, worst %6 (%7), margin %8 %9%10, spread %12")
                             .arg(studyG4(len.toShown(cell.hs)), studyG4(cell.tp), qstr(kpi), seedsText(cell.seeds))
                             .arg(cell.mean ? QString::number(*cell.mean, 'g', 6) : QStringLiteral("-"),
                                  cell.worst ? QString::number(*cell.worst, 'g', 6) : QStringLiteral("-"),
                                  cell.pass ? tr("pass") : tr("fail"),
                                  cell.margin ? QString::number(*cell.margin, 'g', 4) : QStringLiteral("-"), unit,
                                  cell.failedRuns > 0 ? tr(", %1 runs failed").arg(cell.failedRuns) : QString(), p,
                                  cell.spread ? QString::number(*cell.spread, 'g', 4) : QStringLiteral("-"), len.unit));
    }
    if (l.fraction != nullptr) l.fraction->setText(fractionText(lane));
    fitter_->fit();
}

}  // namespace heavelab::ui
