#pragma once
// Labels: FreeType rasterises each glyph (anti-aliased, 8-bit coverage) straight into the final
// image, after the 3-D scene. Internal to the render module; no GL here.
#include <memory>
#include <string>

#include "scole/render/image.hpp"
#include "scole/render/scene.hpp"

namespace scole::render {

class TextRasterizer {
 public:
  /// Loads the TrueType font; InputError naming the file and FreeType's error if it cannot.
  explicit TextRasterizer(const std::string& font_path);
  ~TextRasterizer();
  TextRasterizer(const TextRasterizer&) = delete;
  TextRasterizer& operator=(const TextRasterizer&) = delete;

  /// Blends the label into the image (clipped at the image's edges).
  void Draw(Image& image, const Label& label);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scole::render
