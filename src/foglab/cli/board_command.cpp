// `foglab board BOARD.toml [--procedure both|paper|open-loop] [--target I --injector J | --all-pairs]
//  [--levels L --level-time T] [--from R1 --to R2 --sweep-rate S]`: the procedures of a three-axis board
// (procedures/board_procedure.hpp). The open-loop characterisation recovers the whole 3x3 matrix; the seed paper's
// inter-axis procedure (axis J's DAC as the injector for axis I) reads axis I's dead band, by default for the three
// pairs (0 by 1, 1 by 2, 2 by 0). --json: k_matrix_configured, k_matrix_estimate (3x3), each axis's dead band.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "foglab/cli/command.hpp"
#include "foglab/cli/common.hpp"
#include "foglab/cli/option_checks.hpp"
#include "foglab/config/board_config.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "foglab/loop/lock_theory.hpp"
#include "foglab/procedures/board_procedure.hpp"

namespace foglab::cli {
namespace {

struct BoardCliOptions {
  std::string board_path;
  CommonOptions common;
  std::optional<std::int64_t> seed;
  std::string procedure = "both";
  std::optional<int> target;
  std::optional<int> injector;
  bool all_pairs = false;
  int levels = 9;
  double level_time_s = 0.0;
  std::string from;
  std::string to;
  std::string sweep_rate;
};

double dph(double rad_per_s) { return rad_per_s_to_deg_per_h(rad_per_s); }

nlohmann::ordered_json matrix_json(const Matrix3& m) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& row : m) j.push_back(row);
  return j;
}

nlohmann::ordered_json interval_json(bool exists, double lo_rad_per_s, double hi_rad_per_s) {
  if (!exists) return nullptr;
  return nlohmann::ordered_json::array({dph(lo_rad_per_s), dph(hi_rad_per_s)});
}

std::vector<std::pair<int, int>> pairs_to_run(const BoardCliOptions& o) {
  if (o.target || o.injector) {
    if (!o.target || !o.injector) throw InputError("--target and --injector go together");
    if (o.all_pairs) throw InputError("--all-pairs: not with --target/--injector");
    if (*o.target == *o.injector) throw InputError("--target and --injector: two different axes among 0, 1, 2");
    return {{*o.target, *o.injector}};
  }
  if (o.all_pairs) return {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}};
  return {{0, 1}, {1, 2}, {2, 0}};
}

// The sweep of each pair's target axis, from --from/--to/--sweep-rate in that axis's units (lsb differs by axis).
DeadbandOptions sweep_options(const BoardConfig& board, int target, const BoardCliOptions& o) {
  const DerivedQuantities d = derive(board.axes[static_cast<std::size_t>(target)]);
  DeadbandOptions dopt;
  if (!o.from.empty() || !o.to.empty()) {
    if (o.from.empty() || o.to.empty()) throw InputError("--from and --to go together");
    dopt.from_rad_per_s = parse_rate_arg(o.from, "--from", d);
    dopt.to_rad_per_s = parse_rate_arg(o.to, "--to", d);
    const double earth = deg_per_h_to_rad_per_s(d.earth_rate_input_deg_per_h);
    check_unambiguous_rate(dopt.from_rad_per_s + earth, "--from", o.from, board.axes[static_cast<std::size_t>(target)]);
    check_unambiguous_rate(dopt.to_rad_per_s + earth, "--to", o.to, board.axes[static_cast<std::size_t>(target)]);
    if (dopt.from_rad_per_s == dopt.to_rad_per_s) throw InputError("--from and --to: must differ");
  }
  if (!o.sweep_rate.empty()) {
    dopt.sweep_rate_rad_per_s2 = parse_rate_arg(o.sweep_rate, "--sweep-rate", d);
    if (!(dopt.sweep_rate_rad_per_s2 > 0.0)) throw InputError("--sweep-rate: must be positive ((deg/h)/s)");
  }
  return dopt;
}

