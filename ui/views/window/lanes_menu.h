// LanesMenu: the window's Lanes menu — duplicate lane A, a new lane from a preset or a file,
// save or remove lane B or C. Rebuilt each time it opens, from the lanes the session has.
// Thread: UI thread only.
#pragma once

#include <QMenu>

namespace heavelab::ui {

class FileMenu;
class MainWindow;

class LanesMenu : public QMenu {
    Q_OBJECT
  public:
    LanesMenu(MainWindow& window, const FileMenu& files);
    void rebuild();

  private:
    MainWindow& window_;
    const FileMenu& files_;
};

}  // namespace heavelab::ui
