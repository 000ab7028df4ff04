#include "foglab/stimulus/rate_profile.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/input_file.hpp"
#include "foglab/core/safe_text.hpp"

namespace foglab {

SweepRate::SweepRate(double from, double to, double sweep_rate) : from_(from), to_(to) {
  if (!(sweep_rate > 0.0) || !std::isfinite(sweep_rate)) throw InputError("sweep rate must be positive and finite");
  slope_ = to >= from ? sweep_rate : -sweep_rate;
  duration_s_ = std::abs(to - from) / sweep_rate;
}

double SweepRate::at(double t) const { return t >= duration_s_ ? to_ : from_ + slope_ * std::max(t, 0.0); }

void SweepRate::sample(double t0, double dt, std::span<double> out) const {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(t0 + static_cast<double>(i) * dt);
}

bool SweepRate::affine(double t0, double dt, double& rate0, double& slope) const {
  // Affine over a block only when the block lies wholly inside the ramp or the hold; the engine asks per block of
  // at most 2048 steps, so the one block across the corner is sampled instead.
  const double t1 = t0 + 2048.0 * dt;
  if (t1 <= duration_s_ && t0 >= 0.0) {
    rate0 = from_ + slope_ * t0;
    slope = slope_ * dt;
    return true;
  }
  if (t0 >= duration_s_) {
    rate0 = to_;
    slope = 0.0;
    return true;
  }
  return false;
}

PiecewiseLinearRate::PiecewiseLinearRate(std::vector<double> t, std::vector<double> r)
    : time_s_(std::move(t)), rate_(std::move(r)) {
  FOGLAB_CHECK(!time_s_.empty() && time_s_.size() == rate_.size(), "piecewise-linear profile knots");
}

double PiecewiseLinearRate::at(double t) const {
  if (t <= time_s_.front()) return rate_.front();
  if (t >= time_s_.back()) return rate_.back();
  const auto it = std::upper_bound(time_s_.begin(), time_s_.end(), t);
  const auto hi = static_cast<std::size_t>(it - time_s_.begin());
  const double w = (t - time_s_[hi - 1]) / (time_s_[hi] - time_s_[hi - 1]);
  return rate_[hi - 1] + w * (rate_[hi] - rate_[hi - 1]);
}

void PiecewiseLinearRate::sample(double t0, double dt, std::span<double> out) const {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(t0 + static_cast<double>(i) * dt);
}

StepsRate::StepsRate(std::vector<Level> levels) : levels_(std::move(levels)) {
  if (levels_.empty()) throw InputError("a steps profile needs at least one level");
  double end = 0.0;
  for (const Level& l : levels_) {
    if (!(l.duration_s > 0.0) || !std::isfinite(l.duration_s) || !std::isfinite(l.rate_rad_per_s)) {
      throw InputError("a steps profile needs positive finite durations and finite rates");
    }
    end += l.duration_s;
    ends_s_.push_back(end);
  }
}

double StepsRate::at(double t) const {
  const auto it = std::upper_bound(ends_s_.begin(), ends_s_.end(), t);
  if (it == ends_s_.end()) return levels_.back().rate_rad_per_s;
  return levels_[static_cast<std::size_t>(it - ends_s_.begin())].rate_rad_per_s;
}

void StepsRate::sample(double t0, double dt, std::span<double> out) const {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(t0 + static_cast<double>(i) * dt);
}

PiecewiseLinearRate read_rate_profile_csv(const std::string& path) {
  std::istringstream in(read_bounded_file(path, "rate profile", kMaxRateProfileBytes));
  std::vector<double> t;
  std::vector<double> r;
  std::string line;
  long lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "time_s,rate_deg_per_h") {
        throw InputError(located_message(path, lineno, "", "expected the header time_s,rate_deg_per_h"));
      }
      header = true;
      continue;
    }
    const auto comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos) {
      throw InputError(located_message(path, lineno, "", "expected two comma-separated numbers"));
    }
    double v[2];
    const std::string_view cells[2] = {std::string_view(line).substr(0, comma),
                                       std::string_view(line).substr(comma + 1)};
    const char* names[2] = {"time_s", "rate_deg_per_h"};
    for (int c = 0; c < 2; ++c) {
      const std::string_view cell = cells[c];
      auto [p, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v[c]);
      if (ec != std::errc() || p != cell.data() + cell.size() || !std::isfinite(v[c])) {
        throw InputError(located_message(path, lineno, names[c], quote_input(cell) + " is not a finite number"));
      }
    }
    if (!t.empty() && !(v[0] > t.back())) {
      throw InputError(located_message(path, lineno, "time_s", "time must increase strictly"));
    }
    t.push_back(v[0]);
    r.push_back(deg_per_h_to_rad_per_s(v[1]));
  }
  if (t.empty()) throw InputError(path + ": the rate profile has no rows");
  return PiecewiseLinearRate(std::move(t), std::move(r));
}

}  // namespace foglab
