// Fuzz target: a recorded log through open_log and read (io/log_reader.hpp), as `foglab analyze` and `foglab allan`
// read it. The reader is chosen by the file's extension, so this file is built once per format with
// FOGLAB_FUZZ_LOG_SUFFIX = ".csv", ".tsv", ".txt" (plain numbers), ".jsonl" or ".npy". Every column is selected and the
// file is read to its end in blocks; the reader promises finite values and a 1-based line (record) number per row.
#include <algorithm>
#include <vector>

#include "foglab/io/log_reader.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foglab;
  static fuzz::ScratchFile file(FOGLAB_FUZZ_LOG_SUFFIX);
  file.write(fuzz::as_text(data, size));
  fuzz::accepting_input_errors([&] {
    const auto reader = open_log(file.path());
    const std::size_t columns = reader->columns().size();
    if (columns == 0) fuzz::fuzz_fail("a log opened with no column");
    std::vector<std::size_t> all(columns);
    for (std::size_t c = 0; c < columns; ++c) all[c] = c;
    reader->select(all);
    // Blocks of about 4096 values, whatever the width: the harness must not be what allocates wildly.
    const std::size_t block_rows = std::max<std::size_t>(1, 4096 / columns);
    std::vector<double> block(columns * block_rows);
    while (const std::size_t rows = reader->read(block)) {
      if (rows > block_rows) fuzz::fuzz_fail("read() filled more rows than fit");
      for (std::size_t i = 0; i < rows * columns; ++i) fuzz::expect_finite(block[i], "a log value");
      for (std::size_t r = 0; r < rows; ++r) {
        if (reader->line_of(r) < 1) fuzz::fuzz_fail("a row without a line number");
      }
    }
  });
  return 0;
}
