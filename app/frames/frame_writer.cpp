#include "app/frames/frame_writer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "app/files/input_error.hpp"
#include "app/files/output_file.hpp"
#include "ui/png_encoder.hpp"

extern char** environ;

namespace omnicaster {

namespace {

constexpr std::size_t kMaxQueued = 4;  // frames waiting for the encoder

// ffmpeg reading raw RGB frames on its standard input, writing `out`: H.264, yuv420p (plays
// everywhere).
std::vector<std::string> ffmpeg_arguments(const std::string& ffmpeg, int width, int height, int fps,
                                          bool rgba, const std::string& out) {
  return {ffmpeg,
          "-hide_banner",
          "-loglevel",
          "error",
          "-y",
          "-f",
          "rawvideo",
          "-pix_fmt",
          rgba ? "rgba" : "rgb24",
          "-s",
          std::to_string(width) + "x" + std::to_string(height),
          "-r",
          std::to_string(fps),
          "-i",
          "-",
          "-an",
          "-c:v",
          "libx264",
          "-preset",
          "ultrafast",
          "-crf",
          "18",
          "-pix_fmt",
          "yuv420p",
          out};
}

}  // namespace

// The file at `from` written to the output `to` (a device or a FIFO), then removed.
void copy_to_output(const std::filesystem::path& from, const std::string& to) {
  std::ifstream in(from, std::ios::binary);
  OutputFile out(to);
  std::vector<char> buffer(1 << 16);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
    out.write(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad()) throw std::runtime_error("cannot read the encoded video " + from.string());
  out.commit();
}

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

FrameWriter::FrameWriter(int width, int height, int fps, const std::filesystem::path& video,
                         bool rgba)
    : width_(width), height_(height), rgba_(rgba), video_(video) {
  if (!video_.empty()) {
    const auto ffmpeg = find_in_path("ffmpeg");
    if (!ffmpeg)
      throw std::runtime_error(
          "--video needs ffmpeg, which is not installed (Debian package: ffmpeg)");
    // a file: encoded beside it and renamed into place; a device or a FIFO: encoded in the
    // temporary folder (MP4 needs a file it can seek in) and copied to it when done
    const OutputTarget target = resolve_output(video_.string());
    if (target.kind == OutputKind::standard_output) {
      throw InputError("--video", 0, "standard output ('-') is not a video's output");
    }
    video_streamed_ = target.kind == OutputKind::stream;
    const std::filesystem::path place =
        video_streamed_ ? std::filesystem::temp_directory_path() / "omnicaster-video" : target.path;
    if (!video_streamed_) video_ = target.path;
    video_temp_ = place.parent_path() / ("." + place.filename().string() + "." +
                                         std::to_string(::getpid()) + ".partial.mp4");
    std::vector<std::string> args =
        ffmpeg_arguments(ffmpeg->string(), width, height, fps, rgba, video_temp_.string());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    // its standard input is a pipe from us; its own process group keeps a terminal's SIGINT away
    // from it, so that we decide what becomes of the video
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot start ffmpeg: no pipe");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    pid_t pid = -1;
    const int error = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(fds[0]);
    if (error != 0) {
      ::close(fds[1]);
      throw std::runtime_error("cannot start ffmpeg for " + video_.string() + ": " +
                               std::strerror(error));
    }
    ffmpeg_pid_ = pid;
    ffmpeg_ = ::fdopen(fds[1], "w");
  }
  worker_ = std::thread([this] { work(); });
}

FrameWriter::~FrameWriter() {
  abandon();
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
      std::vector<unsigned char> png;
      if (rgba_) {
        encode_png_from_rgba(job.rgb.data(), width_, height_, png);
      } else {
        encode_png(job.rgb.data(), width_, height_, png);
      }
      write_output_file(job.png.string(),
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
      std::lock_guard lock(mutex_);
      ++written_;
      if (spare_.size() < kMaxSpare) spare_.push_back(std::move(job.rgb));
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

std::vector<unsigned char> FrameWriter::spare_buffer() {
  std::lock_guard lock(mutex_);
  if (spare_.empty()) return {};
  std::vector<unsigned char> buffer = std::move(spare_.back());
  spare_.pop_back();
  return buffer;
}

int FrameWriter::pngs_written() {
  std::lock_guard lock(mutex_);
  return written_;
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
    // end of input: ffmpeg finishes the file and exits
    const bool flushed = std::fclose(ffmpeg_) == 0;
    ffmpeg_ = nullptr;
    int status = 0;
    while (::waitpid(ffmpeg_pid_, &status, 0) < 0 && errno == EINTR) {
    }
    ffmpeg_pid_ = -1;
    if (!flushed || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::filesystem::remove(video_temp_);
      throw std::runtime_error("ffmpeg failed writing " + video_.string());
    }
    if (video_streamed_) {
      copy_to_output(video_temp_, video_.string());
      std::filesystem::remove(video_temp_);
    } else {
      std::filesystem::rename(video_temp_, video_);
    }
  }
}

void FrameWriter::abandon() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    queue_.clear();  // the frame in the encoder's hands is finished, the rest dropped
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  stop_ffmpeg();
}

void FrameWriter::stop_ffmpeg() {
  if (ffmpeg_pid_ < 0) return;
  if (ffmpeg_) std::fclose(ffmpeg_);  // the buffered frame, while ffmpeg still reads
  ffmpeg_ = nullptr;
  ::kill(ffmpeg_pid_, SIGKILL);
  int status = 0;
  while (::waitpid(ffmpeg_pid_, &status, 0) < 0 && errno == EINTR) {
  }
  ffmpeg_pid_ = -1;
  std::error_code ignored;
  std::filesystem::remove(video_temp_, ignored);
}

}  // namespace omnicaster
