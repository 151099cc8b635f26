#include "merge_command.h"

#include <charconv>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cell_table.h"
#include "model/analysis/metrics.h"
#include "model/study/study_file.h"

namespace heavelab::cli {
namespace {

struct MergeOptions {
    std::vector<std::string> inputs;
    std::string outFile;
};

enum class StudyKind { kOperability, kSweep };

const char* withArticle(StudyKind k) {
    return k == StudyKind::kSweep ? "a sweep" : "an operability";
}

// One shard file: its identity lines, column line and rows.
struct ShardFile {
    std::string name;
    StudyKind kind = StudyKind::kOperability;
    std::vector<std::string> header;  // the comment lines (without the column line)
    std::string studyId, definition, criterion, columns;
    std::size_t total = 0;
    std::vector<std::string> rows;  // verbatim, with '\n'
};

[[noreturn]] void refuse(const std::string& what) {
    throw CliError(ExitCode::kBadInput, what);
}

// RFC 4180 fields (the error/status column may be quoted).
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

std::string after(const std::string& line, const std::string& prefix, const ShardFile& s) {
    if (line.rfind(prefix, 0) != 0)
        refuse(s.name + ": not " + withArticle(s.kind) + " CSV (expected a line starting '" +
               prefix + "', got '" + line.substr(0, 60) + "')");
    return line.substr(prefix.size());
}

ShardFile readShard(const std::string& name) {
    std::ifstream in(name, std::ios::binary);
    if (!in) refuse(name + ": cannot open the file");
    ShardFile s;
    s.name = name;
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    if (!lines.empty() && lines[0] == study::kSweepMagic) s.kind = StudyKind::kSweep;
    // operability: magic, study, definition, criterion, shard; sweep: no criterion line
    const std::size_t comments = s.kind == StudyKind::kSweep ? 4 : 5;
    if (lines.size() < comments + 1 ||
        (lines[0] != study::kOperabilityMagic && lines[0] != study::kSweepMagic))
        refuse(name + ": not an operability CSV (first line is not '" +
               std::string(study::kOperabilityMagic) + "') nor a sweep shard (not '" +
               std::string(study::kSweepMagic) + "')");
    s.header.assign(lines.begin(), lines.begin() + static_cast<long>(comments));
    s.studyId = after(lines[1], "# study: ", s);
    s.definition = after(lines[2], "# definition: ", s);
    if (s.kind == StudyKind::kOperability) s.criterion = after(lines[3], "# criterion: ", s);
    const std::string& shardLine = lines[comments - 1];
    const std::string shard = after(shardLine, "# shard: ", s);
    s.columns = lines[comments];
    if (study::fnv1a64Hex(s.definition) != s.studyId)
        refuse(name + ": study id " + s.studyId + " does not match its definition line (edited?)");
    const auto of = shard.rfind(" of ");
    const std::string t = of == std::string::npos ? "" : shard.substr(of + 4);
    const auto r = std::from_chars(t.data(), t.data() + t.size(), s.total);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
        refuse(name + ": malformed shard line '" + shardLine + "'");
    for (std::size_t i = comments + 1; i < lines.size(); ++i) s.rows.push_back(lines[i] + "\n");
    return s;
}

// Merged operability study: header as one shard 1/1, and the cell summary.
void finishOperability(const MergeOptions& o, const std::vector<ShardFile>& files,
                       const std::vector<const std::string*>& byCase) {
    const ShardFile& first = files.front();
    const std::vector<std::string> columns = csvFields(first.columns);
    std::string text;
    for (const auto& h : first.header) {
        if (h.rfind("# shard: ", 0) == 0) continue;
        text += h + "\n";
    }
    text += study::shardLine({1, 1}, {0, first.total}, first.total);
    text += first.columns + "\n";
    for (const auto* row : byCase) text += *row;
    writeOutput(o.outFile, text);

    // summary of the merged study, from the rows as written
    const std::vector<std::string> metrics(columns.begin() + 4, columns.end() - 1);
    study::Criterion crit;
    try {
        crit = study::parseCriterion(first.criterion, metrics, "# criterion");
    } catch (const std::invalid_argument& e) {
        refuse(first.name + ": " + e.what());
    }
    std::size_t kpiCol = 0;
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == crit.kpi) kpiCol = i;
    std::vector<study::CaseKpi> kpis;
    for (const auto* row : byCase) {
        const auto f = csvFields(row->substr(0, row->size() - 1));
        study::CaseKpi k{std::stod(f[1]), std::stod(f[2]), std::nullopt};
        if (f.back().empty()) k.kpi = std::stod(f[kpiCol]);
        kpis.push_back(k);
    }
    std::cout << "Merged " << files.size() << " files, " << first.total << " cases of study "
              << first.studyId << " into " << o.outFile << ":\n";
    printCellSummary(std::cout, study::summariseCells(kpis, crit), crit);
}

// Merged sweep: the plain table the unsharded sweep writes (column line and rows).
void finishSweep(const MergeOptions& o, const std::vector<ShardFile>& files,
                 const std::vector<const std::string*>& byCase) {
    const ShardFile& first = files.front();
    std::string text = first.columns + "\n";
    std::size_t failed = 0;
    for (const auto* row : byCase) {
        text += *row;
        if (!row->ends_with(",ok\n")) ++failed;
    }
    writeOutput(o.outFile, text);
    std::cout << "Merged " << files.size() << " files, " << first.total << " cases of sweep "
              << first.studyId << " into " << o.outFile << " (" << failed << " failed)\n";
}

void execute(const MergeOptions& o) {
    std::vector<ShardFile> files;
    for (const auto& name : o.inputs) files.push_back(readShard(name));
    const ShardFile& first = files.front();
    const std::size_t columnCount = csvFields(first.columns).size();
    std::vector<const std::string*> byCase(first.total, nullptr);
    std::vector<const std::string*> fileOf(first.total, nullptr);
    for (const auto& f : files) {
        if (f.kind != first.kind)
            refuse(f.name + ": " + withArticle(f.kind) + " shard, but " + first.name + " is " +
                   withArticle(first.kind) + " shard (mixed studies)");
        if (f.studyId != first.studyId || f.definition != first.definition ||
            f.columns != first.columns || f.criterion != first.criterion || f.total != first.total)
            refuse(f.name + ": study " + f.studyId + " is not " + first.name + "'s study " +
                   first.studyId + " (mixed studies)");
        for (const auto& row : f.rows) {
            const auto fields = csvFields(row.substr(0, row.size() - 1));
            std::size_t k = 0;
            const std::string& c = fields[0];
            const auto r = std::from_chars(c.data(), c.data() + c.size(), k);
            if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size() ||
                fields.size() != columnCount)
                refuse(f.name + ": malformed row '" + row.substr(0, row.size() - 1).substr(0, 80) +
                       "'");
            if (k >= first.total)
                refuse(f.name + ": case " + c + " is outside the study (cases 0.." +
                       std::to_string(first.total - 1) + ")");
            if (byCase[k] != nullptr)
                refuse(f.name + ": case " + c + " is a duplicate (also in " + *fileOf[k] + ")");
            byCase[k] = &row;
            fileOf[k] = &f.name;
        }
    }
    for (std::size_t k = 0; k < first.total; ++k)
        if (byCase[k] == nullptr)
            refuse("case " + std::to_string(k) + " of " + std::to_string(first.total) +
                   " is missing: no input file has it (gap; " + std::to_string(files.size()) +
                   " files read, first " + first.name + ")");

    if (first.kind == StudyKind::kSweep)
        finishSweep(o, files, byCase);
    else
        finishOperability(o, files, byCase);
    std::cout << std::flush;
    if (!std::cout) throw CliError(ExitCode::kIo, "cannot write the summary to stdout");
}

}  // namespace

Command addMergeCommand(CLI::App& app) {
    auto opts = std::make_shared<MergeOptions>();
    auto* sub = app.add_subcommand(
        "merge",
        "Join the --shard CSVs of one operability study or one sweep; refuses gaps, duplicates "
        "and mixed studies");
    sub->add_option("inputs", opts->inputs,
                    "Shard CSVs written by `operability --out` or `sweep --shard`")
        ->required()
        ->type_name("FILE...");
    sub->add_option("-o,--out", opts->outFile, "Merged CSV (identical to the unsharded run's)")
        ->required()
        ->type_name("FILE");
    sub->footer("Example: heavelab-cli merge part*.csv -o all.csv");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
