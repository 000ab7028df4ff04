#include "foglab/report/adaptive_search_charts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "foglab/core/constants.hpp"

namespace foglab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double dph(double rad_per_s) { return rad_per_s_to_deg_per_h(rad_per_s); }

// v (aligned with the trace's x) at time x: linear between the bucket means, held beyond the ends.
double interpolate(const std::vector<double>& xs, const std::vector<double>& v, double x) {
  if (xs.empty()) return kNaN;
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  if (it == xs.begin()) return v.front();
  if (it == xs.end()) return v.back();
  const auto j = static_cast<std::size_t>(it - xs.begin());
  const double f = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
  return v[j - 1] + f * (v[j] - v[j - 1]);
}

// The dwell's end: the next one's start (the dwells tile the search's gyro time), the last one's own.
double dwell_end(const std::vector<Dwell>& dwells, std::size_t i) {
  return i + 1 < dwells.size() ? dwells[i + 1].start_s : dwells[i].start_s + dwells[i].duration_s;
}

// A value and its sd, the value rounded to the sd's second significant digit ("0.05809 +- 0.00067").
std::string with_sd(double value, double sd) {
  if (!(sd > 0.0) || !std::isfinite(sd)) return fmt::format("{:.4g}", value);
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(sd))), 0, 12);
  return fmt::format("{:.{}f} \u00b1 {:.{}f}", value, decimals, sd, decimals);
}

Chart search_chart(const AdaptiveSearchResult& a) {
  Chart c = make_chart("search", "Adaptive edge search: the gyro output and the injected levels", "gyro time (s)",
                       "rate (deg/h)");
  const DecimatedSeries& t = a.output_trace;
  const bool envelope = t.bucket > 1;
  std::vector<double> out, lo, hi, level, locked, reset;
  const auto point = [&](double x, double lvl, double lock_mark, double reset_mark, std::size_t trace_index) {
    c.x.push_back(x);
    const bool at_trace = trace_index < t.size();
    out.push_back(dph(at_trace ? t.y[trace_index] : interpolate(t.x, t.y, x)));
    if (envelope) {
      lo.push_back(dph(at_trace ? t.min[trace_index] : interpolate(t.x, t.min, x)));
      hi.push_back(dph(at_trace ? t.max[trace_index] : interpolate(t.x, t.max, x)));
    }
    level.push_back(lvl);
    locked.push_back(lock_mark);
    reset.push_back(reset_mark);
  };
  const std::size_t none = t.size();
  std::size_t k = 0;  // the next trace point
  for (std::size_t i = 0; i < a.dwells.size(); ++i) {
    const Dwell& d = a.dwells[i];
    const double start = d.start_s, end = dwell_end(a.dwells, i), in = dph(d.input_rad_per_s);
    point(start, in, kNaN, kNaN, none);
    for (; k < t.size() && t.x[k] < end; ++k) {
      if (t.x[k] >= start) point(t.x[k], in, kNaN, kNaN, k);
    }
    point(end, in, d.reset ? kNaN : in, d.reset ? in : kNaN, none);
  }
  ChartSeries& o = c.add("gyro output", out);
  if (envelope) {
    o.min = std::move(lo);
    o.max = std::move(hi);
  }
  c.add("injected level (input rate)", level);
  c.add("dwell locked (no reset)", locked, "points");
  c.add("dwell reset: outside the band", reset, "points");
  c.caption = fmt::format(
      "The gyro output over the search's {:.4g} s of gyro time{}, and the input rate (true + injected) of each of "
      "its {} dwells; each dwell's end is marked locked, or reset (its level lies outside the band, and a probe "
      "stops at its first reset). The loop's time constant tau/k = {:.4g} s was timed first, from the centre.",
      a.gyro_time_s,
      envelope ? fmt::format(" (each point the mean of {} output samples, their min and max shaded)", t.bucket) : "",
      a.dwells.size(), a.time_constant_s);
  return c;
}

