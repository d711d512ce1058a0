// `mixsim render RUN_DIR --video clip.mp4`: the clip of an existing run, path relative
// to the working directory.
#include <cstdio>

#include "app/command.h"
#include "app/video_options.h"
#include "common/error.h"
#include "render/clip.h"
#include "render/run_log.h"

namespace mixsim {
namespace {

class RenderCommand final : public CliCommand {
 public:
  CLI::App* Register(CLI::App* app) override {
    CLI::App* cmd = app->add_subcommand("render", "Render the clip of an existing run from its logs");
    cmd->add_option("run_dir", run_dir_, "Run directory")->required();
    AddVideoOptions(cmd, &video_, true);
    cmd->add_flag("--force", force_, "Replace an existing clip");
    cmd->add_flag("--quiet", quiet_, "Do not print the clip's figures");
    return cmd;
  }

  int Run() override {
    CheckClipPath(video_.path, false, force_);
    const render::RunLog log = render::LoadRunLog(run_dir_);  // ConfigError on a bad directory
    const render::ClipStats st = render::RenderClip(log, video_.path, ClipOptionsOf(video_));
    if (!quiet_) {
      std::printf("%s: %lld frames (%.1f s at %d fps), rendered in %.1f s, encoded in %.1f s\n",
                  video_.path.c_str(), static_cast<long long>(st.frames), static_cast<double>(st.frames) / video_.fps,
                  video_.fps, st.render_s, st.encode_s);
    }
    return 0;
  }

 private:
  std::string run_dir_;
  VideoArgs video_;
  bool quiet_ = false, force_ = false;
};

}  // namespace

std::unique_ptr<CliCommand> MakeRenderCommand() { return std::make_unique<RenderCommand>(); }

}  // namespace mixsim
