// The study tabs of the main window: "Sweep" and "Operability", wired to the window's
// lanes — studies start from the lanes' scenarios (MainWindow::laneScenario), a clicked case or
// cell becomes a new lane (MainWindow::addLaneScenario). Kept out of main_window.cpp.
// Thread: UI thread.
#pragma once

namespace heavelab::ui {

class MainWindow;
class OperabilityView;
class SweepView;

struct StudyTabs {
    SweepView* sweep = nullptr;
    OperabilityView* operability = nullptr;
};
StudyTabs addStudyTabs(MainWindow& window);

}  // namespace heavelab::ui
