// `foglab board BOARD.toml [--procedure both|paper|open-loop] [--target I --injector J | --all-pairs]
//  [--levels L --level-time T] [--from R1 --to R2 --sweep-rate S]`: the procedures of a three-axis board
// (procedures/board_procedure.hpp). The open-loop characterisation recovers the whole 3x3 matrix; the seed paper's
// inter-axis procedure (axis J's DAC as the injector for axis I) reads axis I's dead band, by default for the three
// pairs (0 by 1, 1 by 2, 2 by 0). --json: k_matrix_configured, k_matrix_estimate (3x3), each axis's dead band.
#include <iostream>
#include <memory>
#include <optional>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/help_text.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/config/board_config.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/error.hpp"
#include "foglab/io/result_json.hpp"
#include "foglab/procedures/board_run.hpp"
#include "foglab/procedures/command_arguments.hpp"
#include "foglab/report/result_tables.hpp"

namespace foglab::cli {
namespace {

struct BoardCliOptions {
  std::string board_path;
  CommonOptions common;
  std::optional<std::int64_t> seed;
  BoardArguments run;  // --procedure, --target, --injector, --all-pairs, --levels, --level-time, the sweep
                      // (procedures/command_arguments.hpp)
};

int run_board_cli(const BoardCliOptions& o) {
  BoardConfig board = load_board_config(o.board_path);
  if (o.seed) apply_board_seed(board, *o.seed);
  const BoardRunOptions opt = board_options_from(o.run, board);
  const BoardRunResult r = run_board(board, opt);
  if (o.common.json) {
    print_json(to_json(r));
  } else {
    std::cout << board_text(board, o.board_path, r);
  }
  return 0;
}

}  // namespace

Command register_board(CLI::App& root) {
  auto o = std::make_shared<BoardCliOptions>();
  CLI::App* app = root.add_subcommand("board", "three-axis board: inter-axis crosstalk matrix and dead bands");
  app->add_option("board", o->board_path, "board configuration (TOML)")->required()->type_name("BOARD.toml");
  add_seed_option(*app, o->seed, kMaxBoardSeed, "override every axis's [noise] seed (axis i gets seed + i)");
  add_output_options(*app, o->common);
  app->add_option("--procedure", o->run.procedure, "both | paper | open-loop")
      ->check(CLI::IsMember({"both", "paper", "open-loop"}));
  app->add_option("--target", o->run.target, "paper's procedure: the axis under test (0, 1, 2)")
      ->type_name("I")
      ->check(whole_number_in(0, kBoardAxes - 1));
  app->add_option("--injector", o->run.injector, "paper's procedure: the axis whose DAC injects")
      ->type_name("J")
      ->check(whole_number_in(0, kBoardAxes - 1));
  app->add_flag("--all-pairs", o->run.all_pairs, "paper's procedure on all six (target, injector) pairs");
  // Decimal syntax here; the range [3, 10000] is characterize_board()'s own.
  app->add_option("--levels", o->run.levels, "open loop: DAC levels per axis")
      ->type_name("L")
      ->check(whole_number<int>());
  app->add_option("--level-time", o->run.level_time_s, duration_help("open loop: gyro time per level (0: from the noise)"))
      ->type_name("T")
      ->check(duration_in_seconds());
  add_sweep_options(*app, o->run.sweep, "each sweep");
  return {app, [o] { return run_board_cli(*o); }};
}

}  // namespace foglab::cli
