#include "foglab/cli/report_options.hpp"

#include "foglab/cli/option_checks.hpp"

namespace foglab::cli {

void add_report_options(CLI::App& app, ReportOptions& o) {
  app.add_option("--report", o.path, "write a self-contained HTML report (charts and every reported number)")
      ->type_name("FILE.html")
      ->check(non_empty_file_name());
  app.add_flag("--progress", o.progress, "progress on stderr even with --json or when stderr is not a terminal");
}

void check_report_option(const ReportOptions& o) {
  if (!o.path.empty()) check_report_path(o.path);
}

std::unique_ptr<Progress> make_command_progress(const std::string& command, double total, const std::string& unit,
                                                const CommonOptions& common, const ReportOptions& report) {
  return make_progress("foglab " + command, total, unit, report.progress, common.quiet, common.json);
}

}  // namespace foglab::cli
