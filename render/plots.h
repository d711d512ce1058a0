// Figures like the paper's Figs. 7-12, drawn by gnuplot (a subprocess) from a run's
// or a comparison's CSV files: speeds with the reference, positions, gaps with the
// Δ line (and, zoomed, near Δ), and AV accelerations; for a physics run also the
// commanded against the realised accelerations and the offsets from the centreline.
// Accelerations are the realised ones (trajectory.csv's `<veh>_a_mps2`).
#pragma once

#include <string>
#include <vector>

namespace mixsim::render {

struct PlotOptions {
  int width_px = 1000, height_px = 560;
};

// `dir` is a run directory (trajectory.csv) or a comparison directory
// (comparison.json and one run directory per controller); the PNGs go to `out_dir`,
// which is created. Returns the files written, in a fixed order. Throws
// std::runtime_error when gnuplot is missing or fails, with its output.
std::vector<std::string> WritePlots(const std::string& dir, const std::string& out_dir,
                                    const PlotOptions& options = {});

// The controllers of a comparison directory, in comparison.json's order.
std::vector<std::string> ComparisonControllers(const std::string& compare_dir);

}  // namespace mixsim::render
