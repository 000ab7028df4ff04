// The charts of the adaptive edge search (deadband --strategy adaptive, procedures/adaptive_edge_search.hpp):
//  - "search": the gyro output over gyro time (the search's decimated trace, with its min/max envelope), the injected
//    level of each dwell as a staircase, and each dwell's end marked at its level: locked (no reset) or reset (the
//    level lies outside the band);
//  - "brackets": each edge's bracket after every probe, [level known inside, level known outside] shaded about its
//    middle and held until the next probe, narrowing to the reported edge, drawn dashed with its +- sd band (the
//    search's lower_sd/upper_sd, its value and sd in the legend); the probes' ends marked as in the first chart.
// On a shared x the step functions are evaluated at every x (a gap would break their lines), with two points at each
// step (the values before and after it); the output is interpolated linearly at the staircase's and markers' x.
#pragma once

#include <vector>

#include "foglab/procedures/adaptive_edge_search.hpp"
#include "foglab/report/report_page.hpp"

namespace foglab {

std::vector<Chart> adaptive_search_charts(const AdaptiveSearchResult& search);

}  // namespace foglab
