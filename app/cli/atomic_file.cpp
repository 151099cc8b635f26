#include "atomic_file.h"

#include <cerrno>
#include <cstring>
#include <random>
#include <system_error>

#include "cli_common.h"

namespace heavelab::cli {
namespace {

std::string describe(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

std::filesystem::path tempPathFor(const std::filesystem::path& target) {
    // same directory, so the rename stays within one file system and is atomic
    std::random_device rd;
    const auto tag = std::to_string(rd() % 1000000u);
    return target.parent_path() / ("." + target.filename().string() + ".tmp" + tag);
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    if (target_.empty() || target_.filename().empty())
        throw CliError(ExitCode::kIo, "cannot write " + describe(target_) + ": not a file name");
    std::error_code ec;
    if (std::filesystem::is_directory(target_, ec))
        throw CliError(ExitCode::kIo, "cannot write " + describe(target_) + ": is a directory");
    temp_ = tempPathFor(target_);
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_)
        throw CliError(ExitCode::kIo,
                       "cannot write " + describe(target_) + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);  // best effort: nothing useful to do on failure
}

void AtomicFile::commit() {
    out_.flush();
    const bool ok = out_.good();
    out_.close();
    if (!ok || out_.fail())
        throw CliError(ExitCode::kIo, "error writing " + describe(target_) +
                                          (errno != 0 ? std::string(": ") + std::strerror(errno)
                                                      : std::string()));
    std::error_code ec;
    std::filesystem::rename(temp_, target_, ec);
    if (ec)
        throw CliError(ExitCode::kIo, "cannot write " + describe(target_) + ": " + ec.message());
    committed_ = true;
}

void writeFileAtomically(const std::filesystem::path& target, const std::string& content) {
    AtomicFile file(target);
    file.stream() << content;
    file.commit();
}

}  // namespace heavelab::cli
