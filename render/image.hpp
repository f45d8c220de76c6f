// An 8-bit sRGB image (rows from the top) and PNG output through libpng.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pushbelt {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row 0 at the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(std::size_t(w) * h * 3, 0) {}
  std::array<int, 3> pixel(int x, int y) const {
    const std::size_t i = (std::size_t(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

class ImageWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes the image as an RGB PNG tagged sRGB. Throws ImageWriteError (with the reason) when the
// file cannot be created or written.
void write_png(const Image& image, const std::string& path);

// Averages factor x factor blocks of an RGBA image (rows from the bottom, as OpenGL reads them)
// in linear light into an sRGB image of size (width / factor, height / factor), rows from the top.
Image downsample_rgba(const std::vector<std::uint8_t>& rgba, int width, int height, int factor);

}  // namespace pushbelt
