#include "render/clip.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/error.h"
#include "common/interrupt.h"
#include "common/limits.h"
#include "render/video_encoder.h"

namespace mixsim::render {

std::int64_t ClipFrames(const RunLog& log, int fps) {
  return ClipFrames(log.rows.empty() ? 0.0 : log.EndTime() - log.rows.front().t_s, fps);
}

std::int64_t ClipFrames(double span_s, int fps) {
  // The epsilon keeps 130 s * 30 fps at 3900 despite binary fractions.
  return static_cast<std::int64_t>(std::floor(span_s * fps + 1e-6)) + 1;
}

void CheckClipFrames(double span_s, int fps) {
  const std::int64_t n = ClipFrames(span_s, fps);
  if (n > limits::kMaxClipFrames) {
    throw ConfigError(SourceMark{"--fps " + std::to_string(fps), 0, 0}, "",
                      "expected a clip of at most " + std::to_string(limits::kMaxClipFrames) +
                          " frames (the run's duration times --fps), got " + std::to_string(n));
  }
}

ClipStats RenderClip(const RunLog& log, const std::string& path, const ClipOptions& o) {
  if (o.fps < 1 || o.fps > 240) throw std::invalid_argument("expected --fps between 1 and 240, got " + std::to_string(o.fps));
  namespace fs = std::filesystem;
  const fs::path target(path);
  // The temporary keeps the .mp4 extension: the muxer is chosen explicitly, but ffmpeg
  // tools looking at a leftover should still know what it is.
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp.mp4");
  const std::int64_t n = ClipFrames(log, o.fps);
  CheckClipFrames(log.rows.empty() ? 0.0 : log.EndTime() - log.rows.front().t_s, o.fps);
  ClipStats st;
  using Clock = std::chrono::steady_clock;
  try {
    SceneRenderer renderer(o.width_px, o.height_px, o.camera);
    VideoEncoder enc(tmp.string(), o.width_px, o.height_px, o.fps);
    // Rendering and encoding each keep less than the two cores busy: encode on a
    // worker thread so they overlap. The queue is short to bound memory (a 720p frame
    // is 3.7 MB).
    constexpr size_t kQueue = 4;
    std::mutex mu;
    std::condition_variable cv;
    std::deque<std::vector<std::uint8_t>> queue;
    bool done = false;
    std::exception_ptr error;
    std::thread worker([&] {
      for (;;) {
        std::vector<std::uint8_t> frame;
        {
          std::unique_lock lock(mu);
          cv.wait(lock, [&] { return done || !queue.empty(); });
          if (queue.empty()) return;
          frame = std::move(queue.front());
          queue.pop_front();
        }
        cv.notify_all();
        try {
          const auto t0 = Clock::now();
          enc.Add(frame);
          st.encode_s += std::chrono::duration<double>(Clock::now() - t0).count();
        } catch (...) {
          std::lock_guard lock(mu);
          error = std::current_exception();
          done = true;
          queue.clear();
          cv.notify_all();
          return;
        }
      }
    });
    // Stops and joins the worker on every exit path: a joinable std::thread left to
    // its destructor would terminate the program.
    struct Join {
      std::mutex& mu;
      std::condition_variable& cv;
      bool& done;
      std::thread& worker;
      // Spelled out: clang 14 (the fuzz preset) has no parenthesised aggregate init.
      Join(std::mutex& m, std::condition_variable& c, bool& d, std::thread& w) : mu(m), cv(c), done(d), worker(w) {}
      ~Join() {
        {
          std::lock_guard lock(mu);
          done = true;
        }
        cv.notify_all();
        worker.join();
      }
    };
    std::optional<Join> join(std::in_place, mu, cv, done, worker);
    for (std::int64_t k = 0; k < n; ++k) {
      ThrowIfInterrupted();
      const auto t0 = Clock::now();
      const auto& px = renderer.Render(FrameAt(log, log.rows.front().t_s + static_cast<double>(k) / o.fps));
      st.render_s += std::chrono::duration<double>(Clock::now() - t0).count();
      std::unique_lock lock(mu);
      cv.wait(lock, [&] { return done || queue.size() < kQueue; });
      if (done) break;
      queue.push_back(px);
      cv.notify_all();
    }
    join.reset();  // the worker drains the queue before it sees `done`
    if (error) std::rethrow_exception(error);
    const auto t2 = Clock::now();
    enc.Finish();
    st.encode_s += std::chrono::duration<double>(Clock::now() - t2).count();
    st.frames = enc.frames();
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, target);
  return st;
}

void ParseSize(const std::string& text, int* w, int* h) {
  const size_t x = text.find('x');
  try {
    size_t a = 0, b = 0;
    if (x != std::string::npos) {
      const int ww = std::stoi(text.substr(0, x), &a), hh = std::stoi(text.substr(x + 1), &b);
      if (a == x && b == text.size() - x - 1 && ww >= 16 && hh >= 16 && ww <= 8192 && hh <= 8192 && ww % 2 == 0 &&
          hh % 2 == 0) {
        *w = ww;
        *h = hh;
        return;
      }
    }
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("expected --size WIDTHxHEIGHT with even numbers from 16 to 8192, got '" + text + "'");
}

}  // namespace mixsim::render
