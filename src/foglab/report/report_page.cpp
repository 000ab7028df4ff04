#include "foglab/report/report_page.hpp"
#include "foglab/report/report_summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "foglab/core/error.hpp"
#include "foglab/io/atomic_file.hpp"
#include "foglab/report/report_assets.hpp"

#ifndef FOGLAB_VERSION
#define FOGLAB_VERSION "0.0.0"
#endif

namespace foglab {
namespace {

// NaN and infinities become null: a gap in a uPlot series.
nlohmann::ordered_json numbers(const std::vector<double>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (double x : v) {
    if (std::isfinite(x)) a.push_back(x);
    else a.push_back(nullptr);
  }
  return a;
}

nlohmann::ordered_json chart_json(const Chart& c) {
  nlohmann::ordered_json j;
  j["id"] = c.id;
  j["title"] = c.title;
  j["x_label"] = c.x_label;
  j["y_label"] = c.y_label;
  j["y2_label"] = c.y2_label;
  j["log_x"] = c.log_x;
  j["log_y"] = c.log_y;
  j["caption"] = c.caption;
  j["x"] = numbers(c.x);
  nlohmann::ordered_json series = nlohmann::ordered_json::array();
  for (const ChartSeries& s : c.series) {
    if (s.y.size() != c.x.size() || (!s.min.empty() && (s.min.size() != s.y.size() || s.max.size() != s.y.size()))) {
      throw InternalError("report chart '" + c.id + "': series '" + s.label + "' is not aligned with x");
    }
    nlohmann::ordered_json sj = {{"label", s.label}, {"style", s.style}, {"axis", s.axis}, {"y", numbers(s.y)}};
    if (!s.min.empty()) {
      sj["min"] = numbers(s.min);
      sj["max"] = numbers(s.max);
      sj["min_label"] = s.min_label;
      sj["max_label"] = s.max_label;
    }
    series.push_back(std::move(sj));
  }
  j["series"] = series;
  nlohmann::ordered_json shades = nlohmann::ordered_json::array();
  for (const ChartShade& s : c.shades) {
    if (!std::isfinite(s.from) || !std::isfinite(s.to)) continue;
    shades.push_back({{"from", s.from}, {"to", s.to}, {"label", s.label}});
  }
  j["shades"] = shades;
  return j;
}

// The JSON goes into a <script type="application/json">: '<' can only stand inside its strings, where \u003c is
// the same character, so no "</script>" or "<!--" in a label can end the element.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char ch : json) {
    if (ch == '<') out += "\\u003c";
    else out += ch;
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

}  // namespace

ChartSeries& Chart::add(std::string label, std::vector<double> y, std::string style, int axis) {
  ChartSeries s;
  s.label = std::move(label);
  s.y = std::move(y);
  s.style = std::move(style);
  s.axis = axis;
  series.push_back(std::move(s));
  return series.back();
}

ChartSeries& Chart::add(std::string label, const DecimatedSeries& d, std::string style, int axis) {
  ChartSeries& s = add(std::move(label), d.y, std::move(style), axis);
  if (d.bucket > 1) {
    s.min = d.min;
    s.max = d.max;
  }
  return s;
}

Chart make_chart(std::string id, std::string title, std::string x_label, std::string y_label) {
  Chart c;
  c.id = std::move(id);
  c.title = std::move(title);
  c.x_label = std::move(x_label);
  c.y_label = std::move(y_label);
  return c;
}

void sort_by_x(Chart& c) {
  std::vector<std::size_t> order(c.x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.x[a] < c.x[b]; });
  auto permute = [&](std::vector<double>& v) {
    if (v.size() != order.size()) return;
    std::vector<double> p(v.size());
    for (std::size_t i = 0; i < order.size(); ++i) p[i] = v[order[i]];
    v = std::move(p);
  };
  permute(c.x);
  for (ChartSeries& s : c.series) {
    permute(s.y);
    permute(s.min);
    permute(s.max);
  }
}

std::string foglab_version() { return FOGLAB_VERSION; }

std::string render_report_html(const ReportPage& page) {
  nlohmann::ordered_json data;
  data["format"] = "foglab-report-1";
  data["command"] = page.command;
  data["title"] = page.title;
  data["version"] = foglab_version();
  data["config"] = page.config;
  data["result"] = page.result;
  data["summary"] = report_summary(page.command, page.result);
  nlohmann::ordered_json charts = nlohmann::ordered_json::array();
  for (const Chart& c : page.charts) charts.push_back(chart_json(c));
  data["charts"] = charts;
  // The result must be printable JSON (print_json refuses non-finite numbers), so dump() cannot meet a NaN there.
  const std::string json = script_safe(data.dump());

  std::string html;
  html.reserve(json.size() + report_assets::uplot_js.size() + 16384);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
          "style-src 'unsafe-inline'; img-src data:\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + html_escape(page.title) + "</title>\n";
  html += "<style>\n";
  html += report_assets::uplot_css;
  html += "\n</style>\n<style>\n";
  html += report_assets::page_css;
  html += "\n</style>\n</head>\n<body>\n<main id=\"report\"><noscript>This report draws its charts with "
          "JavaScript.</noscript></main>\n";
  html += "<script type=\"application/json\" id=\"foglab-data\">";
  html += json;
  html += "</script>\n<script>\n";
  html += report_assets::uplot_js;
  html += "\n</script>\n<script>\n";
  html += report_assets::page_js;
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

void check_report_path(const std::string& path) {
  if (path.empty()) throw InputError("--report: empty file name");
  const std::filesystem::path p(path);
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError("--report: " + path + ": folder '" + dir.string() + "' does not exist");
  }
  if (std::filesystem::is_directory(p, ec)) throw InputError("--report: " + path + ": is a folder");
  const std::filesystem::file_status st = std::filesystem::status(p, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw InputError("--report: " + path + ": not a regular file; foglab writes only regular files");
  }
}

void write_report(const std::string& path, const ReportPage& page) {
  check_report_path(path);
  AtomicFile file(path);
  file.write(render_report_html(page));
  file.commit();
}

void write_command_report(const std::string& path, const std::string& command, const std::string& title,
                          nlohmann::ordered_json config, const nlohmann::ordered_json& result,
                          std::vector<Chart> charts) {
  if (path.empty()) return;
  ReportPage page;
  page.command = command;
  page.title = title;
  page.config = std::move(config);
  page.result = result;
  page.charts = std::move(charts);
  write_report(path, page);
}

}  // namespace foglab
