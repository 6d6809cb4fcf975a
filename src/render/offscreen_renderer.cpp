#include "dtpp/render/offscreen_renderer.hpp"

#include <GL/osmesa.h>
// clang-format off
#include <GL/gl.h>
// clang-format on

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "dtpp/core/error.hpp"

// Mesa's OSMesa keeps a small framebuffer record per context in a list it never frees (about
// 170 bytes per renderer created). LeakSanitizer builds (DTPP_SANITIZE) would report it in every
// program that renders; this hook, read only by the sanitizer runtime, names that one source.
// Weak, so that a program may define its own list.
extern "C" __attribute__((weak)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace dtpp {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kCircleSegments = 40;

struct ContextDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};
using ContextPtr = std::unique_ptr<osmesa_context, ContextDeleter>;

void color(const Rgba& c) {
  glColor4f(c.r, c.g, c.b, c.a);
}

bool isTranslucent(const SceneMarker& m) {
  if (m.colors.empty()) return m.color.a < 0.999f;
  return std::any_of(m.colors.begin(), m.colors.end(), [](const Rgba& c) { return c.a < 0.999f; });
}

// --- Unit primitives, drawn in the current modelview (lit, with normals). Each returns the
// number of triangles it emitted.

int unitCube() {
  static const float n[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  static const float v[6][4][3] = {
      {{.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {.5f, .5f, .5f}, {.5f, -.5f, .5f}},
      {{-.5f, -.5f, -.5f}, {-.5f, -.5f, .5f}, {-.5f, .5f, .5f}, {-.5f, .5f, -.5f}},
      {{-.5f, .5f, -.5f}, {-.5f, .5f, .5f}, {.5f, .5f, .5f}, {.5f, .5f, -.5f}},
      {{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, -.5f, .5f}, {-.5f, -.5f, .5f}},
      {{-.5f, -.5f, .5f}, {.5f, -.5f, .5f}, {.5f, .5f, .5f}, {-.5f, .5f, .5f}},
      {{-.5f, -.5f, -.5f}, {-.5f, .5f, -.5f}, {.5f, .5f, -.5f}, {.5f, -.5f, -.5f}}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3fv(n[f]);
    for (int k = 0; k < 4; ++k) glVertex3fv(v[f][k]);
  }
  glEnd();
  return 12;
}

// Cylinder of diameter 1 and height 1 about z, centred at the origin.
int unitCylinder() {
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kCircleSegments; ++i) {
    const double a = 2.0 * kPi * i / kCircleSegments;
    const double c = std::cos(a), s = std::sin(a);
    glNormal3d(c, s, 0);
    glVertex3d(0.5 * c, 0.5 * s, 0.5);
    glVertex3d(0.5 * c, 0.5 * s, -0.5);
  }
  glEnd();
  for (int side = -1; side <= 1; side += 2) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0, 0, side);
    glVertex3d(0, 0, 0.5 * side);
    for (int i = 0; i <= kCircleSegments; ++i) {
      const double a = 2.0 * kPi * (side > 0 ? i : kCircleSegments - i) / kCircleSegments;
      glVertex3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0.5 * side);
    }
    glEnd();
  }
  return 4 * kCircleSegments;
}

// Sphere of diameter 1.
int unitSphere() {
  const int stacks = 14, slices = 28;
  for (int i = 0; i < stacks; ++i) {
    const double p0 = kPi * (-0.5 + static_cast<double>(i) / stacks);
    const double p1 = kPi * (-0.5 + static_cast<double>(i + 1) / stacks);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double a = 2.0 * kPi * j / slices;
      for (double p : {p1, p0}) {
        const double x = std::cos(p) * std::cos(a), y = std::cos(p) * std::sin(a), z = std::sin(p);
        glNormal3d(x, y, z);
        glVertex3d(0.5 * x, 0.5 * y, 0.5 * z);
      }
    }
    glEnd();
  }
  return 2 * stacks * slices;
}

