#include "ui/views/plot/traces_menu.h"

#include <QActionGroup>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QMouseEvent>

#include <algorithm>
#include <utility>

#include "ui/views/charts/chart_widget.h"

namespace heavelab::ui {

TracesMenu::TracesMenu(ChartConfig defaults, Hooks hooks, QWidget* dialogParent, QWidget* parent)
    : QMenu(parent), defaults_(std::move(defaults)), hooks_(std::move(hooks)), dialogParent_(dialogParent) {
    connect(this, &QMenu::aboutToShow, this, [this] { fill(); });
}

void TracesMenu::mouseReleaseEvent(QMouseEvent* e) {
    QAction* a = activeAction();
    if (a != nullptr && a->isEnabled() && a->property("keepOpen").toBool()) {
        a->trigger();
        return;
    }
    QMenu::mouseReleaseEvent(e);
}

void TracesMenu::fill() {
    clear();
    const PlotChart& c = hooks_.chart();
    addSignals(c);
    addYModes(c);
    addSeparator();
    QAction* reset = addAction(tr("Reset this chart"));
    connect(reset, &QAction::triggered, this, [this] { hooks_.apply(defaults_); });
}

void TracesMenu::addSignals(const PlotChart& c) {
    addSection(tr("Signals"));
    // quantities already on two axes: a third one cannot be added
    std::vector<Quantity> used;
    for (Sig s : c.shown)
        if (std::find(used.begin(), used.end(), traceInfo(s).quantity) == used.end())
            used.push_back(traceInfo(s).quantity);
    for (const TraceInfo& t : traceCatalog()) {
        const bool on = std::find(c.cfg.traces.begin(), c.cfg.traces.end(), t.sig) != c.cfg.traces.end();
        QAction* a = addAction(QStringLiteral("%1 [%2]").arg(t.label, displayScale(t.quantity, false).unit));
        a->setCheckable(true);
        a->setChecked(on);
        a->setProperty("keepOpen", true);
        a->setEnabled(on || used.size() < 2 || std::find(used.begin(), used.end(), t.quantity) != used.end());
        const Sig sig = t.sig;
        connect(a, &QAction::toggled, this, [this, sig](bool checked) {
            ChartConfig cfg = hooks_.chart().cfg;
            auto it = std::find(cfg.traces.begin(), cfg.traces.end(), sig);
            if (checked && it == cfg.traces.end()) cfg.traces.push_back(sig);
            if (!checked && it != cfg.traces.end()) cfg.traces.erase(it);
            hooks_.apply(cfg);
        });
    }
}

void TracesMenu::addYModes(const PlotChart& c) {
    addSection(tr("Y axis"));
    auto* group = new QActionGroup(this);
    const std::pair<YMode, QString> modes[] = {{YMode::kAuto, tr("Auto range")},
                                               {YMode::kAboutStatic, tr("About the static position (offset removed)")},
                                               {YMode::kFixed, tr("Fixed range\u2026")}};
    for (const auto& [mode, text] : modes) {
        QAction* a = addAction(text);
        a->setCheckable(true);
        a->setChecked(c.cfg.mode == mode);
        group->addAction(a);
        const YMode m = mode;
        connect(a, &QAction::triggered, this, [this, m] {
            if (m == YMode::kFixed) {
                editFixedRange();
                return;
            }
            ChartConfig cfg = hooks_.chart().cfg;
            cfg.mode = m;
            hooks_.apply(cfg);
        });
    }
}

void TracesMenu::editFixedRange() {
    const PlotChart& c = hooks_.chart();
    QDialog dlg(dialogParent_);
    dlg.setWindowTitle(tr("Fixed y range"));
    auto* form = new QFormLayout(&dlg);
    const QString unit = c.scaleOf(0).unit;
    auto* lo = new QDoubleSpinBox(&dlg);
    auto* hi = new QDoubleSpinBox(&dlg);
    const NiceRange cur = c.w->yRange(0);
    for (QDoubleSpinBox* b : {lo, hi}) {
        b->setRange(-1e9, 1e9);
        b->setDecimals(4);
        b->setSuffix(QLatin1Char(' ') + unit);
    }
    // the layout keeps the range in kN, m, MPa; the dialog shows the window's units
    const Quantity q = c.axes[0].quantity;
    lo->setValue(c.cfg.mode == YMode::kFixed ? layoutToShown(q, false, c.cfg.fixedLo) : cur.lo);
    hi->setValue(c.cfg.mode == YMode::kFixed ? layoutToShown(q, false, c.cfg.fixedHi) : cur.hi);
    form->addRow(tr("From"), lo);
    form->addRow(tr("To"), hi);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    if (dlg.exec() != QDialog::Accepted || !(hi->value() > lo->value())) return;
    ChartConfig cfg = hooks_.chart().cfg;
    cfg.mode = YMode::kFixed;
    cfg.fixedLo = shownToLayout(q, false, lo->value());
    cfg.fixedHi = shownToLayout(q, false, hi->value());
    hooks_.apply(cfg);
}

}  // namespace heavelab::ui
