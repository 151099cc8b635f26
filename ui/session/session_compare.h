// Two saved sessions of one exercise side by side (File -> Compare sessions): the score and its
// breakdown rule by rule (points), the events of each run with their times (matched by label and
// occurrence: the second "slack off" of A beside the second of B), and the reaction times (the
// scorer's "reaction: <fault>" rules, s from the fault to the first expected action). A value
// one session lacks is empty. Qt-free. Thread: any.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ui/session/session_file.h"

namespace heavelab::ui {

struct CompareRow {
    std::string name;
    std::optional<double> a, b;
};

struct SessionComparison {
    std::string exercise;          // the scenario id both sessions share
    std::string title;             // its title
    SessionPeople whoA, whoB;
    std::optional<double> scoreA, scoreB;   // 0..100; empty = the session has no score
    std::vector<CompareRow> rules;      // points per scoring rule (not the reactions)
    std::vector<CompareRow> events;     // s: when each event happened
    std::vector<CompareRow> reactions;  // s: reaction time per expected reaction
};

// Throws std::invalid_argument with one line if the sessions are of different exercises.
SessionComparison compareSessions(const SessionData& a, const SessionData& b);

}  // namespace heavelab::ui
