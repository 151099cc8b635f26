// EventLogPanel: the exercise's log — every scheduled event, fault triggered now and live edit
// of the current run, in time order, one row each (time, lane, kind, label, keys changed), taken
// from the run stores' markers (so it follows resets and backtracks as the charts do). A click on
// a row asks the charts to centre on that time with the cursor there (timeActivated).
// Thread: UI thread only.
#pragma once

#include <QWidget>

#include <cstdint>
#include <vector>

class QTableWidget;

namespace heavelab::ui {

class RunStore;

class EventLogPanel : public QWidget {
    Q_OBJECT
public:
    explicit EventLogPanel(QWidget* parent = nullptr);

    void setStores(const std::vector<const RunStore*>& stores);
    // Rebuilds the rows if the stores' events changed (cheap otherwise: call after each batch).
    void refresh();
    int rowCount() const;
    double rowTime(int row) const;
    QString rowText(int row, int column) const;  // columns: 0 time, 1 lane, 2 kind, 3 label, 4 keys
    QTableWidget* table() const { return table_; }

signals:
    void timeActivated(double t);

private:
    std::vector<const RunStore*> stores_;
    QTableWidget* table_ = nullptr;
    std::vector<std::uint64_t> seenRun_;
    std::vector<std::size_t> seenCount_;
    std::vector<double> times_;
};

}  // namespace heavelab::ui
