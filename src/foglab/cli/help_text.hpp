// What --help says: the units every rate, duration and angle option accepts (core/quantity.hpp's spellings, so
// the help lists what the parser takes), and a formatter that shows every option's default.
#pragma once

#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace foglab::cli {

// "<what> (deg/h unless suffixed: deg/h (dph), deg/s (dps), rad/s, lsb)"; `bare` is the unit of a bare number.
std::string rate_help(const std::string& what, std::string_view bare = "deg/h");
// "<what> (s unless suffixed: s, ms, min, h)"
std::string duration_help(const std::string& what);
// "<what> (deg unless suffixed: deg, rad, mrad)"
std::string angle_help(const std::string& what);

// CLI11's formatter, with each option's captured default as "[default: X]" after its description (flags and
// options without a default show none; their descriptions say what an absent option means).
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option_desc(const CLI::Option* opt) const override;
  std::string make_option_opts(const CLI::Option* opt) const override;
};

// Sets the formatter and default capture on `app` before its subcommands are added (they inherit both).
void use_help_formatter(CLI::App& app);

// `foglab`, `foglab help`: what foglab is, each command with its one-line description, and where to start.
std::string overview_text(const CLI::App& app);

}  // namespace foglab::cli
