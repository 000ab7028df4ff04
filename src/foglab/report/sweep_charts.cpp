#include "foglab/report/sweep_charts.hpp"

#include <cmath>
#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "foglab/core/constants.hpp"
#include "foglab/procedures/swept_loop_model.hpp"

namespace foglab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> to_deg_per_h(std::span<const double> rad_per_s) {
  std::vector<double> v(rad_per_s.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = rad_per_s_to_deg_per_h(rad_per_s[i]);
  return v;
}

// Time chart and rate chart of a sweep given per point (block or sample): time, input, output, model (NaN: none).
std::vector<Chart> two_charts(std::span<const double> time_s, std::span<const double> input,
                              std::span<const double> output, std::span<const double> model, const std::string& what,
                              std::optional<std::pair<double, double>> band,
                              std::optional<std::pair<double, double>> zero_time) {
  const bool has_model = !model.empty();
  const DecimatedSeries in = decimate_envelope(time_s, input, kReportMaxPoints);
  const DecimatedSeries out = decimate_envelope(time_s, output, kReportMaxPoints);
  DecimatedSeries mod;
  if (has_model) mod = decimate_envelope(time_s, model, kReportMaxPoints);

  Chart t = make_chart("sweep-time", "Output and applied rate against time (Fig. 6a)", "time (s)", "rate (deg/h)");
  t.x = out.x;
  t.add("applied (input) rate", in);
  t.add("gyro output (" + what + ")", out);
  if (has_model) t.add("fitted model", mod.y, "dashed");
  if (zero_time) t.shades.push_back({zero_time->first, zero_time->second, "zero-output interval (time)"});
  t.caption = out.bucket > 1 ? "Decimated for display: each point is the mean of " + std::to_string(out.bucket) + " " +
                                   what + ", the thin lines and the band their min and max."
                             : "Every " + what + " shown.";

  Chart r =
      make_chart("sweep-rate", "Output against applied rate, dead band shaded (Fig. 6b)",
                 "applied (input) rate (deg/h)", "output (deg/h)");
  r.x = in.y;
  r.add("gyro output (" + what + ")", out, "points");
  r.add("output = input", in.y, "dashed");
  if (has_model) r.add("fitted model", mod.y, "line");
  if (band) r.shades.push_back({band->first, band->second, "dead band"});
  r.caption = "The gyro's output against the rate it should read; the dead band is where the output stays at its "
              "plateau while the applied rate moves.";
  sort_by_x(r);
  return {t, r};
}

}  // namespace

std::vector<Chart> sweep_charts(const GyroConfig& config, const DeadbandResult& r) {
  const SweepRecord& rec = r.record;
  const std::vector<double> in = to_deg_per_h(rec.input_rad_per_s);
  const std::vector<double> out = to_deg_per_h(rec.output_rad_per_s);
  std::vector<double> model;
  if (r.fit_ok && r.fit.window.last > r.fit.window.first) {
    model.assign(rec.size(), kNaN);
    const SweptLoopModel m(config);
    const std::vector<double> p =
        m.predict(rec, r.fit.params, r.fit.window.first, r.fit.window.last, r.fit.window.initial_ramp_rad);
    for (std::size_t i = 0; i < p.size() && r.fit.window.first + i < model.size(); ++i) {
      model[r.fit.window.first + i] = rad_per_s_to_deg_per_h(p[i]);
    }
  }
  std::optional<std::pair<double, double>> band;
  if (r.source != BandSource::kNone) {
    band = {{rad_per_s_to_deg_per_h(r.lower_rad_per_s), rad_per_s_to_deg_per_h(r.upper_rad_per_s)}};
  }
  std::optional<std::pair<double, double>> zero_time;
  if (r.raw.found) zero_time = {{r.raw.start_s, r.raw.end_s}};
  return two_charts(rec.time_s, in, out, model, "block means", band, zero_time);
}

std::vector<Chart> log_sweep_charts(const LogSweep& s) {
  std::vector<Chart> charts =
      two_charts(s.time_s, s.applied_deg_per_h, s.output_deg_per_h, s.model_deg_per_h, "samples", s.band_deg_per_h,
                 s.zero_output_time_s);
  Chart b =
      make_chart("block-averages", "Block averages: output against applied rate", "applied rate (deg/h)",
                 "output (deg/h)");
  std::vector<double> out, lo, hi;
  for (const Block& k : s.blocks) {
    b.x.push_back(k.applied);
    out.push_back(k.output);
    lo.push_back(k.output - k.output_se);
    hi.push_back(k.output + k.output_se);
  }
  ChartSeries& o = b.add("block mean output", out, "points");
  o.min = lo;
  o.max = hi;
  o.min_label = "- 1 se";
  o.max_label = "+ 1 se";
  b.add("output = applied", b.x, "dashed");
  if (s.band_deg_per_h) b.shades.push_back({s.band_deg_per_h->first, s.band_deg_per_h->second, "dead band"});
  b.caption = "The block means the analysis reads the zero-output interval from, with +-1 standard error.";
  sort_by_x(b);
  charts.push_back(std::move(b));
  return charts;
}

std::vector<Chart> log_analysis_charts(const SweepLog& log, const AnalyzeResult& r) {
  const std::vector<double> time_s = log.time_s;
  const std::vector<double> applied = to_deg_per_h(log.applied_rad_per_s);
  const std::vector<double> output = to_deg_per_h(log.output_rad_per_s);
  std::vector<Block> blocks = r.blocks;
  for (Block& b : blocks) {
    for (double* x : {&b.applied, &b.applied_min, &b.applied_max, &b.output, &b.output_se}) {
      *x = rad_per_s_to_deg_per_h(*x);
    }
  }
  LogSweep sweep{time_s, applied, output, blocks, std::nullopt, std::nullopt, {}};
  if (r.lower_rad_per_s && r.upper_rad_per_s) {
    sweep.band_deg_per_h = {{rad_per_s_to_deg_per_h(*r.lower_rad_per_s), rad_per_s_to_deg_per_h(*r.upper_rad_per_s)}};
  }
  if (r.zero_output_interval) sweep.zero_output_time_s = {{r.zero_output_interval->start_s, r.zero_output_interval->end_s}};
  std::vector<Chart> charts = log_sweep_charts(sweep);
  if (r.procedure && r.stand_in) {
    for (Chart& c : sweep_charts(*r.stand_in, *r.procedure)) {
      c.id = "record-" + c.id;
      c.title = "The swept-model fit on the log's record: " + c.title;
      charts.push_back(std::move(c));
    }
  }
  return charts;
}

}  // namespace foglab
