#include "foglab/procedures/command_arguments.hpp"

#include <utility>
#include <vector>

#include <fmt/format.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/core/error.hpp"
#include "foglab/core/quantity.hpp"
#include "foglab/procedures/allan_log.hpp"

namespace foglab {

SimulateOptions simulate_options_from(const SimulateArguments& o, const GyroConfig& config) {
  const DerivedQuantities d = derive(config);
  SimulateOptions opt;
  opt.applied_rate_rad_per_s = parse_rate_arg(o.rate, "--rate", d);
  opt.duration_s = parse_duration_s(o.duration, "--duration");
  opt.engine = parse_enum<EngineKind>(o.engine, "--engine");
  opt.trace_path = o.out;
  check_unambiguous_rate(opt.applied_rate_rad_per_s + d.earth_rate_input_rad_per_s, "--rate", o.rate, config);
  simulate_steps(config, opt);
  return opt;
}

CharacterizeRun characterize_run_from(const CharacterizeArguments& o) {
  return {parse_enum<EngineKind>(o.engine, "--engine"), {.points = o.points, .taus_per_point = o.taus}};
}

InjectOptions inject_options_from(const InjectArguments& o, const GyroConfig& config) {
  InjectOptions opt;
  opt.format = inject_format_for(o.out, o.format.empty() ? std::optional<InjectFormat>()
                                                         : parse_enum<InjectFormat>(o.format, "--format"));
  opt.rate_rad_per_s = parse_rate_arg(o.rate, "--rate", derive(config));
  opt.taus = o.taus;
  opt.out_path = o.out;
  opt.rate_label = o.rate;
  opt.accumulator_start = parse_enum<AccumulatorStart>(o.accumulator_start, "--accumulator-start");
  opt.force = o.force;
  return opt;
}

AllanOptions allan_options_from(const AllanArguments& o) {
  AllanOptions opt;
  parse_allan_taus(o.taus, opt);
  check_number_in(o.confidence, "--confidence", kAllanConfidenceRange);
  opt.modified = o.modified;
  opt.confidence = o.confidence;
  return opt;
}

AnalyzeOptions analyze_options_from(const AnalyzeArguments& o) {
  AnalyzeOptions a;
  if (!o.ramp_reset.empty()) a.ramp_reset = parse_enum<RampReset>(o.ramp_reset, "--ramp-reset");
  if (o.block != 0 && !(o.block >= 1 && o.block <= kMaxAnalyzeBlock)) {
    throw InputError(fmt::format("--block: must be a whole number in [1, {}] (got '{}')", kMaxAnalyzeBlock, o.block));
  }
  a.block_samples = static_cast<std::size_t>(o.block);
  return a;
}

BoardRunOptions board_options_from(const BoardArguments& o, const BoardConfig& board) {
  BoardRunOptions opt;
  opt.procedure = parse_enum<BoardProcedure>(o.procedure, "--procedure");
  const bool paper = opt.procedure != BoardProcedure::kOpenLoop;
  if (!paper && (o.target || o.injector || o.all_pairs || !o.sweep.from.empty() || !o.sweep.to.empty() ||
                 !o.sweep.sweep_rate.empty())) {
    throw InputError("--target, --injector, --all-pairs, --from, --to, --sweep-rate: only with the paper's procedure");
  }
  if (paper) {
    opt.pairs = board_pairs_from(o.target, o.injector, o.all_pairs);
    opt.pairs = board_pairs(opt);
    for (InterAxisRequest& p : opt.pairs) {
      const GyroConfig& axis = board.axes[static_cast<std::size_t>(p.target)];
      const DerivedQuantities d = derive(axis);
      parse_sweep_arguments(o.sweep, d, d.earth_rate_input_rad_per_s, axis, p.sweep);
    }
  }
  opt.open_loop = {.levels = o.levels, .level_time_s = o.level_time_s};
  return opt;
}

void apply_board_seed(BoardConfig& board, std::int64_t seed) {
  if (seed < 0 || seed > kMaxBoardSeed) {
    throw InputError(fmt::format("--seed: must be a whole number in [0, {}] (got '{}')", kMaxBoardSeed, seed));
  }
  for (std::size_t i = 0; i < board.axes.size(); ++i) board.axes[i].noise.seed = seed + static_cast<std::int64_t>(i);
}

}  // namespace foglab
