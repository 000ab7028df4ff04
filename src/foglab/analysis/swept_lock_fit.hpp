// The exact slow-time model of a linear-crosstalk loop under a swept input (PHYSICS.md sections 3 and 5), written
// in rate units (rad/s) so that a log alone determines it. With u = k R / K_s (the crosstalk error as a rate),
// h = 2 pi k / K_s (the rate of one full ramp span of error) and T = tau / k, the loop tau dR/dt = -(phi_s + k R)
// becomes
//   du/dt = -(Omega_in(t) + u) / T,   Omega_in = applied(t) + bias,   output = (1 + eps) (Omega_in + u)
// with the ramp's resets as jumps of u by h: bipolar u in (-h, h), jumping to 0 at +-h; centered u in [-h/2, h/2);
// wrap u in [0, h). Locked, u follows -Omega_in and the output is the plateau T dOmega_in/dt; the static band in
// Omega_in is (-h, h), [-h/2, h/2), (-h, 0] respectively.
// An output sample is the mean over its period [midpoints to the neighbouring sample times], i.e.
//   -(1 + eps) T (change of u without its resets) / period,
// integrated exactly: applied is piecewise linear through the samples, on which u(s) = -(al + c s) + c T +
// (u0 + al - c T) exp(-s/T); a reset is placed at its crossing time by bisection.
// Where the model starts: the phase of the free-running sawtooth before lock is not reproducible over many resets
// (a relative rate error of O(k) accumulates), but right after a reset u is known exactly. So the model starts at
// the third-last reset before the lock, at a fitted time t_r inside the sample that shows the reset's jump (the
// output steps by about h against the sweep), with u = its post-reset value, and predicts the samples after that
// one. The timing of the last resets before lock is what measures the entry edge: after the last one u no longer
// depends on h. A log that starts locked
// starts the model locked, u = -Omega_in + T dOmega_in/dt, at the first sample.
// The same holds after the exit: the model follows the data only for the first few resets, so the sample-level
// window ends at the third reset after the lock (a jump of the output with the sweep).
// Far from the band the record enters as block means instead, against the steady state of a constant input:
//   period P = T integral over u's range of du / |Omega_in + u|,  mean output = (1 + eps) sgn(Omega_in) h T / P
//   bipolar P = T ln(|W| / (|W| - h)); centered P = T ln((|W| + h/2) / (|W| - h/2)); wrap W > 0: T ln((W + h) / W),
//   W < -h: T ln(|W| / (|W| - h))   (W = Omega_in)
// for blocks that hold at least 10 periods; a block's weight is first 1 / (h P / D)^2 (a partial period in a
// block of length D, floored by the sample noise), then, refitted, 1 / (their residual rms)^2. Only these blocks
// move the scale-factor error: in the window it would absorb the model's phase error of the sawtooth after the
// exit, so the window is held at the eps of each stage's start.
// The fit is Levenberg-Marquardt (levenberg_marquardt.hpp: numerical Jacobian, Marquardt's step; log h and log T),
// the window grown from its first eighth to its end (continuation: the phase of later resets has many minima); its
// covariance is (J^T J)^-1 times the residual variance per degree of freedom, inverted in correlation form so that it
// does not depend on the log's units. It assumes independent residuals: on noisy sweeps its sigmas are too small
// (tests/procedures/log_analysis_test.cpp, the disabled coverage test; issue 14).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "foglab/core/enum_names.hpp"

