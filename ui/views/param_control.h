// ParamControl: the editor of one model parameter, generated from its ParamSpec:
//   real  -> slider (linear or log, per the table or an override) + spin box in display units
//   int   -> spin box;  bool -> check box;  choice -> combo box (heave_type)
// Label, unit, tooltip (ParamSpec::doc plus the allowed range), slider range and scale and the
// decimals shown all come from the table (ParamSpec::sliderMin/sliderMax/displayDecimals), in the
// window's unit system (display_units.h), redrawn when it changes. edited() carries the SI value:
// a typed number n is stored as n * UnitScale::siPerUnit (one rounding); setValue() updates the
// widgets without emitting it, and a change of units never edits.
// A typed value outside the table's allowed range [min, max] is refused: the control keeps its old
// value, sends nothing and says the allowed range under the box until the next accepted value.
// Thread: UI thread only.
#pragma once

#include <QWidget>

#include "model/physics/params.h"
#include "ui/views/display_units.h"

class QCheckBox;
class QLabel;
class QComboBox;
class QDoubleSpinBox;
class QSlider;
class QSpinBox;

namespace heavelab::ui {

class ParamControl : public QWidget {
    Q_OBJECT
public:
    static constexpr int kSliderSteps = 1000;

    explicit ParamControl(P id, QWidget* parent = nullptr);

    P id() const { return id_; }
    const ParamSpec& spec() const { return paramSpec(id_); }
    QString labelText() const;   // "Sea depth [m]"
    QString toolTipText() const;
    double value() const { return value_; }  // SI
    void setValue(double si);                // no edited() signal
    // Simulates a user edit (tests, preset buttons): updates the widgets and emits edited().
    void edit(double si);

    QSlider* slider() const { return slider_; }
    QDoubleSpinBox* spinBox() const { return spin_; }
    QSpinBox* intBox() const { return intBox_; }
    QCheckBox* checkBox() const { return check_; }
    QComboBox* comboBox() const { return combo_; }
    // The refusal shown under the box ("99999 m refused: allowed 50 to 3000 m"), or empty.
    QString refusedText() const;

signals:
    void edited(heavelab::P id, double si);

private:
    void configureSpin();  // range, decimals, step and suffix of the spin box in unit_
    void applyUnits();
    int toSlider(double si) const;
    double fromSlider(int pos) const;
    void showValue(double si);
    void userChanged(double si);
    void typed(double si);  // from a spin box: refused unless allowed()
    bool allowed(double si) const;
    QString allowedText() const;

    P id_;
    UnitScale unit_;
    double min_, max_;  // SI range of the slider
    bool log_;
    double value_ = 0;
    QSlider* slider_ = nullptr;
    QDoubleSpinBox* spin_ = nullptr;
    QSpinBox* intBox_ = nullptr;
    QCheckBox* check_ = nullptr;
    QComboBox* combo_ = nullptr;
    QLabel* refused_ = nullptr;
};

}  // namespace heavelab::ui
