#pragma once
// "Did you mean": the nearest of the known names to a misspelt one, by edit distance
// (insertions, deletions, substitutions and swaps of neighbours; letter case ignored).
#include <string>
#include <string_view>
#include <vector>

namespace hydromech::core {

/// Optimal-string-alignment distance between a and b, ignoring letter case.
int EditDistance(std::string_view a, std::string_view b);

/// " (did you mean 'hydraulic.PressureSource'?)" when a candidate lies within a small edit
/// distance of `word` (at most 1 for words of up to 4 letters, 2 up to 8, else 3; a dotted
/// candidate also matches on its last part: "PressureSorce" finds "hydraulic.PressureSource"),
/// several when they tie; "" when none does.
std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace hydromech::core
