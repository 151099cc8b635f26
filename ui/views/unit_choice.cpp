#include "ui/views/unit_choice.h"

#include <QActionGroup>
#include <QMenu>
#include <QSettings>

namespace heavelab::ui {
namespace {

const QString kKey = QStringLiteral("units");

}  // namespace

UnitChoice& UnitChoice::instance() {
    static UnitChoice* choice = new UnitChoice;  // lives as long as the process, like the settings
    return *choice;
}

void UnitChoice::set(UnitSystem u) {
    if (u == currentUnitSystem()) return;
    setCurrentUnitSystem(u);
    emit changed(u);
}

void UnitChoice::save(QSettings& s) const { s.setValue(kKey, unitSystemKey(system())); }

void UnitChoice::restore(QSettings& s) {
    if (const auto u = parseUnitSystem(s.value(kKey).toString())) set(*u);
}

QMenu* UnitChoice::makeMenu(QWidget* parent) {
    auto* menu = new QMenu(tr("&Units"), parent);
    menu->setObjectName(QStringLiteral("unitsMenu"));
    auto* group = new QActionGroup(menu);
    for (UnitSystem u : kUnitSystems) {
        QAction* a = menu->addAction(unitSystemName(u));
        a->setCheckable(true);
        a->setChecked(u == system());
        a->setData(unitSystemKey(u));
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, u] { set(u); });
        connect(this, &UnitChoice::changed, a, [a, u](UnitSystem now) { a->setChecked(now == u); });
    }
    menu->setToolTipsVisible(true);
    menu->setToolTip(tr("The units of charts, read-outs, KPIs, the console, studies and the report; "
                        "files and heavelab-cli stay SI."));
    return menu;
}

}  // namespace heavelab::ui
