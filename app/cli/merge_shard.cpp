// Reading one shard CSV for `heavelab-cli merge` (merge_shard.h): a line is at most
// kMaxLineBytes (so /dev/zero or a binary file is refused in milliseconds), the shard line is
// compared with the one `--shard` writes, the case count is bounded before anything is sized
// by it.
#include "merge_shard.h"

#include <charconv>
#include <fstream>

#include "cli_common.h"
#include "model/study/axis.h"
#include "model/study/operability.h"
#include "model/study/study_file.h"
#include "model/study/text_parse.h"
#include "model/util/text_limits.h"

namespace heavelab::cli {
namespace {

// The definition line of a big study is a few kB; a row a few hundred bytes.
constexpr std::size_t kMaxLineBytes = 1 << 20;

[[noreturn]] void refuse(const std::string& what) { throw CliError(ExitCode::kBadInput, what); }

std::string shown(const std::string& text) { return shortenForMessage(text, kMessageFieldChars); }

// std::getline with a length bound: false at the end of the file.
bool readLine(std::istream& in, std::string& line, const std::string& name, std::size_t lineNo) {
    line.clear();
    char c = 0;
    while (in.get(c)) {
        if (c == '\n') return true;
        if (line.size() >= kMaxLineBytes)
            refuse(name + ": line " + std::to_string(lineNo) + " is longer than " +
                   std::to_string(kMaxLineBytes >> 20) + " MiB (not a shard CSV)");
        line += c;
    }
    return !line.empty();
}

std::string after(const std::string& line, const std::string& prefix, const ShardFile& s) {
    if (line.rfind(prefix, 0) != 0)
        refuse(s.name + ": not " + withArticle(s.kind) + " CSV (expected a line starting '" + prefix +
               "', got '" + shown(line) + "')");
    return line.substr(prefix.size());
}

// "# shard: i/N, cases [b, e) of T" exactly as study::shardLine writes it for i/N of T cases.
void readShardLine(ShardFile& s, const std::string& line) {
    const std::string text = after(line, "# shard: ", s);
    const auto malformed = [&](const std::string& why) {
        refuse(s.name + ": malformed shard line '" + shown(line) + "' (" + why + ")");
    };
    const auto comma = text.find(", cases [");
    const auto of = text.rfind(" of ");
    if (comma == std::string::npos || of == std::string::npos || of < comma) malformed("expected 'i/N, cases [b, e) of T'");
    study::Shard shard;
    try {
        shard = study::parseShard(text.substr(0, comma), "shard");
    } catch (const std::invalid_argument&) {
        malformed("expected i/N with 1 <= i <= N");
    }
    const std::string t = text.substr(of + 4);
    const auto r = std::from_chars(t.data(), t.data() + t.size(), s.total);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) malformed("T is not a whole number");
    const std::size_t limit = s.kind == StudyKind::kSweep ? study::kMaxSweepCases : study::kMaxStudyCases;
    if (s.total < 1 || s.total > limit)
        malformed("T = " + shown(t) + " is outside the allowed range [1, " + std::to_string(limit) + "]");
    s.block = study::shardRange(s.total, shard);
    if (study::shardLine(shard, s.block, s.total) != line + "\n")
        malformed("shard " + study::shardText(shard) + " of " + std::to_string(s.total) + " cases holds [" +
                  std::to_string(s.block.begin) + ", " + std::to_string(s.block.end) + ")");
}

bool isNumber(const std::string& cell) {
    if (cell == "nan" || cell == "inf" || cell == "-inf") return true;
    return study::detail::parseFiniteDouble(cell).has_value();
}

// A cell a spreadsheet would evaluate: =, +, -, @, tab or CR first (OWASP's CSV injection list).
bool looksLikeFormula(const std::string& cell) {
    return !cell.empty() && std::string("=+-@\t\r").find(cell.front()) != std::string::npos && !isNumber(cell);
}

void checkRow(const ShardFile& s, const std::string& row, std::size_t columnCount, std::size_t lineNo) {
    const auto bad = [&](const std::string& why) {
        refuse(s.name + ": line " + std::to_string(lineNo) + ": " + why + " in row '" + shown(row) + "'");
    };
    const auto fields = csvFields(row);
    if (fields.size() != columnCount)
        bad(std::to_string(fields.size()) + " fields, the column line has " + std::to_string(columnCount));
    std::size_t k = 0;
    const std::string& c = fields[0];
    const auto r = std::from_chars(c.data(), c.data() + c.size(), k);
    if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size()) bad("the case '" + shown(c) + "' is not a whole number");
    if (k < s.block.begin || k >= s.block.end)
        bad("case " + c + " is outside the shard's cases [" + std::to_string(s.block.begin) + ", " +
            std::to_string(s.block.end) + ")");
    // an operability row: case, hs_m, tp_s, seed, metrics (empty for a failed case), error;
    // a sweep row: case, swept values (numbers or choice names), metrics, status
    for (std::size_t i = 1; i + 1 < fields.size(); ++i) {
        const std::string& cell = fields[i];
        if (s.kind == StudyKind::kOperability && !isNumber(cell) && (i < 4 || !cell.empty()))
            bad("'" + shown(cell) + "' is not a number");
        if (looksLikeFormula(cell)) bad("'" + shown(cell) + "' is neither a number nor a name");
    }
    if (looksLikeFormula(fields.back())) bad("the status '" + shown(fields.back()) + "' starts like a spreadsheet formula");
}

}  // namespace

