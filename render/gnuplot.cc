#include "render/gnuplot.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mixsim::render {

namespace fs = std::filesystem;

std::string GnuplotQuote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

std::string GnuplotHeader(int width_px, int height_px) {
  return "set terminal pngcairo size " + std::to_string(width_px) + "," + std::to_string(height_px) +
         " noenhanced font 'DejaVu Sans,11' linewidth 1\nset datafile separator comma\nset grid\nset key outside right top\n";
}

void RunGnuplot(const std::string& script, const std::string& out_dir) {
  const fs::path file = fs::path(out_dir) / ".plots.gp";
  std::ofstream(file) << script;
  const std::string cmd = "gnuplot " + GnuplotQuote(file.string()) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("plots: cannot start gnuplot");
  std::string out;
  std::array<char, 4096> buf{};
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  const int status = pclose(p);
  fs::remove(file);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("plots: gnuplot failed" +
                             std::string(WIFEXITED(status) && WEXITSTATUS(status) == 127
                                             ? " (not installed? apt-get install gnuplot-nox)"
                                             : "") +
                             ": " + out);
  }
}

}  // namespace mixsim::render
