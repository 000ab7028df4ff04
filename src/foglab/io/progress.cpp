#include "foglab/io/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <unistd.h>

namespace foglab {

std::string progress_line(const std::string& label, double done, double total, const std::string& unit,
                          double elapsed_s) {
  const double fraction = total > 0.0 ? std::clamp(done / total, 0.0, 1.0) : 0.0;
  const double rate = elapsed_s > 0.0 ? done / elapsed_s : 0.0;
  std::string line = fmt::format("{}: {:5.1f} %, {:.3g} {}/s", label, 100.0 * fraction, rate, unit);
  if (rate > 0.0 && fraction < 1.0) line += fmt::format(", {:.1f} s left", (total - done) / rate);
  return line;
}

std::string phase_line(const std::string& label, std::string_view name, std::string_view detail, double elapsed_s) {
  if (detail.empty()) return fmt::format("{}: {}, {:.1f} s", label, name, elapsed_s);
  return fmt::format("{}: {}, {}, {:.1f} s", label, name, detail, elapsed_s);
}

std::string Progress::fit_phase_name(const FitProgress& f) { return fmt::format("fitting {}", f.fit); }

std::string Progress::fit_phase_detail(const FitProgress& f) {
  if (f.part.empty()) return fmt::format("iteration {}", f.iteration);
  return fmt::format("{} {} of {}, iteration {}", f.part, f.index, f.count, f.iteration);
}

Progress::Progress(std::string label, double total, std::string unit, std::ostream& out, Clock clock, double delay_s,
                   double interval_s)
    : label_(std::move(label)), total_(total), unit_(std::move(unit)), out_(out), clock_(std::move(clock)),
      start_s_(clock_()), delay_s_(delay_s), interval_s_(interval_s) {}

void Progress::update(double done, double total) {
  if (finished_) return;
  total_ = total;
  const double now = clock_();
  const double elapsed = now - start_s_;
  if (elapsed < delay_s_ || now - last_s_ < interval_s_) return;
  draw(progress_line(label_, done, total_, unit_, elapsed), now);
}

void Progress::phase(std::string_view name, std::string_view detail) {
  if (finished_) return;
  const double now = clock_();
  if (name != phase_) {
    phase_.assign(name);
    phase_start_s_ = now;
    phase_drawn_ = false;
  }
  // A new phase shows at once (past the delay); its updates at most once per interval.
  if (now - start_s_ < delay_s_ || (phase_drawn_ && now - last_s_ < interval_s_)) return;
  draw(phase_line(label_, phase_, detail, now - phase_start_s_), now);
  phase_drawn_ = true;
}

void Progress::draw(std::string line, double now) {
  last_s_ = now;
  const std::size_t len = line.size();
  if (len < width_) line.append(width_ - len, ' ');  // blank what a longer line left
  width_ = std::max(width_, len);
  out_ << '\r' << line << std::flush;
  drawn_ = true;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!drawn_) return;
  std::string line = fmt::format("{}: 100.0 %, done in {:.1f} s", label_, clock_() - start_s_);
  if (line.size() < width_) line.append(width_ - line.size(), ' ');
  out_ << '\r' << line << '\n' << std::flush;
}

bool progress_enabled(bool forced, bool quiet, bool json, bool terminal) {
  if (forced) return true;
  return terminal && !quiet && !json;
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

double steady_clock_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::unique_ptr<Progress> make_progress(const std::string& label, double total, const std::string& unit, bool forced,
                                        bool quiet, bool json) {
  if (!progress_enabled(forced, quiet, json, stderr_is_terminal())) return nullptr;
  return std::make_unique<Progress>(label, total, unit, std::cerr, steady_clock_s);
}

}  // namespace foglab
