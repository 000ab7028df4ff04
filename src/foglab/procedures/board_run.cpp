#include "foglab/procedures/board_run.hpp"

#include "foglab/config/derived.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"

namespace foglab {

std::vector<InterAxisRequest> board_pairs(const BoardRunOptions& o) {
  if (o.procedure == BoardProcedure::kOpenLoop) return {};
  std::vector<InterAxisRequest> pairs = o.pairs;
  if (pairs.empty()) pairs = {{0, 1, {}}, {1, 2, {}}, {2, 0, {}}};
  for (const InterAxisRequest& p : pairs) {
    if (p.target < 0 || p.target >= kBoardAxes || p.injector < 0 || p.injector >= kBoardAxes ||
        p.target == p.injector) {
      throw InputError("--target and --injector: two different axes among 0, 1, 2");
    }
  }
  return pairs;
}

std::vector<InterAxisRequest> board_pairs_from(std::optional<int> target, std::optional<int> injector, bool all_pairs) {
  if (target || injector) {
    if (!target || !injector) throw InputError("--target and --injector go together");
    if (all_pairs) throw InputError("--all-pairs: not with --target/--injector");
    return {{*target, *injector, {}}};
  }
  if (all_pairs) return {{0, 1, {}}, {0, 2, {}}, {1, 0, {}}, {1, 2, {}}, {2, 0, {}}, {2, 1, {}}};
  return {{0, 1, {}}, {1, 2, {}}, {2, 0, {}}};
}

BoardRunResult run_board(const BoardConfig& board, const BoardRunOptions& o) {
  const std::vector<InterAxisRequest> pairs = board_pairs(o);
  BoardRunResult r;
  r.board = board.name;
  r.procedure = o.procedure;
  r.crosstalk_source = board.source;
  r.k_matrix_configured = board.matrix_k;
  for (std::size_t i = 0; i < board.axes.size(); ++i) {
    for (std::size_t j = 0; j < board.axes.size(); ++j) {
      if (board.has_pair_table(i, j)) r.pair_tables.push_back({i, j, board.pair_table_file[i][j]});
    }
  }
  if (o.procedure != BoardProcedure::kPaper) {
    // Three DACs frozen in turn at L levels of T each: at most 1e7 s of gyro time, as the other procedures.
    if (3.0 * o.open_loop.levels * o.open_loop.level_time_s > 1e7) {
      throw InputError("--levels, --level-time: 3 x L x T = " +
                       std::to_string(3.0 * o.open_loop.levels * o.open_loop.level_time_s) +
                       " s of gyro time; at most 1e7 s");
    }
    r.open_loop = characterize_board(board, o.open_loop);
    r.gyro_time_s += r.open_loop->gyro_time_s;
  }
  for (const InterAxisRequest& p : pairs) {
    InterAxisSummary s;
    s.run = run_inter_axis(board, p.target, p.injector, p.sweep);
    const auto t = static_cast<std::size_t>(p.target);
    s.k_self_configured = board.matrix_k[t][t];
    s.k_cross_configured = board.matrix_k[t][static_cast<std::size_t>(p.injector)];
    const InterAxisResult& x = s.run;
    if (x.self_band_exists) {
      const double third = x.third_axis_shift_rad_per_s;
      const double lo = x.self_band_rad_per_s.lower_rad;
      const double hi = x.self_band_rad_per_s.upper_rad;
      s.lower_edge_theory_rad_per_s = RateInterval{lo + x.shift_lo_rad_per_s + third, lo + x.shift_hi_rad_per_s + third};
      s.upper_edge_theory_rad_per_s = RateInterval{hi + x.shift_lo_rad_per_s + third, hi + x.shift_hi_rad_per_s + third};
    }
    r.gyro_time_s += x.deadband.gyro_time_s;
    r.inter_axis.push_back(std::move(s));
  }
  for (int a = 0; a < kBoardAxes; ++a) {
    const auto ai = static_cast<std::size_t>(a);
    const GyroConfig& c = board.axes[ai];
    BoardAxisSummary& x = r.axes[ai];
    x.axis = a;
    x.name = c.name;
    x.file = board.axis_paths[ai];
    x.tau_s = derive(c).tau_s;
    x.self_crosstalk_model = c.crosstalk.model;
    if (const auto band = lock_interval_rate_rad_per_s(c)) x.dead_band_theory_rad_per_s = RateInterval{band->lower_rad, band->upper_rad};
    for (const InterAxisSummary& s : r.inter_axis) {
      if (s.run.target != a || x.dead_band_measured_rad_per_s) continue;  // the first pair that found one
      const DeadbandResult& db = s.run.deadband;
      if (db.source != BandSource::kNone) x.dead_band_measured_rad_per_s = RateInterval{db.lower_rad_per_s, db.upper_rad_per_s};
      x.measured_by_injector = s.run.injector;
    }
    if (!r.open_loop) {
      for (const InterAxisSummary& s : r.inter_axis) {
        if (s.run.target == a && c.crosstalk.model == CrosstalkModel::kLinear) r.k_matrix_diagonal[ai][ai] = s.run.deadband.k_estimate;
      }
    }
  }
  return r;
}

}  // namespace foglab
