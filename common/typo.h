// Telling a typo from a different word: what "did you mean ...?" messages are built on.
#pragma once

#include <cstddef>
#include <string_view>

namespace mixsim {

// The Levenshtein distance between two words.
size_t EditDistance(std::string_view a, std::string_view b);

// A typo of `word`: one or two edits away, and fewer than half its length.
bool CloseTo(std::string_view typed, std::string_view word);

}  // namespace mixsim
