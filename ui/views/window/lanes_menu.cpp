#include "ui/views/window/lanes_menu.h"

#include <QFileDialog>
#include <QMenuBar>

#include "ui/session/messages.h"
#include "ui/session/session_types.h"
#include "ui/views/main_window.h"
#include "ui/views/window/file_menu.h"

namespace heavelab::ui {

LanesMenu::LanesMenu(MainWindow& window, const FileMenu& files)
    : QMenu(tr("&Lanes"), window.menuBar()), window_(window), files_(files) {
    setObjectName(QStringLiteral("lanesMenu"));
    setToolTipsVisible(true);
    connect(this, &QMenu::aboutToShow, this, &LanesMenu::rebuild);
    rebuild();
}

void LanesMenu::rebuild() {
    clear();
    const int lanes = window_.laneCount();
    if (lanes < kMaxLanes) {
        addAction(tr("&Duplicate A as lane %1").arg(laneName(lanes)), &window_, &MainWindow::duplicateLaneA);
        QMenu* fromPreset = addMenu(tr("Lane %1 from &preset").arg(laneName(lanes)));
        for (const Scenario& p : presets()) {
            const QString id = qstr(p.id);
            QAction* a = fromPreset->addAction(qstr(p.title));
            connect(a, &QAction::triggered, &window_, [this, id] { window_.addLane(id); });
        }
        addAction(tr("Lane %1 from &file\u2026").arg(laneName(lanes)), this, [this] {
            const QString path = QFileDialog::getOpenFileName(&window_, tr("Scenario for a new lane"),
                                                              files_.dialogDir(),
                                                              tr("Scenario files (*.json);;All files (*)"));
            if (!path.isEmpty()) window_.addLane(path);
        });
    } else {
        // no lane beyond C: one line says so instead of greyed-out "lane D" entries
        addAction(tr("Lanes A, B and C are in use: remove one to add another"))->setEnabled(false);
    }
    addSeparator();
    for (int l = 1; l < lanes; ++l) {
        addAction(tr("Save lane %1 scenario as\u2026").arg(laneName(l)), this, [this, l] {
            const QString path = QFileDialog::getSaveFileName(
                &window_, tr("Save lane %1").arg(laneName(l)),
                files_.exportBaseName() + QStringLiteral("-lane%1.json").arg(laneName(l)),
                tr("Scenario files (*.json)"));
            if (!path.isEmpty()) window_.saveLaneScenario(l, path);
        });
        // the lane's letter is the shortcut: "Remove lane B" and "Remove lane C" differ
        addAction(tr("Remove lane &%1").arg(laneName(l)), &window_,
                  [this, l] { window_.removeLane(l); });
    }
}

}  // namespace heavelab::ui
