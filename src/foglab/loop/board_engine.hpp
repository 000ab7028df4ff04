// The board engine: the three loops of a three-axis board (config/board_config.hpp) run together, each the phase
// engine's loop (phase_engine.hpp, PHYSICS.md section 3) at its own transit time tau_i, coupled through the board:
//   d_i,n = phi_s,i(t) + Delta_i,n + e_ii(c_i,n LSB) + sum_{j != i} k_ij R_j(t) + w_i,n      at t = n tau_i
// e_ii the axis's own (self) crosstalk model, evaluated per DAC code exactly as the phase engine does, and R_j(t)
// axis j's DAC output phase c_j LSB as it is at axis i's demodulation instant t: a zero-order hold between axis j's
// updates (the cross term in register units: floor(R_j k_ij,q / 2^48), k_ij,q = round(k_ij 2^48)). A pair with a
// table (BoardConfig::pair_table) adds e_ij(R_j) instead, evaluated per DAC code of axis j as the self term is.
//
// Clocks. Time is an integer number of picoseconds, tau_i,ps = round(tau_i / 1 ps); axis i's n-th demodulation is at
// n tau_i,ps. The event loop takes the earliest pending instant; every axis due then demodulates first (reading the
// DACs as they are), then every one of them updates its registers and its DAC. Equal taus therefore give exactly
// the synchronous map d_i,n = ... + sum_j k_ij R_j,n, whatever the order of the axes; with k_ij = 0 (j != i) each
// axis is the phase engine bit for bit (same drive blocks of 2048 transit times, same noise stream, same kernels).
//
// Modes (BoardEngineOptions):
//  - closed loop (default): all three loops run.
//  - injection (the seed paper's Fig. 5 procedure, PHYSICS.md section 8): axis `source`'s DAC and driver produce
//    the sigma-delta staircase J for axis `target`, added to its drive through its adder (gain g of the target's
//    [injector] section); the source's loop is open, its DAC shows J, updated on the target's clock. The target
//    sees the staircase step wrap_pi(g LSB (J_n - J_n-1)); every axis sees the source's DAC phase J LSB through
//    k_*source (source = "feedback"). With source = "drive" the crosstalk comes from the summed drives: the
//    target's is R_target + J (its self term at c + J, the others see that sum through k_*target) and the source's
//    own drive is 0.
//  - open loop: no loop runs; each DAC holds the code set by hold_code(), and each axis averages its demodulated
//    error d_i (in rad) for mean_error_rad(): the board's e_i(R_0, R_1, R_2) plus the input and the noise.
// Each axis's loop is the phase engine's step (loop/phase_loop.hpp: dac_step() at the demodulation, update() after
// it) and the injection the phase engine's injector path (loop/injector_path.hpp, without the injector DAC's own
// crosstalk). The three axes' architectures are resolved once per run_until(), not per step.
// Output per axis: the phase engine's OutputPeriod; a period runs until next_output(axis) asks for it (a period
// whose samples nobody asked for keeps accumulating).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "foglab/config/board_config.hpp"
#include "foglab/config/derived.hpp"
#include "foglab/core/rng.hpp"
#include "foglab/loop/drive_block.hpp"
#include "foglab/loop/injector_path.hpp"
#include "foglab/loop/output_period.hpp"
#include "foglab/loop/phase_loop.hpp"
#include "foglab/plant/crosstalk_code_table.hpp"
#include "foglab/stimulus/rate_source.hpp"

namespace foglab {

struct BoardInjection {
  int target = 0;               // the axis under test
  int source = 1;               // the axis whose DAC and driver make the staircase
  RateSourcePtr injected_rate;  // the nominal simulated rate on the target, rad/s
};

struct BoardEngineOptions {
  bool include_earth_rate = true;  // each axis adds the earth-rate component of its own [site]/[mount]
  std::optional<BoardInjection> injection;
  bool open_loop = false;
};

class BoardEngine {
 public:
  // applied[i]: the rate applied about axis i's sensitive axis (rad/s).
  BoardEngine(const BoardConfig& board, std::array<RateSourcePtr, kBoardAxes> applied, BoardEngineOptions options = {});

