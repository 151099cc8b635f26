// InstructorPanel: the instructor station — freeze/resume; the named faults of
// training/faults.h with their default sizes, "Trigger now", "Repair now" (for a fault with a
// physical repair) and "Add to exercise at t = ..."; hot keys Ctrl+1 ... Ctrl+0 select the n-th
// fault, Ctrl+Return triggers it, Ctrl+Shift+Return repairs it; the
// exercise timeline (the document's events: edit a time or label in place to move or rename an
// event, delete); snapshots (take, list, backtrack). It holds no state of its own beyond what
// it shows: MainWindow turns its requests into document and controller calls, and feeds it the
// document's events and the worker's snapshot list.
// Thread: UI thread only.
#pragma once

#include <QWidget>

#include <vector>

#include "model/run/events.h"
#include "model/training/faults.h"
#include "ui/session/session_types.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace heavelab::ui {

class InstructorPanel : public QWidget {
    Q_OBJECT
public:
    explicit InstructorPanel(QWidget* parent = nullptr);
    // The hot keys act in `window` whichever dock tab is in front.
    static constexpr int kFaultHotKeys = 10;  // Ctrl+1 ... Ctrl+9, Ctrl+0
    void installHotKeys(QWidget* window);

    void setEvents(const std::vector<ScenarioEvent>& events);  // the document's timeline
    void setSnapshots(const std::vector<SnapshotInfo>& snapshots);
    void setFrozen(bool frozen);  // the run is paused
    // The "Add at t" field proposes the next free time ahead of t (s) and takes times up to
    // tEnd, the scenario's t_end, only.
    void setSimTime(double t, double tEnd);

    // The selected fault and size (its default until edited).
    FaultId selectedFault() const;
    double faultSize() const;
    void selectFault(FaultId id);

    QListWidget* faultList() const { return faults_; }
    QDoubleSpinBox* sizeBox() const { return size_; }
    QDoubleSpinBox* addTimeBox() const { return addAt_; }
    QPushButton* triggerButton() const { return trigger_; }
    QPushButton* repairButton() const { return repair_; }
    QPushButton* addButton() const { return add_; }
    QPushButton* freezeButton() const { return freeze_; }
    QTableWidget* timelineTable() const { return timeline_; }
    QPushButton* deleteEventButton() const { return deleteEvent_; }
    QLineEdit* snapshotName() const { return snapName_; }
    QPushButton* snapshotButton() const { return snap_; }
    QListWidget* snapshotList() const { return snapshots_; }
    QPushButton* backtrackButton() const { return backtrack_; }

signals:
    void freezeRequested(bool freeze);
    void triggerRequested(heavelab::FaultId fault, double size);
    void repairRequested(heavelab::FaultId fault);
    void addRequested(heavelab::FaultId fault, double size, double t);
    void timelineEdited(const std::vector<heavelab::ScenarioEvent>& events);
    void snapshotRequested(const QString& name);
    void backtrackRequested(int snapshotId);

private:
    void onFaultSelected();
    void onTimelineCellChanged(int row, int column);

    QPushButton* freeze_ = nullptr;
    QLabel* frozenLabel_ = nullptr;
    QListWidget* faults_ = nullptr;
    QDoubleSpinBox* size_ = nullptr;
    QLabel* sizeUnit_ = nullptr;
    QPushButton* trigger_ = nullptr;
    QPushButton* repair_ = nullptr;
    QDoubleSpinBox* addAt_ = nullptr;
    QPushButton* add_ = nullptr;
    QTableWidget* timeline_ = nullptr;
    QPushButton* deleteEvent_ = nullptr;
    QLineEdit* snapName_ = nullptr;
    QPushButton* snap_ = nullptr;
    QListWidget* snapshots_ = nullptr;
    QPushButton* backtrack_ = nullptr;
    std::vector<ScenarioEvent> events_;
    bool filling_ = false;
    bool addAtEdited_ = false;
};

}  // namespace heavelab::ui
