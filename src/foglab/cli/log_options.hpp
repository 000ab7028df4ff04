// The options `allan` and `analyze` share for reading a log (procedures/rate_log.hpp LogOptions): LOG, which
// columns, the rate unit, the nominal sample rate, the row limit.
#pragma once

#include <cstddef>

#include <CLI/CLI.hpp>

#include "foglab/procedures/rate_log.hpp"

namespace foglab::cli {

// Adds LOG and its options; --max-rows defaults to `default_max_rows`.
void add_log_options(CLI::App& app, LogOptions& options, bool with_applied, std::size_t default_max_rows);

}  // namespace foglab::cli
