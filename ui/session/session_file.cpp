#include "ui/session/session_file.h"

#include <nlohmann/json.hpp>

#include <array>
#include <bit>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <sys/stat.h>

#include "model/io/scenario_json.h"
#include "model/physics/signal_table.h"
#include "model/util/output_file.h"

namespace heavelab::ui {
namespace {

using nlohmann::json;
// the reader's type: what the model's checked parser (depth limit, duplicate keys) returns
using Header = scenario_io::Json;

// Who put an event into the run (the values of "event_sources").
constexpr std::array<std::string_view, 3> kEventSources{"scenario", "instructor", "trainee"};

static_assert(std::endian::native == std::endian::little, "session files are written little-endian");
static_assert(sizeof(double) == 8);

std::uint64_t fnv1a64(const char* p, std::size_t n) {
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t i = 0; i < n; ++i) {
        h ^= static_cast<unsigned char>(p[i]);
        h *= 1099511628211ull;
    }
    return h;
}

template <typename T>
void put(std::string& out, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
}

template <typename T>
T get(std::string_view in, std::size_t at) {
    T v{};
    std::memcpy(&v, in.data() + at, sizeof(T));
    return v;
}

[[noreturn]] void refuse(const std::string& source, const std::string& what) {
    throw std::invalid_argument(source + ": " + what);
}

std::string bytesText(std::uint64_t n) { return std::to_string(n) + " bytes"; }

// A required header field of the given JSON type.
const Header& field(const Header& o, const char* key, Header::value_t type, const char* typeName,
                    const std::string& source, const std::string& where = "header") {
    const auto it = o.find(key);
    if (it == o.end()) refuse(source, where + " has no \"" + key + "\"");
    const bool ok = it->type() == type ||
                    (type == Header::value_t::number_float && it->is_number()) ||
                    (type == Header::value_t::number_unsigned && it->is_number_integer() && *it >= 0);
    if (!ok) refuse(source, where + " field \"" + key + "\" must be " + typeName);
    return *it;
}

}  // namespace

std::size_t SessionData::columns() { return kSignalCount; }

bool SessionData::exactRerun() const {
    return std::all_of(edits.begin(), edits.end(), [](const SessionEdit& e) { return e.isSnapshot(); });
}

std::size_t SessionData::snapshotCount() const {
    return static_cast<std::size_t>(std::count_if(edits.begin(), edits.end(), [](const SessionEdit& e) { return e.isSnapshot(); }));
}

std::string sessionToBytes(const SessionData& s) {
    if (s.samples.size() != static_cast<std::size_t>(s.rows) * SessionData::columns())
        throw std::invalid_argument("session: the record has " + std::to_string(s.samples.size()) +
                                    " values, rows x columns = " + std::to_string(s.rows * static_cast<long>(SessionData::columns())));
    if (s.eventSources.size() != s.scenario.events.size())
        throw std::invalid_argument("session: one source per event is needed");
    json h;
    h["format"] = "heavelab-session";
    h["version"] = kSessionFormatVersion;
    h["scenario"] = json::parse(scenarioToJson(s.scenario));
    h["event_sources"] = s.eventSources;
    json actions = json::array();
    for (const SessionAction& a : s.actions)
        actions.push_back({{"t", a.t}, {"key", a.key}, {"value", a.value}, {"label", a.label}});
    h["actions"] = actions;
    json edits = json::array();
    for (const SessionEdit& e : s.edits) edits.push_back({{"t", e.t}, {"keys", e.keys}});
    h["edits"] = edits;
    json backtracks = json::array();
    for (const SessionBacktrack& b : s.backtracks) backtracks.push_back({{"t", b.t}, {"from", b.from}});
    h["backtracks"] = backtracks;
    h["score"] = s.scoreJson.empty() ? json(nullptr) : json::parse(s.scoreJson);
    h["trainee"] = s.trainee;
    h["instructor"] = s.instructor;
    json cols = json::array();
    for (const SignalSpec& sp : signalTable()) cols.push_back(std::string(sp.key));
    h["record"] = {{"dt", s.dt}, {"rows", s.rows}, {"columns", cols}, {"encoding", "float64le"}};
    const std::string header = h.dump(1);

    std::string out;
    const std::size_t dataBytes = s.samples.size() * sizeof(double);
    out.reserve(kSessionPreambleBytes + header.size() + dataBytes + 8);
    out.append(kSessionMagic);
    put<std::uint32_t>(out, kSessionFormatVersion);
    put<std::uint32_t>(out, 0);
    put<std::uint64_t>(out, header.size());
    out.append(header);
    out.append(reinterpret_cast<const char*>(s.samples.data()), dataBytes);
    // version 2: the checksum covers the header and the record
    put<std::uint64_t>(out, fnv1a64(out.data() + kSessionPreambleBytes, header.size() + dataBytes));
    return out;
}

