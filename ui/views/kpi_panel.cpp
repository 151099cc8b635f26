#include "ui/views/kpi_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QScrollBar>
#include <QStyle>
#include <QLabel>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "ui/views/unit_choice.h"

#include "ui/views/kpi_catalog.h"

namespace heavelab::ui {
namespace {

using Row = KpiDef;
const std::span<const KpiDef> kRows = dockKpis();  // the dock shows these rows, in order

// The panel's number formatting, in one place: a value and its change against lane A, in the
// window's unit system (kN -> klbf, t); metrics without a converting unit keep the row's.
ShownMetric shownRow(const Row& def) {
    const ShownMetric one = shownMetric(def.metric, def.factor, def.decimals);
    return one.unit.isEmpty() ? ShownMetric{one.value, QString::fromUtf8(def.unit), one.decimals} : one;
}

QString unitSuffix(const ShownMetric& one) {
    return one.unit.isEmpty() ? QString() : QLatin1Char(' ') + one.unit;
}

// Compact (three lanes): the unit goes to the KPI's name, the share in % under the change, so
// that KPI, A, B, B - A, C, C - A fit a dock of 40 % of a 1024 px window.
QString nameText(const Row& def, bool compact) {
    const QString name = KpiPanel::tr(def.label);
    const ShownMetric one = shownRow(def);
    return compact && !one.unit.isEmpty() ? QStringLiteral("%1 [%2]").arg(name, one.unit) : name;
}

QString valueText(const Row& def, double v, bool compact) {
    const ShownMetric one = shownRow(def);
    return QString::number(v * one.value, 'f', one.decimals) + (compact ? QString() : unitSuffix(one));
}

// "+1.234 kN (+2.1 %)"; "0" when the change rounds to nothing at the shown precision (never
// "+0.000" or "-0 %"); the share in % with two significant digits below 10 %.
QString changeText(const Row& def, double a, double v, bool compact) {
    const ShownMetric one = shownRow(def);
    const double d = (v - a) * one.value;
    const QString shown = QString::number(std::abs(d), 'f', one.decimals);
    if (shown.toDouble() == 0.0) return QStringLiteral("0");
    QString text = (d > 0 ? QStringLiteral("+") : QStringLiteral("-")) + shown + (compact ? QString() : unitSuffix(one));
    if (a != 0 && def.unit != std::string_view("%")) {
        const double pct = 100.0 * (v - a) / std::abs(a);
        const QString p = QString::number(std::abs(pct), 'f', std::abs(pct) < 10 ? 1 : 0);
        if (p.toDouble() != 0.0)
            text += QStringLiteral("%1(%2%3 %)").arg(compact ? QStringLiteral("\n") : QStringLiteral(" "),
                                                     pct > 0 ? QStringLiteral("+") : QStringLiteral("-"), p);
    }
    return text;
}

}  // namespace

KpiPanel::KpiPanel(QWidget* parent) : QWidget(parent) {
    auto* col = new QVBoxLayout(this);
    col->setContentsMargins(4, 4, 4, 4);
    auto* form = new QFormLayout;
    mode_ = new QComboBox(this);
    mode_->addItem(tr("Last N heave periods"));
    mode_->addItem(tr("Scenario window (as heavelab-cli)"));
    mode_->setToolTip(tr("Last N periods: the latest N x heave_T (or N x Tp) of the run, live.\n"
                         "Scenario window: [t_win0, t_end) of the scenario, the samples heavelab-cli run "
                         "uses; it fills while the run passes through it, then stays."));
    form->addRow(tr("KPIs over"), mode_);
    periods_ = new QSpinBox(this);
    periods_->setRange(1, 50);
    periods_->setValue(kDefaultPeriods);
    periods_->setSuffix(tr(" heave periods"));
    periods_->setToolTip(tr("The KPIs cover the latest N heave periods (N x heave_T, or N x Tp "
                            "for an irregular sea) of the run."));
    form->addRow(tr("N"), periods_);
    col->addLayout(form);
    window_ = new QLabel(this);
    window_->setWordWrap(true);
    col->addWidget(window_);

    table_ = new QTableWidget(static_cast<int>(kRows.size()), 2, this);
    table_->setHorizontalHeaderLabels({tr("KPI"), tr("Value")});
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->setFocusPolicy(Qt::NoFocus);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    for (int r = 0; r < table_->rowCount(); ++r) {
        const Row& row = kRows[static_cast<std::size_t>(r)];
        auto* name = new QTableWidgetItem(tr(row.label));
        name->setToolTip(tr(row.tip) + QStringLiteral(" (%1)").arg(QString::fromLatin1(row.metric)));
        table_->setItem(r, 0, name);
        auto* value = new QTableWidgetItem(QStringLiteral("\u2013"));
        value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(r, 1, value);
    }
    // at 1280 x 800 the dock still shows several rows; the rest scroll into view
    table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() +
                             4 * table_->verticalHeader()->defaultSectionSize() + 2 * table_->frameWidth());
    col->addWidget(table_, 1);

