// Where a long fit is while it runs, for the progress line's fit phase (io/progress.hpp Progress::fit): which fit,
// which of its parts (a pass of the fit, a stage of a growing window) and the iterations done in that part.
// The fits report at the start of each part (iteration 0) and after each Levenberg-Marquardt iteration: a few
// hundred calls per fit, none per model evaluation, and nothing a fit computes depends on them.
#pragma once

#include <functional>
#include <string_view>

namespace foglab {

struct FitProgress {
  std::string_view fit;   // what is fitted: "the swept loop", "the noise-aware model"
  std::string_view part;  // what the fit is made of: "pass", "stage"; empty: one part
  int index = 0;          // the part, 1 .. count
  int count = 0;
  int iteration = 0;      // iterations done in the part
};

// Called with each report; may be empty (no progress asked for).
using FitObserver = std::function<void(const FitProgress&)>;

}  // namespace foglab
