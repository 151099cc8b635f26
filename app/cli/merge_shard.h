// One shard CSV as `heavelab-cli merge` reads it: bounded lines, the identity lines checked
// (the shard line must be exactly what `--shard i/N` of T cases writes, T within the study's
// case limit), every row's case inside the shard's block and every cell a number, a name or
// the status text (no cell a spreadsheet would run as a formula).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/study/shard.h"

namespace heavelab::cli {

enum class StudyKind { kOperability, kSweep };

const char* withArticle(StudyKind k);

struct ShardFile {
    std::string name;
    StudyKind kind = StudyKind::kOperability;
    std::vector<std::string> header;  // the comment lines (without the column line)
    std::string studyId, definition, criterion, columns;
    std::size_t total = 0;
    study::CaseRange block;          // the cases the shard line says it holds
    std::vector<std::string> rows;  // verbatim, with '\n'
};

// RFC 4180 fields (the error/status column may be quoted).
std::vector<std::string> csvFields(const std::string& line);

// Reads and checks one shard file; throws CliError(kBadInput) naming the file and the line.
ShardFile readShard(const std::string& name);

}  // namespace heavelab::cli
