// Numbered frames and video assembly: names, files, the message without ffmpeg (frames stay),
// and a real video when ffmpeg is installed.
#include "render/frame_sequence.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace pushbelt {
namespace {

namespace fs = std::filesystem;

TEST(FrameSequence, FileNamesAreSixDigitNumbers) {
  EXPECT_EQ(frame_file_name(0), "frame_000000.png");
  EXPECT_EQ(frame_file_name(123), "frame_000123.png");
}

Image gradient(int w, int h, int shift) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = (std::size_t(y) * w + x) * 3;
      im.rgb[i] = std::uint8_t((x * 8 + shift) % 256);
      im.rgb[i + 1] = std::uint8_t(y * 8);
      im.rgb[i + 2] = 128;
    }
  }
  return im;
}

TEST(FrameSequence, WritesNumberedFramesAndSaysWhyThereIsNoVideoWithoutFfmpeg) {
  const fs::path dir = fs::temp_directory_path() / "pushbelt_frames_test";
  fs::remove_all(dir);
  FrameSequence frames(dir.string());
  for (int k = 0; k < 3; ++k) frames.write(gradient(33, 20, 10 * k));
  EXPECT_EQ(frames.count(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(fs::exists(dir / frame_file_name(k)));

  // An empty search path stands for a machine without ffmpeg.
  const auto none = find_program("ffmpeg", std::string());
  EXPECT_FALSE(none.has_value());
  const VideoResult r = assemble_video_with(dir.string(), (dir / "belt.mp4").string(), 10, none);
  EXPECT_FALSE(r.written);
  EXPECT_NE(r.message.find("ffmpeg is not installed"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find(dir.string()), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "belt.mp4"));
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(fs::exists(dir / frame_file_name(k)));
  fs::remove_all(dir);
}

TEST(FrameSequence, AssemblesAVideoWhenFfmpegIsInstalled) {
  const auto ffmpeg = find_program("ffmpeg");
  if (!ffmpeg) GTEST_SKIP() << "ffmpeg not installed on this machine";
  const fs::path dir = fs::temp_directory_path() / "pushbelt_video_test";
  fs::remove_all(dir);
  FrameSequence frames(dir.string());
  for (int k = 0; k < 4; ++k) frames.write(gradient(33, 21, 20 * k));  // odd sizes get padded
  const VideoResult r = assemble_video(dir.string(), (dir / "belt.mp4").string(), 4);
  EXPECT_TRUE(r.written) << r.message;
  EXPECT_GT(fs::file_size(dir / "belt.mp4"), 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pushbelt
