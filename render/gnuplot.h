// Running gnuplot (a subprocess) on a script, for the run plots and the sweep plots.
#pragma once

#include <string>

namespace mixsim::render {

// `s` as a gnuplot single-quoted string.
std::string GnuplotQuote(const std::string& s);
// The terminal and the common settings: a PNG of width × height pixels, CSV data.
std::string GnuplotHeader(int width_px, int height_px);
// Runs `script` (its file is a hidden temporary in `out_dir`). Throws std::runtime_error
// when gnuplot is missing or fails, with its output.
void RunGnuplot(const std::string& script, const std::string& out_dir);

}  // namespace mixsim::render