// Cone with base diameter 1 at z = 0 and apex at z = 1.
int unitCone() {
  glBegin(GL_TRIANGLES);
  const double slope = 0.5;  // radius / height
  for (int i = 0; i < kCircleSegments; ++i) {
    const double a0 = 2.0 * kPi * i / kCircleSegments, a1 = 2.0 * kPi * (i + 1) / kCircleSegments;
    const double am = 0.5 * (a0 + a1);
    glNormal3d(std::cos(am), std::sin(am), slope);
    glVertex3d(0, 0, 1);
    glNormal3d(std::cos(a0), std::sin(a0), slope);
    glVertex3d(0.5 * std::cos(a0), 0.5 * std::sin(a0), 0);
    glNormal3d(std::cos(a1), std::sin(a1), slope);
    glVertex3d(0.5 * std::cos(a1), 0.5 * std::sin(a1), 0);
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glNormal3d(0, 0, -1);
  glVertex3d(0, 0, 0);
  for (int i = kCircleSegments; i >= 0; --i) {
    const double a = 2.0 * kPi * i / kCircleSegments;
    glVertex3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0);
  }
  glEnd();
  return 2 * kCircleSegments;
}

void multMatrix(const Eigen::Matrix4d& m) {
  glMultMatrixd(m.data());
}

Eigen::Matrix4d poseMatrix(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = q.normalized().toRotationMatrix();
  m.block<3, 1>(0, 3) = p;
  return m;
}

// Rotation taking +z onto `dir` (unit).
Eigen::Matrix3d alignZ(const Eigen::Vector3d& dir) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
}

// Arrow from a to b, drawn in world coordinates (current modelview = view).
int arrowBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double shaft_d, double head_d,
                 double head_len) {
  const Eigen::Vector3d d = b - a;
  const double len = d.norm();
  if (len < 1e-9) return 0;
  const Eigen::Vector3d dir = d / len;
  head_len = std::min(head_len > 0 ? head_len : 0.23 * len, len);
  const double shaft_len = len - head_len;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = alignZ(dir);
  int tris = 0;
  if (shaft_len > 1e-9) {
    m.block<3, 1>(0, 3) = a + 0.5 * shaft_len * dir;
    glPushMatrix();
    multMatrix(m);
    glScaled(shaft_d, shaft_d, shaft_len);
    tris += unitCylinder();
    glPopMatrix();
  }
  m.block<3, 1>(0, 3) = a + shaft_len * dir;
  glPushMatrix();
  multMatrix(m);
  glScaled(head_d, head_d, head_len);
  tris += unitCone();
  glPopMatrix();
  return tris;
}

// --- 2D helpers for the legend.

void fillPolygon(Image& img, const std::vector<Eigen::Vector2d>& poly, const Rgba& c) {
  if (poly.size() < 3) return;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : poly) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const int n = 4;  // 4 x 4 samples per pixel
  for (int y = static_cast<int>(std::floor(y0)); y <= static_cast<int>(std::ceil(y1)); ++y)
    for (int x = static_cast<int>(std::floor(x0)); x <= static_cast<int>(std::ceil(x1)); ++x) {
      int hits = 0;
      for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) {
          const double px = x + (sx + 0.5) / n, py = y + (sy + 0.5) / n;
          bool in = false;
          for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            const auto &a = poly[i], &b = poly[j];
            if ((a.y() > py) != (b.y() > py) &&
                px < (b.x() - a.x()) * (py - a.y()) / (b.y() - a.y()) + a.x())
              in = !in;
          }
          hits += in;
        }
      if (hits) img.blend(x, y, c, static_cast<float>(hits) / (n * n));
    }
}

std::vector<Eigen::Vector2d> regularPolygon(double cx, double cy, double r, int sides,
                                            double phase) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < sides; ++i) {
    const double a = phase + 2.0 * kPi * i / sides;
    out.emplace_back(cx + r * std::cos(a), cy - r * std::sin(a));
  }
  return out;
}

