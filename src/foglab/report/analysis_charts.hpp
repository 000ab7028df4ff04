// The charts of the analysis commands:
//  - allan_chart(): the overlapping Allan deviation on log-log axes, each point with its confidence interval (the
//    shaded band between the interval's ends), the fitted five-term model sigma^2(tau) = sum_i c_i tau^p_i
//    (noise_terms.hpp) and one line per active term, evaluated at the curve's taus;
//  - error_curve_chart(): the open-loop e(R) that `characterize` measures, against the ramp phase.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "foglab/analysis/allan_deviation.hpp"
#include "foglab/analysis/allan_analysis.hpp"
#include "foglab/analysis/noise_terms.hpp"
#include "foglab/report/report_page.hpp"

namespace foglab {

// fit: nullptr when the curve had too few points to fit.
Chart allan_chart(const std::string& log, const std::string& column, std::span<const AllanPoint> curve,
                  const NoiseFit* fit, double confidence);

Chart error_curve_chart(std::span<const double> ramp_phase_rad, std::span<const double> error_rad,
                        const std::string& engine);

}  // namespace foglab
