#include "ui/session/edit_mailbox.h"

namespace heavelab::ui {

void EditMailbox::post(int lane, P id, double value) {
    const std::lock_guard lock(mutex_);
    pending_[{lane, id}] = value;
}

std::vector<ParamEdit> EditMailbox::take() {
    std::map<std::pair<int, P>, double> out;
    {
        const std::lock_guard lock(mutex_);
        out.swap(pending_);
    }
    std::vector<ParamEdit> edits;
    edits.reserve(out.size());
    for (const auto& [key, v] : out) edits.push_back({key.first, key.second, v});
    return edits;
}

bool EditMailbox::empty() const {
    const std::lock_guard lock(mutex_);
    return pending_.empty();
}

}  // namespace heavelab::ui
