#include "ui/session/edit_mailbox.h"

namespace heavelab::ui {

void EditMailbox::post(P id, double value) {
    const std::lock_guard lock(mutex_);
    pending_[id] = value;
}

std::vector<std::pair<P, double>> EditMailbox::take() {
    std::map<P, double> out;
    {
        const std::lock_guard lock(mutex_);
        out.swap(pending_);
    }
    return {out.begin(), out.end()};
}

bool EditMailbox::empty() const {
    const std::lock_guard lock(mutex_);
    return pending_.empty();
}

}  // namespace heavelab::ui
