// Text for people: every message the session and the views show goes through shortMessage(),
// so a hostile or broken input (a 10 MB key in a scenario file, control characters) can never
// freeze a label or a message box. Thread: pure functions, any thread.
#pragma once

#include <QString>

#include <string_view>

namespace heavelab::ui {

inline constexpr qsizetype kMaxMessageChars = 400;

// At most maxChars characters (cut in the middle of over-long words and at the end, with "…"),
// control characters other than newline shown as \xNN, at most 12 lines.
QString shortMessage(const QString& text, qsizetype maxChars = kMaxMessageChars);
QString shortMessage(std::string_view utf8, qsizetype maxChars = kMaxMessageChars);
inline QString shortMessage(const char* utf8, qsizetype maxChars = kMaxMessageChars) {
    return shortMessage(std::string_view(utf8), maxChars);
}
QString qstr(std::string_view s);

}  // namespace heavelab::ui
