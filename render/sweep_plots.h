// The figures of `mixsim sweep gather`, drawn by gnuplot from numbers the gather has
// computed: empirical CDFs (the minimum AV-HV gap per controller, with the Δ line) and
// a metric's mean with its 95 % interval against a numeric axis.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace mixsim::render {

struct SweepSeries {
  std::string title;
  std::vector<double> x, y;
  std::vector<double> y_low, y_high;  // error bars (empty: none)
};

struct SweepFigure {
  std::string file;  // PNG name in the output directory
  std::string title, xlabel, ylabel;
  bool steps = false;  // an empirical CDF: drawn as steps
  double vline = NAN;  // a vertical reference line (Δ) when finite
  std::string vline_title;
  std::vector<SweepSeries> series;
};

// Writes every figure into `out_dir` (which exists). Throws std::runtime_error when
// gnuplot is missing or fails.
void WriteSweepFigures(const std::vector<SweepFigure>& figures, const std::string& out_dir);

// The empirical CDF of `values` (finite ones), as the points of a step plot.
SweepSeries EmpiricalCdf(const std::string& title, std::vector<double> values);

}  // namespace mixsim::render