SessionData sessionFromBytes(std::string_view in, const std::string& src) {
    if (in.size() < kSessionPreambleBytes)
        refuse(src, "truncated: " + bytesText(in.size()) + ", a session file starts with " +
                        bytesText(kSessionPreambleBytes));
    if (in.substr(0, kSessionMagic.size()) != kSessionMagic)
        refuse(src, "not a HeaveLab session file (it does not start with \"HEAVELAB-SESSION\")");
    const auto version = get<std::uint32_t>(in, 16);
    if (version == 0 || version > kSessionFormatVersion)
        refuse(src, "session format version " + std::to_string(version) + " is not supported (this program reads 1 to " +
                        std::to_string(kSessionFormatVersion) + ")");
    const auto headerBytes = get<std::uint64_t>(in, 24);
    if (headerBytes > kMaxSessionHeaderBytes)
        refuse(src, "header length " + bytesText(headerBytes) + " exceeds the limit of " + bytesText(kMaxSessionHeaderBytes));
    if (headerBytes > in.size() - kSessionPreambleBytes)
        refuse(src, "truncated: the header needs " + bytesText(headerBytes) + ", the file has " +
                        bytesText(in.size() - kSessionPreambleBytes) + " after the preamble");
    // the model's checked parser: nesting bounded (a dump of a deep header would overflow the
    // stack), a repeated key refused (nlohmann-json would keep the last one silently)
    const Header h = scenario_io::parseChecked(in.substr(kSessionPreambleBytes, headerBytes),
                                               src + ": header is not valid JSON");
    if (!h.is_object()) refuse(src, "header must be a JSON object");
    if (field(h, "format", Header::value_t::string, "a string", src) != "heavelab-session")
        refuse(src, "header field \"format\" must be \"heavelab-session\"");

    SessionData s;
    try {
        s.scenario = parseScenario(field(h, "scenario", Header::value_t::object, "an object", src).dump(), src + " scenario");
    } catch (const std::invalid_argument& e) {
        refuse(src, std::string("bad scenario: ") + e.what());
    }
    for (const Header& v : field(h, "event_sources", Header::value_t::array, "an array", src)) {
        if (!v.is_string() || std::find(kEventSources.begin(), kEventSources.end(), v.get<std::string>()) == kEventSources.end())
            refuse(src, "header field \"event_sources\" holds " + scenario_io::valueText(v) +
                            "; allowed: \"scenario\", \"instructor\", \"trainee\"");
        s.eventSources.push_back(v.get<std::string>());
    }
    if (s.eventSources.size() != s.scenario.events.size())
        refuse(src, "\"event_sources\" has " + std::to_string(s.eventSources.size()) + " entries for " +
                        std::to_string(s.scenario.events.size()) + " events");
    for (const Header& a : field(h, "actions", Header::value_t::array, "an array", src)) {
        if (!a.is_object()) refuse(src, "each action must be an object");
        SessionAction act;
        act.t = field(a, "t", Header::value_t::number_float, "a number", src, "action").get<double>();
        act.key = field(a, "key", Header::value_t::string, "a string", src, "action").get<std::string>();
        act.value = field(a, "value", Header::value_t::number_float, "a number", src, "action").get<double>();
        act.label = field(a, "label", Header::value_t::string, "a string", src, "action").get<std::string>();
        if (findParam(act.key) == nullptr) refuse(src, "action key \"" + act.key + "\" is not a parameter");
        s.actions.push_back(std::move(act));
    }
    for (const Header& e : field(h, "edits", Header::value_t::array, "an array", src)) {
        if (!e.is_object()) refuse(src, "each edit must be an object");
        SessionEdit ed;
        ed.t = field(e, "t", Header::value_t::number_float, "a number", src, "edit").get<double>();
        for (const Header& k : field(e, "keys", Header::value_t::array, "an array", src, "edit")) {
            if (!k.is_string()) refuse(src, "edit keys must be strings");
            ed.keys.push_back(k.get<std::string>());
        }
        s.edits.push_back(std::move(ed));
    }
    // optional: files written before backtracks were recorded have none
    if (h.contains("backtracks"))
        for (const Header& b : field(h, "backtracks", Header::value_t::array, "an array", src)) {
            if (!b.is_object()) refuse(src, "each backtrack must be an object");
            SessionBacktrack bt;
            bt.t = field(b, "t", Header::value_t::number_float, "a number", src, "backtrack").get<double>();
            bt.from = field(b, "from", Header::value_t::number_float, "a number", src, "backtrack").get<double>();
            if (!(bt.t >= 0 && bt.t <= bt.from))
                refuse(src, "backtrack to t = " + formatValue(bt.t) + " s from " + formatValue(bt.from) +
                                " s: t must be at least 0 and at most \"from\"");
            s.backtracks.push_back(bt);
        }
    if (const auto it = h.find("score"); it != h.end() && !it->is_null()) {
        if (!it->is_object()) refuse(src, "header field \"score\" must be an object or null");
        s.scoreJson = it->dump();
    }
    // who: optional, so that sessions recorded without names still load
    for (auto [key, out] : {std::pair{"trainee", &s.trainee}, std::pair{"instructor", &s.instructor}})
        if (h.contains(key)) *out = field(h, key, Header::value_t::string, "a string", src).get<std::string>();
    const Header& rec = field(h, "record", Header::value_t::object, "an object", src);
    s.dt = field(rec, "dt", Header::value_t::number_float, "a number", src, "record").get<double>();
    if (!(s.dt == s.scenario.params[P::dt_out]))
        refuse(src, "record dt " + formatValue(s.dt) + " s differs from the scenario's dt_out " +
                        formatValue(s.scenario.params[P::dt_out]) + " s");
    const std::uint64_t rows = field(rec, "rows", Header::value_t::number_unsigned, "a non-negative integer", src, "record")
                                   .get<std::uint64_t>();
    if (field(rec, "encoding", Header::value_t::string, "a string", src, "record") != "float64le")
        refuse(src, "record encoding must be \"float64le\"");
    const Header& cols = field(rec, "columns", Header::value_t::array, "an array", src, "record");
    if (cols.size() != kSignalCount)
        refuse(src, "record has " + std::to_string(cols.size()) + " columns, this program's signal table has " +
                        std::to_string(kSignalCount));
    for (std::size_t i = 0; i < kSignalCount; ++i)
        if (!cols[i].is_string() || cols[i].get<std::string>() != signalTable()[i].key)
            refuse(src, "record column " + std::to_string(i + 1) + " is " + cols[i].dump() + ", expected \"" +
                            std::string(signalTable()[i].key) + "\"");

    const std::size_t at = kSessionPreambleBytes + headerBytes;
    const std::uint64_t have = in.size() - at;
    if (rows > (kMaxSessionRecordBytes / 8) / kSignalCount)
        refuse(src, "record of " + std::to_string(rows) + " rows exceeds the limit of " + bytesText(kMaxSessionRecordBytes));
    const std::uint64_t need = rows * kSignalCount * 8 + 8;
    if (have < need)
        refuse(src, "truncated: the record of " + std::to_string(rows) + " rows needs " + bytesText(need) +
                        " (with its checksum), the file has " + bytesText(have));
    if (have > need) refuse(src, bytesText(have - need) + " of unexpected data after the record");
    const std::size_t dataBytes = static_cast<std::size_t>(need - 8);
    // version 1 covered the record only; version 2 the header too
    const std::size_t sumFrom = version == 1 ? at : kSessionPreambleBytes;
    if (get<std::uint64_t>(in, at + dataBytes) != fnv1a64(in.data() + sumFrom, at + dataBytes - sumFrom))
        refuse(src, std::string(version == 1 ? "record" : "header or record") + " checksum mismatch: the file is damaged");
    s.rows = static_cast<long>(rows);
    s.samples.resize(static_cast<std::size_t>(rows) * kSignalCount);
    std::memcpy(s.samples.data(), in.data() + at, dataBytes);
    return s;
}

