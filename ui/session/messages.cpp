#include "ui/session/messages.h"

#include <QStringList>

namespace heavelab::ui {
namespace {
constexpr qsizetype kMaxWord = 80;   // a "word" longer than this is cut to its two ends
constexpr qsizetype kMaxLines = 12;
const QString kEllipsis = QStringLiteral("\u2026");
}  // namespace

QString qstr(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString shortMessage(std::string_view utf8, qsizetype maxChars) {
    // look at no more than a bounded prefix and suffix of a huge text
    const std::size_t limit = static_cast<std::size_t>(maxChars) * 8;
    if (utf8.size() > 2 * limit) {
        return shortMessage(qstr(utf8.substr(0, limit)) + kEllipsis +
                                qstr(utf8.substr(utf8.size() - limit / 4)),
                            maxChars);
    }
    return shortMessage(qstr(utf8), maxChars);
}

QString shortMessage(const QString& text, qsizetype maxChars) {
    QString in = text.size() > maxChars * 8 ? text.left(maxChars * 8) + kEllipsis + text.right(maxChars * 2)
                                            : text;
    QString out;
    out.reserve(std::min(in.size(), maxChars) + 16);
    qsizetype word = 0, lines = 1;
    for (qsizetype i = 0; i < in.size(); ++i) {
        const QChar c = in.at(i);
        if (c == QLatin1Char('\n')) {
            if (++lines > kMaxLines) {
                out += kEllipsis;
                break;
            }
            out += c;
            word = 0;
            continue;
        }
        if (c.isSpace()) word = 0;
        else if (++word > kMaxWord) {
            // skip to the last kMaxWord / 4 characters of this word
            qsizetype end = i;
            while (end < in.size() && !in.at(end).isSpace()) ++end;
            if (end - i > kMaxWord / 4) {
                out += kEllipsis;
                i = end - kMaxWord / 4 - 1;
                word = 0;
                continue;
            }
        }
        if (c.category() == QChar::Other_Control || c.category() == QChar::Other_Format)
            out += QStringLiteral("\\x%1").arg(c.unicode(), 2, 16, QLatin1Char('0'));
        else
            out += c;
        if (out.size() >= maxChars) {
            out += kEllipsis;
            break;
        }
    }
    return out;
}

}  // namespace heavelab::ui
