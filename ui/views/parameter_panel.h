// ParameterPanel: the model controls, generated from the parameter table (units, ranges and
// tooltips from ParamSpec), in groups: well & formation, compensation, impedance sub, heave,
// advanced. Special rows: formation-hardness presets (soft / medium-hard / very hard k6),
// the transport delay (0 = off, or 10-150 ms) with "retune feed-forward" (designFeedForward ->
// ks2, ks3), and enabling that follows the switches (sub, sea type, delay).
// Edits leave as editRequested(id, SI value); the model's answer comes back via setParams().
// The panel holds no parameter set of its own: values are in its controls, the model's set in
// the ScenarioDocument. The mouse wheel scrolls the panel unless a control has focus.
// Thread: UI thread only.
#pragma once

#include <QWidget>

#include <array>
#include <map>

#include "model/physics/params.h"
#include <functional>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QPushButton;

namespace heavelab::ui {

class ParamControl;

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr double kSoftK6 = 3.6e5;       // N/m, paper Sec. 4
    static constexpr double kMediumHardK6 = 1.2e6;
    static constexpr double kVeryHardK6 = 3.6e6;
    static constexpr double kDefaultDelay = 0.07;  // s, when the delay is switched back on

    // modelParams(lane): the parameters the model runs with in that lane (the controller's
    // mirror); read, never written.
    explicit ParameterPanel(std::function<Params(int)> modelParams, QWidget* parent = nullptr);

    // Which lane the controls show and edit (0 = A); laneCount sets the selector's choices.
    int lane() const;
    void setLaneCount(int n);
    QComboBox* laneBox() const { return laneBox_; }

    // Shows the parameters the model runs with; updates every control silently.
    void setParams(const Params& p);
    // The value a control shows (SI), which may be ahead of the model by a pending edit.
    double shownValue(P id) const;

    ParamControl* control(P id) const;
    QPushButton* formationButton(int i) const { return formation_[static_cast<std::size_t>(i)]; }
    QPushButton* retuneButton() const { return retune_; }
    QCheckBox* delayCheck() const { return delayOn_; }

    // Sends ks2, ks3 from the feed-forward design rule for the current parameters.
    void retuneFeedForward();

signals:
    void editRequested(int lane, heavelab::P id, double si);
    void laneChanged(int lane);
    void message(const QString& text);

private:
    ParamControl* add(QFormLayout* form, P id);
    void onEdited(P id, double si);
    void updateEnabled();
    void updateDelayWidgets();
    void updateFormationButtons();

    std::function<Params(int)> model_;
    QComboBox* laneBox_ = nullptr;
    QWidget* laneRow_ = nullptr;
    std::map<P, ParamControl*> controls_;
    std::array<QPushButton*, 3> formation_{};
    QCheckBox* delayOn_ = nullptr;
    QPushButton* retune_ = nullptr;
    QLabel* gains_ = nullptr;
};

}  // namespace heavelab::ui
