// `board`: the procedures of a three-axis board (procedures/board_procedure.hpp) as one job: the open-loop
// characterisation of the whole 3x3 k matrix and/or the seed paper's inter-axis procedure on a list of
// (target, injector) pairs, with each axis's closed-form band beside what was measured.
// An inter-axis pair's edges in closed form: the self band's edge moved by -k_tj J / K_s (J in [0, 2 pi): the range
// [shift_lo, shift_hi]) plus the third axis's term -k_tl <R_l> / K_s.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "foglab/config/board_config.hpp"
#include "foglab/core/enum_names.hpp"
#include "foglab/core/result_field.hpp"
#include "foglab/procedures/board_procedure.hpp"

namespace foglab {

enum class BoardProcedure { kBoth, kPaper, kOpenLoop };
inline constexpr std::array kBoardProcedureNames{std::pair{std::string_view("both"), BoardProcedure::kBoth},
                                                 std::pair{std::string_view("paper"), BoardProcedure::kPaper},
                                                 std::pair{std::string_view("open-loop"), BoardProcedure::kOpenLoop}};
constexpr EnumNames<BoardProcedure> enum_names(BoardProcedure) { return kBoardProcedureNames; }

struct InterAxisRequest {
  int target = 0;
  int injector = 1;
  DeadbandOptions sweep;  // in the target's units; zeros: the target's defaults
};

struct BoardRunOptions {
  BoardProcedure procedure = BoardProcedure::kBoth;
  std::vector<InterAxisRequest> pairs;  // the paper's procedure (empty: (0, 1), (1, 2), (2, 0))
  BoardCharacterizeOptions open_loop;
};

// A closed interval of rates written as [lower, upper] deg/h.
using RateInterval = std::array<double, 2>;

struct BoardAxisSummary {
  int axis = 0;
  std::string name;
  std::string file;
  double tau_s = 0.0;
  CrosstalkModel self_crosstalk_model = CrosstalkModel::kNone;
  std::optional<RateInterval> dead_band_theory_rad_per_s;
  std::optional<RateInterval> dead_band_measured_rad_per_s;  // by the first pair that targets this axis
  std::optional<int> measured_by_injector;

  template <class V>
  void visit(V& v) const {
    v("axis", axis, {});
    v("name", name, {});
    v("file", file, {});
    v("tau_s", tau_s, {});
    v("self_crosstalk_model", self_crosstalk_model, {});
    v("dead_band_theory_deg_per_h", dead_band_theory_rad_per_s, {.scale = kDegPerHPerRadPerS});
    v("dead_band_measured_deg_per_h", dead_band_measured_rad_per_s, {.scale = kDegPerHPerRadPerS});
    if (measured_by_injector) v("dead_band_measured_by_injector", *measured_by_injector, {});
  }
};

// One pair's reading against its closed form.
struct InterAxisSummary {
  InterAxisResult run;
  double k_self_configured = 0.0;
  double k_cross_configured = 0.0;
  std::optional<RateInterval> lower_edge_theory_rad_per_s;
  std::optional<RateInterval> upper_edge_theory_rad_per_s;

  template <class V>
  void visit(V& v) const;
};

struct PairTable {
  std::size_t axis = 0;
  std::size_t dac = 0;
  std::string table;
  template <class V>
  void visit(V& v) const {
    v("axis", axis, {});
    v("dac", dac, {});
    v("table", table, {});
  }
};

struct BoardRunResult {
  std::string board;
  BoardProcedure procedure = BoardProcedure::kBoth;
  CrosstalkSource crosstalk_source = CrosstalkSource::kFeedback;
  Matrix3 k_matrix_configured{};
  std::vector<PairTable> pair_tables;  // their terms are 0 in k_matrix_configured
  std::optional<BoardCharacterization> open_loop;
  // Without the open loop: the paper's procedure sees only the diagonal (linear self terms).
  std::array<std::array<std::optional<double>, kBoardAxes>, kBoardAxes> k_matrix_diagonal{};
  std::array<BoardAxisSummary, kBoardAxes> axes;
  std::vector<InterAxisSummary> inter_axis;
  double gyro_time_s = 0.0;

  template <class V>
  void visit(V& v) const;
};

// The pairs the options name (the default three when none), each checked: InputError naming --target/--injector.
std::vector<InterAxisRequest> board_pairs(const BoardRunOptions& options);

// The pairs --target I --injector J (together), or --all-pairs (the six), else the default three (0 by 1, 1 by 2,
// 2 by 0); InputError for one of target/injector alone or with all_pairs.
std::vector<InterAxisRequest> board_pairs_from(std::optional<int> target, std::optional<int> injector, bool all_pairs);

BoardRunResult run_board(const BoardConfig& board, const BoardRunOptions& options);

namespace board_run_detail {

struct OpenLoopView {
  const BoardCharacterization& c;
  template <class V>
  void visit(V& v) const {
    v("levels", c.levels, {});
    v("level_time_s", c.level_time_s, {});
    v("gyro_time_s", c.gyro_time_s, {});
    // Per frozen DAC j: its levels, and every axis i's mean error at each (error_rad[j][i][l]).
    v("level_rad", c.level_rad, {});
    v("error_rad", c.error_rad, {});
  }
};

}  // namespace board_run_detail

template <class V>
void InterAxisSummary::visit(V& v) const {
  const DeadbandResult& db = run.deadband;
  const ResultField rate{.scale = kDegPerHPerRadPerS};
  v("target", run.target, {});
  v("injector", run.injector, {});
  v("lower_deg_per_h", db.lower_rad_per_s, rate);
  v("upper_deg_per_h", db.upper_rad_per_s, rate);
  v("half_width_deg_per_h", db.half_width_rad_per_s(), rate);
  v("center_deg_per_h", db.center_rad_per_s(), rate);
  v("half_width_source", db.source, {});
  v("k_estimate", db.k_estimate, {});
  v("k_self_configured", k_self_configured, {});
  v("k_cross_configured", k_cross_configured, {});
  std::optional<RateInterval> self;
  if (run.self_band_exists) self = RateInterval{run.self_band_rad_per_s.lower_rad, run.self_band_rad_per_s.upper_rad};
  v("self_band_theory_deg_per_h", self, rate);
  v("shift_range_theory_deg_per_h", RateInterval{run.shift_lo_rad_per_s, run.shift_hi_rad_per_s}, rate);
  v("third_axis_shift_deg_per_h", run.third_axis_shift_rad_per_s, rate);
  v("lower_edge_theory_range_deg_per_h", lower_edge_theory_rad_per_s, rate);
  v("upper_edge_theory_range_deg_per_h", upper_edge_theory_rad_per_s, rate);
  v("gyro_time_s", db.gyro_time_s, {});
}

template <class V>
void BoardRunResult::visit(V& v) const {
  v("board", board, {});
  v("procedure", procedure, {});
  v("crosstalk_source", crosstalk_source, {});
  v("k_matrix_configured", k_matrix_configured, {});
  v("pair_tables", pair_tables, {});
  if (open_loop) {
    v("k_matrix_estimate", open_loop->k_estimate, {});
    v("k_matrix_sd", open_loop->k_sd, {});
    v("method", std::string_view("open-loop"), {});
    v("open_loop", board_run_detail::OpenLoopView{*open_loop}, {});
  } else {
    v("k_matrix_estimate", k_matrix_diagonal, {});
    v("method", std::string_view("paper (the diagonal only)"), {});
  }
  v("axes", axes, {});
  v("inter_axis", inter_axis, {});
  v("gyro_time_s", gyro_time_s, {});
}

}  // namespace foglab