void strokeRect(Image& img, int x0, int y0, int x1, int y1, int w, const Rgba& c) {
  img.fillRect(x0, y0, x1, y0 + w, c);
  img.fillRect(x0, y1 - w, x1, y1, c);
  img.fillRect(x0, y0 + w, x0 + w, y1 - w, c);
  img.fillRect(x1 - w, y0 + w, x1, y1 - w, c);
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

namespace {

// Layout of the 2D overlays in output pixels.
struct OverlayLayout {
  double k = 1.0;  // Size factor relative to a 720-pixel-high image.
  int title_px = 0, subtitle_px = 0, legend_px = 0, header_px = 0;
  int pad = 0, row_h = 0, swatch = 0;
  int legend_w = 0, legend_h = 0;
  int title_h = 0;
};

class SceneDrawer {
 public:
  SceneDrawer(const CameraMatrices& m, int ss) : m_(m), ss_(ss) {
    right_ = m.view.block<1, 3>(0, 0).transpose();
    up_ = m.view.block<1, 3>(1, 0).transpose();
  }

  int triangles = 0;

  // Draws one marker (current modelview = view). Returns false for unsupported markers.
  bool draw(const SceneMarker& mk) {
    const Eigen::Matrix4d pose = poseMatrix(mk.position, mk.orientation);
    const Eigen::Vector3d& s = mk.scale;
    switch (mk.type) {
      case MarkerType::kCube:
      case MarkerType::kSphere:
      case MarkerType::kCylinder:
        lit(true);
        color(mk.color);
        glPushMatrix();
        multMatrix(pose);
        glScaled(s.x(), s.y(), s.z());
        triangles += shape(mk.type);
        glPopMatrix();
        return true;
      case MarkerType::kCubeList:
      case MarkerType::kSphereList: {
        lit(true);
        const MarkerType t =
            mk.type == MarkerType::kCubeList ? MarkerType::kCube : MarkerType::kSphere;
        for (size_t i = 0; i < mk.points.size(); ++i) {
          color(pointColor(mk, i));
          glPushMatrix();
          multMatrix(pose);
          glTranslated(mk.points[i].x(), mk.points[i].y(), mk.points[i].z());
          glScaled(s.x(), s.y(), s.z());
          triangles += shape(t);
          glPopMatrix();
        }
        return true;
      }
      case MarkerType::kArrow: {
        lit(true);
        color(mk.color);
        if (mk.points.size() >= 2) {
          triangles +=
              arrowBetween(world(mk, mk.points[0]), world(mk, mk.points[1]), s.x(), s.y(), s.z());
        } else {
          // Pose-based arrow along local +x: length scale.x, width scale.y, height scale.z.
          glPushMatrix();
          multMatrix(pose);
          glScaled(s.x(), s.y(), s.z());
          triangles +=
              arrowBetween(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.5, 1.0, 0.23);
          glPopMatrix();
        }
        return true;
      }
      case MarkerType::kLineStrip:
      case MarkerType::kLineList: {
        lit(false);
        const size_t step = mk.type == MarkerType::kLineStrip ? 1 : 2;
        for (size_t i = 0; i + 1 < mk.points.size(); i += step)
          ribbon(world(mk, mk.points[i]), world(mk, mk.points[i + 1]), pointColor(mk, i),
                 pointColor(mk, i + 1), s.x());
        return true;
      }
      case MarkerType::kPoints: {
        lit(false);
        glBegin(GL_QUADS);
        for (size_t i = 0; i < mk.points.size(); ++i) {
          const Eigen::Vector3d c = world(mk, mk.points[i]);
          const Eigen::Vector3d dx = 0.5 * s.x() * right_, dy = 0.5 * s.y() * up_;
          color(pointColor(mk, i));
          const std::array<Eigen::Vector3d, 4> quad = {c - dx - dy, c + dx - dy, c + dx + dy,
                                                       c - dx + dy};
          for (const Eigen::Vector3d& v : quad) glVertex3d(v.x(), v.y(), v.z());
          triangles += 2;
        }
        glEnd();
        return true;
      }
      case MarkerType::kTriangleList: {
        lit(true);
        glBegin(GL_TRIANGLES);
        for (size_t i = 0; i + 2 < mk.points.size(); i += 3) {
          std::array<Eigen::Vector3d, 3> v;
          for (int k = 0; k < 3; ++k)
            v[k] = mk.position + mk.orientation.normalized() * mk.points[i + k].cwiseProduct(s);
          Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]);
          if (n.norm() < 1e-12) continue;
          n.normalize();
          glNormal3d(n.x(), n.y(), n.z());
          for (int k = 0; k < 3; ++k) {
            color(pointColor(mk, i + k));
            glVertex3d(v[k].x(), v[k].y(), v[k].z());
          }
          ++triangles;
        }
        glEnd();
        return true;
      }
      case MarkerType::kTextViewFacing:
      case MarkerType::kMeshResource:
        return false;
    }
    return false;
  }

  void groundGrid(const GroundGrid& g) {
    if (!g.enabled || g.cell_count_x <= 0 || g.cell_count_y <= 0 || !(g.cell_size > 0)) return;
    lit(false);
    glLineWidth(static_cast<float>(std::max(1.0, g.line_width_px * ss_)));
    color(g.color);
    const double hx = 0.5 * g.cell_count_x * g.cell_size, hy = 0.5 * g.cell_count_y * g.cell_size;
    const Eigen::Vector3d& c = g.center;
    glBegin(GL_LINES);
    for (int i = 0; i <= g.cell_count_x; ++i) {
      const double x = c.x() - hx + i * g.cell_size;
      glVertex3d(x, c.y() - hy, c.z());
      glVertex3d(x, c.y() + hy, c.z());
    }
    for (int j = 0; j <= g.cell_count_y; ++j) {
      const double y = c.y() - hy + j * g.cell_size;
      glVertex3d(c.x() - hx, y, c.z());
      glVertex3d(c.x() + hx, y, c.z());
    }
    glEnd();
    glLineWidth(1.0f);
  }

  // Distance from the eye along the view direction, for back-to-front sorting.
  double depthOf(const SceneMarker& mk) const {
    Eigen::Vector3d c = mk.position;
    if (!mk.points.empty()) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const auto& p : mk.points) sum += p;
      c = world(mk, sum / static_cast<double>(mk.points.size()));
    }
    return -(m_.view * c.homogeneous()).z();
  }

 private:
  static Rgba pointColor(const SceneMarker& mk, size_t i) {
    return i < mk.colors.size() ? mk.colors[i] : mk.color;
  }
  static Eigen::Vector3d world(const SceneMarker& mk, const Eigen::Vector3d& p) {
    return mk.position + mk.orientation.normalized() * p;
  }
  void lit(bool on) {
    if (on)
      glEnable(GL_LIGHTING);
    else
      glDisable(GL_LIGHTING);
  }
  int shape(MarkerType t) {
    switch (t) {
      case MarkerType::kCube:
        return unitCube();
      case MarkerType::kSphere:
        return unitSphere();
      default:
        return unitCylinder();
    }
  }
  // A camera-facing band of width w (metres) from a to b, extended by w / 2 at both ends so that
  // the corners of strips close.
  void ribbon(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgba& ca, const Rgba& cb,
              double w) {
    Eigen::Vector3d d = b - a;
    const double len = d.norm();
    if (len < 1e-12) return;
    d /= len;
    const Eigen::Vector3d to_eye = (m_.eye - 0.5 * (a + b)).normalized();
    Eigen::Vector3d side = d.cross(to_eye);
    if (side.norm() < 1e-9) side = d.unitOrthogonal();
    side = side.normalized() * (0.5 * w);
    const Eigen::Vector3d a2 = a - d * (0.5 * w), b2 = b + d * (0.5 * w);
    glBegin(GL_QUADS);
    color(ca);
    glVertex3d((a2 - side).x(), (a2 - side).y(), (a2 - side).z());
    glVertex3d((a2 + side).x(), (a2 + side).y(), (a2 + side).z());
    color(cb);
    glVertex3d((b2 + side).x(), (b2 + side).y(), (b2 + side).z());
    glVertex3d((b2 - side).x(), (b2 - side).y(), (b2 - side).z());
    glEnd();
    triangles += 2;
  }

  const CameraMatrices& m_;
  int ss_;
  Eigen::Vector3d right_, up_;
};

