// TrainingStation: the driller's console window (View -> Driller's console), File -> Save
// session / Open session (replay mode with a scrub bar and playback speed) and File -> Debrief.
// While a session is replayed the charts and the console show the replay; the live run goes on
// untouched and is back on screen with "Back to live".
// Thread: UI thread only.
#pragma once

#include <QObject>
#include <QString>

#include <memory>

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

    void showConsole();
    // Asynchronous for the live run (the record is recomputed): the window's sessionSaveFinished().
    void saveSession(const QString& path);
    bool openSession(const QString& path);  // enters replay mode
    void leaveReplay();                     // back to the live run
    bool writeDebrief(
        const QString& path);  // of the replayed session; false + the window's lastError()

  private:
    void buildReplayBar();
    void updateReplayBar(double t);
    void saveSessionDialog();
    void openSessionDialog();
    void debriefDialog();

    MainWindow& window_;
    FileMenu& file_;
    ConsolePanel* console_ = nullptr;
    QWidget* consoleWindow_ = nullptr;
    std::unique_ptr<SessionReplay> replay_;
    QString replayPath_;
    int replayCount_ = 0;
    QToolBar* replayBar_ = nullptr;
    QSlider* replaySlider_ = nullptr;
    QLabel* replayTime_ = nullptr;
    QComboBox* replaySpeed_ = nullptr;
    QAction* play_ = nullptr;
};

}  // namespace heavelab::ui
