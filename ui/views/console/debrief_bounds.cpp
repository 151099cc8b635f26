// The debrief's size bound (debrief_bounds.h): label cutting and the grouping of events into
// chart spans.
#include "ui/views/console/debrief_bounds.h"

#include <algorithm>

namespace heavelab::ui {

QString debriefLabel(const QString& text, int maxChars) {
    if (text.size() <= maxChars) return text;
    return text.left(maxChars - 1) + QChar(0x2026);
}

std::vector<DebriefGroup> groupDebriefEvents(const std::vector<double>& t, double window, double duration,
                                             std::size_t maxGroups) {
    std::vector<DebriefGroup> groups;
    for (std::size_t i = 0; i < t.size() && groups.size() < maxGroups;) {
        std::size_t j = i;
        while (j + 1 < t.size() && t[j + 1] <= t[i] + 2 * window) ++j;
        const double t0 = std::max(0.0, t[i] - window), t1 = std::min(duration, t[j] + window);
        if (t1 > t0) groups.push_back({i, j, t0, t1});
        i = j + 1;
    }
    return groups;
}

}  // namespace heavelab::ui