OverlayLayout layoutOverlay(const Scene& scene, const RenderOptions& opt, TextRasterizer& font,
                            TextRasterizer& bold) {
  OverlayLayout l;
  l.k = std::max(0.55, std::min(opt.height / 720.0, opt.width / 1000.0)) * opt.text_scale;
  l.title_px = static_cast<int>(std::lround(24 * l.k));
  l.subtitle_px = static_cast<int>(std::lround(15 * l.k));
  l.legend_px = std::max(9, static_cast<int>(std::lround(14 * l.k)));
  l.header_px = std::max(10, static_cast<int>(std::lround(15 * l.k)));
  l.pad = std::max(4, static_cast<int>(std::lround(12 * l.k)));
  l.row_h = static_cast<int>(std::lround(1.6 * l.legend_px));
  l.swatch = static_cast<int>(std::lround(1.05 * l.legend_px));
  if (!scene.title.empty() || !scene.subtitle.empty()) {
    l.title_h = l.pad;
    if (!scene.title.empty()) l.title_h += static_cast<int>(std::lround(1.3 * l.title_px));
    if (!scene.subtitle.empty()) l.title_h += static_cast<int>(std::lround(1.4 * l.subtitle_px));
  }
  if (opt.legend && !scene.legend.empty()) {
    int text_w = 0;
    for (const LegendEntry& e : scene.legend) {
      if (e.swatch == LegendSwatch::kHeader) {
        text_w = std::max(text_w, bold.measure(e.label, l.header_px).width);
      } else {
        const int sw = e.swatch == LegendSwatch::kOpacityRamp ? 3 * l.swatch : l.swatch;
        text_w = std::max(text_w, sw + l.pad / 2 + font.measure(e.label, l.legend_px).width);
      }
    }
    l.legend_w = text_w + 2 * l.pad;
    l.legend_h = static_cast<int>(scene.legend.size()) * l.row_h + 2 * l.pad - l.row_h / 4;
  }
  return l;
}

