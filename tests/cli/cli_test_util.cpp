#include "cli_test_util.h"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace heavelab::cli::test {
namespace {

std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += "'\\''";
        else out += c;
    }
    return out + "'";
}

}  // namespace

const std::string& cliPath() {
    static const std::string path = [] {
        const char* env = std::getenv("HEAVELAB_CLI");
        if (env == nullptr || *env == '\0') return std::string(HEAVELAB_CLI_PATH);
        // a wrong name must not fall back to the uninstrumented build silently
        if (access(env, X_OK) != 0)
            throw std::runtime_error(std::string("HEAVELAB_CLI: not an executable: ") + env);
        return std::string(env);
    }();
    return path;
}

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("heavelab_cli_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

CliResult runCli(const std::vector<std::string>& args, const TempDir& tmp) {
    std::string cmd = shellQuote(cliPath());
    for (const auto& a : args) cmd.append(" ").append(shellQuote(a));
    const auto outPath = tmp.path("stdout.txt");
    const auto errPath = tmp.path("stderr.txt");
    cmd.append(" >").append(shellQuote(outPath.string()));
    cmd.append(" 2>").append(shellQuote(errPath.string()));
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readFile(outPath);
    r.err = readFile(errPath);
    return r;
}

std::string readFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return {};
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeFile(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> cells;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

long countNewlines(const std::string& text) {
    return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

const std::vector<std::string>& specMetricNames(bool withSub) {
    // transcribed from the metric definitions, independently of the model's metrics.cpp
    static const std::vector<std::string> base{
        "bit_mean_kN",     "bit_pp_kN",         "bit_std_kN",     "bit_min_kN",
        "bit_max_kN",      "off_bottom_frac",   "liftoffs",       "bit_hf_rms_kN",
        "rope_mean_kN",    "rope_pp_kN",        "rope_std_kN",    "rope_hf_rms_kN",
        "stroke_pp_m",     "act_force_pp_kN",   "act_force_mean_kN", "bit_disp_pp_mm",
        "comp_disp_pp_mm", "block_disp_pp_mm"};
    static const std::vector<std::string> withSubNames = [] {
        auto v = base;
        v.insert(v.end(), {"sub_z_mean_m", "sub_z_pp_mm"});
        return v;
    }();
    return withSub ? withSubNames : base;
}

}  // namespace heavelab::cli::test
