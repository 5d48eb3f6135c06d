// PNG encoding and decoding with stb (libstb-dev; its implementation is compiled into libstb.so,
// so STB_IMAGE*_IMPLEMENTATION is not defined here).
#include "scole/render/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "scole/core/error.hpp"

namespace scole::render {
namespace {
void Append(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

std::string EncodePng(const Image& image) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != std::size_t(4) * image.width * image.height)
    throw InputError({}, "image", "not a valid RGBA image",
                     std::to_string(image.width) + "x" + std::to_string(image.height));
  std::string bytes;
  if (!stbi_write_png_to_func(&Append, &bytes, image.width, image.height, 4, image.rgba.data(),
                              4 * image.width))
    throw NumericalError("PNG encoding failed", "stbi_write_png_to_func");
  return bytes;
}

void WritePng(const Image& image, const std::string& path) {
  const std::string bytes = EncodePng(image);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw InputError({path}, "", "cannot write the PNG file");
}

Image DecodePng(const std::string& bytes, const std::string& name) {
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.compare(0, 8, kSignature) != 0) throw InputError({name}, "", "not a PNG (no PNG signature)");
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<int>(bytes.size()), &w, &h, &channels, 4);
  if (!data) throw InputError({name}, "", std::string("not a readable PNG: ") + stbi_failure_reason());
  Image image(w, h);
  std::copy(data, data + image.rgba.size(), image.rgba.begin());
  stbi_image_free(data);
  return image;
}

Image ReadPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path}, "", "cannot open the PNG file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return DecodePng(bytes, path);
}

Image Grid(const std::vector<Image>& images, std::size_t columns) {
  const int w = images.front().width, h = images.front().height;
  const std::size_t cols = std::min(columns, images.size()), rows = (images.size() + cols - 1) / cols;
  Image out(static_cast<int>(cols) * w, static_cast<int>(rows) * h);
  std::fill(out.rgba.begin(), out.rgba.end(), std::uint8_t{255});
  for (std::size_t i = 0; i < images.size(); ++i) {
    const int x0 = static_cast<int>(i % cols) * w, y0 = static_cast<int>(i / cols) * h;
    for (int y = 0; y < h; ++y) std::copy_n(images[i].at(0, y), 4 * w, out.at(x0, y0 + y));
  }
  return out;
}

}  // namespace scole::render
