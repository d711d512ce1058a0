// H.264 in MP4 through libavformat/libavcodec (libx264), fed top-down RGBA frames.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mixsim::render {

class VideoEncoder {
 public:
  // Opens `path` for writing; throws std::runtime_error with FFmpeg's reason.
  VideoEncoder(const std::string& path, int width_px, int height_px, int fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void Add(const std::vector<std::uint8_t>& rgba);
  // Flushes the encoder and writes the trailer; without it the file is not playable.
  void Finish();
  std::int64_t frames() const { return next_pts_; }

 private:
  struct Av;
  std::unique_ptr<Av> av_;
  std::int64_t next_pts_ = 0;
  bool finished_ = false;
};

}  // namespace mixsim::render
