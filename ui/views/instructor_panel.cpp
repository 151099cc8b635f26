#include "ui/views/instructor_panel.h"

#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QShortcut>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "ui/session/exercise_timeline.h"
#include "ui/session/messages.h"

namespace heavelab::ui {
namespace {

QString keyValues(const ScenarioEvent& e) {
    QStringList parts;
    for (const auto& [id, v] : e.set) parts << QStringLiteral("%1=%2").arg(qstr(paramSpec(id).key), qstr(formatValue(v)));
    return parts.join(QStringLiteral(", "));
}

int decimalsFor(double defaultSize) {
    const double a = std::abs(defaultSize);
    if (a == 0 || a >= 100) return 0;
    if (a >= 1) return 2;
    return 4;
}

}  // namespace

InstructorPanel::InstructorPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("instructorPanel"));
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);

    // -- freeze
    auto* runRow = new QHBoxLayout;
    freeze_ = new QPushButton(tr("Freeze"), this);
    freeze_->setObjectName(QStringLiteral("freezeButton"));
    freeze_->setCheckable(true);
    freeze_->setToolTip(tr("Freeze: stop the simulation clock (the trainee's controls stay live; their "
                           "changes apply at the frozen time). Resume: run on at the chosen speed."));
    frozenLabel_ = new QLabel(this);
    runRow->addWidget(freeze_);
    runRow->addWidget(frozenLabel_, 1);
    lay->addLayout(runRow);
    connect(freeze_, &QPushButton::clicked, this, [this](bool on) { emit freezeRequested(on); });

    // -- faults
    auto* fbox = new QGroupBox(tr("Faults"), this);
    auto* fl = new QVBoxLayout(fbox);
    faults_ = new QListWidget(fbox);
    faults_->setObjectName(QStringLiteral("faultList"));
    for (const FaultSpec& f : faultTable()) {
        auto* item = new QListWidgetItem(qstr(f.name), faults_);
        const int row = faults_->count() - 1;
        const QKeySequence key(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_0 + (row + 1) % kFaultHotKeys));
        QString tip = qstr(f.description);
        if (!f.repair.empty()) tip += tr("\nRepair: %1.").arg(qstr(f.repair));
        if (row < kFaultHotKeys) item->setText(tr("%1 (%2)").arg(qstr(f.name), key.toString(QKeySequence::NativeText)));
        item->setToolTip(tip);
        item->setData(Qt::UserRole, static_cast<int>(f.id));
    }
    faults_->setMinimumHeight(90);
    fl->addWidget(faults_, 1);
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(new QLabel(tr("Size"), fbox));
    size_ = new QDoubleSpinBox(fbox);
    size_->setObjectName(QStringLiteral("faultSize"));
    size_->setKeyboardTracking(false);
    sizeRow->addWidget(size_, 1);
    sizeUnit_ = new QLabel(fbox);
    sizeRow->addWidget(sizeUnit_);
    fl->addLayout(sizeRow);
    trigger_ = new QPushButton(tr("Trigger now"), fbox);
    trigger_->setObjectName(QStringLiteral("triggerNow"));
    trigger_->setToolTip(tr("Apply the fault at the current sample time, to every lane; logged and marked "
                            "on the charts. Reset undoes it. (Ctrl+Return)"));
    repair_ = new QPushButton(tr("Repair now"), fbox);
    repair_->setObjectName(QStringLiteral("repairNow"));
    auto* actRow = new QHBoxLayout;
    actRow->addWidget(trigger_, 1);
    actRow->addWidget(repair_, 1);
    fl->addLayout(actRow);

    auto* addRow = new QHBoxLayout;
    add_ = new QPushButton(tr("Add to exercise at t ="), fbox);
    add_->setObjectName(QStringLiteral("addToExercise"));
    add_->setToolTip(tr("Add the fault to the exercise timeline (saved with the scenario)"));
    addAt_ = new QDoubleSpinBox(fbox);
    addAt_->setObjectName(QStringLiteral("addAt"));
    addAt_->setRange(0, 1e6);
    addAt_->setDecimals(2);
    addAt_->setSuffix(tr(" s"));
    addAt_->setKeyboardTracking(false);
    addRow->addWidget(add_);
    addRow->addWidget(addAt_, 1);
    fl->addLayout(addRow);
    lay->addWidget(fbox, 3);
    connect(faults_, &QListWidget::currentRowChanged, this, [this] { onFaultSelected(); });
    connect(trigger_, &QPushButton::clicked, this, [this] { emit triggerRequested(selectedFault(), faultSize()); });
    connect(repair_, &QPushButton::clicked, this, [this] { emit repairRequested(selectedFault()); });
    connect(add_, &QPushButton::clicked, this, [this] { emit addRequested(selectedFault(), faultSize(), addAt_->value()); });
    connect(addAt_, &QDoubleSpinBox::valueChanged, this, [this] { addAtEdited_ = true; });

    // -- timeline
    auto* tbox = new QGroupBox(tr("Exercise timeline"), this);
    auto* tl = new QVBoxLayout(tbox);
    timeline_ = new QTableWidget(0, 3, tbox);
    timeline_->setObjectName(QStringLiteral("timelineTable"));
    timeline_->setHorizontalHeaderLabels({tr("t (s)"), tr("Label"), tr("Keys")});
    timeline_->verticalHeader()->hide();
    timeline_->horizontalHeader()->setStretchLastSection(true);
    timeline_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    timeline_->setSelectionBehavior(QAbstractItemView::SelectRows);
    timeline_->setSelectionMode(QAbstractItemView::SingleSelection);
    timeline_->setToolTip(tr("The scenario's events. Double-click a time to move an event, a label to rename "
                             "it. Future events of the run follow at once; Reset replays the whole timeline."));
    timeline_->setMinimumHeight(80);
    tl->addWidget(timeline_, 1);
    deleteEvent_ = new QPushButton(tr("Delete event"), tbox);
    deleteEvent_->setObjectName(QStringLiteral("deleteEvent"));
    tl->addWidget(deleteEvent_);
    lay->addWidget(tbox, 2);
    connect(timeline_, &QTableWidget::cellChanged, this, &InstructorPanel::onTimelineCellChanged);
    connect(deleteEvent_, &QPushButton::clicked, this, [this] {
        const int row = timeline_->currentRow();
        if (row < 0 || row >= static_cast<int>(events_.size())) return;
        auto events = events_;
        events.erase(events.begin() + row);
        emit timelineEdited(events);
    });

    // -- snapshots
    auto* sbox = new QGroupBox(tr("Snapshots"), this);
    auto* sl = new QVBoxLayout(sbox);
    auto* snapRow = new QHBoxLayout;
    snapName_ = new QLineEdit(sbox);
    snapName_->setObjectName(QStringLiteral("snapshotName"));
    snapName_->setPlaceholderText(tr("name (optional)"));
    snap_ = new QPushButton(tr("Take snapshot"), sbox);
    snap_->setObjectName(QStringLiteral("takeSnapshot"));
    snap_->setToolTip(tr("Keep the whole state of every lane at the current time"));
    snapRow->addWidget(snapName_, 1);
    snapRow->addWidget(snap_);
    sl->addLayout(snapRow);
    snapshots_ = new QListWidget(sbox);
    snapshots_->setObjectName(QStringLiteral("snapshotList"));
    snapshots_->setMinimumHeight(50);
    sl->addWidget(snapshots_, 1);
    backtrack_ = new QPushButton(tr("Backtrack to snapshot"), sbox);
    backtrack_->setObjectName(QStringLiteral("backtrack"));
    backtrack_->setToolTip(tr("Every lane continues from the snapshot exactly as it did then; the run after "
                              "that time is discarded (charts, log, later snapshots)"));
    sl->addWidget(backtrack_);
    lay->addWidget(sbox, 2);
    connect(snap_, &QPushButton::clicked, this, [this] {
        emit snapshotRequested(snapName_->text().trimmed());
        snapName_->clear();
    });
    auto doBacktrack = [this] {
        const QListWidgetItem* item = snapshots_->currentItem();
        if (item != nullptr) emit backtrackRequested(item->data(Qt::UserRole).toInt());
    };
    connect(backtrack_, &QPushButton::clicked, this, doBacktrack);
    connect(snapshots_, &QListWidget::itemDoubleClicked, this, doBacktrack);

    faults_->setCurrentRow(0);
    setFrozen(true);
    setSnapshots({});
}

