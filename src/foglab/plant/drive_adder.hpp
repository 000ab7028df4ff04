// The adder before the Y-waveguide (PHYSICS.md section 8, the paper's eq. 9): the one place where the drive is summed,
//   V_drive = V_feedback + V_injected
// V_injected is the simulated-rate injector's DAC voltage (0 while no injector is plugged in). Crosstalk with
// source = "feedback" takes V_feedback (before this adder), source = "drive" takes V_drive (after it).
// Ideal unity-gain adder; output at i reflects inputs at i.
#pragma once

namespace foglab {

struct DriveAdder final {
  struct Params {};

  explicit DriveAdder(Params = {}) {}
  void reset() {}
  double step(double v_feedback_v, double v_injected_v) const { return v_feedback_v + v_injected_v; }
};

}  // namespace foglab
