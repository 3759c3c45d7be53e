// Where rendered frames go: PNG files encoded and written atomically on a worker thread, and
// optionally an H.264 video through an ffmpeg subprocess (app/README.md, Platform facts). Rendering
// stays on the main thread; the queue is bounded so memory stays flat.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace omnicaster {

class FrameWriter {
 public:
  // `video`: an .mp4 path, or empty for none. @throws std::runtime_error when ffmpeg is missing
  // (naming the Debian package) or cannot be started.
  // `rgba`: the frames come as RGBA (width×height×4, the alpha ignored), else as RGB.
  FrameWriter(int width, int height, int fps, const std::filesystem::path& video,
              bool rgba = false);
  ~FrameWriter();  // finishes the queue; a video still open is discarded (as abandon())
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues top-down RGB (or RGBA) pixels for `png` (empty path: video only). Also feeds the video,
  // in order.
  // @throws std::runtime_error with the worker's first failure (a write that failed).
  void add(std::vector<unsigned char> rgb, const std::filesystem::path& png);

  // Waits for every queued frame, closes the video and renames it into place.
  // @throws std::runtime_error for a failed write or a failed ffmpeg.
  void finish();

  // Stops early (a signal): the PNG being encoded is finished, the queued ones are dropped,
  // ffmpeg is stopped and its partial video removed. Never throws.
  void abandon();

  // PNG files written so far (each complete: written atomically).
  int pngs_written();

  // A frame buffer the worker has finished with (its contents stale), or an empty one: reading
  // the next frame into it spares the allocator a fresh few megabytes (page faults, zeroing).
  std::vector<unsigned char> spare_buffer();

 private:
  struct Job {
    std::vector<unsigned char> rgb;
    std::filesystem::path png;
  };
  void work();
  void rethrow_failure();

  void stop_ffmpeg();

  int width_, height_;
  bool rgba_;
  std::filesystem::path video_, video_temp_;
  bool video_streamed_ = false;  // the video goes to a device or a FIFO, copied when done
  std::FILE* ffmpeg_ = nullptr;  // its standard input
  int ffmpeg_pid_ = -1;          // in a process group of its own: a terminal's Ctrl+C is ours
  int written_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  static constexpr std::size_t kMaxSpare = 2;
  std::vector<std::vector<unsigned char>> spare_;  // finished jobs' buffers
  bool closing_ = false;
  std::exception_ptr failure_;
  std::thread worker_;
};

// The directory of PATH that holds an executable `name`, if any.
std::optional<std::filesystem::path> find_in_path(const std::string& name);

}  // namespace omnicaster
