// Fuzz target: a board file (TOML, config/board_config.hpp) through parse_board_config. Its axis and pair-table paths
// resolve against examples/board (FOGLAB_FUZZ_BOARD_DIR), whose x.toml, y.toml and z.toml are the axes the seeds
// name. An accepted board must hold finite couplings.
#include "foglab/config/board_config.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foglab;
  fuzz::accepting_input_errors([&] {
    const BoardConfig board = parse_board_config(fuzz::as_text(data, size), "BOARD.toml", FOGLAB_FUZZ_BOARD_DIR);
    for (const auto& row : board.matrix_k) {
      for (const double k : row) fuzz::expect_finite(k, "matrix_k");
    }
  });
  return 0;
}
