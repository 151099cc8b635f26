// The one way HeaveLab writes an output file (CLI --csv/--metrics/--out/--save-scenario,
// scenario saving, later the GUI's exports). Qt-free.
//
//   * regular file or new path: written to a hidden temporary file in the same directory and
//     renamed over the target on commit(), so the target is never half-written and a failed or
//     interrupted run leaves the old content;
//   * symbolic link: followed; the link stays and its final target gets the data (atomically,
//     by the rule above);
//   * character/block device, FIFO, socket: written directly (renaming over /dev/null or a FIFO
//     would replace it with a regular file);
//   * "-": standard output.
//
// Live temporary files are kept in a small async-signal-safe registry so an interrupt handler
// can remove them (removeLiveTempFiles); the CLI installs one for SIGINT/SIGTERM.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace heavelab {

// An output could not be opened, written or committed; the message names the path and the
// system's reason ("No space left on device", "Read-only file system", ...).
class OutputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class OutputFile {
  public:
    // Opens the output (temporary file, device or stdout); throws OutputError.
    explicit OutputFile(std::filesystem::path target);
    ~OutputFile();  // discards the temporary file unless commit() succeeded
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream();
    // Flushes and checks the stream; for a temporary file closes it and renames it over the
    // target. Throws OutputError (the target is then unchanged).
    void commit();

    const std::filesystem::path& target() const { return target_; }
    bool isStdout() const { return mode_ == Mode::kStdout; }

    class FdBuffer;  // a stream buffer over a file descriptor that keeps the first write error

  private:
    enum class Mode { kStdout, kDirect, kAtomic };
    void open(const std::filesystem::path& p);
    std::filesystem::path target_;    // as given
    std::filesystem::path resolved_;  // symlinks followed
    std::filesystem::path temp_;
    std::unique_ptr<FdBuffer> buffer_;
    std::unique_ptr<std::ostream> file_;
    Mode mode_ = Mode::kAtomic;
    int slot_ = -1;  // temp registry slot
    bool committed_ = false;
};

// Whole content in one go (OutputFile + commit).
void writeFileAtomically(const std::filesystem::path& target, std::string_view data);

// The file an output path finally names: symlinks followed (also dangling ones), made absolute
// and lexically normal. "-" stays "-". Used to refuse an output that names an input or another
// output.
std::filesystem::path resolveOutputPath(const std::filesystem::path& target);
// True when a and b (inputs or outputs) name the same file: the same resolved path, or the same
// existing file (hard links, bind mounts). "-" equals only "-".
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// Unlinks every temporary file an OutputFile currently holds. Async-signal-safe: call it from a
// SIGINT/SIGTERM handler, then _exit.
void removeLiveTempFiles() noexcept;
// Number of live temporary files (tests).
int liveTempFileCount() noexcept;

}  // namespace heavelab
