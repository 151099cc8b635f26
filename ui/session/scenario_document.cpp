#include "ui/session/scenario_document.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <QFile>

#include <exception>
#include <filesystem>

#include "model/util/output_file.h"

#include "ui/session/messages.h"

namespace heavelab::ui {
namespace {

bool sameValue(const Params& a, const Params& b, P id) {
    return a.isSet(id) == b.isSet(id) && (!a.isSet(id) || a[id] == b[id]);
}

QString shown(const Params& p, P id) {
    return p.isSet(id) || !paramSpec(id).derivable ? qstr(formatValue(p[id])) : QStringLiteral("derived");
}

}  // namespace

ScenarioDocument::ScenarioDocument() {
    base_ = Scenario{"default", "Defaults", "All parameters at their spec defaults.", Params()};
    params_ = base_.params;
}

void ScenarioDocument::setPreset(const Scenario& s) {
    base_ = s;
    params_ = s.params;
    events_ = s.events;
    path_.clear();
}

void ScenarioDocument::setEvents(std::vector<ScenarioEvent> events) {
    events_ = EventSchedule(std::move(events)).events();
}

void ScenarioDocument::setFile(const Scenario& s, const QString& path) {
    base_ = s;
    if (base_.id.empty()) base_.id = QFileInfo(path).completeBaseName().toStdString();
    if (base_.title.empty()) base_.title = base_.id;
    params_ = s.params;
    events_ = s.events;
    path_ = QFileInfo(path).absoluteFilePath();
}

QStringList ScenarioDocument::changedKeys() const {
    QStringList keys;
    for (const ParamSpec& s : paramTable())
        if (!sameValue(base_.params, params_, s.id)) keys << qstr(s.key);
    return keys;
}

Scenario ScenarioDocument::toSave(const QString& path, const QString& title) const {
    Scenario s = base_;
    s.params = params_;
    s.events = events_;
    const QStringList keys = changedKeys();
    const bool modified = !keys.isEmpty() || eventsModified();
    if (modified || !title.isEmpty()) s.id = QFileInfo(path).completeBaseName().toStdString();
    if (!title.isEmpty()) s.title = title.toStdString();
    else if (modified) s.title = base_.title + " (modified)";
    if (keys.isEmpty() && eventsModified())
        s.description = QStringLiteral("Timeline changed from %1 (%2 events). %1: %3")
                            .arg(qstr(base_.id))
                            .arg(events_.size())
                            .arg(qstr(base_.description))
                            .toStdString();
    if (!keys.isEmpty()) {
        QStringList changes;
        for (const QString& k : keys) {
            const P id = findParam(k.toStdString())->id;
            changes << QStringLiteral("%1 %2 -> %3").arg(k, shown(base_.params, id), shown(params_, id));
        }
        s.description = QStringLiteral("Changed from %1: %2. %1: %3")
                            .arg(qstr(base_.id), changes.join(QStringLiteral(", ")), qstr(base_.description))
                            .toStdString();
    }
    return s;
}

QString ScenarioDocument::save(const QString& path, const QString& title) {
    const Scenario s = toSave(path, title);
    std::string json;
    try {
        json = scenarioToJson(s);
    } catch (const std::exception& e) {
        return shortMessage(e.what());
    }
    try {
        writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()), json);
    } catch (const std::exception& e) {
        return shortMessage(e.what());
    }
    setFile(s, path);
    return {};
}

QString ScenarioDocument::windowTitle() const {
    const QString where = path_.isEmpty() ? qstr(base_.id) : QFileInfo(path_).fileName();
    // "[*]": Qt shows "*" there while the window is marked modified (setWindowModified)
    QString title = qstr(base_.title);
    // preset titles start with their id ("A1 - ..."): say it once
    if (title.startsWith(where)) title = title.mid(where.size()).remove(0, title.mid(where.size()).indexOf(QRegularExpression(QStringLiteral("\\w"))));
    return title.isEmpty() ? QStringLiteral("HeaveLab \u2014 %1[*]").arg(where)
                           : QStringLiteral("HeaveLab \u2014 %1[*] \u2014 %2").arg(where, title);
}

}  // namespace heavelab::ui