void drawLegend(Image& img, const Scene& scene, const OverlayLayout& l, TextRasterizer& font,
                TextRasterizer& bold) {
  const int x0 = img.width() - l.legend_w - l.pad, y0 = l.pad;
  img.fillRect(x0, y0, x0 + l.legend_w, y0 + l.legend_h, scene.overlay.panel);
  strokeRect(img, x0, y0, x0 + l.legend_w, y0 + l.legend_h, 1, scene.overlay.panel_border);
  int y = y0 + l.pad;
  const int sw = l.swatch;
  for (const LegendEntry& e : scene.legend) {
    const double cy = y + 0.5 * l.row_h - l.row_h * 0.12;
    const int sx = x0 + l.pad;
    const int sy = static_cast<int>(std::lround(cy - 0.5 * sw));
    int text_x = sx + sw + l.pad / 2;
    switch (e.swatch) {
      case LegendSwatch::kHeader:
        bold.draw(img, e.label, sx, cy, l.header_px, scene.overlay.text, TextAlign::kStart,
                  TextAlign::kCenter);
        y += l.row_h;
        continue;
      case LegendSwatch::kBox:
        img.fillRect(sx, sy, sx + sw, sy + sw, e.color);
        break;
      case LegendSwatch::kOpacityRamp: {
        const int w = (3 * sw) / 4;
        for (int i = 0; i < 4; ++i) {
          const int bx = sx + i * w;
          img.fillRect(bx, sy, bx + w - 1, sy + sw, e.color.withAlpha(0.25f * (i + 1)));
          strokeRect(img, bx, sy, bx + w - 1, sy + sw, 1, e.color);
        }
        text_x = sx + 3 * sw + l.pad / 2;
        break;
      }
      case LegendSwatch::kPentagon:
        fillPolygon(img, regularPolygon(sx + 0.5 * sw, cy, 0.58 * sw, 5, kPi / 2), e.color);
        break;
      case LegendSwatch::kOutline:
        strokeRect(img, sx, sy, sx + sw, sy + sw, std::max(2, sw / 6), e.color);
        break;
      case LegendSwatch::kLine: {
        const int t = std::max(2, sw / 5);
        img.fillRect(sx, static_cast<int>(cy) - t / 2, sx + sw, static_cast<int>(cy) - t / 2 + t,
                     e.color);
        break;
      }
      case LegendSwatch::kDisc:
        fillPolygon(img, regularPolygon(sx + 0.5 * sw, cy, 0.5 * sw, 32, 0), e.color);
        break;
    }
    font.draw(img, e.label, text_x, cy, l.legend_px, scene.overlay.text, TextAlign::kStart,
              TextAlign::kCenter);
    y += l.row_h;
  }
}

}  // namespace

