// The debrief's size bound: however many events a session holds and however long their labels,
// the PDF stays a few pages. Events close in time share one pair of charts (a group spans the
// events within 2 * kDebriefWindow of its first), at most kMaxDebriefChartGroups groups get
// charts, the timeline table lists at most kMaxDebriefTableRows rows, and every label is cut to
// kMaxDebriefLabelChars characters; the PDF says what was left out. Pure functions, no drawing.
#pragma once

#include <QString>

#include <cstddef>
#include <vector>

namespace heavelab::ui {

inline constexpr std::size_t kMaxDebriefChartGroups = 12;
inline constexpr std::size_t kMaxDebriefTableRows = 200;
inline constexpr int kMaxDebriefLabelChars = 120;
inline constexpr int kMaxDebriefDescriptionChars = 2000;

// A label or "set" text cut to maxChars with an ellipsis.
QString debriefLabel(const QString& text, int maxChars = kMaxDebriefLabelChars);

struct DebriefGroup {
    std::size_t first = 0, last = 0;  // indices into the time-sorted events, inclusive
    double t0 = 0, t1 = 0;            // the chart span: first - window .. last + window, clipped
};

// Groups of the sorted times: a group takes every next time within 2 * window of its first
// time; at most maxGroups groups (the first ones). Spans clipped to [0, duration]; a group with
// an empty span is left out.
std::vector<DebriefGroup> groupDebriefEvents(const std::vector<double>& sortedTimes, double window, double duration,
                                             std::size_t maxGroups = kMaxDebriefChartGroups);

}  // namespace heavelab::ui
