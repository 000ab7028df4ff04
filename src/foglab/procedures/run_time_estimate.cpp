#include "foglab/procedures/run_time_estimate.hpp"

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/error.hpp"

namespace foglab {
namespace {

// "42 s", "7.5 min", "3.1 h", "2.4 days".
std::string human_duration(double s) {
  if (s < 120.0) return fmt::format("{:.3g} s", s);
  if (s < 7200.0) return fmt::format("{:.3g} min", s / 60.0);
  if (s < 172800.0) return fmt::format("{:.3g} h", s / 3600.0);
  return fmt::format("{:.3g} days", s / 86400.0);
}

}  // namespace

double estimated_run_s(double transit_times, EngineKind engine, const GyroConfig& config) {
  if (engine == EngineKind::kPhase) return transit_times / kPhaseStepsPerS;
  return transit_times * static_cast<double>(config.sample.samples_per_tau) / kSampleSamplesPerS;
}

std::optional<std::string> check_run_time_consent(const std::string& option, double transit_times, EngineKind engine,
                                                  const GyroConfig& config, bool allow_long) {
  const double run_s = estimated_run_s(transit_times, engine, config);
  const double gyro_s = transit_times * derive(config).tau_s;
  const char* name = engine == EngineKind::kPhase ? "phase" : "sample";
  if (run_s > kMaxRunWithoutConsent_s && !allow_long) {
    // The longest gyro time the policy takes without consent, for this gyro and engine.
    const double cap_gyro_s = gyro_s * kMaxRunWithoutConsent_s / run_s;
    throw InputError(fmt::format("{}: {:.6g} s of gyro time would take about {} on the {} engine; without "
                                 "--allow-long at most {:.6g} s ({} of run time)",
                                 option, gyro_s, human_duration(run_s), name, cap_gyro_s,
                                 human_duration(kMaxRunWithoutConsent_s)));
  }
  if (!(run_s > kAnnounceRun_s)) return std::nullopt;
  return fmt::format("{:.6g} s of gyro time ({:.4g} transit times): estimated run time {} on the {} engine", gyro_s,
                     transit_times, human_duration(run_s), name);
}

}  // namespace foglab
