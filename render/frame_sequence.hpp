// Numbered frames of a run (frame_000000.png, frame_000001.png, ...) in one folder, and a video
// assembled from them with ffmpeg when it is installed. Without ffmpeg the frames stay and the
// caller gets a message saying so; nothing fails.
#pragma once

#include <optional>
#include <string>

#include "render/image.hpp"

namespace pushbelt {

// "frame_000123.png" for index 123.
std::string frame_file_name(int index);

class FrameSequence {
 public:
  // Creates the folder when missing; throws ImageWriteError when it cannot.
  explicit FrameSequence(std::string directory);
  // Writes the next frame and returns its path.
  std::string write(const Image& image);
  int count() const { return count_; }
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  int count_ = 0;
};

// The full path of an executable found on `search_path` (a PATH-style list; the process's PATH
// when not given), if any.
std::optional<std::string> find_program(const std::string& name, const std::optional<std::string>& search_path = std::nullopt);

struct VideoResult {
  bool written = false;
  std::string message;  // what happened, for the user: the video's path, or why there is none
};

// Assembles frames_dir/frame_%06d.png into `video_path` (H.264 MP4 at `fps`) with the ffmpeg
// found on PATH. Without ffmpeg, or when it fails, returns written = false and a message; the
// frames are left as they are. ffmpeg's log goes to frames_dir/ffmpeg.log.
VideoResult assemble_video(const std::string& frames_dir, const std::string& video_path, double fps);

// The same with the ffmpeg executable given (nullopt: there is none), for callers and tests that
// choose it.
VideoResult assemble_video_with(const std::string& frames_dir, const std::string& video_path, double fps,
                                const std::optional<std::string>& ffmpeg);

}  // namespace pushbelt