int run_board(const BoardCliOptions& o) {
  BoardConfig board = load_board_config(o.board_path);
  if (o.seed) {
    for (std::size_t i = 0; i < board.axes.size(); ++i) board.axes[i].noise.seed = *o.seed + static_cast<std::int64_t>(i);
  }
  const bool paper = o.procedure != "open-loop";
  const bool open_loop = o.procedure != "paper";
  if (!paper && (o.target || o.injector || o.all_pairs || !o.from.empty() || !o.to.empty() || !o.sweep_rate.empty())) {
    throw InputError("--target, --injector, --all-pairs, --from, --to, --sweep-rate: only with the paper's procedure");
  }
  const auto pairs = paper ? pairs_to_run(o) : std::vector<std::pair<int, int>>{};
  // Every sweep's options before the first run: a bad --from fails at once, not after the open-loop part.
  std::vector<DeadbandOptions> sweeps;
  for (const auto& pair : pairs) sweeps.push_back(sweep_options(board, pair.first, o));

  nlohmann::ordered_json j;
  j["board"] = board.name;
  j["procedure"] = o.procedure;
  j["crosstalk_source"] = std::string(enum_to_name(board.source));
  j["k_matrix_configured"] = matrix_json(board.matrix_k);
  nlohmann::ordered_json tables = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < board.axes.size(); ++r) {
    for (std::size_t c = 0; c < board.axes.size(); ++c) {
      if (board.has_pair_table(r, c)) tables.push_back({{"axis", r}, {"dac", c}, {"table", board.pair_table_file[r][c]}});
    }
  }
  j["pair_tables"] = tables;  // their terms are 0 in k_matrix_configured
  double gyro_time_s = 0.0;

  std::optional<BoardCharacterization> ch;
  if (open_loop) {
    // Three DACs frozen in turn at L levels of T each: at most 1e7 s of gyro time, as the other procedures.
    if (3.0 * o.levels * o.level_time_s > 1e7) {
      throw InputError("--levels, --level-time: 3 x L x T = " + std::to_string(3.0 * o.levels * o.level_time_s) +
                       " s of gyro time; at most 1e7 s");
    }
    ch = characterize_board(board, {.levels = o.levels, .level_time_s = o.level_time_s});
    gyro_time_s += ch->gyro_time_s;
  }
  std::vector<InterAxisResult> inter;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    inter.push_back(run_inter_axis(board, pairs[p].first, pairs[p].second, sweeps[p]));
    gyro_time_s += inter.back().deadband.gyro_time_s;
  }

  if (ch) {
    j["k_matrix_estimate"] = matrix_json(ch->k_estimate);
    j["k_matrix_sd"] = matrix_json(ch->k_sd);
    j["method"] = "open-loop";
    nlohmann::ordered_json ol;
    ol["levels"] = ch->levels;
    ol["level_time_s"] = ch->level_time_s;
    ol["gyro_time_s"] = ch->gyro_time_s;
    // Per frozen DAC j: its levels, and every axis i's mean error at each (error_rad[j][i][l]).
    ol["level_rad"] = ch->level_rad;
    ol["error_rad"] = ch->error_rad;
    j["open_loop"] = ol;
  } else {
    // The paper's procedure sees only the diagonal: the band's width is the self term's.
    nlohmann::ordered_json m = nlohmann::ordered_json::array();
    for (int r = 0; r < kBoardAxes; ++r) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array({nullptr, nullptr, nullptr});
      for (const InterAxisResult& x : inter) {
        if (x.target == r && board.axes[static_cast<std::size_t>(r)].crosstalk.model == CrosstalkModel::kLinear) {
          row[static_cast<std::size_t>(r)] = x.deadband.k_estimate;
        }
      }
      m.push_back(row);
    }
    j["k_matrix_estimate"] = m;
    j["method"] = "paper (the diagonal only)";
  }

  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (int a = 0; a < kBoardAxes; ++a) {
    const GyroConfig& c = board.axes[static_cast<std::size_t>(a)];
    const DerivedQuantities d = derive(c);
    nlohmann::ordered_json x;
    x["axis"] = a;
    x["name"] = c.name;
    x["file"] = board.axis_paths[static_cast<std::size_t>(a)];
    x["tau_s"] = d.tau_s;
    x["self_crosstalk_model"] = std::string(enum_to_name(c.crosstalk.model));
    const auto band = lock_interval_rate_rad_per_s(c);
    x["dead_band_theory_deg_per_h"] = band ? interval_json(true, band->lower_rad, band->upper_rad) : nullptr;
    x["dead_band_measured_deg_per_h"] = nullptr;
    for (const InterAxisResult& r : inter) {
      if (r.target == a && x["dead_band_measured_deg_per_h"].is_null()) {
        x["dead_band_measured_deg_per_h"] = interval_json(r.deadband.source != "none", r.deadband.lower_rad_per_s,
                                                          r.deadband.upper_rad_per_s);
        x["dead_band_measured_by_injector"] = r.injector;
      }
    }
    axes.push_back(x);
  }
  j["axes"] = axes;

  nlohmann::ordered_json ia = nlohmann::ordered_json::array();
  for (const InterAxisResult& r : inter) {
    const DeadbandResult& db = r.deadband;
    nlohmann::ordered_json x;
    x["target"] = r.target;
    x["injector"] = r.injector;
    x["lower_deg_per_h"] = dph(db.lower_rad_per_s);
    x["upper_deg_per_h"] = dph(db.upper_rad_per_s);
    x["half_width_deg_per_h"] = dph(0.5 * (db.upper_rad_per_s - db.lower_rad_per_s));
    x["center_deg_per_h"] = dph(0.5 * (db.upper_rad_per_s + db.lower_rad_per_s));
    x["half_width_source"] = db.source;
    x["k_estimate"] = db.k_estimate;
    x["k_self_configured"] = board.matrix_k[static_cast<std::size_t>(r.target)][static_cast<std::size_t>(r.target)];
    x["k_cross_configured"] = board.matrix_k[static_cast<std::size_t>(r.target)][static_cast<std::size_t>(r.injector)];
    x["self_band_theory_deg_per_h"] =
        interval_json(r.self_band_exists, r.self_band_rad_per_s.lower_rad, r.self_band_rad_per_s.upper_rad);
    x["shift_range_theory_deg_per_h"] = interval_json(true, r.shift_lo_rad_per_s, r.shift_hi_rad_per_s);
    x["third_axis_shift_deg_per_h"] = dph(r.third_axis_shift_rad_per_s);
    // Where the closed form puts each edge: the self band's edge moved by -k_tj J / K_s (J in [0, 2 pi)) and the
    // third axis's term.
    const double third = r.third_axis_shift_rad_per_s;
    x["lower_edge_theory_range_deg_per_h"] =
        interval_json(r.self_band_exists, r.self_band_rad_per_s.lower_rad + r.shift_lo_rad_per_s + third,
                      r.self_band_rad_per_s.lower_rad + r.shift_hi_rad_per_s + third);
    x["upper_edge_theory_range_deg_per_h"] =
        interval_json(r.self_band_exists, r.self_band_rad_per_s.upper_rad + r.shift_lo_rad_per_s + third,
                      r.self_band_rad_per_s.upper_rad + r.shift_hi_rad_per_s + third);
    x["gyro_time_s"] = db.gyro_time_s;
    ia.push_back(x);
  }
  j["inter_axis"] = ia;
  j["gyro_time_s"] = gyro_time_s;

  if (o.common.json) {
    print_json(j);
    return 0;
  }
  std::cout << fmt::format("foglab board: {} ({}), crosstalk from the {}\n", board.name, o.board_path,
                           j["crosstalk_source"].get<std::string>());
  for (int a = 0; a < kBoardAxes; ++a) {
    const auto& x = axes[static_cast<std::size_t>(a)];
    std::cout << fmt::format("  axis {} {:<12} tau {:.4f} us  self term {}\n", a, x["name"].get<std::string>(),
                             x["tau_s"].get<double>() * 1e6, x["self_crosstalk_model"].get<std::string>());
  }
  auto print_matrix = [](const char* title, const Matrix3& m) {
    std::cout << "  " << title << "\n";
    for (const auto& row : m) std::cout << fmt::format("    {:>12.5g} {:>12.5g} {:>12.5g}\n", row[0], row[1], row[2]);
  };
  print_matrix("k configured (row i: axis i's error, column j: axis j's DAC)", board.matrix_k);
  if (ch) {
    print_matrix("k estimated, open loop", ch->k_estimate);
    std::cout << fmt::format("  open loop: {} levels x {:.4g} s per DAC, {:.4g} s of gyro time\n", ch->levels,
                             ch->level_time_s, ch->gyro_time_s);
  }
  for (const auto& x : ia) {
    std::cout << fmt::format(
        "  axis {} by axis {}'s DAC: band [{:.6g}, {:.6g}] deg/h ({}), k_estimate {:.4g} (self {:.4g}, cross {:.4g}), "
        "{:.0f} s\n",
        x["target"].get<int>(), x["injector"].get<int>(), x["lower_deg_per_h"].get<double>(),
        x["upper_deg_per_h"].get<double>(), x["half_width_source"].get<std::string>(), x["k_estimate"].get<double>(),
        x["k_self_configured"].get<double>(), x["k_cross_configured"].get<double>(), x["gyro_time_s"].get<double>());
  }
  std::cout << fmt::format("  gyro time {:.4g} s\n", gyro_time_s);
  return 0;
}

}  // namespace

