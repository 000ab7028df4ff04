// "Did you mean" for a misspelt name (config keys, commands, options): the candidates within a small edit distance.
// The distance is Damerau-Levenshtein's optimal string alignment (insert, delete, substitute, swap two neighbours:
// "coil_lenght_m" is one swap from "coil_length_m"), so the usual typos count 1.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace foglab {

// The least number of single-character inserts, deletes, substitutions and adjacent swaps turning a into b.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidates within max_distance of `word` (and not equal to it), nearest first, ties in the candidates' order.
std::vector<std::string> nearest_names(std::string_view word, const std::vector<std::string>& candidates,
                                       std::size_t max_distance = 2);

// " (did you mean 'a'?)" or " (did you mean 'a' or 'b'?)" for the nearest names, "" when none is within
// max_distance: what an "unknown key" or "unknown command" message appends.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates,
                         std::size_t max_distance = 2);

}  // namespace foglab
