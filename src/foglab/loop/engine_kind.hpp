// Which engine runs a job: the phase engine (one step per transit time, the loop in the phase domain) or the sample
// engine (the detection chain sample by sample: modulation, detector, ADC, demodulation). The CLI's --engine and
// every result's "engine" field use these names.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "foglab/config/gyro_config.hpp"
#include "foglab/core/enum_names.hpp"

namespace foglab {

enum class EngineKind { kPhase, kSample };

inline constexpr std::array kEngineKindNames{std::pair{std::string_view("phase"), EngineKind::kPhase},
                                             std::pair{std::string_view("sample"), EngineKind::kSample}};
constexpr EnumNames<EngineKind> enum_names(EngineKind) { return kEngineKindNames; }

// The one rule of which engine runs which [suppression] method: random-walk modulation acts on the sample engine's
// modulation, every other method is a phase-engine kernel (loop/suppression.hpp). Returns why `engine` cannot run
// `method`, or nothing when it can (kNone runs on both). The engines' config checks and `suppression` use it.
constexpr std::optional<std::string_view> suppression_unsupported(EngineKind engine, SuppressionMethod method) {
  if (method == SuppressionMethod::kNone) return std::nullopt;
  if (engine == EngineKind::kPhase && method == SuppressionMethod::kRandomWalkModulation) {
    return "acts on the sample engine's modulation (the phase engine has none): run with --engine sample";
  }
  if (engine == EngineKind::kSample && method != SuppressionMethod::kRandomWalkModulation) {
    return "runs on the phase engine only: run with --engine phase";
  }
  return std::nullopt;
}

}  // namespace foglab
