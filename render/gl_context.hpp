// The off-screen OpenGL context (OSMesa: Mesa's software rasteriser, no window system or display,
// so pictures render in CI and over ssh alike) and a multisampled render target read back to
// memory. OpenGL types stay inside the .cpp files.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pushbelt {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The process's one off-screen context (OpenGL 3.3 core or later), created on first use and
// current on the calling thread afterwards. Rendering is single-threaded. Throws RenderError when
// OSMesa cannot create a context.
class OffscreenContext {
 public:
  static OffscreenContext& instance();
  int max_samples() const { return max_samples_; }
  int max_size() const { return max_size_; }  // largest render-target side [px]
  std::string renderer_name() const { return renderer_; }

 private:
  OffscreenContext();
  void* context_ = nullptr;
  std::vector<std::uint8_t> dummy_;  // OSMesa wants a default buffer; drawing goes to framebuffers
  int max_samples_ = 0, max_size_ = 0;
  std::string renderer_;
};

// A colour + depth framebuffer of width x height with `samples` samples per pixel (0: none),
// resolved to single samples when read.
class RenderTarget {
 public:
  RenderTarget(int width, int height, int samples);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;
  void bind() const;
  // RGBA rows from the bottom (OpenGL order).
  std::vector<std::uint8_t> read_rgba() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_, samples_;
  unsigned draw_fbo_ = 0, colour_rb_ = 0, depth_rb_ = 0;
  unsigned resolve_fbo_ = 0, resolve_rb_ = 0;
};

// A linked shader program from vertex and fragment source; throws RenderError with the log.
unsigned compile_program(const char* vertex_source, const char* fragment_source);

}  // namespace pushbelt
