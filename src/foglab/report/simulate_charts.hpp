// The charts of a constant-rate run (foglab simulate), fed one output sample at a time (memory O(points)):
//  - the output and input rate over the whole run, decimated with min/max envelopes;
//  - as in the paper's Fig. 2, a window of a few reset periods at full output resolution: the output's sawtooth at
//    the reset frequency beside the ramp phase R (end of each output period) and its 2 pi resets. The window
//    starts at the first reset in the second half of the run (steady state), with kLeadIn samples before it, and
//    holds kWindowResets resets (kWindowResets - 1 whole periods), at least kWindowMin and at most kWindowMax output
//    samples; a run without resets there (locked, or a reset period longer than the window) shows kWindowMax
//    samples from the second half's start. The window is decimated for display like the whole run (min/max
//    envelopes: the ramp's envelope keeps each reset's full drop). The reset frequency is in the caption.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "foglab/loop/output_period.hpp"
#include "foglab/analysis/envelope_decimator.hpp"
#include "foglab/report/report_page.hpp"

namespace foglab {

class SimulateCharts {
 public:
  static constexpr std::size_t kLeadIn = 20;
  static constexpr std::int64_t kWindowResets = 4;
  static constexpr std::size_t kWindowMin = 200;
  static constexpr std::size_t kWindowMax = 60000;  // 10 min at 100 Hz

  // outputs: the number of samples the run will give; duration_s: its length.
  SimulateCharts(std::int64_t outputs, double duration_s);
  void add(const OutputSample& s);
  std::vector<Chart> charts();

 private:
  struct Row {
    double time_s, output_deg_per_h, ramp_rad;
    std::int64_t resets;
  };
  EnvelopeDecimator output_, input_;
  double half_s_;
  enum class State { kFirstHalf, kWaiting, kWindow, kDone } state_ = State::kFirstHalf;
  std::deque<Row> lead_;
  std::vector<Row> window_;
  std::int64_t window_resets_ = 0;
};

}  // namespace foglab
