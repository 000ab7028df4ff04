#include "foglab/loop/board_engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include "foglab/core/error.hpp"

namespace foglab {

std::size_t BoardEngine::idx(int axis) {
  if (axis < 0 || axis >= kBoardAxes) throw InputError("axis " + std::to_string(axis) + ": must be 0, 1 or 2");
  return static_cast<std::size_t>(axis);
}

BoardEngine::Axis::Axis(const GyroConfig& c)
    : derived(derive(c)),
      noise(static_cast<std::uint64_t>(c.noise.seed), /*stream_id=*/1),
      loop(make_phase_loop(c)),
      lsb_units(std::int64_t{1} << (kPhaseBits - c.loop.ramp_bits)),
      rate(kBlock, 0.0),
      noise_scratch(kBlock, 0.0),
      drive(kBlock, 0) {}

BoardEngine::BoardEngine(const BoardConfig& board, std::array<RateSourcePtr, kBoardAxes> applied,
                         BoardEngineOptions options)
    : open_loop_(options.open_loop),
      drive_crosstalk_(board.source == CrosstalkSource::kDrive) {
  if (options.injection) {
    const BoardInjection& inj = *options.injection;
    idx(inj.target);
    idx(inj.source);
    if (inj.target == inj.source) throw InputError("the injecting axis must differ from the axis under test");
    FOGLAB_CHECK(inj.injected_rate != nullptr, "an injection needs its rate profile");
    if (open_loop_) throw InputError("the injection procedure needs the loops closed");
    target_ = inj.target;
    source_axis_ = inj.source;
    injected_ = inj.injected_rate;
  }
  for (const GyroConfig& c : board.axes) axes_.emplace_back(c);
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const GyroConfig& c = board.axes[i];
    Axis& a = axes_[i];
    FOGLAB_CHECK(applied[i] != nullptr, "every axis needs a rate source");
    if (c.crosstalk.model == CrosstalkModel::kCircuit) {
      throw InputError(located_message(c.source_file, c.line_of("crosstalk.model"), "crosstalk.model",
                                       "\"circuit\" crosstalk emerges in the sample engine only"));
    }
    a.drive_input = drive_input(c, a.derived, options.include_earth_rate);
    a.tau_ps = std::llround(a.derived.tau_s * 1e12);
    FOGLAB_CHECK(a.tau_ps > 0, "tau below a picosecond");
    a.source = applied[i];
    const bool extend = drive_crosstalk_ && static_cast<int>(i) == target_;
    a.self = std::make_shared<const CrosstalkCodeTable>(c, extend);
    for (std::size_t j = 0; j < axes_.size(); ++j) {
      a.cross_q[j] = j == i ? 0 : std::llrint(board.matrix_k[i][j] * 0x1.0p48);
      if (j != i && board.has_pair_table(i, j)) {
        // e_ij per code of axis j's DAC, over its architecture's range and 2^N codes above it (the injector's
        // staircase J in [0, 2^N), and the summed drive c + J).
        GyroConfig g = board.axes[j];
        g.crosstalk = CrosstalkParams{};
        g.crosstalk.model = CrosstalkModel::kTable;
        g.table_data = board.pair_table[i][j];
        a.cross_table[j] = std::make_shared<const CrosstalkCodeTable>(g, /*extend_for_injector=*/true);
      }
      if (a.cross_q[j] != 0 || a.cross_table[j]) {
        const std::int64_t* table =
            a.cross_table[j] ? a.cross_table[j]->units.data() + a.cross_table[j]->offset : nullptr;
        a.cross[static_cast<std::size_t>(a.cross_count++)] = {j, axes_[j].lsb_units, a.cross_q[j], table};
      }
    }
  }
  if (target_ >= 0) {
    const GyroConfig& c = board.axes[static_cast<std::size_t>(target_)];
    injector_ = InjectorPath({.dac_bits = c.loop.ramp_bits,
                              .gain = (1.0 + c.injector.gain_error) * (1.0 + c.injector.adder_mismatch),
                              .crosstalk_k = 0.0});
    axes_[static_cast<std::size_t>(source_axis_)].ticks = false;
    axes_[static_cast<std::size_t>(source_axis_)].next_ps = std::numeric_limits<std::int64_t>::max();
  }
}

double BoardEngine::ramp_phase_rad(int axis) const {
  return std::visit([](const auto& l) { return l.ramp.phase_rad(); }, axes_[idx(axis)].loop);
}

double BoardEngine::rate_register_rad(int axis) const {
  return std::visit([](const auto& l) { return units_to_phase(l.integrator.rate); }, axes_[idx(axis)].loop);
}

double BoardEngine::unwrapped_ramp_rad(int axis) const {
  const Axis& a = axes_[idx(axis)];
  const std::int64_t r = std::visit([](const auto& l) { return l.ramp.ramp; }, a.loop);
  return units_to_phase(static_cast<int128>(r) + static_cast<int128>(a.net_resets) * kTwoPiUnits);
}

void BoardEngine::hold_code(int axis, std::int64_t code) {
  Axis& a = axes_[idx(axis)];
  if (!open_loop_) throw InputError("hold_code: only in the open-loop mode");
  const auto [offset, count] =
      std::visit([](const auto& l) { return std::pair{l.ramp.code_offset(), l.ramp.code_count()}; }, a.loop);
  if (code < -offset || code >= count - offset) {
    throw InputError("axis " + std::to_string(axis) + ": DAC code " + std::to_string(code) + " is out of its range");
  }
  a.held_code = code;
  std::visit([code](auto& l) { l.dac.reset(code); }, a.loop);
  a.visible_code = code;
}

