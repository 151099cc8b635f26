// SweepAxesForm: the axis rows of the Sweep tab — parameter 1 and, when its box is ticked,
// parameter 2, each a key of the parameter table (real and integer parameters) with from / to
// / n and linear or log spacing. Choosing a key fills from / to with its slider range, or 0.5x
// to 1.5x of the scenario's value when it has none. axes() turns the rows into the model's
// sweep axes (study::rangeAxis).
// Thread: UI thread only.
#pragma once

#include <QObject>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

#include "model/io/scenario.h"
#include "model/study/sweep.h"

class QCheckBox;
class QComboBox;
class QGridLayout;
class QLineEdit;
class QSpinBox;
class QWidget;

namespace heavelab::ui {

struct SweepAxisInput {
    QString key;
    double from = 0, to = 1;
    int n = 5;
    bool log = false;
};

class SweepAxesForm final : public QObject {
public:
    // The rows' widgets are owner's children; baseScenario: lane A's scenario now (for defaults).
    SweepAxesForm(QWidget* owner, std::function<Scenario()> baseScenario);
    QGridLayout* grid() const { return grid_; }

    void set(const SweepAxisInput& first, const std::optional<SweepAxisInput>& second);
    // The sweep axes of the rows in use; std::invalid_argument for an unknown key or a from / to
    // that is not a number (and whatever rangeAxis rejects).
    std::vector<study::SweepAxis> axes() const;
    bool firstIsLog() const;  // parameter 1 log-spaced

private:
    struct Row {
        QComboBox* key = nullptr;
        QLineEdit* from = nullptr;
        QLineEdit* to = nullptr;
        QSpinBox* n = nullptr;
        QCheckBox* log = nullptr;
    };
    Row makeRow(int row, const QString& label);
    void fillDefaults(Row& r);

    QWidget* owner_;
    std::function<Scenario()> baseScenario_;
    QGridLayout* grid_ = nullptr;
    Row rows_[2];
    QCheckBox* second_ = nullptr;
};

}  // namespace heavelab::ui
