#pragma once
/// @file image.hpp
/// An 8-bit RGBA image in memory and its PNG encoding (stb_image_write: no timestamps or
/// other metadata, so the same pixels always give the same bytes).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace scole::render {

/// Pixels row by row from the top row down (the right way up), 4 bytes R G B A per pixel;
/// pixel (x, y) starts at rgba[4 (y width + x)].
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(std::size_t(4) * w * h, 0) {}
  std::uint8_t* at(int x, int y) { return &rgba[std::size_t(4) * (std::size_t(y) * width + x)]; }
  const std::uint8_t* at(int x, int y) const {
    return &rgba[std::size_t(4) * (std::size_t(y) * width + x)];
  }
  std::array<std::uint8_t, 4> pixel(int x, int y) const {
    const std::uint8_t* p = at(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
};

/// The PNG file's bytes (RGBA, 8 bits per channel).
std::string EncodePng(const Image& image);
/// Writes EncodePng(image) to `path`; throws InputError naming the path if it cannot.
void WritePng(const Image& image, const std::string& path);
/// Decodes a PNG (any colour type, converted to RGBA); throws InputError naming `name`
/// and the decoder's reason if the bytes are not a PNG.
Image DecodePng(const std::string& bytes, const std::string& name = "<png>");
/// Reads and decodes a PNG file; throws InputError if it is missing or broken.
Image ReadPng(const std::string& path);

/// The images (all of one size; at least one) in rows of `columns`, left to right, top to
/// bottom; the cells of a last, shorter row are left white. columns >= images.size(): side by
/// side.
Image Grid(const std::vector<Image>& images, std::size_t columns);

}  // namespace scole::render
