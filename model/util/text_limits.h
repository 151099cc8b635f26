// Bounded, printable text for messages: a user-supplied key, value or file name may be
// megabytes long or hold control characters, and an error line (terminal, GUI status bar,
// message box) that echoes it verbatim freezes the GUI or garbles the terminal.
// Every message the model, the CLI and the GUI build from user input goes through
// shortenForMessage. Qt-free.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace heavelab {

// Default limit for one echoed key or value.
inline constexpr std::size_t kMessageFieldChars = 64;
// Default limit for a whole message line.
inline constexpr std::size_t kMessageChars = 200;

// At most maxChars characters (UTF-8 code points) of text: control characters (and DEL)
// escaped as \n, \r, \t or \xHH, bytes that are not valid UTF-8 escaped as \xHH, and, when
// longer, cut with "…" as the last character. Reads no more of text than it needs, so a
// 10 MB input costs microseconds. maxChars < 1 behaves as 1.
std::string shortenForMessage(std::string_view text, std::size_t maxChars = kMessageChars);

}  // namespace heavelab
