// `heavelab-cli merge part*.csv -o all.csv`: joins the shard CSVs of one operability study
// (operability_study.h) into the CSV the unsharded run writes, byte for byte. Refuses, with exit
// 2 and one line naming the file and case: a file that is not an operability CSV, mixed studies
// (a different study id, definition or column header), a study id that does not match its
// definition, a duplicate case, a case outside the study, and any missing case (gap). Prints the
// per-cell summary of the merged study on stdout.
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addMergeCommand(CLI::App& app);

}  // namespace heavelab::cli