    connect(periods_, &QSpinBox::valueChanged, this, &KpiPanel::periodsChanged);
    connect(mode_, &QComboBox::currentIndexChanged, this, [this](int i) {
        periods_->setEnabled(i == 0);
        emit modeChanged(i == 0 ? KpiMode::kLastPeriods : KpiMode::kScenarioWindow);
    });
    setResult(KpiResult{});
    connect(&UnitChoice::instance(), &UnitChoice::changed, this, &KpiPanel::fillColumns);
}

int KpiPanel::periods() const { return periods_->value(); }
void KpiPanel::setPeriods(int n) { periods_->setValue(n); }

KpiMode KpiPanel::mode() const {
    return mode_->currentIndex() == 0 ? KpiMode::kLastPeriods : KpiMode::kScenarioWindow;
}

void KpiPanel::setMode(KpiMode m) { mode_->setCurrentIndex(m == KpiMode::kLastPeriods ? 0 : 1); }

void KpiPanel::clear() {
    KpiResult r;
    r.unavailable = tr("new run");
    for (auto& x : results_) x = KpiResult{};
    setResult(r);
}

void KpiPanel::setResult(const KpiResult& r) {
    result_ = r;
    const long n = r.k1 - r.k0;
    if (r.metrics.empty()) {
        window_->setText(r.unavailable.isEmpty() ? tr("No samples yet.") : tr("No KPIs: %1.").arg(r.unavailable));
    } else if (r.mode == KpiMode::kScenarioWindow) {
        window_->setText(tr("[t_win0, t_end) = [%1, %2) s: t = %3 \u2026 %4 s (%5 samples)%6")
                             .arg(r.windowStart, 0, 'g', 6)
                             .arg(r.windowEnd, 0, 'g', 6)
                             .arg(r.t0, 0, 'f', 2)
                             .arg(r.t1, 0, 'f', 2)
                             .arg(n)
                             .arg(r.partial ? tr("\nfilling") : tr("\ncomplete: equals heavelab-cli run")));
    } else {
        window_->setText(tr("t = %1 \u2026 %2 s (%3 samples)%4")
                             .arg(r.t0, 0, 'f', 2)
                             .arg(r.t1, 0, 'f', 2)
                             .arg(n)
                             .arg(r.partial ? tr("\nfilling: %1 of %2 s")
                                                  .arg(static_cast<double>(n) * (r.t1 - r.t0) /
                                                           std::max(1.0, static_cast<double>(n - 1)),
                                                       0, 'f', 1)
                                                  .arg(r.periods * r.period, 0, 'f', 0)
                                            : QString()));
    }
    fillColumns();
}

void KpiPanel::setLaneResult(const KpiResult& r) {
    if (r.lane < 0 || r.lane >= kMaxLanes) return;
    if (r.lane == 0) {
        setResult(r);
        return;
    }
    results_[static_cast<std::size_t>(r.lane)] = r;
    fillColumns();
}

