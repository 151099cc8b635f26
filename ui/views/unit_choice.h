// UnitChoice: the unit system the window shows, chosen in View > Units or with --units, kept in
// QSettings ("units": si, metric or oilfield). Widgets that show numbers connect to changed()
// and redraw; what they draw reads currentUnitSystem() (unit_system.h).
// Thread: UI thread only.
#pragma once

#include <QObject>

#include "ui/views/unit_system.h"

class QMenu;
class QSettings;
class QWidget;

namespace heavelab::ui {

class UnitChoice : public QObject {
    Q_OBJECT
public:
    static UnitChoice& instance();

    UnitSystem system() const { return currentUnitSystem(); }
    // Sets the system shown and emits changed() if it differs.
    void set(UnitSystem u);
    void save(QSettings& s) const;
    // The saved system; an unknown or missing entry leaves the choice as it is.
    void restore(QSettings& s);
    // A "Units" menu: one checked item per system, following set() from anywhere.
    QMenu* makeMenu(QWidget* parent);

signals:
    void changed(heavelab::ui::UnitSystem u);

private:
    UnitChoice() = default;
};

}  // namespace heavelab::ui
