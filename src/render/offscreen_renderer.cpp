#include "dtpp/render/offscreen_renderer.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "dtpp/core/error.hpp"
#include "gl_primitives.hpp"
#include "marker_drawer.hpp"
#include "overlay.hpp"

// Mesa's OSMesa keeps a small framebuffer record per context in a list it never frees (about
// 170 bytes per renderer created). LeakSanitizer builds (DTPP_SANITIZE) would report it in every
// program that renders; this hook, read only by the sanitizer runtime, names that one source.
// Weak, so that a program may define its own list.
extern "C" __attribute__((weak)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace dtpp {
namespace {

struct ContextDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};
using ContextPtr = std::unique_ptr<osmesa_context, ContextDeleter>;

bool isTranslucent(const SceneMarker& m) {
  if (m.colors.empty()) return m.color.a < 0.999f;
  return std::any_of(m.colors.begin(), m.colors.end(), [](const Rgba& c) { return c.a < 0.999f; });
}

// The camera: the caller's, or fitted to the scene's focus box in the picture below the title
// and beside the legend.
CameraParams fitSceneCamera(const CameraParams& camera_in, const OverlayLayout& layout,
                            const Eigen::AlignedBox3d& focus, int W, int H) {
  CameraParams camera = camera_in;
  if (camera.auto_fit && !focus.isEmpty()) {
    PixelRect region{0, static_cast<double>(layout.title_h), static_cast<double>(W),
                     static_cast<double>(H)};
    // Leave the legend's column free when it would otherwise cover a large part of the picture.
    if (layout.legend_w > 0) region.x1 = W - layout.legend_w - 1.5 * layout.pad;
    if (region.x1 - region.x0 < 0.4 * W) region.x1 = W;
    camera = fitCamera(camera, focus, W, H, region);
  }
  return camera;
}

// Near and far planes must hold every marker, not only the focus box.
double sceneRadius(const Scene& scene, const Eigen::AlignedBox3d& focus,
                   const CameraParams& camera) {
  Eigen::AlignedBox3d all = markerBounds(scene.markers);
  if (!focus.isEmpty()) all.extend(focus);
  double radius = 1.0;
  if (!all.isEmpty())
    for (int i = 0; i < 8; ++i)
      radius = std::max(
          radius, (all.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - camera.focal_point)
                      .norm());
  if (scene.grid.enabled)
    radius = std::max(radius, (scene.grid.center - camera.focal_point).norm() +
                                  0.75 * scene.grid.cell_size *
                                      std::max(scene.grid.cell_count_x, scene.grid.cell_count_y));
  return radius;
}

// Clears the buffer and sets depth, blending, projection and the camera-fixed lights.
void setupGl(const Scene& scene, const CameraMatrices& mats, int gl_width, int gl_height) {
  glViewport(0, 0, gl_width, gl_height);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(mats.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  // A key light above and to the left of the camera and a weak fill light, both fixed to the
  // camera (rviz also lights the scene from the viewpoint).
  const GLfloat key_pos[] = {-0.35f, 0.6f, 1.0f, 0.0f};
  const GLfloat fill_pos[] = {0.6f, -0.2f, 0.6f, 0.0f};
  const GLfloat key_diffuse[] = {0.68f, 0.68f, 0.68f, 1.0f};
  const GLfloat fill_diffuse[] = {0.16f, 0.16f, 0.16f, 1.0f};
  const GLfloat ambient[] = {0.3f, 0.3f, 0.3f, 1.0f};
  const GLfloat specular[] = {0.18f, 0.18f, 0.18f, 1.0f};
  const GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, key_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, none);
  glLightfv(GL_LIGHT1, GL_AMBIENT, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  glLoadMatrixd(mats.view.data());
}

// Opaque markers, then the ground grid and translucent markers back to front. Returns the text
// labels, which are drawn later on the output image.
std::vector<const SceneMarker*> drawMarkers(const Scene& scene, const CameraMatrices& mats, int ss,
                                            RenderStats& stats) {
  MarkerDrawer drawer(mats, ss);
  std::vector<const SceneMarker*> translucent, labels;
  glDepthMask(GL_TRUE);
  for (const SceneMarker& mk : scene.markers) {
    if (mk.type == MarkerType::kTextViewFacing) {
      labels.push_back(&mk);
      continue;
    }
    if (mk.type == MarkerType::kMeshResource) {
      ++stats.skipped_markers;
      continue;
    }
    if (isTranslucent(mk)) {
      translucent.push_back(&mk);
      continue;
    }
    if (drawer.draw(mk))
      ++stats.markers_drawn;
    else
      ++stats.skipped_markers;
  }
  // The grid and translucent markers blend over what is behind them but hide nothing.
  glDepthMask(GL_FALSE);
  drawer.groundGrid(scene.grid);
  std::stable_sort(translucent.begin(), translucent.end(),
                   [&](const SceneMarker* a, const SceneMarker* b) {
                     return drawer.depthOf(*a) > drawer.depthOf(*b);
                   });
  for (const SceneMarker* mk : translucent) {
    // Closed shapes show only their front faces, as in rviz: the light passes one translucent
    // layer, so a cell's opacity is exactly its marker's alpha.
    const bool closed = mk->type == MarkerType::kCube || mk->type == MarkerType::kSphere ||
                        mk->type == MarkerType::kCylinder || mk->type == MarkerType::kCubeList ||
                        mk->type == MarkerType::kSphereList;
    if (closed) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
    }
    drawer.draw(*mk);
    glDisable(GL_CULL_FACE);
    ++stats.markers_drawn;
  }
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glFinish();
  stats.triangles = drawer.triangles;
  return labels;
}

// Box-filters the supersampled buffer straight into the output; OSMesa's rows run bottom to top.
Image downsample(const std::vector<std::uint8_t>& buffer, int gl_width, int gl_height, int W, int H,
                 int ss) {
  Image image(W, H);
  const unsigned n = static_cast<unsigned>(ss * ss);
  const size_t row_bytes = static_cast<size_t>(gl_width) * 4;
  std::vector<unsigned> acc(static_cast<size_t>(W) * 3);
  // Rounded means by table lookup: integer division per channel is the loop's bottleneck.
  std::vector<std::uint8_t> mean(255 * n + 1);
  for (unsigned v = 0; v < mean.size(); ++v) mean[v] = static_cast<std::uint8_t>((v + n / 2) / n);
  for (int y = 0; y < H; ++y) {
    std::fill(acc.begin(), acc.end(), 0u);
    for (int dy = 0; dy < ss; ++dy) {
      const std::uint8_t* row = buffer.data() + (gl_height - 1 - (y * ss + dy)) * row_bytes;
      for (int x = 0; x < W; ++x) {
        unsigned* a = &acc[static_cast<size_t>(x) * 3];
        for (int dx = 0; dx < ss; ++dx) {
          const std::uint8_t* p = row + static_cast<size_t>(x * ss + dx) * 4;
          a[0] += p[0];
          a[1] += p[1];
          a[2] += p[2];
        }
      }
    }
    for (int x = 0; x < W; ++x) {
      const unsigned* a = &acc[static_cast<size_t>(x) * 3];
      image.at(x, y) = {mean[a[0]], mean[a[1]], mean[a[2]], 255};
    }
  }
  return image;
}

void drawLabels(Image& image, const std::vector<const SceneMarker*>& labels,
                const CameraParams& camera, const CameraMatrices& mats, const RenderOptions& opt,
                const OverlayLayout& layout, const Scene& scene, TextRasterizer& font,
                RenderStats& stats) {
  const int W = image.width(), H = image.height();
  // Labels, far ones first so that near ones stay on top.
  struct Label {
    const SceneMarker* mk;
    Eigen::Vector2d px;
    double depth;
    int size;
  };
  std::vector<Label> placed;
  for (const SceneMarker* mk : labels) {
    double d = 0;
    const Eigen::Vector2d p = projectToPixel(camera, W, H, mk->position, &d);
    if (d <= 0 || mk->text.empty()) continue;
    // rviz's scale.z is the height of a capital letter; DejaVu's cap height is 0.73 em.
    const Eigen::Vector3d up = mats.view.block<1, 3>(1, 0).transpose();
    const Eigen::Vector2d q = projectToPixel(camera, W, H, mk->position + mk->scale.z() * up);
    const double cap_px = (q - p).norm();
    const int size =
        std::max(opt.min_label_px, static_cast<int>(std::lround(cap_px / 0.73 * opt.text_scale)));
    placed.push_back({mk, p, d, std::min(size, 4 * layout.title_px)});
    ++stats.markers_drawn;
  }
  std::stable_sort(placed.begin(), placed.end(),
                   [](const Label& a, const Label& b) { return a.depth > b.depth; });
  for (const Label& l : placed) {
    const int halo = std::max(1, static_cast<int>(std::lround(l.size / 9.0)));
    font.draw(image, l.mk->text, l.px.x(), l.px.y(), l.size, l.mk->color.withAlpha(1.0f),
              TextAlign::kCenter, TextAlign::kCenter, halo,
              scene.overlay.text_halo.withAlpha(scene.overlay.text_halo.a * l.mk->color.a));
  }
}

}  // namespace

struct OffscreenRenderer::Impl {
  ContextPtr context;
  std::vector<std::uint8_t> buffer;
  int gl_width = 0, gl_height = 0;
  TextRasterizer font;
  TextRasterizer bold;
  Impl(const std::string& font_path, const std::string& bold_path)
      : font(font_path), bold(bold_path) {}
};

OffscreenRenderer::OffscreenRenderer(const RenderOptions& options) : options_(options) {
  const std::string src = "render options";
  if (options.width < 1 || options.width > 8192)
    throw InputError(src, "width", std::to_string(options.width), "must be in [1, 8192] pixels");
  if (options.height < 1 || options.height > 8192)
    throw InputError(src, "height", std::to_string(options.height), "must be in [1, 8192] pixels");
  if (options.supersample < 1 || options.supersample > 4)
    throw InputError(src, "supersample", std::to_string(options.supersample), "must be 1 to 4");
  if (!(options.text_scale > 0.0) || options.text_scale > 10.0)
    throw InputError(src, "text_scale", std::to_string(options.text_scale), "must be in (0, 10]");
  impl_ = std::make_unique<Impl>(options.font_path, options.bold_font_path);
  impl_->gl_width = options.width * options.supersample;
  impl_->gl_height = options.height * options.supersample;
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  impl_->context.reset(OSMesaCreateContextAttribs(attributes, nullptr));
  if (!impl_->context) throw RenderError("OSMesa: cannot create an offscreen GL context");
  impl_->buffer.assign(static_cast<size_t>(impl_->gl_width) * impl_->gl_height * 4, 0);
  if (!OSMesaMakeCurrent(impl_->context.get(), impl_->buffer.data(), GL_UNSIGNED_BYTE,
                         impl_->gl_width, impl_->gl_height))
    throw RenderError("OSMesa: cannot bind the " + std::to_string(impl_->gl_width) + "x" +
                      std::to_string(impl_->gl_height) + " buffer");
}

OffscreenRenderer::~OffscreenRenderer() {
  // Unbind before the context goes, so that Mesa releases the framebuffer it made for us.
  if (impl_ && impl_->context && OSMesaGetCurrentContext() == impl_->context.get())
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

std::string OffscreenRenderer::glRenderer() const {
  OSMesaMakeCurrent(impl_->context.get(), impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->gl_width,
                    impl_->gl_height);
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "";
}

RenderResult OffscreenRenderer::render(const Scene& scene, const CameraParams& camera_in) {
  Impl& im = *impl_;
  RenderResult result;
  const int W = options_.width, H = options_.height, ss = options_.supersample;
  if (!OSMesaMakeCurrent(im.context.get(), im.buffer.data(), GL_UNSIGNED_BYTE, im.gl_width,
                         im.gl_height))
    throw RenderError("OSMesa: cannot make the context current");

  const OverlayLayout layout = layoutOverlay(scene, options_, im.font, im.bold);
  const Eigen::AlignedBox3d focus = scene.focus ? *scene.focus : markerBounds(scene.markers);
  const CameraParams camera = fitSceneCamera(camera_in, layout, focus, W, H);
  result.camera = camera;
  const double radius = sceneRadius(scene, focus, camera);
  const CameraMatrices mats = cameraMatrices(camera, static_cast<double>(W) / H, radius);

  setupGl(scene, mats, im.gl_width, im.gl_height);
  const std::vector<const SceneMarker*> labels = drawMarkers(scene, mats, ss, result.stats);
  Image image = downsample(im.buffer, im.gl_width, im.gl_height, W, H, ss);
  drawLabels(image, labels, camera, mats, options_, layout, scene, im.font, result.stats);

  // Title block (top left) and legend (top right).
  drawTitle(image, scene, layout, im.font, im.bold);
  if (options_.legend && !scene.legend.empty()) drawLegend(image, scene, layout, im.font, im.bold);
  result.image = std::move(image);
  return result;
}

}  // namespace dtpp
