// shortenForMessage: escapes control characters and invalid UTF-8, cuts with an ellipsis.
#include "model/util/text_limits.h"

#include <vector>

namespace heavelab {
namespace {

constexpr std::string_view kEllipsis = "\xE2\x80\xA6";  // U+2026

// Length of the valid UTF-8 sequence starting at text[i], or 0 if it is not one.
std::size_t utf8Length(std::string_view text, std::size_t i) {
    const auto b = static_cast<unsigned char>(text[i]);
    std::size_t len = 0;
    if (b < 0x80) return 1;
    if (b >= 0xC2 && b <= 0xDF)
        len = 2;
    else if (b >= 0xE0 && b <= 0xEF)
        len = 3;
    else if (b >= 0xF0 && b <= 0xF4)
        len = 4;
    else
        return 0;
    if (i + len > text.size()) return 0;
    for (std::size_t k = 1; k < len; ++k)
        if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return 0;
    const auto b1 = static_cast<unsigned char>(text[i + 1]);
    // overlong forms, UTF-16 surrogates and code points above U+10FFFF
    if ((b == 0xE0 && b1 < 0xA0) || (b == 0xED && b1 > 0x9F) || (b == 0xF0 && b1 < 0x90) ||
        (b == 0xF4 && b1 > 0x8F))
        return 0;
    return len;
}

std::string hexEscape(unsigned char c) {
    constexpr std::string_view kHex = "0123456789abcdef";
    return std::string("\\x") + kHex[c >> 4] + kHex[c & 0xF];
}

}  // namespace

std::string shortenForMessage(std::string_view text, std::size_t maxChars) {
    if (maxChars < 1) maxChars = 1;
    // one printable piece per input character; each piece counts as its printed length in
    // characters, so an escape like \x1b is 4 of the budget
    struct Piece {
        std::size_t bytesOut;  // size of out after this piece
        std::size_t chars;     // characters printed so far
    };
    std::string out;
    std::vector<Piece> pieces;
    std::size_t chars = 0;
    std::size_t i = 0;
    while (i < text.size() && chars <= maxChars) {
        const auto c = static_cast<unsigned char>(text[i]);
        std::size_t len = utf8Length(text, i);
        if (c < 0x20 || c == 0x7F) {
            if (c == '\n')
                out += "\\n";
            else if (c == '\r')
                out += "\\r";
            else if (c == '\t')
                out += "\\t";
            else
                out += hexEscape(c);
            chars += out.size() - (pieces.empty() ? 0 : pieces.back().bytesOut);
            len = 1;
        } else if (len == 0) {
            out += hexEscape(c);
            chars += 4;
            len = 1;
        } else {
            out.append(text.substr(i, len));
            chars += 1;
        }
        pieces.push_back({out.size(), chars});
        i += len;
    }
    if (i >= text.size() && chars <= maxChars) return out;
    // too long: keep the longest prefix of whole pieces that leaves room for the ellipsis
    std::size_t keep = 0;
    for (const Piece& p : pieces) {
        if (p.chars + 1 > maxChars) break;
        keep = p.bytesOut;
    }
    out.resize(keep);
    out.append(kEllipsis);
    return out;
}

}  // namespace heavelab
