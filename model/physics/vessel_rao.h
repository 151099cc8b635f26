// Vessel heave RAO: the complex transfer function H(omega) from wave elevation at the vessel's
// origin to its heave at the drill floor (docs/model.md, section "The vessel").
//   heave of a wave component a sin(omega t + phi) = |H(omega)| a sin(omega t + phi + arg H(omega))
// Read from a CSV table (period_s, frequency_hz or frequency_rad_s; amplitude_m_per_m;
// phase_deg, a phase lead), sorted by omega; between rows the amplitude and the unwrapped phase
// are interpolated linearly in omega; outside the table the nearest end row is held.
// The built-in vessels are tables shipped in resources/vessels/ and read by the same reader.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace heavelab {

struct VesselRao {
    std::vector<double> omega;  // rad/s, strictly increasing
    std::vector<double> amp;    // m/m
    std::vector<double> phase;  // rad, unwrapped (neighbouring rows differ by at most pi)
    bool operator==(const VesselRao&) const = default;
};

struct RaoValue {
    double amp = 1;    // m/m
    double phase = 0;  // rad
};

inline constexpr std::size_t kMaxRaoFileBytes = 4 * 1024 * 1024;

// Throws std::invalid_argument naming the source and the line: a header other than
// period_s | frequency_hz | frequency_rad_s, amplitude_m_per_m, phase_deg; fewer than 3 rows;
// a period or frequency <= 0; a negative amplitude; two rows at the same frequency.
VesselRao parseVesselRao(std::string_view text, const std::string& source);
VesselRao loadVesselRao(const std::filesystem::path& path);
// The shipped tables by vessel name ("semisub", "drillship"); throws for other names.
const VesselRao& builtInVessel(std::string_view name);

// H at omega (rad/s): amplitude and unwrapped phase interpolated, the end rows held outside.
RaoValue raoAt(const VesselRao& rao, double omega);

}  // namespace heavelab
