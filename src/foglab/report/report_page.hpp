// A self-contained HTML report: one page holding uPlot's JS and CSS (embedded in the binary at build time, see
// report_assets.hpp), the page's renderer (report_page.js) and the data as one JSON object:
//   {"format": "foglab-report-1", "command", "title", "version", "config", "result", "summary", "charts": [...]}
// `summary` (report_summary.hpp) names the results of the card at the top of the page, by their paths in `result`.
// `result` is the very object the command prints with --json; the header of the page shows every scalar of it (and
// every array of at most 64 numbers), each in an element with data-key = its path ("fit.lower_deg_per_h",
// "tau_s[3]"), so a test can compare the page with the --json output. Charts are aligned x/y series (NaN: no point),
// with optional min/max envelopes (envelope_decimator.hpp) and shaded x-ranges. Nothing is fetched at view time;
// a Content-Security-Policy of default-src 'none' makes the browser refuse any request the page might try.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "foglab/analysis/envelope_decimator.hpp"

namespace foglab {

// Points per trace at most: past this the decimation keeps min/max envelopes (envelope_decimator.hpp).
inline constexpr std::size_t kReportMaxPoints = 4000;

struct ChartSeries {
  std::string label;
  std::vector<double> y;         // aligned with Chart::x; NaN: no point
  std::vector<double> min, max;  // the envelope, empty or aligned with y
  std::string min_label = "min";  // legend names of the envelope's edges (an interval: "lower", "upper")
  std::string max_label = "max";
  std::string style = "line";    // "line" | "points" | "dashed" | "bars" (a histogram: one bar per x)
  int axis = 0;                  // 0: the left y axis, 1: the right one
};

struct ChartShade {
  double from = 0.0;  // x range
  double to = 0.0;
  std::string label;
};

struct Chart {
  std::string id;
  std::string title;
  std::string x_label, y_label, y2_label;
  bool log_x = false;
  bool log_y = false;
  std::vector<double> x;
  std::vector<ChartSeries> series;
  std::vector<ChartShade> shades;
  std::string caption;

  ChartSeries& add(std::string label, std::vector<double> y, std::string style = "line", int axis = 0);
  // A decimated trace: its y, with its envelope when the buckets hold more than one sample.
  ChartSeries& add(std::string label, const DecimatedSeries& d, std::string style = "line", int axis = 0);
};

// A chart with its identity and axis labels; data, shades and caption are added to it.
Chart make_chart(std::string id, std::string title, std::string x_label, std::string y_label);

// Orders the chart's points by x (uPlot's aligned data wants x ascending), every series permuted alike.
void sort_by_x(Chart& chart);

struct ReportPage {
  std::string command;
  std::string title;
  nlohmann::ordered_json config;  // the configuration (null for a log's analysis without a gyro)
  nlohmann::ordered_json result;  // the --json object
  std::vector<Chart> charts;
};

std::string render_report_html(const ReportPage& page);

// Throws InputError naming --report when `path`'s folder does not exist or is not a folder (checked before a
// run, so a long run does not end in a failed write).
void check_report_path(const std::string& path);

// Writes the page atomically (io/atomic_file.hpp).
void write_report(const std::string& path, const ReportPage& page);

// A command's page (titled `title`, with its --json object and charts) written to `path`; nothing when path is "".
void write_command_report(const std::string& path, const std::string& command, const std::string& title,
                          nlohmann::ordered_json config, const nlohmann::ordered_json& result,
                          std::vector<Chart> charts);

// The foglab version the page carries.
std::string foglab_version();

}  // namespace foglab
