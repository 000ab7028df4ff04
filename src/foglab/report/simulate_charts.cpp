#include "foglab/report/simulate_charts.hpp"

#include <limits>

#include <fmt/format.h>

#include "foglab/core/constants.hpp"

namespace foglab {

SimulateCharts::SimulateCharts(std::int64_t outputs, double duration_s)
    : output_(static_cast<std::size_t>(outputs), kReportMaxPoints),
      input_(static_cast<std::size_t>(outputs), kReportMaxPoints),
      half_s_(0.5 * duration_s) {}

void SimulateCharts::add(const OutputSample& s) {
  const double out = rad_per_s_to_deg_per_h(s.rate_rad_per_s);
  output_.add(s.time_s, out);
  input_.add(s.time_s, rad_per_s_to_deg_per_h(s.input_rad_per_s + s.injected_rad_per_s));
  const Row row{s.time_s, out, s.ramp_phase_rad, s.resets};
  switch (state_) {
    case State::kFirstHalf:
      if (s.time_s < half_s_) break;
      state_ = State::kWaiting;
      [[fallthrough]];
    case State::kWaiting:
      if (s.resets > 0) {
        window_.assign(lead_.begin(), lead_.end());
        window_.push_back(row);
        window_resets_ = s.resets;
        state_ = State::kWindow;
        break;
      }
      window_.push_back(row);  // kept in case no reset comes within kWindowMax samples
      lead_.push_back(row);
      if (lead_.size() > kLeadIn) lead_.pop_front();
      if (window_.size() >= kWindowMax) state_ = State::kDone;
      break;
    case State::kWindow:
      window_.push_back(row);
      window_resets_ += s.resets;
      if ((window_resets_ >= kWindowResets && window_.size() >= kWindowMin) || window_.size() >= kWindowMax) {
        state_ = State::kDone;
      }
      break;
    case State::kDone:
      break;
  }
}

std::vector<Chart> SimulateCharts::charts() {
  const DecimatedSeries out = output_.finish();
  const DecimatedSeries in = input_.finish();
  Chart run = make_chart("output-time", "Output rate over the run", "time (s)", "rate (deg/h)");
  run.x = out.x;
  run.add("input rate (applied + earth)", in);
  run.add("gyro output", out);
  run.caption = out.bucket > 1 ? fmt::format("Decimated for display: each point is the mean of {} output samples, the "
                                             "thin lines and the band their min and max.", out.bucket)
                               : "Every output sample shown.";

  Chart saw =
      make_chart("sawtooth", "Output sawtooth and ramp with its resets, a few reset periods (Fig. 2)", "time (s)",
                 "output (deg/h)");
  saw.y2_label = "ramp phase R (rad)";
  std::vector<double> time, output, ramp, resets;
  std::int64_t count = 0;
  for (const Row& r : window_) {
    time.push_back(r.time_s);
    output.push_back(r.output_deg_per_h);
    ramp.push_back(r.ramp_rad);
    resets.push_back(r.resets > 0 ? r.ramp_rad : std::numeric_limits<double>::quiet_NaN());
    count += r.resets;
  }
  const DecimatedSeries w_out = decimate_envelope(time, output, kReportMaxPoints);
  saw.x = w_out.x;
  saw.add("gyro output (per output period)", w_out);
  saw.add("ramp phase R", decimate_envelope(time, ramp, kReportMaxPoints), "line", 1);
  saw.add("output period with a 2 pi reset", decimate_envelope(time, resets, kReportMaxPoints).y, "points", 1);
  if (window_.size() >= 2) {
    const double span = window_.back().time_s - window_.front().time_s;
    saw.caption = count > 0 ? fmt::format("{} output samples over {:.6g} s holding {} resets: reset frequency "
                                          "{:.6g} Hz. R is read at the end of each output period.",
                                          window_.size(), span, count, static_cast<double>(count) / span)
                            : fmt::format("No reset within {} output samples of the run's second half: the loop is "
                                          "locked (or its reset period is longer than {:.6g} s).",
                                          window_.size(), span);
  }
  return {run, saw};
}

}  // namespace foglab
