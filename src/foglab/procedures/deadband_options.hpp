// What a dead-band run is asked to do (procedures/deadband_procedure.hpp): the method, its sweep, the engine and the
// analysis blocks. Rates in rad/s; zeros are filled from the gyro by with_defaults().
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <utility>

#include "foglab/core/enum_names.hpp"
#include "foglab/core/fit_progress.hpp"
#include "foglab/loop/engine_kind.hpp"

namespace foglab {

enum class DeadbandMethod { kInjected, kTurntable };
inline constexpr std::array kDeadbandMethodNames{std::pair{std::string_view("injected"), DeadbandMethod::kInjected},
                                                 std::pair{std::string_view("turntable"), DeadbandMethod::kTurntable}};
constexpr EnumNames<DeadbandMethod> enum_names(DeadbandMethod) { return kDeadbandMethodNames; }

struct DeadbandOptions {
  DeadbandMethod method = DeadbandMethod::kInjected;
  // injected: simulated rate from -> to (rad/s) at sweep_rate (rad/s^2), over a true applied rate
  double from_rad_per_s = 0.0;
  double to_rad_per_s = 0.0;
  double sweep_rate_rad_per_s2 = 0.0;
  double true_rate_rad_per_s = 0.0;
  // turntable
  double table_rate_deg_per_s = 0.0;  // 0: from the gyro (with_defaults)
  double span_deg = 0.0;
  double tilt_deg = 0.0;
  EngineKind engine = EngineKind::kPhase;
  // analysis blocks (0: automatic) and an optional trace of the engine's output samples
  double block_s = 0.0;
  std::string trace_path;
  // Called once per analysis block of the recording with the gyro time done and the sweep's total (s); may be empty.
  std::function<void(double done_s, double total_s)> progress;
  // Follows the fit of the recorded sweep once the recording is done (analyze_sweep); may be empty.
  FitObserver fit_progress;
};

}  // namespace foglab
