#include "render/video_encoder.h"

#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace mixsim::render {
namespace {

std::string AvError(int err) {
  char b[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, b, sizeof b);
  return b;
}

void Check(int err, const std::string& what) {
  if (err < 0) throw std::runtime_error("video: " + what + ": " + AvError(err));
}

}  // namespace

struct VideoEncoder::Av {
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* pkt = nullptr;
  SwsContext* sws = nullptr;
  int width = 0, height = 0;

  ~Av() {
    sws_freeContext(sws);
    av_packet_free(&pkt);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
  }

  // Drains every packet the encoder has ready (frame == nullptr flushes).
  void Send(AVFrame* f) {
    Check(avcodec_send_frame(enc, f), "encoding a frame");
    for (;;) {
      const int r = avcodec_receive_packet(enc, pkt);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      Check(r, "receiving a packet");
      // The muxer picks its own time base (1/15360 for MP4): rescale, and give each
      // packet its duration or the last frame has none.
      pkt->duration = 1;
      av_packet_rescale_ts(pkt, enc->time_base, stream->time_base);
      pkt->stream_index = stream->index;
      Check(av_interleaved_write_frame(fmt, pkt), "writing a packet");
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps) : av_(std::make_unique<Av>()) {
  if (width % 2 || height % 2) throw std::invalid_argument("video: expected an even frame size for yuv420p");
  av_log_set_level(AV_LOG_ERROR);  // x264's statistics are noise on a CLI's stderr
  Av& a = *av_;
  a.width = width;
  a.height = height;
  Check(avformat_alloc_output_context2(&a.fmt, nullptr, "mp4", path.c_str()), "creating the MP4 muxer");
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!codec) throw std::runtime_error("video: FFmpeg has no H.264 encoder (libx264)");
  a.stream = avformat_new_stream(a.fmt, nullptr);
  a.enc = avcodec_alloc_context3(codec);
  a.enc->width = width;
  a.enc->height = height;
  a.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  a.enc->time_base = AVRational{1, fps};
  a.enc->framerate = AVRational{fps, 1};
  a.enc->gop_size = 2 * fps;
  a.enc->thread_count = 0;  // all cores; FFmpeg's default is one thread
  if (a.fmt->oformat->flags & AVFMT_GLOBALHEADER) a.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(a.enc->priv_data, "preset", "superfast", 0);
  av_opt_set(a.enc->priv_data, "crf", "23", 0);
  Check(avcodec_open2(a.enc, codec, nullptr), "opening the H.264 encoder");
  Check(avcodec_parameters_from_context(a.stream->codecpar, a.enc), "copying codec parameters");
  a.stream->time_base = a.enc->time_base;
  a.stream->avg_frame_rate = a.enc->framerate;
  Check(avio_open(&a.fmt->pb, path.c_str(), AVIO_FLAG_WRITE), "opening " + path);
  Check(avformat_write_header(a.fmt, nullptr), "writing the MP4 header");
  a.frame = av_frame_alloc();
  a.frame->format = AV_PIX_FMT_YUV420P;
  a.frame->width = width;
  a.frame->height = height;
  Check(av_frame_get_buffer(a.frame, 0), "allocating a frame");
  a.pkt = av_packet_alloc();
  a.sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                         nullptr, nullptr);
  if (!a.sws) throw std::runtime_error("video: no RGBA -> YUV420P converter");
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::Add(const std::vector<std::uint8_t>& rgba) {
  Av& a = *av_;
  if (rgba.size() != static_cast<size_t>(a.width) * a.height * 4) throw std::invalid_argument("video: wrong frame size");
  Check(av_frame_make_writable(a.frame), "making a frame writable");
  const std::uint8_t* src[1] = {rgba.data()};
  const int stride[1] = {4 * a.width};
  sws_scale(a.sws, src, stride, 0, a.height, a.frame->data, a.frame->linesize);
  a.frame->pts = next_pts_++;
  a.Send(a.frame);
}

void VideoEncoder::Finish() {
  if (finished_) return;
  av_->Send(nullptr);
  Check(av_write_trailer(av_->fmt), "writing the MP4 trailer");
  Check(avio_closep(&av_->fmt->pb), "closing the file");
  finished_ = true;
}

}  // namespace mixsim::render
