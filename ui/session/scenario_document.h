// ScenarioDocument: the one current scenario of the session — where it came from (preset or
// file), the parameters it had then (the base), the parameters the model runs with now, and so
// whether it is modified and which keys changed. Saving an edited scenario gives it a new
// identity (id = file name, title "<base title> (modified)" unless the user names it, a
// description listing the changed keys), so a saved file never poses as the preset.
// Thread: UI thread only. Qt Core only.
#pragma once

#include <QString>
#include <QStringList>

#include "model/io/scenario.h"

namespace heavelab::ui {

class ScenarioDocument {
public:
    ScenarioDocument();

    void setPreset(const Scenario& s);
    void setFile(const Scenario& s, const QString& path);
    // The parameters the model now runs with (from the worker's reports).
    void setParams(const Params& p) { params_ = p; }
    // The exercise's timeline (schema v2 events), as edited by the instructor; a timeline that
    // differs from the base's marks the document modified. Kept sorted by t (stable).
    const std::vector<ScenarioEvent>& events() const { return events_; }
    void setEvents(std::vector<ScenarioEvent> events);
    bool eventsModified() const { return events_ != base_.events; }

    const Scenario& base() const { return base_; }
    const Params& params() const { return params_; }
    QString filePath() const { return path_; }
    bool isModified() const { return !changedKeys().isEmpty() || eventsModified(); }
    QStringList changedKeys() const;
    // What would be saved now: new identity when modified (see above).
    Scenario toSave(const QString& path, const QString& title = QString()) const;
    // Writes toSave(path, title) atomically; on success the file becomes the document.
    // Returns an empty string, or a one-line error naming the file.
    QString save(const QString& path, const QString& title = QString());
    // "HeaveLab — A3[*] — title" / "HeaveLab — file.json[*] — title"; [*] marks modified.
    QString windowTitle() const;

private:
    Scenario base_;
    Params params_;
    std::vector<ScenarioEvent> events_;
    QString path_;
};

}  // namespace heavelab::ui
