// Peak statistics of a sampled record: its crests (the largest value between two successive
// up-crossings of the record's mean, one per cycle), their empirical exceedance curve and the
// most probable maximum over a stated duration under the narrow-band Gaussian assumption:
//   crest amplitudes a = crest - mean are Rayleigh, P(a > x) = exp(-x^2 / (2 sigma^2)), with
//   sigma the record's standard deviation; in a duration D there are N = D / T_z crests, T_z the
//   mean up-crossing period of the record (its length / its up-crossings), and the mode of the
//   largest of N independent Rayleigh crests is
//   MPM = mean + sigma sqrt(2 ln N).
// A Gaussian record is symmetric about its mean: the most probable minimum is
//   mean - sigma sqrt(2 ln N).
// Units are the record's. The assumption fails for a non-Gaussian, broad-band or clipped record
// (docs/model.md, section "Spectra and peak statistics").
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace heavelab {

struct PeakStatistics {
    double mean = 0;
    double std = 0;               // population standard deviation sigma
    double upcrossingPeriod = 0;  // T_z, s; NaN without an up-crossing
    double duration = 0;          // record length n dt, s
    double observedMax = 0;       // largest sample
    double observedMin = 0;       // smallest sample
    std::vector<double> crests;   // amplitudes above the mean, largest first
};

// Throws std::invalid_argument when the record has fewer than two samples or dt is not positive.
PeakStatistics peakStatistics(std::span<const double> y, double dt);

// Rayleigh exceedance probability of a crest amplitude x for standard deviation sigma.
double rayleighExceedance(double x, double sigma);

// mean + sigma sqrt(2 ln N), N = duration / T_z; NaN when N < 1 or T_z is unknown.
double mostProbableMaximum(const PeakStatistics& s, double duration);
// mean - sigma sqrt(2 ln N), likewise.
double mostProbableMinimum(const PeakStatistics& s, double duration);

// One point of the exceedance curve: the i-th largest crest amplitude (i = 1 ..) with its
// empirical exceedance probability i / (n + 1) and the Rayleigh one.
struct ExceedancePoint {
    double amplitude;
    double empirical;
    double rayleigh;
};
std::vector<ExceedancePoint> exceedanceCurve(const PeakStatistics& s);

}  // namespace heavelab
