#include "ui/session/messages.h"

#include <string>

#include "model/util/text_limits.h"

namespace heavelab::ui {
namespace {
constexpr int kMaxLines = 12;
constexpr std::size_t kMaxLineChars = 300;
}  // namespace

QString qstr(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

QString shortMessage(std::string_view utf8, qsizetype maxChars) {
    // the model's shortenForMessage (escapes, cuts, reads only what it needs) line by line:
    // a GUI message keeps its line breaks, at most kMaxLines of them
    std::string out;
    std::size_t budget = static_cast<std::size_t>(std::max<qsizetype>(1, maxChars));
    std::size_t start = 0;
    for (int line = 0; line < kMaxLines && budget > 0; ++line) {
        const std::size_t nl = utf8.find('\n', start);
        const std::string_view text = utf8.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
        const std::string cut = shortenForMessage(text, std::min(budget, kMaxLineChars));
        out += cut;
        budget -= std::min(budget, static_cast<std::size_t>(QString::fromUtf8(cut.data(), static_cast<qsizetype>(cut.size())).size()));
        if (nl == std::string_view::npos) return qstr(out);
        out += '\n';
        start = nl + 1;
    }
    return qstr(out) + QStringLiteral("\u2026");
}

QString shortMessage(const QString& text, qsizetype maxChars) {
    // never convert more than the message can show (a 10 MB text stays cheap)
    const qsizetype keep = std::min<qsizetype>(text.size(), maxChars * 4 + 64);
    const QByteArray utf8 = text.left(keep).toUtf8();
    QString s = shortMessage(std::string_view(utf8.constData(), static_cast<std::size_t>(utf8.size())), maxChars);
    if (keep < text.size() && !s.endsWith(QStringLiteral("\u2026"))) s += QStringLiteral("\u2026");
    return s;
}

}  // namespace heavelab::ui
