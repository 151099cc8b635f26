// Study CSV identity lines and rows; the format is in study_file.h.
#include "model/study/study_file.h"

#include <cstdint>
#include <cstdio>

#include "model/util/text_limits.h"

namespace heavelab::study {

std::string fnv1a64Hex(const std::string& text) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char ch : text) {
        h ^= ch;
        h *= 0x100000001b3ULL;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string csvQuote(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string csvField(const std::string& text) {
    return text.find_first_of(",\"\n\r") == std::string::npos ? text : csvQuote(text);
}

std::string shardLine(Shard shard, CaseRange range, std::size_t total) {
    return "# shard: " + shardText(shard) + ", cases [" + std::to_string(range.begin) + ", " +
           std::to_string(range.end) + ") of " + std::to_string(total) + "\n";
}

std::string operabilityCsvHeader(const OperabilityStudy& s, Shard shard, CaseRange range) {
    const std::string def = s.definitionLine();
    std::string h = std::string(kOperabilityMagic) + "\n";
    h += "# study: " + fnv1a64Hex(def) + "\n";
    h += "# definition: " + def + "\n";
    h += "# criterion: " + s.criterion.text() + "\n";
    h += shardLine(shard, range, s.caseCount());
    h += "case,hs_m,tp_s,seed";
    for (const auto& m : s.metricColumns()) h += "," + m;
    h += ",error\n";
    return h;
}

std::string sweepIdentityHeader(const Sweep& s, Shard shard, CaseRange range) {
    const std::string def = s.definitionLine();
    std::string h = std::string(kSweepMagic) + "\n";
    h += "# study: " + fnv1a64Hex(def) + "\n";
    h += "# definition: " + def + "\n";
    h += shardLine(shard, range, s.caseCount());
    return h;
}

std::string sweepColumnLine(const Sweep& s) {
    std::string h = "case";
    for (const auto& a : s.axes) h.append(",").append(a.spec->key);
    for (const auto& n : s.metricColumns()) h.append(",").append(csvField(n));
    return h + ",status\n";
}

std::string sweepCsvRow(const Sweep& s, const SweepCaseResult& r) {
    std::string row = std::to_string(r.index);
    for (const auto& v : r.valueTexts) row.append(",").append(csvField(v));
    for (const auto& n : s.metricColumns()) {
        row += ',';
        for (const auto& [name, value] : r.result.metrics)
            if (name == n) {
                row += formatValue(value);
                break;
            }
    }
    row.append(",").append(r.result.ok() ? std::string("ok")
                                         : csvQuote(shortenForMessage(r.result.error)));
    return row + "\n";
}

std::string operabilityCsvRow(const OperabilityStudy& s, const OperabilityCaseResult& r) {
    std::string row = std::to_string(r.c.index) + "," + formatValue(r.c.hs) + "," +
                      formatValue(r.c.tp) + "," + std::to_string(r.c.seed);
    for (const auto& name : s.metricColumns()) {
        row += ",";
        for (const auto& [n, v] : r.result.metrics)
            if (n == name) row += formatValue(v);
    }
    row.append(",").append(csvField(r.result.error));
    return row + "\n";
}

}  // namespace heavelab::study