namespace foglab {

enum class LockArchitecture { kBipolar, kCentered, kWrap };
inline constexpr std::array kLockArchitectureNames{
    std::pair{std::string_view("wrap"), LockArchitecture::kWrap},
    std::pair{std::string_view("centered"), LockArchitecture::kCentered},
    std::pair{std::string_view("bipolar"), LockArchitecture::kBipolar}};
constexpr EnumNames<LockArchitecture> enum_names(LockArchitecture) { return kLockArchitectureNames; }

// The fit evaluates the model at most kStepsPerSample integration steps per sample of its window (a lock's entry
// and exit need a few; a record with many resets per sample is no sweep through a band); a single evaluation of a
// whole record at most kMaxModelSteps.
inline constexpr long kStepsPerSample = 256;
inline constexpr long kMaxModelSteps = 100'000'000;

struct SweptLockParams {
  double bias_rad_per_s = 0.0;   // b: Omega_in = applied + b
  double scale_error = 0.0;      // eps
  double span_rad_per_s = 1.0;   // h
  double time_constant_s = 1.0;  // T = tau / k
  double start_time_s = 0.0;     // t_r, when the model starts after a reset
};

struct SweepStart {
  std::size_t first_sample = 0;  // the first sample predicted
  bool after_reset = false;      // else: locked at the left edge of first_sample
  bool at_upper = false;         // the reset was at the upper end of u's range
};

// The static band in applied rate: (lower, upper).
std::pair<double, double> static_band(const SweptLockParams& p, LockArchitecture arch);

// Predicted outputs of samples start.first_sample .. n-1 (after_reset: t_r is clamped into the sample before).
// Empty when the integration needs more than max_steps steps (each moves u by at most h/16 or catches one reset).
std::vector<double> swept_lock_model(const SweptLockParams& p, LockArchitecture arch, std::span<const double> time_s,
                                     std::span<const double> applied, const SweepStart& start,
                                     long max_steps = kMaxModelSteps);

// Where to start for a lock that the data show from sample `lock_first` on with a sweep of sign `sweep_sign`: the
// `resets`-th last jump of the output by more than h/2 against the sweep before it (or the earliest, if fewer).
SweepStart find_sweep_start(std::span<const double> output, std::size_t lock_first, double span, double sweep_sign,
                            int resets = 3);
// The end (exclusive) of the sample window: after the third jump by more than h/2 with the sweep after `lock_last`.
std::size_t find_sweep_end(std::span<const double> output, std::size_t lock_last, double span, double sweep_sign);

// The steady-state mean output at constant Omega_in (before 1 + eps) and its reset period; nullopt when locked.
struct SteadyState {
  double output_rad_per_s = 0.0;
  double period_s = 0.0;
};
std::optional<SteadyState> steady_state(double omega_in, double span, double time_constant_s, LockArchitecture arch);

struct SweptLockFit {
  SweptLockParams value;
  SweptLockParams sigma;
  double lower_rad_per_s = 0.0, upper_rad_per_s = 0.0, lower_sigma_rad_per_s = 0.0, upper_sigma_rad_per_s = 0.0;
  double half_width_rad_per_s = 0.0, half_width_sigma_rad_per_s = 0.0;
  double residual_rms_rad_per_s = 0.0;
  SweepStart start;
  std::size_t end = 0;
  std::size_t samples_fitted = 0;
  std::size_t far_blocks = 0;
  int iterations = 0;
  bool converged = false;
  bool failed = false;  // the model could not follow the record (see kStepsPerSample): no result
};

// The fit's stages at most, for a window [first_sample, end): one per window of the continuation (the first eighth,
// doubled up to the whole window), then the pass with the far blocks and the one that weights them by their scatter.
int swept_lock_fit_stages(std::size_t first_sample, std::size_t end);

// Called with the stage (1 .. stages, as swept_lock_fit_stages counts them; the last one may be skipped) and the
// iterations done in it, at the stage's start and after each iteration (a progress line's; the fit does not depend
// on it).
using SweptLockFitObserver = std::function<void(int stage, int stages, int iterations)>;

// Needs at least 10 samples from start.first_sample; `guess` seeds bias, eps, h and T (t_r: the middle of the
// sample before start.first_sample).
// Samples outside [start.first_sample - 1, end) enter as block means of `block` samples (choose blocks of many
// reset periods: ~20 T).
SweptLockFit fit_swept_lock(std::span<const double> time_s, std::span<const double> applied,
                            std::span<const double> output, LockArchitecture arch, const SweptLockParams& guess,
                            const SweepStart& start, std::size_t end, std::size_t block,
                            const SweptLockFitObserver& observer = {});

}  // namespace foglab