RenderResult OffscreenRenderer::render(const Scene& scene, const CameraParams& camera_in) {
  Impl& im = *impl_;
  RenderResult result;
  const int W = options_.width, H = options_.height, ss = options_.supersample;
  if (!OSMesaMakeCurrent(im.context.get(), im.buffer.data(), GL_UNSIGNED_BYTE, im.gl_width,
                         im.gl_height))
    throw RenderError("OSMesa: cannot make the context current");

  const OverlayLayout layout = layoutOverlay(scene, options_, im.font, im.bold);
  Eigen::AlignedBox3d focus = scene.focus ? *scene.focus : markerBounds(scene.markers);
  CameraParams camera = camera_in;
  if (camera.auto_fit && !focus.isEmpty()) {
    PixelRect region{0, static_cast<double>(layout.title_h), static_cast<double>(W),
                     static_cast<double>(H)};
    // Leave the legend's column free when it would otherwise cover a large part of the picture.
    if (layout.legend_w > 0) region.x1 = W - layout.legend_w - 1.5 * layout.pad;
    if (region.x1 - region.x0 < 0.4 * W) region.x1 = W;
    camera = fitCamera(camera, focus, W, H, region);
  }
  result.camera = camera;

  // Near and far planes must hold every marker, not only the focus box.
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
  const CameraMatrices mats = cameraMatrices(camera, static_cast<double>(W) / H, radius);

  glViewport(0, 0, im.gl_width, im.gl_height);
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

  SceneDrawer drawer(mats, ss);
  std::vector<const SceneMarker*> translucent, labels;
  glDepthMask(GL_TRUE);
  for (const SceneMarker& mk : scene.markers) {
    if (mk.type == MarkerType::kTextViewFacing) {
      labels.push_back(&mk);
      continue;
    }
    if (mk.type == MarkerType::kMeshResource) {
      ++result.stats.skipped_markers;
      continue;
    }
    if (isTranslucent(mk)) {
      translucent.push_back(&mk);
      continue;
    }
    if (drawer.draw(mk))
      ++result.stats.markers_drawn;
    else
      ++result.stats.skipped_markers;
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
    ++result.stats.markers_drawn;
  }
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glFinish();
  result.stats.triangles = drawer.triangles;

  // Box-filter the supersampled buffer straight into the output; OSMesa's rows run bottom to top.
  Image image(W, H);
  {
    const unsigned n = static_cast<unsigned>(ss * ss);
    const size_t row_bytes = static_cast<size_t>(im.gl_width) * 4;
    std::vector<unsigned> acc(static_cast<size_t>(W) * 3);
    // Rounded means by table lookup: integer division per channel is the loop's bottleneck.
    std::vector<std::uint8_t> mean(255 * n + 1);
    for (unsigned v = 0; v < mean.size(); ++v) mean[v] = static_cast<std::uint8_t>((v + n / 2) / n);
    for (int y = 0; y < H; ++y) {
      std::fill(acc.begin(), acc.end(), 0u);
      for (int dy = 0; dy < ss; ++dy) {
        const std::uint8_t* row = im.buffer.data() + (im.gl_height - 1 - (y * ss + dy)) * row_bytes;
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
  }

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
    const int size = std::max(options_.min_label_px,
                              static_cast<int>(std::lround(cap_px / 0.73 * options_.text_scale)));
    placed.push_back({mk, p, d, std::min(size, 4 * layout.title_px)});
    ++result.stats.markers_drawn;
  }
  std::stable_sort(placed.begin(), placed.end(),
                   [](const Label& a, const Label& b) { return a.depth > b.depth; });
  for (const Label& l : placed) {
    const int halo = std::max(1, static_cast<int>(std::lround(l.size / 9.0)));
    im.font.draw(image, l.mk->text, l.px.x(), l.px.y(), l.size, l.mk->color.withAlpha(1.0f),
                 TextAlign::kCenter, TextAlign::kCenter, halo,
                 scene.overlay.text_halo.withAlpha(scene.overlay.text_halo.a * l.mk->color.a));
  }

  // Title block (top left) and legend (top right).
  int ty = layout.pad;
  if (!scene.title.empty()) {
    im.bold.draw(image, scene.title, layout.pad, ty, layout.title_px, scene.overlay.text,
                 TextAlign::kStart, TextAlign::kStart, 1, scene.overlay.text_halo);
    ty += static_cast<int>(std::lround(1.3 * layout.title_px));
  }
  if (!scene.subtitle.empty())
    im.font.draw(image, scene.subtitle, layout.pad, ty, layout.subtitle_px, scene.overlay.text,
                 TextAlign::kStart, TextAlign::kStart, 1, scene.overlay.text_halo);
  if (options_.legend && !scene.legend.empty()) drawLegend(image, scene, layout, im.font, im.bold);
  result.image = std::move(image);
  return result;
}

}  // namespace dtpp
