// `heavelab-cli merge part*.csv -o all.csv`: joins the shard CSVs of one operability study or of
// one sweep (identity lines: model/study/study_file.h) into the CSV the unsharded run writes,
// byte for byte. Refuses, with exit 2 and one line naming the file and case: a file that is not
// a study CSV, mixed studies (a different study id, definition or column header, or a sweep
// shard with an operability one), a study id that does not match its definition, a duplicate
// case, a case outside the study, and any missing case (gap). Prints the per-cell summary of a
// merged operability study (a merged sweep: its case and failure count) on stdout.
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addMergeCommand(CLI::App& app);

}  // namespace heavelab::cli