void InstructorPanel::installHotKeys(QWidget* window) {
    const auto hotKey = [window](const QKeySequence& key, auto&& then) {
        auto* hot = new QShortcut(key, window);
        hot->setContext(Qt::WindowShortcut);
        QObject::connect(hot, &QShortcut::activated, window, then);
    };
    for (int row = 0; row < std::min(faults_->count(), kFaultHotKeys); ++row)
        hotKey(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_0 + (row + 1) % kFaultHotKeys)),
               [this, row] { faults_->setCurrentRow(row); });
    for (QPushButton* button : {trigger_, repair_})
        hotKey(button == trigger_ ? QKeySequence(Qt::CTRL | Qt::Key_Return) : QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Return),
               [button] {
                   if (button->isEnabled()) button->click();
               });
}

FaultId InstructorPanel::selectedFault() const {
    const QListWidgetItem* item = faults_->currentItem();
    return item != nullptr ? static_cast<FaultId>(item->data(Qt::UserRole).toInt()) : faultTable().front().id;
}

double InstructorPanel::faultSize() const {
    return faultSpec(selectedFault()).hasSize ? size_->value() : faultSpec(selectedFault()).defaultSize;
}

void InstructorPanel::selectFault(FaultId id) {
    for (int i = 0; i < faults_->count(); ++i)
        if (faults_->item(i)->data(Qt::UserRole).toInt() == static_cast<int>(id)) faults_->setCurrentRow(i);
}

