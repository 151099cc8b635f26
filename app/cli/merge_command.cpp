#include "merge_command.h"

#include <algorithm>
#include <charconv>
#include <iostream>
#include <memory>
#include <optional>

#include "cell_table.h"
#include "merge_shard.h"
#include "model/analysis/metrics.h"
#include "model/study/study_file.h"

namespace heavelab::cli {
namespace {

struct MergeOptions {
    std::vector<std::string> inputs;
    std::string outFile;
};

[[noreturn]] void refuse(const std::string& what) {
    throw CliError(ExitCode::kBadInput, what);
}

// A cell readShard has checked to be a number.
double number(const std::string& cell) {
    double v = 0;
    std::from_chars(cell.data(), cell.data() + cell.size(), v);
    return v;
}

// The first case no file holds, when the files' blocks do not cover [0, total); the blocks
// are checked before any table of `total` entries is made, so a hostile total costs nothing.
std::optional<std::size_t> firstGap(const std::vector<ShardFile>& files, std::size_t total) {
    std::vector<study::CaseRange> blocks;
    for (const auto& f : files) blocks.push_back({f.block.begin, f.block.begin + f.rows.size()});
    std::sort(blocks.begin(), blocks.end(),
              [](const study::CaseRange& x, const study::CaseRange& y) { return x.begin < y.begin; });
    std::size_t covered = 0;
    for (const auto& b : blocks) {
        if (b.begin > covered) return covered;
        covered = std::max(covered, b.end);
    }
    if (covered < total) return covered;
    return std::nullopt;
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

    // the summary of the merged study, from the rows as written (every number was checked by
    // readShard), computed before the file is written so a refusal leaves no output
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
        study::CaseKpi k{number(f[1]), number(f[2]), std::nullopt};
        if (f.back().empty() && !f[kpiCol].empty()) k.kpi = number(f[kpiCol]);
        kpis.push_back(k);
    }
    const auto cells = study::summariseCells(kpis, crit);
    writeOutput(o.outFile, text);
    std::cout << "Merged " << files.size() << " files, " << first.total << " cases of study "
              << first.studyId << " into " << o.outFile << ":\n";
    printCellSummary(std::cout, cells, crit);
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
    std::vector<NamedPath> paths;
    for (const auto& name : o.inputs) paths.push_back({"the input shard", name, false});
    paths.push_back({"-o", o.outFile, true});
    checkDistinctPaths(paths);
    std::vector<ShardFile> files;
    for (const auto& name : o.inputs) files.push_back(readShard(name));
    const ShardFile& first = files.front();
    for (const auto& f : files) {
        if (f.kind != first.kind)
            refuse(f.name + ": " + withArticle(f.kind) + " shard, but " + first.name + " is " +
                   withArticle(first.kind) + " shard (mixed studies)");
        if (f.studyId != first.studyId || f.definition != first.definition ||
            f.columns != first.columns || f.criterion != first.criterion || f.total != first.total)
            refuse(f.name + ": study " + f.studyId + " is not " + first.name + "'s study " +
                   first.studyId + " (mixed studies)");
    }
    if (const auto gap = firstGap(files, first.total))
        refuse("case " + std::to_string(*gap) + " of " + std::to_string(first.total) +
               " is missing: no input file has it (gap; " + std::to_string(files.size()) +
               " files read, first " + first.name + ")");
    // every case is in some file's rows, so these tables are no bigger than the input
    std::vector<const std::string*> byCase(first.total, nullptr);
    std::vector<const std::string*> fileOf(first.total, nullptr);
    for (const auto& f : files) {
        for (const auto& row : f.rows) {
            std::size_t k = 0;
            std::from_chars(row.data(), row.data() + row.size(), k);  // checked by readShard
            const std::string c = std::to_string(k);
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
