// Fuzz target: a crosstalk table (config/crosstalk_table_csv.hpp), read from a scratch file. An accepted table holds
// finite phases and errors.
#include "foglab/config/crosstalk_table_csv.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foglab;
  static fuzz::ScratchFile file(".csv");
  file.write(fuzz::as_text(data, size));
  fuzz::accepting_input_errors([&] {
    const CrosstalkTableData table = read_crosstalk_table_csv(file.path());
    for (const double x : table.ramp_phase_rad) fuzz::expect_finite(x, "ramp_phase_rad");
    for (const double x : table.error_rad) fuzz::expect_finite(x, "error_rad");
  });
  return 0;
}
