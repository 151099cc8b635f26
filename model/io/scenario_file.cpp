// Scenario files on disk (scenario.h): a bounded read (a scenario is a few kB; /dev/zero or a
// huge file is refused without eating the memory) and an atomic write (OutputFile).
#include "model/io/scenario.h"

#include <fstream>
#include <stdexcept>
#include <system_error>

#include "model/util/output_file.h"
#include "model/util/text_limits.h"

namespace heavelab {

Scenario loadScenarioFile(const std::filesystem::path& path) {
    const std::string name = shortenForMessage(path.string());
    if (path.empty()) throw std::invalid_argument("scenario file: empty file name");
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw std::invalid_argument(name + ": is a directory, not a scenario file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(name + ": cannot open the scenario file");
    // bounded read: /dev/zero or a huge file must not eat the memory
    std::string text(kMaxScenarioBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxScenarioBytes)
        throw std::invalid_argument(name + ": larger than " +
                                    std::to_string(kMaxScenarioBytes / (1024 * 1024)) +
                                    " MiB, not a scenario file (they are a few kB)");
    if (in.bad()) throw std::invalid_argument(name + ": read error");
    Scenario sc = parseScenario(text, path.string(), path.parent_path());
    checkScenarioScoring(sc, path.string());
    if (sc.id.empty()) sc.id = path.stem().string();
    return sc;
}

void saveScenarioFile(const Scenario& sc, const std::filesystem::path& path) {
    writeFileAtomically(path, scenarioToJson(sc));  // OutputError is a std::runtime_error
}

}  // namespace heavelab
