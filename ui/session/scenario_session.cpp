#include "ui/session/scenario_session.h"

#include "model/run/lanes.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <filesystem>

#include "ui/session/messages.h"
#include "ui/session/sim_controller.h"

namespace heavelab::ui {

ScenarioSession::ScenarioSession(SimController& controller, const ScenarioDocument& initial,
                                 QObject* parent)
    : QObject(parent), controller_(controller) {
    lanes_[0] = initial;
    // lane A's document follows what the model runs (the start parameters plus the live edits)
    connect(&controller_, &SimController::paramsApplied, this, [this](const ParamsReport& r) {
        if (r.lane == 0) lanes_[0].setParams(r.base);
    });
    connect(&controller_, &SimController::paramsRejected, this, [this](const ParamsReport& r) {
        if (r.lane == 0) lanes_[0].setParams(r.base);
        // a new lane the worker did not add: the entries after it move down, as its lanes will
        if (r.keys.contains(QStringLiteral("*")) && r.lane >= running() && r.lane < count_) {
            for (int l = r.lane; l + 1 < count_; ++l)
                lanes_[static_cast<std::size_t>(l)] = lanes_[static_cast<std::size_t>(l + 1)];
            --count_;
        }
    });
}

Scenario ScenarioSession::resolve(const QString& presetOrFile) {
    const QFileInfo fi(presetOrFile);
    if (!fi.exists()) return presetById(presetOrFile.toStdString());
    Scenario s =
        loadScenarioFile(std::filesystem::path(QFile::encodeName(presetOrFile).toStdString()));
    if (s.id.empty()) s.id = fi.completeBaseName().toStdString();
    return s;
}

int ScenarioSession::running() const {
    return controller_.laneCount();
}

QString ScenarioSession::whyNoNewLane() const {
    if (count_ < kMaxLanes) return {};
    return QCoreApplication::translate("ScenarioSession", "At most %1 lanes (A, B, C)")
        .arg(kMaxLanes);
}

QString ScenarioSession::load(int lane, const Scenario& s, const QString& file) {
    if (lane == 0) {
        ScenarioDocument& doc = lanes_[0];
        if (file.isEmpty())
            doc.setPreset(s);
        else
            doc.setFile(s, file);
        controller_.setConsoleScenario(doc.base());  // what the console's scorer judges
        controller_.loadScenario(doc.params(), doc.events());
    } else {
        if (const QString full = whyNoNewLane(); !full.isEmpty()) return full;
        lane = count_++;
        // the scenario as read: its id names the preset or the file (resolve())
        lanes_[static_cast<std::size_t>(lane)].setPreset(s);
        controller_.addLane(s.params);
    }
    emit loaded(lane);
    return {};
}

void ScenarioSession::removeLane(int lane) {
    if (lane <= 0 || lane >= running()) return;
    for (int l = lane; l + 1 < count_; ++l)
        lanes_[static_cast<std::size_t>(l)] = lanes_[static_cast<std::size_t>(l + 1)];
    --count_;
    controller_.removeLane(lane);
}

Scenario ScenarioSession::laneScenario(int lane) const {
    // what each lane starts from: its start parameters plus the live edits, without what the
    // exercise's timed events changed since (a re-run applies them again, at their times)
    if (lane <= 0 || lane >= running()) {
        Scenario s = document().base();
        s.params = document().params();
        s.events = document().events();
        return s;
    }
    Scenario s = lanes_[static_cast<std::size_t>(lane)].base();
    s.params = runStartBesideA(controller_.params(lane), s.params, document().params(), document().events());
    s.events = document().events();
    return s;
}

QString ScenarioSession::saveLane(int lane, const QString& path) const {
    ScenarioDocument doc = lanes_[static_cast<std::size_t>(lane)];
    doc.setParams(controller_.params(lane));
    return doc.save(path);
}

QStringList ScenarioSession::laneTitles() const {
    QStringList names;
    for (int l = 0; l < running(); ++l)
        names << QStringLiteral("%1: %2").arg(laneName(l),
                                              qstr(lanes_[static_cast<std::size_t>(l)].base().id));
    return names;
}

QStringList ScenarioSession::laneFiles() const {
    QStringList files;
    for (int l = 0; l < count_; ++l)
        if (const QString& f = lanes_[static_cast<std::size_t>(l)].filePath(); !f.isEmpty()) files << f;
    return files;
}

}  // namespace heavelab::ui
