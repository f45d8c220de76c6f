#include "render/image.hpp"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "render/colormap.hpp"

namespace pushbelt {
namespace {

// libpng reports errors by longjmp; this function holds no objects with destructors between
// setjmp and the calls that may jump, so the jump leaks nothing but what the cleanup frees.
const char* write_png_rows(FILE* file, const Image& image, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return "libpng could not start";
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return "libpng could not start";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return "libpng failed while writing";
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return nullptr;
}

}  // namespace

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0) throw ImageWriteError("'" + path + "': the image is empty");
  FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw ImageWriteError("cannot write '" + path + "': " + std::strerror(errno));
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(&image.rgb[std::size_t(y) * image.width * 3]);
  const char* problem = write_png_rows(file, image, rows);
  const bool closed = std::fclose(file) == 0;
  if (problem != nullptr) throw ImageWriteError("'" + path + "': " + problem);
  if (!closed) throw ImageWriteError("'" + path + "': writing failed (disk full?)");
}

Image downsample_rgba(const std::vector<std::uint8_t>& rgba, int width, int height, int factor) {
  static const std::vector<double> to_linear = [] {
    std::vector<double> t(256);
    for (int i = 0; i < 256; ++i) t[i] = srgb_to_linear(i / 255.0);
    return t;
  }();
  const int w = width / factor, h = height / factor;
  Image out(w, h);
  const double inv = 1.0 / (factor * factor);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* row = &rgba[(std::size_t(y * factor + dy) * width + std::size_t(x) * factor) * 4];
        for (int dx = 0; dx < factor; ++dx) {
          for (int c = 0; c < 3; ++c) sum[c] += to_linear[row[dx * 4 + c]];
        }
      }
      // OpenGL rows start at the bottom; the image's at the top.
      const std::size_t o = (std::size_t(h - 1 - y) * w + x) * 3;
      for (int c = 0; c < 3; ++c) out.rgb[o + c] = std::uint8_t(std::lround(255.0 * linear_to_srgb(sum[c] * inv)));
    }
  }
  return out;
}

}  // namespace pushbelt