  // Runs until `axis` completes its output period and returns its sample.
  OutputSample next_output(int axis);
  // Runs until `axis` has made `steps` more transit times.
  void advance(int axis, std::int64_t steps);

  // Open loop: the DAC of `axis` holds `code` from now on (no step is seen); clear_error_sums() starts an average.
  void hold_code(int axis, std::int64_t code);
  void clear_error_sums();
  double mean_error_rad(int axis) const;
  std::int64_t error_samples(int axis) const { return axes_[idx(axis)].error_count; }

  std::int64_t steps(int axis) const { return axes_[idx(axis)].step; }
  std::int64_t tau_ps(int axis) const { return axes_[idx(axis)].tau_ps; }
  double time_s() const { return static_cast<double>(now_ps_) * 1e-12; }
  const DerivedQuantities& derived(int axis) const { return axes_[idx(axis)].derived; }
  double ramp_phase_rad(int axis) const;
  double rate_register_rad(int axis) const;
  double unwrapped_ramp_rad(int axis) const;
  std::int64_t total_resets(int axis) const { return axes_[idx(axis)].total_resets; }
  double dac_phase_rad(int axis) const {
    const Axis& a = axes_[idx(axis)];
    return units_to_phase(a.visible_code * a.lsb_units);
  }

 private:
  static constexpr std::int64_t kBlock = 2048;

  struct Axis {
    explicit Axis(const GyroConfig& c);
    DerivedQuantities derived;
    DriveInput drive_input;
    std::int64_t tau_ps = 0;
    RateSourcePtr source;
    GaussianStream noise;
    AnyPhaseLoop loop;
    std::shared_ptr<const CrosstalkCodeTable> self;
    std::array<std::int64_t, kBoardAxes> cross_q{};  // round(k_ij 2^48), 0 on the diagonal
    std::int64_t lsb_units = 0;
    std::int64_t held_code = 0;      // open loop
    std::array<std::shared_ptr<const CrosstalkCodeTable>, kBoardAxes> cross_table;  // per-pair tables, or null
    // The nonzero inter-axis terms, for the per-step loop: axis j, its LSB, and k_ij,q or the table (at code 0).
    struct CrossTerm {
      std::size_t j = 0;
      std::int64_t lsb_units = 0;
      std::int64_t q = 0;
      const std::int64_t* table = nullptr;
    };
    std::array<CrossTerm, kBoardAxes - 1> cross{};
    int cross_count = 0;
    std::int64_t visible_code = 0;   // the DAC code (phase / LSB) the other axes' detection sees (ZOH)
    bool ticks = true;               // false for the injection source: its DAC follows the target's clock
    std::int64_t step = 0;
    std::int64_t next_ps = 0;  // step tau_ps: the instant of the next demodulation (int64::max when not ticking)
    std::int64_t total_resets = 0;
    std::int64_t net_resets = 0;
    OutputPeriod period;
    int128 error_sum = 0;
    std::int64_t error_count = 0;
    std::vector<double> rate;
    std::vector<double> noise_scratch;
    std::vector<std::int64_t> drive;
  };

  static std::size_t idx(int axis);
  // Runs events until axis `axis` has made `target_step` steps.
  void run_until(std::size_t axis, std::int64_t target_step);
  // The event loop with the three axes' loops as their own types.
  template <class L0, class L1, class L2>
  void run_events(std::size_t axis, std::int64_t target_step, L0& loop0, L1& loop1, L2& loop2);
  // The demodulation of axis i at its instant (new drive block every kBlock steps: can throw on the input range).
  template <class L>
  std::int64_t demodulate(std::size_t i, L& loop);
  template <class L>
  void update(std::size_t i, std::int64_t d, L& loop) noexcept;

  std::vector<Axis> axes_;  // kBoardAxes of them
  bool open_loop_ = false;
  bool drive_crosstalk_ = false;
  std::int64_t now_ps_ = 0;

  // The injection (target_ < 0: none).
  int target_ = -1;
  int source_axis_ = -1;
  RateSourcePtr injected_;
  InjectorPath injector_{InjectorPath::Params{}};
};

}  // namespace foglab
