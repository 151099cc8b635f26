#include "ui/views/event_log_panel.h"

#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <tuple>

#include "ui/session/run_store.h"

namespace heavelab::ui {

EventLogPanel::EventLogPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("eventLog"));
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(2, 2, 2, 2);
    table_ = new QTableWidget(0, 5, this);
    table_->setObjectName(QStringLiteral("eventLogTable"));
    table_->setHorizontalHeaderLabels({tr("t (s)"), tr("Lane"), tr("Kind"), tr("Label"), tr("Keys")});
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    table_->setToolTip(tr("Events, faults and live edits of this run; click a row to show that time on the charts"));
    lay->addWidget(table_);
    connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
        if (row >= 0 && row < static_cast<int>(times_.size())) emit timeActivated(times_[static_cast<std::size_t>(row)]);
    });
}

void EventLogPanel::setStores(const std::vector<const RunStore*>& stores) {
    stores_ = stores;
    seenRun_.assign(stores.size(), ~std::uint64_t{0});
    seenCount_.assign(stores.size(), 0);
    refresh();
}

void EventLogPanel::refresh() {
    bool changed = seenRun_.size() != stores_.size();
    for (std::size_t l = 0; l < stores_.size() && !changed; ++l)
        changed = stores_[l]->runId() != seenRun_[l] || stores_[l]->markers().size() != seenCount_[l];
    if (!changed) return;
    struct Row {
        double t;
        int lane;
        const Marker* m;
    };
    std::vector<Row> rows;
    for (std::size_t l = 0; l < stores_.size(); ++l) {
        seenRun_[l] = stores_[l]->runId();
        seenCount_[l] = stores_[l]->markers().size();
        for (const Marker& m : stores_[l]->markers())
            if (m.kind == MarkerKind::kEdit || m.kind == MarkerKind::kEvent) rows.push_back({m.t, static_cast<int>(l), &m});
    }
    std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return std::tie(a.t, a.lane) < std::tie(b.t, b.lane); });
    table_->setRowCount(static_cast<int>(rows.size()));
    times_.clear();
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        const Row& row = rows[static_cast<std::size_t>(r)];
        const bool event = row.m->kind == MarkerKind::kEvent;
        const QStringList cells{QString::number(row.t, 'f', 3), laneName(row.lane), event ? tr("event") : tr("edit"),
                                row.m->label, row.m->keys};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = table_->item(r, c);
            if (item == nullptr) {
                item = new QTableWidgetItem;
                table_->setItem(r, c, item);
            }
            item->setText(cells[c]);
            item->setToolTip(c >= 3 ? cells[c] : QString());
            item->setForeground(event ? QColor(170, 20, 20) : QColor(100, 30, 140));
        }
        times_.push_back(row.t);
    }
    if (!rows.empty()) table_->scrollToBottom();
}

int EventLogPanel::rowCount() const { return table_->rowCount(); }
double EventLogPanel::rowTime(int row) const { return times_.at(static_cast<std::size_t>(row)); }
QString EventLogPanel::rowText(int row, int column) const {
    const auto* item = table_->item(row, column);
    return item != nullptr ? item->text() : QString();
}

}  // namespace heavelab::ui
