#include "app/render_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "common/error.h"
#include "render/clip.h"
#include "render/html_report.h"
#include "render/plots.h"
#include "render/run_log.h"

namespace mixsim {
namespace {

namespace fs = std::filesystem;

render::ClipOptions Options(const VideoArgs& v) {
  render::ClipOptions o;
  o.fps = v.fps;
  render::ParseSize(v.size, &o.width_px, &o.height_px);
  o.camera = render::ParseCamera(v.camera);
  return o;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch directory removed on every exit path.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device rd;
    for (int i = 0; i < 100 && path_.empty(); ++i) {
      const fs::path p = fs::temp_directory_path() / ("mixsim-render-" + std::to_string(rd()));
      if (fs::create_directory(p)) path_ = p;
    }
    if (path_.empty()) throw std::runtime_error("cannot create a scratch directory in " + fs::temp_directory_path().string());
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A missing or malformed run directory is bad input (exit 2), not an internal error.
render::RunLog LoadRun(const std::string& dir) {
  try {
    return render::LoadRunLog(dir);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
}

}  // namespace

void AddVideoOptions(CLI::App* cmd, VideoArgs* v, bool required) {
  auto* video = cmd->add_option("--video", v->path, "Write an H.264 MP4 clip of the run");
  if (required) video->required();
  cmd->add_option("--fps", v->fps, "Clip frame rate")->capture_default_str()->check(CLI::Range(1, 240));
  cmd->add_option("--size", v->size, "Clip size WIDTHxHEIGHT (even numbers)")
      ->capture_default_str()
      ->check([](const std::string& s) {
        try {
          int w = 0, h = 0;
          render::ParseSize(s, &w, &h);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      });
  cmd->add_option("--camera", v->camera, "Camera: chase or side")
      ->capture_default_str()
      ->check(CLI::IsMember({"chase", "side"}));
}

std::string AddRunVideo(const VideoArgs& v, const std::map<std::string, std::string>& files, OutputDirectory* out) {
  const render::RunLog log = render::ParseRunLog(files);
  const fs::path target(v.path);
  if (target.is_absolute()) {
    render::RenderClip(log, target.string(), Options(v));
    return target.string();
  }
  // OutputDirectory takes content, not files: render into scratch space and hand the
  // bytes over, so the clip is committed with (and only with) the rest of the run.
  ScratchDir scratch;
  const fs::path clip = scratch.path() / "clip.mp4";
  render::RenderClip(log, clip.string(), Options(v));
  out->Write(target.string(), ReadFile(clip));
  return (fs::path(out->dir()) / target).string();
}

int RenderCommand(const std::string& run_dir, const VideoArgs& v, bool quiet) {
  const render::RunLog log = LoadRun(run_dir);
  const render::ClipStats st = render::RenderClip(log, v.path, Options(v));
  if (!quiet) {
    std::printf("%s: %lld frames (%.1f s at %d fps), rendered in %.1f s, encoded in %.1f s\n", v.path.c_str(),
                static_cast<long long>(st.frames), static_cast<double>(st.frames) / v.fps, v.fps, st.render_s,
                st.encode_s);
  }
  return 0;
}

int PlotCommand(const std::string& dir, bool quiet) {
  const bool compare = fs::exists(fs::path(dir) / "comparison.json");
  if (compare ? render::ComparisonControllers(dir).empty() : !fs::exists(fs::path(dir) / "trajectory.csv")) {
    throw ConfigError(dir + ": expected a run directory (trajectory.csv) or a compare directory "
                      "(comparison.json and its runs), got neither");
  }
  const fs::path plots = fs::path(dir) / "plots";
  // Written beside and swapped in, so an existing plots/ survives a failed run of gnuplot.
  const fs::path tmp = fs::path(dir) / ".plots.tmp";
  fs::remove_all(tmp);
  std::vector<std::string> files;
  try {
    files = render::WritePlots(dir, tmp.string());
  } catch (...) {
    fs::remove_all(tmp);
    throw;
  }
  fs::remove_all(plots);
  fs::rename(tmp, plots);
  if (!quiet) {
    for (const std::string& f : files) std::cout << (plots / fs::path(f).filename()).string() << "\n";
  }
  return 0;
}

void AddComparisonFigures(const std::vector<std::pair<std::string, std::map<std::string, std::string>>>& runs,
                          const std::string& comparison_json, const std::string& report_md, OutputDirectory* out) {
  ScratchDir scratch;
  for (const auto& [name, files] : runs) {
    fs::create_directories(scratch.path() / name);
    for (const auto& [file, content] : files) std::ofstream(scratch.path() / name / file, std::ios::binary) << content;
  }
  std::ofstream(scratch.path() / "comparison.json") << comparison_json;
  const std::vector<std::string> pngs = render::WritePlots(scratch.path().string(), (scratch.path() / "plots").string());
  std::vector<render::Figure> figures;
  for (const std::string& png : pngs) {
    const std::string name = fs::path(png).filename().string();
    figures.push_back({name, ReadFile(png)});
    out->Write("plots/" + name, figures.back().png);
  }
  out->Write("report.html", render::HtmlReport(report_md, figures));
}

}  // namespace mixsim
