#include "app/frame_writer.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "app/atomic_file.hpp"
#include "ui/png_encoder.hpp"

namespace omnicaster {

namespace {

// Single-quoted for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

constexpr std::size_t kMaxQueued = 4;  // frames waiting for the encoder

}  // namespace

std::optional<std::filesystem::path> find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string_view rest(path);
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::filesystem::path candidate = std::filesystem::path(rest.substr(0, colon)) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

FrameWriter::FrameWriter(int width, int height, int fps, const std::filesystem::path& video)
    : width_(width), height_(height), video_(video) {
  if (!video_.empty()) {
    const auto ffmpeg = find_in_path("ffmpeg");
    if (!ffmpeg)
      throw std::runtime_error(
          "--video needs ffmpeg, which is not installed (Debian package: ffmpeg)");
    video_temp_ = video_.parent_path() / ("." + video_.filename().string() + ".partial.mp4");
    // raw RGB frames on stdin → H.264, yuv420p (plays everywhere)
    const std::string cmd = shell_quote(ffmpeg->string()) +
                            " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                            std::to_string(width) + "x" + std::to_string(height) + " -r " +
                            std::to_string(fps) +
                            " -i - -an -c:v libx264 -preset ultrafast -crf 18 -pix_fmt yuv420p " +
                            shell_quote(video_temp_.string());
    ffmpeg_ = ::popen(cmd.c_str(), "w");
    if (!ffmpeg_) throw std::runtime_error("cannot start ffmpeg for " + video_.string());
  }
  worker_ = std::thread([this] { work(); });
}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (ffmpeg_) {
    ::pclose(ffmpeg_);
    std::filesystem::remove(video_temp_);
  }
}

void FrameWriter::rethrow_failure() {
  if (failure_) std::rethrow_exception(failure_);
}

void FrameWriter::add(std::vector<unsigned char> rgb, const std::filesystem::path& png) {
  if (ffmpeg_ && std::fwrite(rgb.data(), 1, rgb.size(), ffmpeg_) != rgb.size()) {
    throw std::runtime_error("ffmpeg stopped accepting frames for " + video_.string());
  }
  if (png.empty()) return;
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < kMaxQueued || failure_; });
  rethrow_failure();
  queue_.push_back({std::move(rgb), png});
  changed_.notify_all();
}

void FrameWriter::work() {
  // the encoder yields to the renderer: it runs in the gaps while llvmpipe's threads wait for the
  // next frame (about 7% more frames/s on 2 cores); Linux sets niceness per thread
  (void)::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 19);
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    try {
      const std::vector<unsigned char> png = encode_png(job.rgb.data(), width_, height_);
      write_file_atomically(
          job.png, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

void FrameWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  rethrow_failure();
  if (ffmpeg_) {
    const int status = ::pclose(ffmpeg_);
    ffmpeg_ = nullptr;
    if (status != 0) {
      std::filesystem::remove(video_temp_);
      throw std::runtime_error("ffmpeg failed writing " + video_.string());
    }
    std::filesystem::rename(video_temp_, video_);
  }
}

}  // namespace omnicaster
