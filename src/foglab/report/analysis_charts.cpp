#include "foglab/report/analysis_charts.hpp"

#include <fmt/format.h>

namespace foglab {

Chart allan_chart(const std::string& column, std::span<const AllanPoint> curve, const NoiseFit* fit,
                  double confidence) {
  static constexpr const char* kNames[kNoiseTerms] = {"quantization", "angle random walk", "bias instability",
                                                      "rate random walk", "rate ramp"};
  Chart c = make_chart("allan-" + column, "Allan deviation of '" + column + "'", "tau (s)", "Allan deviation (deg/h)");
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
      c.add(kNames[i], line, "dashed");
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
