#include "spectra_output.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "model/analysis/peak_statistics.h"
#include "model/analysis/psd.h"
#include "model/util/text_limits.h"

namespace heavelab::cli {
namespace {

constexpr double kKilo = 1e-3;  // N -> kN, as the metrics

std::string knownSignals() {
    std::string s;
    for (const SignalSpec& spec : signalTable())
        s += (s.empty() ? "" : ", ") + std::string(spec.key);
    return s;
}

// NaN (an MPM over less than one crest) as JSON null, as the metrics write it
nlohmann::ordered_json number(double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr;
}

nlohmann::ordered_json peaksJson(const std::vector<double>& y, double dt, double duration) {
    const PeakStatistics s = peakStatistics(y, dt);
    nlohmann::ordered_json j;
    j["mean_kN"] = s.mean * kKilo;
    j["std_kN"] = s.std * kKilo;
    j["upcrossing_period_s"] = number(s.upcrossingPeriod);
    j["crests"] = s.crests.size();
    j["observed_max_kN"] = s.observedMax * kKilo;
    j["mpm_kN"] = number(mostProbableMaximum(s, duration) * kKilo);
    j["observed_min_kN"] = s.observedMin * kKilo;
    j["most_probable_min_kN"] = number(mostProbableMinimum(s, duration) * kKilo);
    auto curve = nlohmann::ordered_json::array();
    for (const ExceedancePoint& e : exceedanceCurve(s))
        curve.push_back({{"crest_kN", e.amplitude * kKilo},
                         {"empirical", e.empirical},
                         {"rayleigh", e.rayleigh}});
    j["exceedance"] = std::move(curve);
    return j;
}

}  // namespace

void addSpectraOptions(CLI::App& sub, SpectraOptions& o) {
    auto* psd =
        sub.add_option("--psd", o.psdSignal,
                       "Welch PSD (Hann window, 50 % overlap) of this output signal over the "
                       "metric window (keys: heavelab-cli signals)")
            ->type_name("SIGNAL");
    auto* out = sub.add_option("--psd-out", o.psdFile,
                               "Write the PSD as CSV f_Hz,psd_<unit>2_per_Hz (SI unit; - = stdout)")
                    ->type_name("FILE");
    sub.add_option("--psd-resolution", o.psdResolution,
                   "PSD frequency resolution in Hz (segments of the next power of two samples; "
                   "default: segments of about a quarter of the metric window)")
        ->type_name("HZ")
        ->check(CLI::PositiveNumber)
        ->needs(psd);
    psd->needs(out);
    out->needs(psd);
    sub.add_option(
           "--peaks", o.peaksFile,
           "Write the peak statistics of bit load and rope load over the metric window as "
           "JSON: crest exceedance curve vs Rayleigh, most probable maximum and minimum (kN)")
        ->type_name("FILE");
    sub.add_option("--peaks-duration", o.peaksDuration,
                   "Duration of the most probable maximum in s (default 10800: three hours)")
        ->type_name("S")
        ->check(CLI::Range(1.0, 1e9));
}

std::vector<NamedPath> spectraPaths(const SpectraOptions& o) {
    return {{"--psd-out", o.psdFile, true}, {"--peaks", o.peaksFile, true}};
}

SpectraRecorder::SpectraRecorder(const SpectraOptions& o, const Params& p)
    : o_(o), window_(metricWindow(p)), dt_(p[P::dt_out]) {
    if (!o.psdSignal.empty()) {
        psdSignal_ = findSignal(o.psdSignal);
        if (psdSignal_ == nullptr)
            throw CliError(ExitCode::kBadInput,
                           "--psd: unknown signal '" +
                               shortenForMessage(o.psdSignal, kMessageFieldChars) +
                               "' (known: " + knownSignals() + ")");
        if (o.psdResolution > 0) {
            const std::size_t l = segmentLengthForResolution(o.psdResolution, dt_);
            const auto n = static_cast<std::size_t>(std::max(0L, window_.k1 - window_.k0));
            if (l > n) {
                std::size_t longest = 8;  // the longest power-of-two segment the window holds
                while (2 * longest <= n) longest *= 2;
                throw CliError(
                    ExitCode::kBadInput,
                    "--psd-resolution " + formatNumber(o.psdResolution) + " Hz needs " +
                        std::to_string(l) + " samples, the metric window has " + std::to_string(n) +
                        " (allowed >= " + formatNumber(1.0 / (static_cast<double>(longest) * dt_)) +
                        " Hz)");
            }
        }
    }
    // refused before the run: a window this short has no spectrum or statistics to give
    const long samples = window_.k1 - window_.k0;
    if (psdSignal_ != nullptr && samples < 8)
        throw CliError(ExitCode::kBadInput,
                       "--psd: the metric window holds " + std::to_string(std::max(0L, samples)) +
                           " samples, a spectrum needs at least 8 (t_win0, t_end, dt_out)");
    if (!o.peaksFile.empty() && samples < 2)
        throw CliError(ExitCode::kBadInput,
                       "--peaks: the metric window holds " + std::to_string(std::max(0L, samples)) +
                           " samples, peak statistics need at least 2 (t_win0, t_end, dt_out)");
    psdOut_ = openOutput(o.psdFile);
    peaks_ = openOutput(o.peaksFile);
}

SpectraRecorder::~SpectraRecorder() = default;

void SpectraRecorder::onSample(const Sample& s) {
    const long k = std::lround(s.t / dt_);
    if (k < window_.k0 || k >= window_.k1) return;
    if (psdSignal_ != nullptr) psd_.push_back(psdSignal_->read(s));
    if (peaks_) {
        bit_.push_back(s.s.bitLoad);
        rope_.push_back(s.s.ropeLoad);
    }
}

void SpectraRecorder::finish(bool quiet) {
    if (psdOut_) {
        PsdSettings settings;
        if (o_.psdResolution > 0)
            settings.segmentLength = segmentLengthForResolution(o_.psdResolution, dt_);
        Psd psd;
        try {
            psd = welchPsd(psd_, dt_, settings);
        } catch (const std::invalid_argument& e) {
            throw CliError(ExitCode::kBadInput,
                           std::string("--psd ") + std::string(psdSignal_->key) + ": " + e.what());
        }
        std::ostream& out = psdOut_->stream();
        out << "f_Hz,psd_" << psdUnitToken(psdSignal_->unit) << "_per_Hz\n";
        for (std::size_t k = 0; k < psd.f.size(); ++k)
            out << formatNumber(psd.f[k]) << ',' << formatNumber(psd.density[k]) << '\n';
        commitOutput(*psdOut_);
        if (!quiet)
            std::fprintf(stderr, "%s: %s\n", std::string(psdSignal_->key).c_str(),
                         describePsd(psd).c_str());
    }
    if (peaks_) {
        nlohmann::ordered_json j;
        j["method"] =
            "crests between mean up-crossings; Rayleigh crests of a narrow-band Gaussian record: "
            "MPM = mean + std sqrt(2 ln N), N = duration / upcrossing period";
        j["duration_s"] = o_.peaksDuration;
        j["record_s"] = static_cast<double>(bit_.size()) * dt_;
        j["bit_load"] = peaksJson(bit_, dt_, o_.peaksDuration);
        j["rope_load"] = peaksJson(rope_, dt_, o_.peaksDuration);
        peaks_->stream() << j.dump(2) << '\n';
        commitOutput(*peaks_);
    }
}

}  // namespace heavelab::cli
