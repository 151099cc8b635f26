// BodePanel: the paper's impedance view — the small-signal frequency response of the current
// configuration (analysis/linear_model.h: linearised about the balanced equilibrium, Coulomb seal
// and dolly friction as describing-function dampers, pump loss as c_eq), from
// vessel heave or from a seal force on the compensator to the bit load, the wire-rope load and
// the stroke. Magnitude in dB re 1 SI unit per SI unit, phase in degrees, 0.02-20 Hz (log);
// natural frequencies (modes) marked, the wave band shaded (the regular wave's frequency, or
// where the JONSWAP spectrum exceeds 5 % of its peak). Follows every applied edit.
// Thread: UI thread only (400 frequencies take ~3 ms).
#pragma once

#include <QWidget>

#include <array>

#include "model/physics/params.h"

class QComboBox;
class QLabel;

namespace heavelab::ui {

class BodeChart;

class BodePanel : public QWidget {
    Q_OBJECT
public:
    explicit BodePanel(QWidget* parent = nullptr);

    void setParams(const Params& p) { setParams(0, p); }
    void setParams(int lane, const Params& p);  // lanes overlay: A solid, B dashed, C dotted
    void setLaneCount(int n);
    QComboBox* inputBox() const { return input_; }
    BodeChart* magnitudeChart() const { return mag_; }
    BodeChart* phaseChart() const { return phase_; }
    QString message() const;  // why nothing is shown (empty when it is)
    double lastComputeMs() const { return computeMs_; }

private:
    void recompute();

    void rebuildCurves();

    std::array<Params, 3> params_{};
    int lanes_ = 1;
    QComboBox* input_ = nullptr;
    QLabel* info_ = nullptr;
    BodeChart* mag_ = nullptr;
    BodeChart* phase_ = nullptr;
    double computeMs_ = 0;
};

}  // namespace heavelab::ui