void KpiPanel::setLanes(const QStringList& names) {
    lanes_ = std::max<int>(1, static_cast<int>(names.size()));
    QStringList headers{tr("KPI")};
    for (int l = 0; l < lanes_; ++l) {
        headers << names.value(l, laneName(l));
        if (l > 0) headers << tr("%1 \u2212 A").arg(laneName(l));
    }
    table_->setColumnCount(static_cast<int>(headers.size()));
    table_->setHorizontalHeaderLabels(headers);
    // with two lanes the KPI names keep their width and the dock widens (up to 40 % of the
    // window); with three the names wrap in what the numbers leave, the rows take two lines
    const bool compact = this->compact();
    table_->horizontalHeader()->setSectionResizeMode(
        0, lanes_ == 2 ? QHeaderView::ResizeToContents : QHeaderView::Stretch);
    table_->setWordWrap(compact);
    table_->verticalHeader()->setSectionResizeMode(compact ? QHeaderView::ResizeToContents : QHeaderView::Fixed);
    for (int c = 1; c < table_->columnCount(); ++c) {
        table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
        for (int row = 0; row < table_->rowCount(); ++row)
            if (table_->item(row, c) == nullptr) {
                auto* v = new QTableWidgetItem;
                v->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                table_->setItem(row, c, v);
            }
    }
    for (int l = 1; l < kMaxLanes; ++l) results_[static_cast<std::size_t>(l)] = KpiResult{};
    widthAsked_ = 0;
    fillColumns();
}

void KpiPanel::fillColumns() {
    auto valueOf = [](const KpiResult& r, const char* metric, double& out) {
        for (const auto& [name, value] : r.metrics)
            if (name == metric) {
                out = value;
                return true;
            }
        return false;
    };
    const bool compact = this->compact();
    for (int row = 0; row < table_->rowCount(); ++row) {
        const Row& def = kRows[static_cast<std::size_t>(row)];
        table_->item(row, 0)->setText(nameText(def, compact));
        double a = 0;
        const bool haveA = valueOf(result_, def.metric, a);
        int col = 1;
        for (int l = 0; l < lanes_; ++l) {
            const KpiResult& r = l == 0 ? result_ : results_[static_cast<std::size_t>(l)];
            double v = 0;
            const bool have = valueOf(r, def.metric, v) && r.runId == result_.runId;
            table_->item(row, col++)->setText(have ? valueText(def, v, compact) : QStringLiteral("\u2013"));
            if (l == 0) continue;
            table_->item(row, col++)->setText(have && haveA ? changeText(def, a, v, compact) : QStringLiteral("\u2013"));
        }
    }
    // the dock grows (once per width) until every column shows without scrolling
    if (const int need = sizeHint().width(); need > widthAsked_) {
        widthAsked_ = need;
        emit widthWanted(need);
    }
}

QSize KpiPanel::sizeHint() const {
    int w = table_->frameWidth() * 2 + table_->verticalScrollBar()->sizeHint().width();
    const QFontMetrics fm = table_->fontMetrics();
    const int pad = 2 * table_->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, table_) + 8;
    for (int c = 0; c < table_->columnCount(); ++c) {
        int col = table_->horizontalHeader()->sectionSizeHint(c);
        for (int r = 0; r < table_->rowCount(); ++r)
            if (const QTableWidgetItem* it = table_->item(r, c))
                for (const QString& line : it->text().split(QLatin1Char('\n')))
                    col = std::max(col, fm.horizontalAdvance(line) + pad);
        // compact: the names wrap, a third of the longest is enough
        w += compact() && c == 0 ? col / 3 : col;
    }
    const QMargins m = layout()->contentsMargins();
    return {std::max(QWidget::sizeHint().width(), w + m.left() + m.right()), QWidget::sizeHint().height()};
}

QString KpiPanel::shownText(const std::string& name, int column) const {
    for (int row = 0; row < table_->rowCount(); ++row)
        if (name == kRows[static_cast<std::size_t>(row)].metric && column < table_->columnCount()) return table_->item(row, column)->text();
    return {};
}

}  // namespace heavelab::ui
