// What every fuzz target shares. A target feeds one input to a foglab entry point and accepts exactly two outcomes:
// a result that keeps the entry point's promise (finite numbers, ...) or an InputError (the CLI's exit status 2).
// Anything else is a finding: another exception escapes and terminates (libFuzzer reports it as a crash, the replay
// driver dies with it), a broken promise calls fuzz_fail(), and the sanitizers report memory errors and undefined
// behaviour. libFuzzer's -timeout and -rss_limit_mb make hangs and wild allocations findings too.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "foglab/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace foglab::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void fuzz_fail(const std::string& what) {
  std::fprintf(stderr, "fuzz target: broken promise: %s\n", what.c_str());
  std::abort();
}

inline void expect_finite(double x, const char* what) {
  if (!std::isfinite(x)) fuzz_fail(std::string(what) + " is not finite");
}

// Runs `f`, letting an InputError (rejected input, a correct outcome) end it quietly.
template <class F>
void accepting_input_errors(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

// A file the readers (which take a path) read the input from: made once per process with mkstemps, so parallel
// fuzzers never share one, rewritten for every input, removed at exit.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& suffix);
  ~ScratchFile();
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  // Replaces the file's contents with `bytes`; returns its path.
  const std::string& write(std::string_view bytes);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace foglab::fuzz
