// libFuzzer target: the scenario parser. Any input either is refused with std::invalid_argument
// (never a crash, hang, leak or sanitizer report) or parses to a scenario whose saved text reads
// back to an equal scenario and saves to the same text (the round trip of scenario.h).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "model/io/scenario.h"

namespace {
[[noreturn]] void mismatch(const char* what) {
    std::fprintf(stderr, "fuzz_scenario: round trip mismatch: %s\n", what);
    std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    heavelab::Scenario sc;
    try {
        sc = heavelab::parseScenario(text, "fuzz.json");
    } catch (const std::invalid_argument&) {
        return 0;  // refused: fine
    }
    const std::string saved = heavelab::scenarioToJson(sc);
    heavelab::Scenario again;
    try {
        again = heavelab::parseScenario(saved, "saved.json");
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "fuzz_scenario: saved text refused: %s\n", e.what());
        std::abort();
    }
    if (!(again.params == sc.params)) mismatch("params");
    if (again.id != sc.id || again.title != sc.title || again.description != sc.description)
        mismatch("metadata");
    if (heavelab::scenarioToJson(again) != saved) mismatch("saved text");
    return 0;
}
