// A rendered clip read back through libavformat/libavcodec: frame count, duration, size.
#include "render/clip.h"

#include <gtest/gtest.h>

#include <filesystem>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "tests/render/test_scene.h"

namespace mixsim::render {
namespace {

namespace fs = std::filesystem;

struct Decoded {
  int frames = 0, width = 0, height = 0;
  double duration_s = 0.0;
  std::string codec;
};

Decoded Decode(const std::string& path) {
  Decoded d;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(fmt, nullptr);
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const AVStream* st = fmt->streams[s];
  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, st->codecpar);
  avcodec_open2(dec, codec, nullptr);
  d.codec = codec->name;
  d.duration_s = static_cast<double>(st->duration) * av_q2d(st->time_base);
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      ++d.frames;
      d.width = frame->width;
      d.height = frame->height;
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s) avcodec_send_packet(dec, pkt);
    av_packet_unref(pkt);
    drain();
  }
  avcodec_send_packet(dec, nullptr);
  drain();
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  return d;
}

TEST(Clip, DecodesToTheExpectedFramesDurationAndSize) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mixsim_clip_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const RunLog log = TestRun();  // 2 s
  ClipOptions o;
  o.fps = 15;
  o.width_px = 192;
  o.height_px = 108;
  const std::string path = (dir / "clip.mp4").string();
  const ClipStats st = RenderClip(log, path, o);
  EXPECT_EQ(ClipFrames(log, 15), 31);  // t = 0, 1/15, ..., 2 s
  EXPECT_EQ(st.frames, 31);
  const Decoded d = Decode(path);
  EXPECT_EQ(d.codec, "h264");
  EXPECT_EQ(d.frames, 31);
  EXPECT_EQ(d.width, 192);
  EXPECT_EQ(d.height, 108);
  EXPECT_NEAR(d.duration_s, 31.0 / 15.0, 1e-3);
  // Only the clip: the temporary file was renamed into place.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(Clip, FailedRenderLeavesNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mixsim_clip_fail";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ClipOptions o;
  o.width_px = 191;  // odd: yuv420p refuses it
  o.height_px = 108;
  EXPECT_ANY_THROW(RenderClip(TestRun(), (dir / "clip.mp4").string(), o));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Clip, ParsesSize) {
  int w = 0, h = 0;
  ParseSize("1280x720", &w, &h);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  try {
    ParseSize("1280x", &w, &h);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "expected --size WIDTHxHEIGHT with even numbers from 16 to 8192, got '1280x'");
  }
}

}  // namespace
}  // namespace mixsim::render