const char* withArticle(StudyKind k) { return k == StudyKind::kSweep ? "a sweep" : "an operability"; }

std::vector<std::string> csvFields(const std::string& line) {
    std::vector<std::string> f(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                f.back() += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                f.back() += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            f.emplace_back();
        } else {
            f.back() += c;
        }
    }
    return f;
}

ShardFile readShard(const std::string& name) {
    std::ifstream in(name, std::ios::binary);
    if (!in) refuse(name + ": cannot open the file");
    ShardFile s;
    s.name = name;
    std::string line;
    std::vector<std::string> lines;
    // operability: magic, study, definition, criterion, shard; sweep: no criterion line
    std::size_t comments = 5;
    while (lines.size() < comments + 1 && readLine(in, line, name, lines.size() + 1)) {
        if (lines.empty() && line == study::kSweepMagic) {
            s.kind = StudyKind::kSweep;
            comments = 4;
        }
        lines.push_back(line);
        if (lines.size() == 1 && line != study::kOperabilityMagic && line != study::kSweepMagic) break;
    }
    if (lines.size() < comments + 1 || (lines[0] != study::kOperabilityMagic && lines[0] != study::kSweepMagic))
        refuse(name + ": not an operability CSV (first line is not '" + std::string(study::kOperabilityMagic) +
               "') nor a sweep shard (not '" + std::string(study::kSweepMagic) + "')");
    s.header.assign(lines.begin(), lines.begin() + static_cast<long>(comments));
    s.studyId = after(lines[1], "# study: ", s);
    s.definition = after(lines[2], "# definition: ", s);
    if (s.kind == StudyKind::kOperability) s.criterion = after(lines[3], "# criterion: ", s);
    if (study::fnv1a64Hex(s.definition) != s.studyId)
        refuse(name + ": study id " + shown(s.studyId) + " does not match its definition line (edited?)");
    readShardLine(s, lines[comments - 1]);
    s.columns = lines[comments];
    const std::size_t columnCount = csvFields(s.columns).size();
    std::size_t lineNo = comments + 1;
    while (readLine(in, line, name, ++lineNo)) {
        if (s.rows.size() >= s.block.size())
            refuse(name + ": line " + std::to_string(lineNo) + ": more rows than the shard's " +
                   std::to_string(s.block.size()) + " cases");
        checkRow(s, line, columnCount, lineNo);
        s.rows.push_back(line + "\n");
    }
    if (in.bad()) refuse(name + ": read error");
    return s;
}

}  // namespace heavelab::cli
