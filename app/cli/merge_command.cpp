#include "merge_command.h"

#include <charconv>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "model/metrics.h"
#include "operability_study.h"

namespace heavelab::cli {
namespace {

struct MergeOptions {
    std::vector<std::string> inputs;
    std::string outFile;
};

struct ShardFile {
    std::string name;
    std::vector<std::string> header;  // the 5 comment lines and the column line
    std::string studyId, definition, criterion, columns;
    std::size_t total = 0;
    std::vector<std::string> rows;  // verbatim, with '\n'
};

[[noreturn]] void refuse(const std::string& what) {
    throw CliError(ExitCode::kBadInput, what);
}

// RFC 4180 fields (the error column may be quoted).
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

std::string after(const std::string& line, const std::string& prefix, const std::string& file) {
    if (line.rfind(prefix, 0) != 0)
        refuse(file + ": not an operability CSV (expected a line starting '" + prefix + "', got '" +
               line.substr(0, 60) + "')");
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
    if (lines.size() < 6 || lines[0] != kOperabilityMagic)
        refuse(name + ": not an operability CSV (first line is not '" +
               std::string(kOperabilityMagic) + "')");
    s.header.assign(lines.begin(), lines.begin() + 6);
    s.studyId = after(lines[1], "# study: ", name);
    s.definition = after(lines[2], "# definition: ", name);
    s.criterion = after(lines[3], "# criterion: ", name);
    const std::string shard = after(lines[4], "# shard: ", name);
    s.columns = lines[5];
    if (fnv1a64Hex(s.definition) != s.studyId)
        refuse(name + ": study id " + s.studyId + " does not match its definition line (edited?)");
    const auto of = shard.rfind(" of ");
    const std::string t = of == std::string::npos ? "" : shard.substr(of + 4);
    const auto r = std::from_chars(t.data(), t.data() + t.size(), s.total);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
        refuse(name + ": malformed shard line '" + lines[4] + "'");
    for (std::size_t i = 6; i < lines.size(); ++i) s.rows.push_back(lines[i] + "\n");
    return s;
}

void execute(const MergeOptions& o) {
    std::vector<ShardFile> files;
    for (const auto& name : o.inputs) files.push_back(readShard(name));
    const ShardFile& first = files.front();
    const std::vector<std::string> columns = csvFields(first.columns);
    std::vector<const std::string*> byCase(first.total, nullptr);
    std::vector<const std::string*> fileOf(first.total, nullptr);
    for (const auto& f : files) {
        if (f.studyId != first.studyId || f.definition != first.definition ||
            f.columns != first.columns || f.criterion != first.criterion)
            refuse(f.name + ": study " + f.studyId + " is not " + first.name + "'s study " +
                   first.studyId + " (mixed studies)");
        for (const auto& row : f.rows) {
            const auto fields = csvFields(row.substr(0, row.size() - 1));
            std::size_t k = 0;
            const std::string& c = fields[0];
            const auto r = std::from_chars(c.data(), c.data() + c.size(), k);
            if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size() ||
                fields.size() != columns.size())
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

    std::string text;
    for (std::size_t i = 0; i < 4; ++i) text += first.header[i] + "\n";
    text += "# shard: 1/1, cases [0, " + std::to_string(first.total) + ") of " +
            std::to_string(first.total) + "\n";
    text += first.columns + "\n";
    for (const auto* row : byCase) text += *row;
    writeOutput(o.outFile, text);

    // summary of the merged study, from the rows as written
    const std::vector<std::string> metrics(columns.begin() + 4, columns.end() - 1);
    const Criterion crit = parseCriterion(first.criterion, metrics);
    std::size_t kpiCol = 0;
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == crit.kpi) kpiCol = i;
    std::vector<CaseKpi> kpis;
    for (const auto* row : byCase) {
        const auto f = csvFields(row->substr(0, row->size() - 1));
        CaseKpi k{f[1], f[2], std::nullopt};
        if (f.back().empty()) k.kpi = std::stod(f[kpiCol]);
        kpis.push_back(std::move(k));
    }
    std::cout << "Merged " << files.size() << " files, " << first.total << " cases of study "
              << first.studyId << " into " << o.outFile << ":\n";
    printCellSummary(std::cout, kpis, crit);
    std::cout << std::flush;
    if (!std::cout) throw CliError(ExitCode::kIo, "cannot write the summary to stdout");
}

}  // namespace

Command addMergeCommand(CLI::App& app) {
    auto opts = std::make_shared<MergeOptions>();
    auto* sub = app.add_subcommand(
        "merge",
        "Join the --shard CSVs of one operability study; refuses gaps, duplicates and "
        "mixed studies");
    sub->add_option("inputs", opts->inputs, "Shard CSVs written by `operability --out`")
        ->required()
        ->type_name("FILE...");
    sub->add_option("-o,--out", opts->outFile, "Merged CSV (identical to the unsharded run's)")
        ->required()
        ->type_name("FILE");
    sub->footer("Example: heavelab-cli merge part*.csv -o all.csv");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
