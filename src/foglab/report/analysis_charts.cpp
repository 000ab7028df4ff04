#include "foglab/report/analysis_charts.hpp"

#include <filesystem>

#include <fmt/format.h>

namespace foglab {

Chart allan_chart(const std::string& log, const std::string& column, std::span<const AllanPoint> curve,
                  const NoiseFit* fit, double confidence) {
  // A headerless log names its columns by index: "column 1 of daq.txt", else "'wx' of imu.jsonl".
  const bool unnamed = !column.empty() && column.find_first_not_of("0123456789") == std::string::npos;
  const std::string file = std::filesystem::path(log).filename().string();
  const std::string what = unnamed ? "column " + column + " of " + file : "'" + column + "' of " + file;
  Chart c = make_chart("allan-" + column, "Allan deviation of " + what, "tau (s)", "Allan deviation (deg/h)");
  c.log_x = true;
  c.log_y = true;
  std::vector<double> dev, lo, hi;
  for (const AllanPoint& p : curve) {
    c.x.push_back(p.tau_s);
    dev.push_back(p.deviation);
    lo.push_back(p.lower);
    hi.push_back(p.upper);
  }
  ChartSeries& s = c.add("overlapping ADEV", dev, "points");
  s.min = lo;
  s.max = hi;
  s.min_label = "lower";
  s.max_label = "upper";
  if (fit) {
    std::vector<double> total;
    for (double tau : c.x) total.push_back(noise_model_deviation(fit->value, tau));
    c.add("fitted model", total, "line");
    for (std::size_t i = 0; i < kNoiseTerms; ++i) {
      if (!fit->active[i]) continue;
      std::array<double, kNoiseTerms> one{};
      one[i] = fit->value[i];
      std::vector<double> line;
      for (double tau : c.x) line.push_back(noise_model_deviation(one, tau));
      // The legend carries the term's value: "angle random walk 0.0050 deg/sqrt(h)".
      const NoiseTermKey& key = kNoiseTermKeys[i];
      c.add(fmt::format("{} {:.2g} {}", key.doc, fit->value[i] * key.scale, key.unit), line, "dashed");
    }
  }
  c.caption = fmt::format("Points: the deviation at each tau; band: its {:g} % confidence interval (chi-squared, "
                          "equivalent degrees of freedom). Dashed: each noise term of the fit alone.",
                          100.0 * confidence);
  return c;
}

Chart error_curve_chart(std::span<const double> ramp_phase_rad, std::span<const double> error_rad,
                        const std::string& engine) {
  Chart c =
      make_chart("error-curve", "Open-loop error e(R) against the ramp phase (" + engine + " engine)",
                 "ramp phase R (rad)", "demodulated error e (rad)");
  c.x.assign(ramp_phase_rad.begin(), ramp_phase_rad.end());
  c.add("e(R)", std::vector<double>(error_rad.begin(), error_rad.end()), "points");
  c.add("e(R), joined", std::vector<double>(error_rad.begin(), error_rad.end()), "line");
  c.caption = "The loop locks where the Sagnac phase is cancelled by e(R) for some R: the dead band spans the range "
              "of e over the ramp's range (PHYSICS.md section 5).";
  sort_by_x(c);
  return c;
}

}  // namespace foglab
