// The options of the commands that can write an HTML report and show progress: --report FILE.html (the page of
// report/report_page.hpp, written atomically) and --progress (progress on stderr even with --json or when stderr
// is not a terminal; see progress.hpp for when it shows by itself).
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "foglab/cli/common.hpp"
#include "foglab/io/progress.hpp"
#include "foglab/report/report_page.hpp"

namespace foglab::cli {

struct ReportOptions {
  std::string path;  // "" = no report
  bool progress = false;
};

void add_report_options(CLI::App& app, ReportOptions& options);

// Checks --report's folder before the run (one line, exit 2, when it is missing).
void check_report_option(const ReportOptions& options);

// The progress reporter for `command` with these options (nullptr: silent).
std::unique_ptr<Progress> make_command_progress(const std::string& command, double total, const std::string& unit,
                                                const CommonOptions& common, const ReportOptions& report);

}  // namespace foglab::cli