void BoardEngine::clear_error_sums() {
  for (Axis& a : axes_) {
    a.error_sum = 0;
    a.error_count = 0;
  }
}

double BoardEngine::mean_error_rad(int axis) const {
  const Axis& a = axes_[idx(axis)];
  if (a.error_count == 0) throw InputError("no open-loop samples of axis " + std::to_string(axis) + " yet");
  return units_to_phase(a.error_sum) / static_cast<double>(a.error_count);
}

template <class L>
std::int64_t BoardEngine::demodulate(std::size_t i, L& loop) {
  Axis& a = axes_[i];
  const auto k = static_cast<std::size_t>(a.step % kBlock);
  const bool target = static_cast<int>(i) == target_;
  if (k == 0) {
    // A new block of the axis's own transit times, as the phase engine's: drive, noise and the injector's rate word.
    fill_drive_block(*a.source, a.drive_input, static_cast<double>(a.step) * a.derived.tau_s, a.noise, a.rate,
                     a.noise_scratch, a.drive);
    if (target) {
      const double centre_s = (static_cast<double>(a.step) + 0.5 * static_cast<double>(kBlock)) * a.derived.tau_s;
      injector_.set_rate(*injected_, centre_s, a.derived.lsb_rate_rad_per_s);
    }
  }
  const std::int64_t code = open_loop_ ? a.held_code : loop.code();
  std::int64_t d = loop.dac_step(code) + a.drive[k];
  std::int64_t xt_code = code;
  if (target) {
    // The staircase of this tau: J_n, its step through the adder seen modulo 2 pi.
    const InjectorPath::Step st = injector_.step();
    a.period.injected_steps += st.step_lsb;
    d += st.error_units;
    Axis& src = axes_[static_cast<std::size_t>(source_axis_)];
    if (drive_crosstalk_) {
      xt_code += st.level;
      a.visible_code = xt_code;
      src.visible_code = 0;
    } else {
      src.visible_code = st.level;
    }
  }
  if (a.self->active) d += a.self->units[static_cast<std::size_t>(xt_code + a.self->offset)];
  for (int m = 0; m < a.cross_count; ++m) {
    const Axis::CrossTerm& c = a.cross[static_cast<std::size_t>(m)];
    const std::int64_t seen = axes_[c.j].visible_code;
    d += c.table != nullptr ? c.table[seen]
                            : static_cast<std::int64_t>((static_cast<int128>(seen * c.lsb_units) * c.q) >> 48);
  }
  return d;
}

template <class L>
void BoardEngine::update(std::size_t i, std::int64_t d, L& loop) noexcept {
  Axis& a = axes_[i];
  const auto k = static_cast<std::size_t>(a.step % kBlock);
  ++a.step;
  a.next_ps += a.tau_ps;
  if (open_loop_) {
    a.error_sum += d;
    ++a.error_count;
    return;
  }
  const LoopUpdate u = loop.update(d);
  a.net_resets += u.jump;
  a.total_resets += (u.period != 0);
  a.period.add(u);
  a.period.steps += 1;
  a.period.sum_input_rad_per_s += a.rate[k];
  a.visible_code = loop.code() + (drive_crosstalk_ && static_cast<int>(i) == target_ ? injector_.code() : 0);
}

template <class L0, class L1, class L2>
void BoardEngine::run_events(std::size_t axis, std::int64_t target_step, L0& loop0, L1& loop1, L2& loop2) {
  static_assert(kBoardAxes == 3);
  std::array<bool, kBoardAxes> due{};
  std::array<std::int64_t, kBoardAxes> d{};
  // f(i, loop of axis i) for i = 0, 1, 2 in that order.
  const auto each = [&](auto&& f) {
    f(std::size_t{0}, loop0);
    f(std::size_t{1}, loop1);
    f(std::size_t{2}, loop2);
  };
  while (axes_[axis].step < target_step) {
    const std::int64_t t = std::min({axes_[0].next_ps, axes_[1].next_ps, axes_[2].next_ps});
    FOGLAB_CHECK(t < std::numeric_limits<std::int64_t>::max() / 2, "board time beyond the picosecond clock's range");
    for (std::size_t i = 0; i < kBoardAxes; ++i) due[i] = axes_[i].next_ps == t;
    // Every axis due now reads the DACs as they are, then all of them update (simultaneous instants).
    each([&](std::size_t i, auto& loop) {
      if (due[i]) d[i] = demodulate(i, loop);
    });
    each([&](std::size_t i, auto& loop) {
      if (due[i]) update(i, d[i], loop);
    });
    now_ps_ = t;
  }
}

void BoardEngine::run_until(std::size_t axis, std::int64_t target_step) {
  std::visit([&](auto&... loops) { run_events(axis, target_step, loops...); }, axes_[0].loop, axes_[1].loop,
             axes_[2].loop);
}

void BoardEngine::advance(int axis, std::int64_t steps) {
  if (steps < 0) throw InputError("advance: negative step count");
  const std::size_t i = idx(axis);
  if (!axes_[i].ticks) throw InputError("axis " + std::to_string(axis) + " is the injector: its loop does not run");
  run_until(i, axes_[i].step + steps);
}

OutputSample BoardEngine::next_output(int axis) {
  const std::size_t i = idx(axis);
  Axis& a = axes_[i];
  if (!a.ticks) throw InputError("axis " + std::to_string(axis) + " is the injector: it has no output");
  run_until(i, a.step + a.period.remaining(a.derived.steps_per_output));
  return a.period.take(a.step, a.derived, ramp_phase_rad(axis));
}

}  // namespace foglab
