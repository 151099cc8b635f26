// Shard blocks of a case list; the arithmetic is in shard.h.
#include "model/study/shard.h"

#include <algorithm>
#include <stdexcept>

#include "model/util/text_limits.h"
#include "model/study/text_parse.h"

namespace heavelab::study {

Shard parseShard(const std::string& text, const std::string& field) {
    const auto parts = detail::split(text, '/');
    const auto i = parts.size() == 2 ? detail::parseWholeLong(parts[0]) : std::nullopt;
    const auto n = parts.size() == 2 ? detail::parseWholeLong(parts[1]) : std::nullopt;
    if (!i || !n || *n < 1 || *i < 1 || *i > *n)
        throw std::invalid_argument(field + " '" + shortenForMessage(text, kMessageFieldChars) +
                                    "': expected i/N with 1 <= i <= N (whole numbers)");
    return {*i, *n};
}

CaseRange shardRange(std::size_t total, Shard shard) {
    // floor(total * i / N) in 128 bits: exact for every valid i/N (total * i overflows 64 bits
    // for large i)
    __extension__ typedef unsigned __int128 Wide;  // GCC and Clang; __extension__: -Wpedantic
    const auto i = static_cast<Wide>(shard.index);
    const auto n = static_cast<Wide>(shard.count);
    const auto t = static_cast<Wide>(total);
    return {static_cast<std::size_t>(t * (i - 1) / n), static_cast<std::size_t>(t * i / n)};
}

std::string shardText(Shard shard) {
    return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

long shardCountFor(std::size_t total, std::size_t casesPerShard, const std::string& field) {
    if (casesPerShard == 0)
        throw std::invalid_argument(field + " 0: the cases per shard must be at least 1");
    return static_cast<long>(std::max<std::size_t>(1, (total + casesPerShard - 1) / casesPerShard));
}

}  // namespace heavelab::study
