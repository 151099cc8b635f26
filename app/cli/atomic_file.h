// Output files are written to a temporary file in the target's directory and renamed over the
// target on success, so a failed or interrupted run never leaves a truncated file behind.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace heavelab::cli {

class AtomicFile {
public:
    // Opens the temporary file; throws CliError(kIo) naming the target path.
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();  // removes the temporary file unless commit() succeeded
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return out_; }
    // Flushes, closes and renames onto the target; throws CliError(kIo) naming the path.
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path temp_;
    std::ofstream out_;
    bool committed_ = false;
};

// Whole-content convenience.
void writeFileAtomically(const std::filesystem::path& target, const std::string& content);

}  // namespace heavelab::cli
