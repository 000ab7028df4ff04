#include "foglab/analysis/allan_analysis.hpp"

#include <fmt/format.h>

#include "foglab/core/error.hpp"

namespace foglab {

std::optional<double> AllanAxisResult::term_value(const NoiseTermKey& t) const {
  const auto i = static_cast<std::size_t>(t.term);
  if (const auto& r = readouts[t.term]) return r->value * t.scale;
  if (fit && fit->active[i]) return fit->value[i] * t.scale;
  return std::nullopt;
}

AllanAxisResult analyze_allan_axis(const std::string& source, const std::string& column, const IntegratedAngle& angle, double tau0_s,
                                   const AllanOptions& o) {
  AllanAxisResult r;
  r.column = column;
  r.samples = static_cast<std::int64_t>(angle.samples());
  if (r.samples < 4) {
    throw InputError(
        fmt::format("{}: column '{}': {} samples, at least 4 are needed", source, column, r.samples));
  }
  auto sizes = [&](AllanKind kind) {
    if (!o.grid) return cluster_sizes_for_taus(o.taus_s, tau0_s, r.samples, kind, "--taus");
    if (*o.grid == TauGrid::kAll && r.samples > 200000) {
      throw InputError("--taus all: " + std::to_string(r.samples) +
                       " samples would need O(N^2) work; use octave, decade or a list (all allows 200000)");
    }
    return cluster_sizes(*o.grid, r.samples, kind);
  };
  r.tau0_s = tau0_s;
  r.mean_rate_deg_per_h = angle.mean_rate();
  r.confidence = o.confidence;
  r.adev = allan_deviation(angle.angle(), tau0_s, sizes(AllanKind::kOverlapping), AllanKind::kOverlapping,
                           o.confidence);
  r.readouts = read_noise_terms(r.adev);
  if (r.adev.size() >= 2) r.fit = fit_noise_model(r.adev);
  r.modified = o.modified;
  if (o.modified) {
    r.mdev = allan_deviation(angle.angle(), tau0_s, sizes(AllanKind::kModified), AllanKind::kModified, o.confidence);
  }
  return r;
}

}  // namespace foglab
