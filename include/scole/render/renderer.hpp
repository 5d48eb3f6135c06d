#pragma once
/// @file renderer.hpp
/// Draws a Scene off-screen (OSMesa, software, no display needed) into an Image. The only
/// place that knows the GL context is src/render/renderer.cpp; no GL type appears here.
#include <memory>
#include <string>

#include "scole/render/image.hpp"
#include "scole/render/scene.hpp"

namespace scole::render {

/// Owns one off-screen GL context and its buffers, created on the first Render() and kept
/// for the next ones (creating a context costs more than drawing a small scene). One
/// Renderer per thread; not copyable.
///
/// Conventions: the image is the right way up (row 0 is the top); the scene is drawn at
/// supersampling x the size and box-filtered down; labels are drawn afterwards at the final
/// size with FreeType and DejaVu Sans (FindFont()). Lit items (meshes, tubes, solids) get
/// one white directional light from the viewer's upper left plus ambient light; polylines
/// and labels are unlit.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Validates the scene (InputError), draws it; NumericalError (flag "OSMesa" or the GL
  /// error's name) if the GL context cannot be made or drawing fails.
  Image Render(const Scene& scene);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-off: Renderer().Render(scene).
Image Render(const Scene& scene);

/// The TrueType font used for labels: $SCOLE_FONT if set, else
/// /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf (Debian's fonts-dejavu-core). Throws
/// InputError listing the paths tried if none exists.
std::string FindFont();

}  // namespace scole::render