void InstructorPanel::onFaultSelected() {
    const FaultSpec& f = faultSpec(selectedFault());
    const QSignalBlocker b(size_);
    size_->setEnabled(f.hasSize);
    if (f.hasSize) {
        size_->setSpecialValueText(QString());
        size_->setDecimals(decimalsFor(f.defaultSize));
        size_->setRange(f.minSize, f.maxSize);
        size_->setSingleStep(std::abs(f.defaultSize) > 0 ? std::abs(f.defaultSize) / 10 : 0.1);
        size_->setValue(f.defaultSize);
        size_->setToolTip(tr("%1 (default %2)").arg(qstr(f.sizeLabel), qstr(formatValue(f.defaultSize))));
    } else {
        size_->setSpecialValueText(tr("no size"));
        size_->setRange(0, 0);
        size_->setToolTip(tr("this fault has no size"));
    }
    sizeUnit_->setText(f.hasSize ? qstr(f.sizeUnit) : QString());
    trigger_->setEnabled(f.live);
    repair_->setEnabled(!f.repair.empty());
    repair_->setToolTip(f.repair.empty()
                            ? tr("This fault has no physical repair; Reset undoes it")
                            : tr("Repair at the current sample time: %1 (Ctrl+Shift+Return)").arg(qstr(f.repair)));
}

void InstructorPanel::setEvents(const std::vector<ScenarioEvent>& events) {
    events_ = events;
    filling_ = true;
    timeline_->setRowCount(static_cast<int>(events.size()));
    for (int r = 0; r < static_cast<int>(events.size()); ++r) {
        const ScenarioEvent& e = events[static_cast<std::size_t>(r)];
        auto* t = new QTableWidgetItem(QString::number(e.t, 'f', 3));
        auto* label = new QTableWidgetItem(QString::fromStdString(e.label));
        auto* keys = new QTableWidgetItem(keyValues(e));
        keys->setFlags(keys->flags() & ~Qt::ItemIsEditable);
        keys->setToolTip(keys->text());
        timeline_->setItem(r, 0, t);
        timeline_->setItem(r, 1, label);
        timeline_->setItem(r, 2, keys);
    }
    filling_ = false;
    deleteEvent_->setEnabled(!events.empty());
}

void InstructorPanel::onTimelineCellChanged(int row, int column) {
    if (filling_ || row < 0 || row >= static_cast<int>(events_.size())) return;
    auto events = events_;
    ScenarioEvent& e = events[static_cast<std::size_t>(row)];
    const QString text = timeline_->item(row, column)->text().trimmed();
    if (column == 0) {
        bool ok = false;
        const double t = text.toDouble(&ok);
        if (!ok || !(t >= 0)) {
            setEvents(events_);  // back to the last good timeline
            return;
        }
        e.t = t;
    } else if (column == 1) {
        e.label = text.toStdString();
    } else {
        return;
    }
    emit timelineEdited(events);
}

void InstructorPanel::setSnapshots(const std::vector<SnapshotInfo>& snapshots) {
    const int keep = snapshots_->currentRow();
    snapshots_->clear();
    for (const SnapshotInfo& s : snapshots) {
        auto* item = new QListWidgetItem(QStringLiteral("%1  (t = %2 s)").arg(s.name).arg(s.t, 0, 'f', 2), snapshots_);
        item->setData(Qt::UserRole, s.id);
    }
    if (snapshots_->count() > 0) snapshots_->setCurrentRow(std::clamp(keep, 0, snapshots_->count() - 1));
    backtrack_->setEnabled(!snapshots.empty());
}

void InstructorPanel::setFrozen(bool frozen) {
    freeze_->setChecked(frozen);
    freeze_->setText(frozen ? tr("Resume") : tr("Freeze"));
    frozenLabel_->setText(frozen ? tr("<b style='color:#1060c0'>FROZEN</b>") : tr("running"));
}

void InstructorPanel::setSimTime(double t, double tEnd) {
    const QSignalBlocker b(addAt_);
    addAt_->setMaximum(tEnd);  // an event past the end would be refused
    // propose a free time ahead of the run until the instructor types one
    if (!addAtEdited_ && !addAt_->hasFocus()) addAt_->setValue(nextFreeEventTime(t, tEnd, events_));
}

}  // namespace heavelab::ui