void saveSessionFile(const SessionData& s, const std::filesystem::path& path) {
    writeFileAtomically(path, sessionToBytes(s));
}

SessionData loadSessionFile(const std::filesystem::path& path) {
    const std::string src = path.filename().string();
    // stat first: opening a FIFO would wait for a writer, and a device has no size
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) refuse(src, std::string("cannot be opened for reading: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) refuse(src, "is a directory, not a session file");
    if (!S_ISREG(st.st_mode)) refuse(src, "is not a regular file (a device, FIFO or socket), not a session file");
    std::ifstream f(path, std::ios::binary);
    if (!f) refuse(src, "cannot be opened for reading");
    f.seekg(0, std::ios::end);
    const std::streamoff end = f.tellg();
    if (end < 0) refuse(src, "cannot be read to its end (not a session file)");
    const auto size = static_cast<std::uint64_t>(end);
    if (size > kMaxSessionHeaderBytes + kMaxSessionRecordBytes + kSessionPreambleBytes + 8)
        refuse(src, "file of " + bytesText(size) + " exceeds the session size limit");
    f.seekg(0);
    std::string bytes(static_cast<std::size_t>(size), '\0');
    f.read(bytes.data(), static_cast<std::streamsize>(size));
    if (!f) refuse(src, "read error");
    return sessionFromBytes(bytes, src);
}

}  // namespace heavelab::ui