Command register_board(CLI::App& root) {
  auto o = std::make_shared<BoardCliOptions>();
  CLI::App* app = root.add_subcommand("board", "three-axis board: inter-axis crosstalk matrix and dead bands");
  app->add_option("board", o->board_path, "board configuration (TOML)")->required()->type_name("BOARD.toml");
  add_seed_option(*app, o->seed, std::int64_t{1} << 62, "override every axis's [noise] seed (axis i gets seed + i)");
  add_output_options(*app, o->common);
  app->add_option("--procedure", o->procedure, "both | paper | open-loop")
      ->check(CLI::IsMember({"both", "paper", "open-loop"}));
  app->add_option("--target", o->target, "paper's procedure: the axis under test (0, 1, 2)")
      ->type_name("I")
      ->check(whole_number_in(0, kBoardAxes - 1));
  app->add_option("--injector", o->injector, "paper's procedure: the axis whose DAC injects")
      ->type_name("J")
      ->check(whole_number_in(0, kBoardAxes - 1));
  app->add_flag("--all-pairs", o->all_pairs, "paper's procedure on all six (target, injector) pairs");
  // Decimal syntax here; the range [3, 10000] is characterize_board()'s own.
  app->add_option("--levels", o->levels, "open loop: DAC levels per axis")
      ->type_name("L")
      ->check(whole_number<int>());
  app->add_option("--level-time", o->level_time_s, "open loop: gyro time per level, s (0: from the noise)")
      ->type_name("T");
  app->add_option("--from", o->from, "injected rate at the start of each sweep (deg/h unless suffixed)");
  app->add_option("--to", o->to, "injected rate at the end of each sweep");
  app->add_option("--sweep-rate", o->sweep_rate, "sweep rate, (deg/h)/s");
  return {app, [o] { return run_board(*o); }};
}

}  // namespace foglab::cli
