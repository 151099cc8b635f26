// A saved session's bytes with another header, for tests of old and damaged files: the
// preamble's length follows the new header, the record is kept, and the checksum (FNV-1a 64
// over header and record, the format's, session_file.h) is computed for the new header.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <string>

#include "ui/session/session_file.h"

namespace heavelab::ui::test {

// The header's JSON as it is in bytes.
inline nlohmann::json sessionHeaderOf(const std::string& bytes) {
    std::uint64_t n = 0;
    std::memcpy(&n, bytes.data() + 24, 8);
    return nlohmann::json::parse(bytes.substr(kSessionPreambleBytes, n));
}

inline std::string sessionWithHeader(const std::string& bytes, const nlohmann::json& h) {
    std::uint64_t n = 0;
    std::memcpy(&n, bytes.data() + 24, 8);
    const std::string header = h.dump();
    std::string out = bytes.substr(0, 24);
    const std::uint64_t len = header.size();
    out.append(reinterpret_cast<const char*>(&len), 8);
    out += header + bytes.substr(kSessionPreambleBytes + n);
    std::uint64_t sum = 1469598103934665603ull;  // FNV-1a offset basis
    for (std::size_t i = kSessionPreambleBytes; i + 8 < out.size(); ++i) {
        sum ^= static_cast<unsigned char>(out[i]);
        sum *= 1099511628211ull;
    }
    std::memcpy(out.data() + out.size() - 8, &sum, 8);
    return out;
}

}  // namespace heavelab::ui::test
