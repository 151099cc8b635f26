// `heavelab-cli run --psd SIGNAL --psd-out FILE [--psd-resolution HZ]` and `--peaks FILE
// [--peaks-duration S]`: the spectrum of one output signal and the peak statistics of the bit
// load and the rope load, both over the run's metric window (model/analysis/psd.h,
// peak_statistics.h). The PSD CSV is `f_Hz,psd_<unit>2_per_Hz` in the signal's SI unit; the
// peaks JSON is in kN, as the metrics.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cli_common.h"
#include "model/analysis/metrics.h"
#include "model/physics/params.h"
#include "model/physics/signal_table.h"

namespace heavelab::cli {

struct SpectraOptions {
    std::string psdSignal;
    std::string psdFile;
    double psdResolution = 0;  // Hz; 0 = the default segment (record / 4)
    std::string peaksFile;
    double peaksDuration = 10800;  // s: the sea state's three hours
};

void addSpectraOptions(CLI::App& sub, SpectraOptions& o);

// The output files, for checkDistinctPaths.
std::vector<NamedPath> spectraPaths(const SpectraOptions& o);

// Keeps the signals it needs over the metric window; nothing when neither output is asked for.
class SpectraRecorder : public SampleSink {
public:
    // Throws CliError(kBadInput) for an unknown signal (naming the known ones) and opens the
    // outputs, so a bad path fails before the run.
    SpectraRecorder(const SpectraOptions& o, const Params& p);
    ~SpectraRecorder() override;
    bool active() const { return psdSignal_ != nullptr || peaks_ != nullptr; }
    void onSample(const Sample& s) override;
    // Computes and commits the outputs; the PSD's description to stderr unless quiet.
    void finish(bool quiet);

private:
    SpectraOptions o_;
    MetricWindow window_;
    double dt_;
    const SignalSpec* psdSignal_ = nullptr;
    std::vector<double> psd_, bit_, rope_;
    std::unique_ptr<OutputFile> psdOut_, peaks_;
};

}  // namespace heavelab::cli
