// The options of simulate, characterize, inject, allan, analyze and board as the CLI's options and the Python keywords give
// them (text, with the CLI's defaults), and the library's options from them, checked with the CLI's one-line
// messages naming the option (deadband's: deadband_arguments.hpp; suppression's: suppression_comparison.hpp).
// The ranges the CLI's parser checks as it reads an option (cli/option_checks.hpp number_in) are checked here too.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "foglab/analysis/allan_analysis.hpp"
#include "foglab/config/board_config.hpp"
#include "foglab/config/gyro_config.hpp"
#include "foglab/core/number_range.hpp"
#include "foglab/loop/characterize.hpp"
#include "foglab/procedures/board_run.hpp"
#include "foglab/procedures/constant_rate_run.hpp"
#include "foglab/procedures/injector_sequence.hpp"
#include "foglab/procedures/log_analysis.hpp"
#include "foglab/procedures/rate_arguments.hpp"

namespace foglab {

// `simulate`: the applied rate (inside the loop's unambiguous range with the earth rate), the duration (as
// simulate_steps takes it), the engine, the trace file.
struct SimulateArguments {
  std::string rate = "0";        // deg/h unless suffixed
  std::string duration = "10";   // s unless suffixed
  std::string engine = "phase";  // phase | sample
  std::string out;               // the output trace (.csv or .npy)
};
SimulateOptions simulate_options_from(const SimulateArguments& arguments, const GyroConfig& config);

// `characterize`: by default the sample engine (e(R) emerging from the detection board), 64 levels, 200 taus each.
struct CharacterizeArguments {
  int points = CharacterizeOptions{}.points;
  std::int64_t taus = CharacterizeOptions{}.taus_per_point;
  std::string engine = "sample";
};
struct CharacterizeRun {
  EngineKind engine = EngineKind::kSample;
  CharacterizeOptions options;
};
CharacterizeRun characterize_run_from(const CharacterizeArguments& arguments);

// `inject`: the rate, the number of transit times, the accumulator's start, --force, the format ("" : from out's extension, else csv; as
// inject_format_for decides) and the file ("" : the text goes to InjectOptions::text, set by the caller).
struct InjectArguments {
  std::string rate;
  std::int64_t taus = 0;
  std::string format;
  std::string out;
  std::string accumulator_start = "zero";  // zero | half
  bool force = false;                      // more than kInjectTausWithoutForce taus
};
InjectOptions inject_options_from(const InjectArguments& arguments, const GyroConfig& config);

// `allan`: the tau grid or list (parse_allan_taus), the modified deviation, the intervals' confidence: up to
// 1 - 1e-6 (4.9 sigma; beyond, (1 + P) / 2 rounds toward 1 in double and the chi-square quantile of the interval's
// lower end overflows: 0.9999999999999999 did).
struct AllanArguments {
  std::string taus = "octave";
  bool modified = false;
  double confidence = 0.683;
};
inline constexpr NumberRange kAllanConfidenceRange{.min = 0.0, .max = 0.999999, .min_open = true};
AllanOptions allan_options_from(const AllanArguments& arguments);

// `analyze`: the reset architecture ("" : the gyro's, else bipolar) and the samples per displayed block (0: 1/400 of
// the log; at most 1e12, far beyond any log that fits in memory).
struct AnalyzeArguments {
  std::string ramp_reset;
  std::int64_t block = 0;
};
inline constexpr std::int64_t kMaxAnalyzeBlock = 1'000'000'000'000;
AnalyzeOptions analyze_options_from(const AnalyzeArguments& arguments);

// `board`: the procedure; for the paper's, the pairs (one target/injector pair, all six, or by default (0, 1),
// (1, 2), (2, 0)) and their sweeps in each target axis's units (lsb differs by axis); the open loop's levels.
struct BoardArguments {
  std::string procedure = "both";  // both | paper | open-loop
  std::optional<int> target;
  std::optional<int> injector;
  bool all_pairs = false;
  int levels = BoardCharacterizeOptions{}.levels;
  double level_time_s = BoardCharacterizeOptions{}.level_time_s;  // 0: from the noise
  SweepArguments sweep;
};
// Every pair's sweep is checked before the first run: a bad --from fails at once, not after the open-loop part.
BoardRunOptions board_options_from(const BoardArguments& arguments, const BoardConfig& board);
// --seed of a board: axis i gets seed + i; InputError outside [0, 2^62].
inline constexpr std::int64_t kMaxBoardSeed = std::int64_t{1} << 62;
void apply_board_seed(BoardConfig& board, std::int64_t seed);

}  // namespace foglab
