#include "render/frame_sequence.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

extern char** environ;

namespace pushbelt {

std::string frame_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", index);
  return name;
}

FrameSequence::FrameSequence(std::string directory) : directory_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (!std::filesystem::is_directory(directory_)) throw ImageWriteError("cannot create the frame folder '" + directory_ + "'");
}

std::string FrameSequence::write(const Image& image) {
  const std::string path = (std::filesystem::path(directory_) / frame_file_name(count_)).string();
  write_png(image, path);
  ++count_;
  return path;
}

std::optional<std::string> find_program(const std::string& name, const std::optional<std::string>& search_path) {
  std::string path;
  if (search_path) {
    path = *search_path;
  } else if (const char* env = std::getenv("PATH")) {
    path = env;
  }
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::string candidate = (std::filesystem::path(dir) / name).string();
    if (::access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) return candidate;
  }
  return std::nullopt;
}

// ffmpeg runs as a child process with an argument vector (no shell, so paths need no quoting).
VideoResult assemble_video(const std::string& frames_dir, const std::string& video_path, double fps) {
  return assemble_video_with(frames_dir, video_path, fps, find_program("ffmpeg"));
}

VideoResult assemble_video_with(const std::string& frames_dir, const std::string& video_path, double fps,
                                const std::optional<std::string>& program) {
  VideoResult r;
  if (!program) {
    r.message = "ffmpeg is not installed, so no video was made; the frames are in " + frames_dir +
                " (install ffmpeg, or assemble them with any tool that reads frame_%06d.png)";
    return r;
  }
  if (!std::filesystem::exists(std::filesystem::path(frames_dir) / frame_file_name(0))) {
    r.message = "no frames in " + frames_dir + " (expected " + frame_file_name(0) + ")";
    return r;
  }
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", fps > 0 ? fps : 25.0);
  const std::string pattern = (std::filesystem::path(frames_dir) / "frame_%06d.png").string();
  // Even sizes: H.264 with 4:2:0 chroma needs them.
  std::vector<std::string> args = {*program, "-y", "-loglevel", "error", "-framerate", rate, "-i", pattern,
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", video_path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = (std::filesystem::path(frames_dir) / "ffmpeg.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program->c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    r.message = "could not start " + *program + "; the frames are in " + frames_dir;
    return r;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::filesystem::exists(video_path)) {
    r.written = true;
    r.message = "video written: " + video_path;
  } else {
    r.message = "ffmpeg failed (see " + log + "); the frames are in " + frames_dir;
  }
  return r;
}

}  // namespace pushbelt
