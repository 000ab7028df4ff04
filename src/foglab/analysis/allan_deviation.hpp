// Allan deviations from the integrated angle x (analysis/integrated_angle.hpp), N = x.size() angle points,
// cluster size m (tau = m tau0), in the units of the rate (IEEE 952 Annex C; NIST SP 1065 eqs. 11 and 14):
//   overlapping  sigma^2(m)     = sum_{i=0}^{N-2m-1} (x_{i+2m} - 2 x_{i+m} + x_i)^2 / (2 m^2 (N - 2m))
//   modified     Mod sigma^2(m) = sum_{j=0}^{N-3m}  S_j^2 / (2 m^4 (N - 3m + 1)),  S_j = sum_{i=j}^{j+m-1} d_i,
//                                 d_i = x_{i+2m} - 2 x_{i+m} + x_i, S slid along j in O(1) per step
// Each is O(N) per tau and needs x only (one double per sample).
//
// Confidence: sigma_hat^2 edf / sigma^2 is chi-squared with edf degrees of freedom. edf is the Howe-Allan-Barnes
// closed form for the overlapping estimator (NIST SP 1065 table 5) for the noise type at that tau, identified by
// the lag-1 autocorrelation of the cluster averages (Riley & Greenhall 2004; alpha 2 white angle, 0 white rate,
// -1 flicker rate, -2 random-walk rate; with fewer than 100 averages the type of the tau below, and never whiter
// than it):
//   white angle (alpha=2)  (N+1)(N-2m) / (2(N-m))
//   white rate  (alpha=0)  (3(N-1)/(2m) - 2(N-2)/N) 4m^2/(4m^2+5)
//   flicker     (alpha=-1) m=1: 2(N-2)^2/(2.3N-4.9);  m>=2: 5N^2/(4m(N+3m))
//   random walk (alpha=-2) (N-2)/m ((N-1)^2 - 3m(N-1) + 4m^2)/(N-3)^2
// The modified deviation uses the same forms (an approximation: Greenhall's edf differs by tens of percent).
// Interval at `confidence` (two-sided): [sigma_hat sqrt(edf / chi2_{(1+c)/2}), sigma_hat sqrt(edf / chi2_{(1-c)/2})].
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace foglab {

enum class TauGrid { kOctave, kDecade, kAll };
enum class AllanKind { kOverlapping, kModified };
// In order of redness: a longer tau never identifies a whiter type than a shorter one.
enum class NoiseType { kWhiteAngle, kWhiteRate, kFlickerRate, kRandomWalkRate };

// Cluster sizes for `samples` rate samples (N = samples + 1 angle points), all with at least one term:
//   octave 1, 2, 4, ...; decade 1, 2, 5, 10, 20, 50, ...; all 1, 2, 3, ... Largest m: samples / 2 (ADEV),
//   samples / 3 (MDEV).
std::vector<std::int64_t> cluster_sizes(TauGrid grid, std::int64_t samples, AllanKind kind);
// Cluster sizes nearest to explicit taus (s); InputError naming `option` for a tau outside [tau0, max].
std::vector<std::int64_t> cluster_sizes_for_taus(std::span<const double> taus_s, double tau0_s, std::int64_t samples,
                                                 AllanKind kind, const std::string& option);
// The largest cluster size the estimator allows.
std::int64_t max_cluster_size(std::int64_t samples, AllanKind kind);

struct AllanPoint {
  std::int64_t m = 0;
  double tau_s = 0.0;
  double deviation = 0.0;  // rate units
  std::int64_t terms = 0;  // summands
  NoiseType noise = NoiseType::kWhiteRate;
  double edf = 0.0;
  double lower = 0.0;  // confidence interval of the deviation
  double upper = 0.0;
};

// The deviation at each cluster size (ascending, unique), with edf and confidence interval. Runs the taus on up to
// `threads` threads (results identical whatever the count).
std::vector<AllanPoint> allan_deviation(std::span<const double> angle, double tau0_s,
                                        std::span<const std::int64_t> cluster_sizes, AllanKind kind,
                                        double confidence = 0.683, unsigned threads = 0);

// The kernels, exposed for tests and benchmarks: the sums of squares above divided by their normalisation.
double overlapping_allan_variance(std::span<const double> angle, std::int64_t m);
double modified_allan_variance(std::span<const double> angle, std::int64_t m);

double equivalent_dof(NoiseType noise, std::int64_t angle_points, std::int64_t m);
const char* noise_type_name(NoiseType noise);

}  // namespace foglab
