#include "render/sweep_plots.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/format.h"
#include "render/gnuplot.h"

namespace mixsim::render {

namespace fs = std::filesystem;

SweepSeries EmpiricalCdf(const std::string& title, std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  std::sort(values.begin(), values.end());
  SweepSeries s;
  s.title = title;
  const double n = static_cast<double>(values.size());
  if (!values.empty()) {  // the steps start from 0 at the smallest value
    s.x.push_back(values.front());
    s.y.push_back(0.0);
  }
  for (size_t i = 0; i < values.size(); ++i) {
    s.x.push_back(values[i]);
    s.y.push_back(static_cast<double>(i + 1) / n);
  }
  return s;
}

void WriteSweepFigures(const std::vector<SweepFigure>& figures, const std::string& out_dir) {
  static const char* colours[] = {"#1a4dbf", "#f07f1a", "#2a9d3a", "#c0392b", "#7d6bd6", "#58b4d8", "#8c564b", "#e377c2"};
  std::string script = GnuplotHeader(1000, 560);
  int data_files = 0;
  std::vector<fs::path> written;
  for (const SweepFigure& f : figures) {
    std::ostringstream g;
    g << "set output " << GnuplotQuote((fs::path(out_dir) / f.file).string()) << "\n";
    g << "set title " << GnuplotQuote(f.title) << "\nset xlabel " << GnuplotQuote(f.xlabel) << "\nset ylabel "
      << GnuplotQuote(f.ylabel) << "\nset autoscale\n";
    // The x range holds the data and the reference line (autoscale ignores arrows).
    double lo = f.vline, hi = f.vline;
    for (const SweepSeries& s : f.series) {
      for (double x : s.x) {
        lo = std::isnan(lo) ? x : std::min(lo, x);
        hi = std::isnan(hi) ? x : std::max(hi, x);
      }
    }
    if (std::isfinite(lo) && std::isfinite(hi)) {
      const double pad = std::max(0.05 * (hi - lo), 1e-3 * std::max(1.0, std::abs(hi)));
      g << "set xrange [" << FormatShortest(lo - pad) << ":" << FormatShortest(hi + pad) << "]\n";
    }
    if (std::isfinite(f.vline)) {
      g << "set arrow 1 from " << FormatShortest(f.vline) << ", graph 0 to " << FormatShortest(f.vline)
        << ", graph 1 nohead lw 1.5 lc rgb '#c00000' dt 2\n";
    } else {
      g << "unset arrow 1\n";
    }
    g << "plot ";
    bool any = false;
    for (size_t i = 0; i < f.series.size(); ++i) {
      const SweepSeries& s = f.series[i];
      if (s.x.empty()) continue;
      const fs::path data = fs::path(out_dir) / (".series-" + std::to_string(data_files++) + ".csv");
      std::ofstream out(data);
      for (size_t k = 0; k < s.x.size(); ++k) {
        out << FormatShortest(s.x[k]) << "," << FormatShortest(s.y[k]);
        if (!s.y_low.empty()) out << "," << FormatShortest(s.y_low[k]) << "," << FormatShortest(s.y_high[k]);
        out << "\n";
      }
      written.push_back(data);
      const std::string colour = colours[i % 8];
      g << (any ? ", \\\n     " : "") << GnuplotQuote(data.string());
      if (f.steps) {
        g << " using 1:2 with steps lw 2 lc rgb '" << colour << "'";
      } else if (!s.y_low.empty()) {
        g << " using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '" << colour << "'";
      } else {
        g << " using 1:2 with linespoints lw 2 pt 7 lc rgb '" << colour << "'";
      }
      g << " title " << GnuplotQuote(s.title);
      any = true;
    }
    if (!any) continue;
    if (std::isfinite(f.vline)) g << ", \\\n     NaN with lines lw 1.5 lc rgb '#c00000' dt 2 title " << GnuplotQuote(f.vline_title);
    script += g.str() + "\n";
  }
  std::exception_ptr error;
  try {
    RunGnuplot(script, out_dir);
  } catch (...) {
    error = std::current_exception();
  }
  std::error_code ec;
  for (const fs::path& p : written) fs::remove(p, ec);
  if (error) std::rethrow_exception(error);
}

}  // namespace mixsim::render
