// The "events" array of scenario files (scenario_events.h): reading with every key checked,
// and writing in the same form.
#include "model/io/scenario_events.h"

#include "model/io/scenario_values.h"

namespace heavelab::scenario_io {

std::vector<ScenarioEvent> readEvents(const Json& arr, const Params& base,
                                      const std::string& source) {
    std::vector<ScenarioEvent> out;
    std::size_t n = 0;
    for (const Json& ev : arr) {
        ++n;
        const std::string who = "events[" + std::to_string(n - 1) + "]";
        if (!ev.is_object()) fail(source, q(who) + " must be an object, not " + typeName(ev));
        ScenarioEvent e;
        bool hasT = false, hasSet = false;
        for (const auto& item : ev.items()) {
            const std::string& key = item.key();
            const Json& v = item.value();
            if (key == "t") {
                if (!v.is_number())
                    fail(source, q(who + ".t") + " has type " + typeName(v) + ", expected a number (s)");
                e.t = v.get<double>();
                hasT = true;
            } else if (key == "label") {
                if (!v.is_string()) fail(source, q(who + ".label") + " must be a string");
                e.label = v.get<std::string>();
            } else if (key == "by") {
                if (!v.is_string() || (v.get_ref<const std::string&>() != "trainee" &&
                                       v.get_ref<const std::string&>() != "instructor"))
                    fail(source, q(who + ".by") + " is " + valueText(v) +
                                     ", expected \"instructor\" or \"trainee\"");
                e.by = v.get_ref<const std::string&>() == "trainee" ? EventSource::kTrainee
                                                                    : EventSource::kInstructor;
            } else if (key == "set") {
                if (!v.is_object()) fail(source, q(who + ".set") + " must be an object");
                hasSet = true;
                for (const auto& [pk, pv] : v.items()) {
                    const ParamSpec* s = findParam(pk);
                    const std::string where = who + ".set." + pk;
                    if (s == nullptr)
                        fail(source, "unknown parameter " + q(where) +
                                         " (heavelab-cli params lists them)");
                    if (s->group != ParamGroup::kModel && s->group != ParamGroup::kHeave)
                        fail(source, "parameter " + q(where) + " of section \"" +
                                         std::string(groupName(s->group)) +
                                         "\" cannot be changed by an event (only model and heave keys)");
                    if (pv.is_null())
                        fail(source, q(where) + " is null; an event sets a value, it cannot "
                                                "return a key to derived");
                    Params scratch = base;
                    readValue(scratch, *s, pv, where, source);
                    e.set.emplace_back(s->id, scratch[s->id]);
                }
            } else {
                fail(source, "unknown key " + q(who + "." + key) + " (allowed: t, set, label, by)");
            }
        }
        if (!hasT) fail(source, q(who) + " has no \"t\" (s)");
        if (!hasSet) fail(source, q(who) + " has no \"set\"");
        out.push_back(std::move(e));
    }
    return out;
}

Json eventsToJson(const std::vector<ScenarioEvent>& events) {
    Json arr = Json::array();
    for (const ScenarioEvent& e : events) {
        Json ev;
        ev["t"] = e.t;
        Json set = Json::object();
        for (const auto& [k, v] : e.set) {
            Params one;
            one.setRaw(k, v);
            set[std::string(paramSpec(k).key)] = valueToJson(one, paramSpec(k));
        }
        ev["set"] = std::move(set);
        if (!e.label.empty()) ev["label"] = e.label;
        if (e.by == EventSource::kTrainee) ev["by"] = "trainee";
        arr.push_back(std::move(ev));
    }
    return arr;
}

}  // namespace heavelab::scenario_io
