// SPDX-License-Identifier: MIT
#pragma once
// A minimal PNG reader for the render tests: 8-bit RGB or RGBA, not interlaced (what
// rsvg-convert writes), inflated with zlib, unfiltered, and composited over white.

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace sabpi::test {

struct Rgb {
  std::uint8_t r, g, b;
};

struct Image {
  std::size_t width = 0, height = 0;
  std::vector<Rgb> pixels;  // row-major, composited over white

  /// Pixels within `tolerance` per channel of the colour "#rrggbb".
  std::size_t count(const std::string& hex, int tolerance = 6) const {
    const auto channel = [&](std::size_t i) {
      return static_cast<int>(std::strtol(hex.substr(i, 2).c_str(), nullptr, 16));
    };
    const int r = channel(1), g = channel(3), b = channel(5);
    std::size_t n = 0;
    for (const Rgb& p : pixels)
      n += std::abs(p.r - r) <= tolerance && std::abs(p.g - g) <= tolerance &&
           std::abs(p.b - b) <= tolerance;
    return n;
  }
  /// Pixels that are not (nearly) white.
  std::size_t non_white() const {
    std::size_t n = 0;
    for (const Rgb& p : pixels) n += p.r < 245 || p.g < 245 || p.b < 245;
    return n;
  }
};

namespace detail {

inline std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

inline int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace detail

/// Reads a PNG file; throws std::runtime_error for anything it does not handle.
inline Image read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  const std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  static constexpr std::array<unsigned char, 8> signature{0x89, 'P',  'N',  'G',
                                                          '\r', '\n', 0x1a, '\n'};
  if (file.size() < 8 || !std::equal(signature.begin(), signature.end(), file.begin()))
    throw std::runtime_error(path + ": not a PNG file");
  Image img;
  int color_type = -1;
  std::vector<unsigned char> idat;
  for (std::size_t at = 8; at + 12 <= file.size();) {
    const std::uint32_t length = detail::be32(&file[at]);
    if (at + 12 + length > file.size()) throw std::runtime_error(path + ": truncated chunk");
    const std::string type(file.begin() + static_cast<std::ptrdiff_t>(at + 4),
                           file.begin() + static_cast<std::ptrdiff_t>(at + 8));
    const unsigned char* data = &file[at + 8];
    if (type == "IHDR") {
      img.width = detail::be32(data);
      img.height = detail::be32(data + 4);
      color_type = data[9];
      if (data[8] != 8 || (color_type != 2 && color_type != 6) || data[12] != 0)
        throw std::runtime_error(path + ": only 8-bit RGB(A), non-interlaced PNGs are read");
    } else if (type == "IDAT") {
      idat.insert(idat.end(), data, data + length);
    } else if (type == "IEND") {
      break;
    }
    at += 12 + length;
  }
  if (color_type < 0 || img.width == 0 || img.height == 0)
    throw std::runtime_error(path + ": no image header");
  const std::size_t bpp = color_type == 6 ? 4 : 3, stride = img.width * bpp;
  std::vector<unsigned char> raw(img.height * (stride + 1));
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, idat.data(), static_cast<uLong>(idat.size())) != Z_OK ||
      raw_size != raw.size())
    throw std::runtime_error(path + ": bad image data");

  // Undo the per-row filters (PNG spec, section 9), in place.
  std::vector<unsigned char> prev(stride, 0);
  img.pixels.resize(img.width * img.height);
  for (std::size_t y = 0; y < img.height; ++y) {
    unsigned char* row = &raw[y * (stride + 1) + 1];
    const int filter = row[-1];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= bpp ? row[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      int add = 0;
      switch (filter) {
        case 0:
          break;
        case 1:
          add = a;
          break;
        case 2:
          add = b;
          break;
        case 3:
          add = (a + b) / 2;
          break;
        case 4:
          add = detail::paeth(a, b, c);
          break;
        default:
          throw std::runtime_error(path + ": bad filter type");
      }
      row[i] = static_cast<unsigned char>(row[i] + add);
    }
    for (std::size_t x = 0; x < img.width; ++x) {
      const unsigned char* p = row + x * bpp;
      const int alpha = bpp == 4 ? p[3] : 255;
      const auto over_white = [&](int v) {
        return static_cast<std::uint8_t>((v * alpha + 255 * (255 - alpha) + 127) / 255);
      };
      img.pixels[y * img.width + x] = {over_white(p[0]), over_white(p[1]), over_white(p[2])};
    }
    std::copy(row, row + stride, prev.begin());
  }
  return img;
}

}  // namespace sabpi::test
