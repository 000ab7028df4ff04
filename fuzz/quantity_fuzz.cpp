// Fuzz target: the quantities typed on the command line (core/quantity.hpp): rates, durations, rate units. The input
// is one text, tried as each. A parsed rate must be finite and convert to finite rad/s (for an LSB rate of 11 deg/h,
// the paper's gyro); a parsed duration must be finite.
#include "foglab/core/quantity.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foglab;
  const std::string_view text = fuzz::as_text(data, size);
  constexpr double kLsbRateRadPerS = 5.37e-5;  // 11.08 deg/h
  fuzz::accepting_input_errors([&] {
    const RateQuantity q = parse_rate(text, "--rate");
    fuzz::expect_finite(q.value, "a rate");
    fuzz::expect_finite(q.to_rad_per_s(kLsbRateRadPerS), "a rate in rad/s");
  });
  fuzz::accepting_input_errors([&] { fuzz::expect_finite(parse_duration_s(text, "--duration"), "a duration"); });
  fuzz::accepting_input_errors([&] {
    const RateUnit u = parse_rate_unit(text, "--units");
    if (rate_unit_from_name(rate_unit_name(u)) != u) fuzz::fuzz_fail("a unit's name does not name it");
  });
  return 0;
}