// Each edge's bracket in force: {inside, outside}, NaN before its first probe.
struct BracketState {
  std::array<std::array<double, 2>, 2> edges{{{kNaN, kNaN}, {kNaN, kNaN}}};  // [0] upper, [1] lower
};

Chart bracket_chart(const AdaptiveSearchResult& a) {
  Chart c = make_chart("brackets", "Adaptive edge search: the brackets narrowing to the edges", "gyro time (s)",
                       "input rate (deg/h)");
  std::array<std::vector<double>, 2> mid, lo, hi;
  std::vector<double> locked, reset;
  BracketState state;
  const auto point = [&](double x, double lock_mark, double reset_mark) {
    c.x.push_back(x);
    for (std::size_t e = 0; e < 2; ++e) {
      const auto [inside, outside] = state.edges[e];
      mid[e].push_back(0.5 * (inside + outside));
      lo[e].push_back(std::min(inside, outside));
      hi[e].push_back(std::max(inside, outside));
    }
    locked.push_back(lock_mark);
    reset.push_back(reset_mark);
  };
  // The probes' ends and the bracket updates in time order (a probe's bracket follows its read after a reset).
  std::size_t b = 0;
  const auto brackets_until = [&](double x) {
    for (; b < a.brackets.size() && a.brackets[b].time_s <= x; ++b) {
      const EdgeBracket& e = a.brackets[b];
      point(e.time_s, kNaN, kNaN);  // the step: before, then after
      state.edges[e.edge > 0 ? 0 : 1] = {dph(e.inside_rad_per_s), dph(e.outside_rad_per_s)};
      point(e.time_s, kNaN, kNaN);
    }
  };
  point(0.0, kNaN, kNaN);
  for (std::size_t i = 0; i < a.dwells.size(); ++i) {
    const Dwell& d = a.dwells[i];
    if (std::string_view(d.purpose).rfind("probe", 0) != 0) continue;
    const double end = dwell_end(a.dwells, i);
    brackets_until(end);
    const double in = dph(d.input_rad_per_s);
    point(end, d.reset ? kNaN : in, d.reset ? in : kNaN);
  }
  brackets_until(a.gyro_time_s);
  point(a.gyro_time_s, kNaN, kNaN);
  const std::array<const char*, 2> names{"upper", "lower"};
  for (std::size_t e = 0; e < 2; ++e) {
    ChartSeries& s = c.add(fmt::format("{} edge bracket", names[e]), mid[e]);
    s.min = std::move(lo[e]);
    s.max = std::move(hi[e]);
  }
  const auto edge = [&](const char* name, double value, double sd) {
    ChartSeries& s = c.add(fmt::format("{} edge {} deg/h", name, with_sd(dph(value), dph(sd))),
                           std::vector<double>(c.x.size(), dph(value)), "dashed");
    s.min.assign(c.x.size(), dph(value - sd));
    s.max.assign(c.x.size(), dph(value + sd));
  };
  edge("upper", a.upper_rad_per_s, a.upper_sd_rad_per_s);
  edge("lower", a.lower_rad_per_s, a.lower_sd_rad_per_s);
  c.add("probe locked (no reset)", locked, "points");
  c.add("probe reset: outside the band", reset, "points");
  c.caption = "Each edge's bracket after every probe, from the level known inside the band to the one known outside "
              "(shaded about its middle): a probe that resets moves the outer end in, one that stays locked the inner "
              "end out, until the bracket is 4 % of the edge's distance from the centre. The dashed lines are the "
              "reported edges with +- sd shaded: the middle of the bracket widened inwards by a probe's resolution "
              "(and, under noise, outwards by two edge scatters), sd its width / sqrt 12.";
  return c;
}

}  // namespace

std::vector<Chart> adaptive_search_charts(const AdaptiveSearchResult& a) {
  if (a.dwells.empty()) return {};
  return {search_chart(a), bracket_chart(a)};
}

}  // namespace foglab
