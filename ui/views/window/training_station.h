// TrainingStation: the driller's console window (View -> Driller's console), File -> Save
// session / Open session (replay mode with a scrub bar and playback speed), File -> Compare
// sessions and File -> Debrief. Who runs the exercise (trainee, instructor) is asked when an
// exercise is loaded in an interactive window and goes into every session saved.
// While a session is replayed the charts and the console show the replay; the live run goes on
// untouched and is back on screen with "Back to live".
// Thread: UI thread only.
#pragma once

#include <QObject>
#include <QString>

#include <memory>

#include "ui/session/session_file.h"

class QAction;
class QComboBox;
class QLabel;
class QMenu;
class QSlider;
class QToolBar;
class QWidget;

namespace heavelab::ui {

class ConsolePanel;
class FileMenu;
class MainWindow;
class SessionReplay;

class TrainingStation : public QObject {
    Q_OBJECT
  public:
    // The session entries go into `file` above Quit, the console's into `view`.
    TrainingStation(MainWindow& window, FileMenu& file, QMenu& view);
    ~TrainingStation() override;

    ConsolePanel* consolePanel() const { return console_; }
    QWidget* consoleWindow() const { return consoleWindow_; }
    SessionReplay* replay() const { return replay_.get(); }
    // the replayed session's file name ("" when not replaying)
    QString replayFileName() const { return replay_ ? replayFile_ : QString(); }

    void showConsole();
    // Asynchronous for the live run (the record is recomputed): the window's sessionSaveFinished().
    void saveSession(const QString& path);
    bool openSession(const QString& path);  // enters replay mode
    void leaveReplay();                     // back to the live run
    bool writeDebrief(
        const QString& path);  // of the replayed session; false + the window's lastError()

    // Who runs the exercise, written into the sessions saved from the live run.
    const SessionPeople& sessionPeople() const { return people_; }
    void setSessionPeople(const SessionPeople& people) { people_ = people; }
    // The who dialog with the exercise's briefing, only in an interactive window on a real
    // display (offscreen only when a test asks for it). The run holds while it is open, since
    // the trainee has not started; it goes on when the dialog closes if it was running.
    void askSessionPeople(const Scenario& exercise);
    void setAsksOffscreen(bool asks) { asksOffscreen_ = asks; }
    // Two saved sessions of one exercise side by side (a non-modal dialog); false + the
    // window's lastError() if either does not load or they are of different exercises.
    bool compareSessions(const QString& pathA, const QString& pathB);

  private:
    void buildReplayBar();
    void showBriefing(const Scenario& s);  // on the console: the live exercise's or the replay's
    void updateReplayBar(double t);
    void saveSessionDialog();
    void openSessionDialog();
    void debriefDialog();
    void compareSessionsDialog();

    MainWindow& window_;
    FileMenu& file_;
    ConsolePanel* console_ = nullptr;
    QWidget* consoleWindow_ = nullptr;
    std::unique_ptr<SessionReplay> replay_;
    QString replayPath_;
    SessionPeople people_;
    int replayCount_ = 0;
    QString replayFile_;
    bool asksOffscreen_ = false;
    QToolBar* replayBar_ = nullptr;
    QSlider* replaySlider_ = nullptr;
    QLabel* replayTime_ = nullptr;
    QComboBox* replaySpeed_ = nullptr;
    QAction* play_ = nullptr;
};

}  // namespace heavelab::ui
