// Runs the built heavelab-cli in a shell and captures exit code, stdout and stderr.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace heavelab::cli::test {

struct CliResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// A fresh directory per test, removed at destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::filesystem::path path(const std::string& name) const { return dir_ / name; }
    const std::filesystem::path& dir() const { return dir_; }
private:
    std::filesystem::path dir_;
};

// The heavelab-cli under test: $HEAVELAB_CLI when set (tools/sanitizers.sh names the
// instrumented build's), else the one built beside these tests.
const std::string& cliPath();

// args are shell-quoted; stdout and stderr go to files in tmp.
CliResult runCli(const std::vector<std::string>& args, const TempDir& tmp);

std::string readFile(const std::filesystem::path& p);
void writeFile(const std::filesystem::path& p, const std::string& text);
std::vector<std::string> splitLines(const std::string& text);
std::vector<std::string> splitCsv(const std::string& line);  // no quoted commas expected
long countNewlines(const std::string& text);

// The metric names in order (the sub-only ones last).
const std::vector<std::string>& specMetricNames(bool withSub);

}  // namespace heavelab::cli::test
