#pragma once
// Offscreen 3D renderer: draws a Scene through Mesa's OSMesa software rasterizer (legacy
// fixed-function OpenGL into a memory buffer), so it needs no display, X server or GPU. Lighting,
// grid and transparency follow rviz's look: a headlight-style directional light, the ground grid
// blended over the floor, translucent markers sorted back to front after the opaque ones. Text
// labels, title and legend are drawn with FreeType after the 3D pass, on top of everything.
//
// Anti-aliasing: the 3D pass renders at `supersample` times the output size and is box-filtered
// down. Output is deterministic: the same scene, camera and options give the same pixels.

#include <memory>
#include <string>

#include "dtpp/render/camera.hpp"
#include "dtpp/render/image.hpp"
#include "dtpp/render/scene.hpp"
#include "dtpp/render/text_rasterizer.hpp"

namespace dtpp {

struct RenderOptions {
  int width = 1280;     ///< Output pixels.
  int height = 720;     ///< Output pixels.
  int supersample = 2;  ///< 1 (none) to 4: the 3D pass renders at this multiple of the size.
  std::string font_path = kDefaultFontPath;
  std::string bold_font_path = kDefaultBoldFontPath;
  bool legend = true;       ///< Draw the scene's legend panel.
  double text_scale = 1.0;  ///< Multiplies every overlay font size.
  int min_label_px = 11;    ///< Smallest pixel size of a 3D text label (far labels stay legible).
};

/// What one render did.
struct RenderStats {
  int markers_drawn = 0;
  int skipped_markers = 0;  ///< Unsupported types (MESH_RESOURCE) or invalid markers.
  int triangles = 0;
};

struct RenderResult {
  Image image;
  CameraParams camera;  ///< The camera actually used (after auto-fit): use it with projectToPixel.
  RenderStats stats;
};

/// Thrown when OSMesa cannot create or bind its context.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OffscreenRenderer {
 public:
  /// Creates the OSMesa context and loads the fonts. Throws InputError (field "width",
  /// "height", "supersample", "font") for bad options and RenderError if OSMesa fails.
  explicit OffscreenRenderer(const RenderOptions& options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders the scene. With camera.auto_fit the scene's focus box (or marker bounds) is framed
  /// in the area the legend and title leave free.
  RenderResult render(const Scene& scene, const CameraParams& camera);

  const RenderOptions& options() const { return options_; }
  /// GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string glRenderer() const;

 private:
  struct Impl;
  RenderOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtpp
