// Progress of a long run on stderr, one line overwritten in place:
//   "foglab deadband: 42.0 %, 1.23e+03 gyro s/s, 3.4 s left"
// done fraction f = done / total, rate r = done / elapsed (in the run's own unit: gyro seconds, samples), time left
// (total - done) / r. Silent for the first `delay_s` (2 s: a short run prints nothing), then at most one line per
// `interval_s`; finish() ends the line it drew ("done in 7.9 s"), and prints nothing when nothing was drawn.
// The clock is injected (seconds, monotonic) so the format and the timing rules are testable.
// After the run a command may go on (a fit of the recorded sweep): phase(name, detail) turns the line into
//   "foglab deadband: fitting the swept loop, pass 1 of 2, iteration 7, 2.1 s"
// with the time since `name` began; the same delay and interval hold, except that a new name is drawn at once (past
// the delay) so a short phase still shows what runs. fit() is the phase of a FitProgress (core/fit_progress.hpp):
// "fitting <fit>", detail "<part> <index> of <count>, iteration <iteration>" (no part: the iteration alone).
// When to show it at all (progress_enabled): only when asked for by --progress, or else when stderr is a terminal
// and neither --json nor --quiet was given.
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

#include "foglab/core/fit_progress.hpp"

namespace foglab {

class Progress {
 public:
  using Clock = std::function<double()>;
  Progress(std::string label, double total, std::string unit, std::ostream& out, Clock clock,
           double delay_s = 2.0, double interval_s = 0.2);

  void update(double done) { update(done, total_); }
  void update(double done, double total);  // a total only known once the run started
  void phase(std::string_view name, std::string_view detail = {});
  void fit(const FitProgress& f) { phase(fit_phase_name(f), fit_phase_detail(f)); }
  void finish();
  bool drawn() const { return drawn_; }

  static std::string fit_phase_name(const FitProgress& f);
  static std::string fit_phase_detail(const FitProgress& f);

 private:
  std::string label_;
  double total_;
  std::string unit_;
  std::ostream& out_;
  Clock clock_;
  double start_s_;
  double delay_s_;
  double interval_s_;
  double last_s_ = -1e300;
  bool drawn_ = false;
  bool finished_ = false;
  std::size_t width_ = 0;
  std::string phase_;  // the phase's name ("" while the run itself goes on)
  double phase_start_s_ = 0.0;
  bool phase_drawn_ = false;  // the current phase's name has been drawn

  void draw(std::string line, double now);
};

// The line for `done` of `total` after `elapsed_s` (no \r).
std::string progress_line(const std::string& label, double done, double total, const std::string& unit,
                          double elapsed_s);
// The line of a phase `name` (with its `detail`, if any) after `elapsed_s` in it (no \r).
std::string phase_line(const std::string& label, std::string_view name, std::string_view detail, double elapsed_s);

bool progress_enabled(bool forced, bool quiet, bool json, bool stderr_is_terminal);
bool stderr_is_terminal();
double steady_clock_s();

// A reporter on std::cerr when progress_enabled(...), else nullptr (callers test the pointer: nothing is done).
std::unique_ptr<Progress> make_progress(const std::string& label, double total, const std::string& unit, bool forced,
                                        bool quiet, bool json);

}  // namespace foglab
