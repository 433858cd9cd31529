// Scene → screen triangles → spans: the software half of the thesis's Phong
// renderer (§4.1). The coverage rule is documented in raster.hpp.
#include "host/render/raster.hpp"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace hwsim::render {

namespace {

// ---------------------------------------------------------------- set-up ----

/// The values interpolated over a triangle, all screen-linear.
struct Attr {
  dvec3 n;
  double z = 0;
  dvec3 w;
};
Attr operator+(const Attr& a, const Attr& b) { return {a.n + b.n, a.z + b.z, a.w + b.w}; }
Attr operator-(const Attr& a, const Attr& b) { return {a.n - b.n, a.z - b.z, a.w - b.w}; }
Attr operator*(const Attr& a, double s) { return {a.n * s, a.z * s, a.w * s}; }

struct WalkVertex {
  int x = 0, y = 0;
  Attr a;
};

/// ∂A/∂x and ∂A/∂y over the triangle: moves a value found on an edge to the
/// centre of the pixel the span ends on.
struct Gradient {
  Attr gx, gy;
};

Gradient gradient(const WalkVertex& v0, const WalkVertex& v1, const WalkVertex& v2) {
  const double e1x = v1.x - v0.x, e1y = v1.y - v0.y;
  const double e2x = v2.x - v0.x, e2y = v2.y - v0.y;
  const double det = e1x * e2y - e2x * e1y; // ±2·area, non-zero here
  const Attr d1 = v1.a - v0.a, d2 = v2.a - v0.a;
  return {(d1 * e2y - d2 * e1y) * (1.0 / det), (d2 * e1x - d1 * e2x) * (1.0 / det)};
}

/// Which triangle a vertex belongs to, for an error: "triangle 3" of the
/// list walked, or "object 'ABC', triangle 3" of a scene's mesh.
struct TrianglePlace {
  const std::string* object = nullptr; // none: an index into the triangles walked
  std::size_t triangle = 0;
};

std::string describe_vertex(const TrianglePlace& at, int vertex, double x, double y) {
  const std::string tri = at.object != nullptr ? fmt::format("object '{}', triangle {}", *at.object, at.triangle)
                                               : fmt::format("triangle {}", at.triangle);
  return fmt::format("{}: vertex {} at screen ({:g}, {:g}) is outside the thesis's 12-bit screen address range "
                     "0…4095",
                     tri, vertex, x, y);
}

/// Rounds a screen coordinate to its pixel address, checking the 12-bit limit.
int snap(double v, const TrianglePlace& at, int vertex, double x, double y) {
  if (!std::isfinite(v)) throw std::out_of_range(describe_vertex(at, vertex, x, y) + " (not finite)");
  const double r = std::floor(v + 0.5);
  if (r < 0 || r > kMaxScreenAddress) throw std::out_of_range(describe_vertex(at, vertex, x, y));
  return static_cast<int>(r);
}

// ------------------------------------------------------------- edge walk ----

/// The body of step_OF, as docs/THESIS.md §5.1 reads Figs. 4.5–4.6: true when the error
/// overflows and the minor axis takes a step.
bool step_OF(int of1, int delta1, int mp, int& of1_out) {
  if (of1 >= mp) {
    of1_out = of1 - mp;
    return false;
  }
  of1_out = of1 + delta1;
  return true;
}

/// One edge, top to bottom, walked as Fig. 4.5: the major axis steps by one
/// pixel, the minor one when step_OF overflows, the values step by Δ/bp. It
/// stops on each row at that row's boundary pixel ⌈x_edge(y)⌉ (the first pixel
/// centre at or right of the edge). The thesis starts the error at of1 = bp/2,
/// which picks the pixel nearest a *line*; a fill boundary needs the ceiling,
/// which is the same step_OF started at 0 or bp − 1 (see the constructor), and
/// for x-major edges the first (going right) or last (going left) pixel of
/// the row's run.
class EdgeWalker {
public:
  EdgeWalker(const WalkVertex& top, const WalkVertex& bottom)
      : x0_(top.x), y0_(top.y), dx_(bottom.x - top.x), dy_(bottom.y - top.y), x_(top.x), y_(top.y), a_(top.a) {
    assert(dy_ > 0);
    const int adx = dx_ < 0 ? -dx_ : dx_;
    ddx_ = dx_ < 0 ? -1 : 1;
    x_major_ = adx > dy_;
    bp_ = x_major_ ? adx : dy_; // Fig. 4.5: bp = max(|dx|, |dy|), mp = min
    mp_ = x_major_ ? dy_ : adx;
    delta1_ = bp_ - mp_;
    // With of1 starting at s, after k major steps the minor coordinate has
    // moved ⌈(k·mp − s)/bp⌉: s = 0 gives ⌈k·mp/bp⌉, s = bp − 1 gives ⌊k·mp/bp⌋.
    // y-major: x must be ⌈x0 + k·dx/dy⌉ → ⌈⌉ going right, ⌊⌋ going left.
    // x-major: the row after i steps must be ⌊⌋ going right (a row starts at
    // its first column ⌈x_edge⌉), ⌈⌉ going left (a row ends at ⌈x_edge⌉).
    const bool ceiling = x_major_ ? dx_ < 0 : dx_ >= 0;
    of1_ = ceiling ? 0 : bp_ - 1;
    da_ = (bottom.a - top.a) * (1.0 / bp_);
    settle();
  }

  int x() const { return x_; }
  int y() const { return y_; }

  /// The edge's value moved to the centre of pixel (px, y()).
  Attr value_at(int px, const Gradient& g) const {
    // The walked value belongs to the edge point after i of bp steps.
    const double ex = x0_ + static_cast<double>(i_) * dx_ / bp_;
    const double ey = y0_ + static_cast<double>(i_) * dy_ / bp_;
    return a_ + g.gx * (px - ex) + g.gy * (y_ - ey);
  }

  /// Walks on to the next row's boundary pixel.
  void next_row() {
    const int row = y_;
    while (y_ == row && i_ < bp_) step();
    settle();
    assert(y_ == row + 1);
  }

private:
  void step() {
    const bool minor = step_OF(of1_, delta1_, mp_, of1_);
    if (x_major_) {
      x_ += ddx_;
      if (minor) ++y_;
    } else {
      ++y_;
      if (minor) x_ += ddx_;
    }
    a_ = a_ + da_;
    ++i_;
  }

  /// Going left along an x-major edge, the boundary is the row's last pixel:
  /// walk while the next step stays on this row (step_OF would not overflow).
  void settle() {
    if (!x_major_ || dx_ > 0) return;
    while (i_ < bp_ && of1_ >= mp_) step();
  }

  int x0_, y0_, dx_, dy_;
  int ddx_ = 1;
  bool x_major_ = false;
  int bp_ = 1, mp_ = 0, delta1_ = 1, of1_ = 0;
  int x_, y_, i_ = 0;
  Attr a_, da_;
};

Span make_span(int y, int xl, int xr, const Attr& l, const Attr& r, int index) {
  Span s;
  s.y = y;
  s.xl = xl;
  s.xr = xr;
  s.nl = l.n;
  s.nr = r.n;
  s.zl = l.z;
  s.zr = r.z;
  s.wl = l.w;
  s.wr = r.w;
  s.triangle = index;
  return s;
}

// -------------------------------------------------------------- transform ----

struct ClipVertex {
  dvec3 s; // screen x, y (not yet snapped), window depth z
  dvec3 n;
  dvec3 w;
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
  return {a.s + (b.s - a.s) * t, a.n + (b.n - a.n) * t, a.w + (b.w - a.w) * t};
}

bool lex_less(const dvec3& a, const dvec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

/// Sutherland–Hodgman against one side of the viewport (axis 0 = x, 1 = y;
/// keep ≥ c when `lower`, ≤ c otherwise). The crossing point is computed with
/// the edge's ends in a fixed order, so the two triangles sharing the edge get
/// the same point to the last bit and stay gap-free after clipping.
void clip_side(const std::vector<ClipVertex>& in, std::vector<ClipVertex>& out, int axis, double c, bool lower) {
  out.clear();
  const auto inside = [&](const ClipVertex& v) { return lower ? v.s[axis] >= c : v.s[axis] <= c; };
  for (std::size_t i = 0; i < in.size(); ++i) {
    const ClipVertex& p = in[i];
    const ClipVertex& q = in[(i + 1) % in.size()];
    const bool pin = inside(p), qin = inside(q);
    if (pin) out.push_back(p);
    if (pin != qin) {
      const ClipVertex& a = lex_less(p.s, q.s) ? p : q;
      const ClipVertex& b = lex_less(p.s, q.s) ? q : p;
      ClipVertex v = lerp(a, b, (c - a.s[axis]) / (b.s[axis] - a.s[axis]));
      v.s[axis] = c;
      out.push_back(v);
    }
  }
}

void check_mesh(const Object& o, std::size_t index) {
  const Mesh& m = o.mesh;
  const std::string name = "object " + std::to_string(index) + " (" + o.name + ")";
  if (m.normals.size() != m.positions.size())
    throw std::invalid_argument(name + ": " + std::to_string(m.normals.size()) + " normals for " +
                                std::to_string(m.positions.size()) + " positions");
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] >= m.positions.size())
        throw std::invalid_argument(name + ": triangle index " + std::to_string(t[k]) + " out of range");
}

std::int64_t twice_area(const ScreenTriangle& t) {
  const auto X = [&](int k) { return static_cast<std::int64_t>(t.v[k].screen.x); };
  const auto Y = [&](int k) { return static_cast<std::int64_t>(t.v[k].screen.y); };
  return (X(1) - X(0)) * (Y(2) - Y(0)) - (Y(1) - Y(0)) * (X(2) - X(0));
}

} // namespace

std::vector<ScreenTriangle> transform(const Scene& scene, const TransformOptions& options) {
  const Camera& cam = scene.camera;
  const bool screen = cam.kind == "screen";
  if (!screen && cam.kind != "perspective")
    throw std::invalid_argument("camera kind \"" + cam.kind + "\": expected \"perspective\" or \"screen\"");
  const int max_size = screen ? kMaxScreenAddress + 1 : kMaxScreenAddress;
  if (cam.width < 1 || cam.height < 1 || cam.width > max_size || cam.height > max_size)
    throw std::invalid_argument("image " + std::to_string(cam.width) + "×" + std::to_string(cam.height) +
                                ": width and height must be 1…" + std::to_string(max_size) +
                                " (12-bit screen addresses; a perspective frame's clip edge x = width "
                                "must itself be an address)");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) check_mesh(scene.objects[i], i);

  const glm::dmat4 view = glm::lookAt(cam.position, cam.target, cam.up);
  // Near and far fitted to the scene: depth only ranks, but must stay finite.
  double far_plane = 0;
  if (!screen)
    for (const Object& o : scene.objects)
      for (const dvec3& p : o.mesh.positions) far_plane = std::max(far_plane, -(view * (o.model * glm::dvec4(p, 1))).z);
  const double near_plane = far_plane * 1e-6;
  const glm::dmat4 proj = screen || far_plane <= 0
                              ? glm::dmat4(1.0)
                              : glm::perspective(glm::radians(cam.fov_deg), static_cast<double>(cam.width) / cam.height,
                                                 near_plane, far_plane * 1.01);

  std::vector<ScreenTriangle> out;
  std::vector<ClipVertex> poly, tmp;
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    const Object& o = scene.objects[oi];
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(o.model)));
    for (std::size_t ti = 0; ti < o.mesh.triangles.size(); ++ti) {
      const glm::uvec3& tri = o.mesh.triangles[ti];
      const TrianglePlace at{&o.name, ti};
      ScreenTriangle st;
      st.material = o.material;
      st.object = static_cast<int>(oi);
      ClipVertex cv[3];
      bool behind = false;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec4 w = o.model * glm::dvec4(o.mesh.positions[tri[k]], 1);
        cv[k].w = dvec3(w) / w.w;
        const dvec3 n = normal_matrix * o.mesh.normals[tri[k]];
        const double len = glm::length(n);
        cv[k].n = len > 0 ? n / len : n;
        if (screen) {
          cv[k].s = cv[k].w;
        } else {
          const glm::dvec4 eye = view * glm::dvec4(cv[k].w, 1);
          if (-eye.z <= near_plane) behind = true;
          const glm::dvec4 c = proj * eye;
          const dvec3 ndc = dvec3(c) / c.w;
          cv[k].s = {(ndc.x + 1) * 0.5 * cam.width - 0.5, (1 - ndc.y) * 0.5 * cam.height - 0.5, (ndc.z + 1) * 0.5};
        }
      }
      if (screen) {
        for (int k = 0; k < 3; ++k) {
          st.v[k] = {cv[k].s, cv[k].n, cv[k].w};
          st.v[k].screen.x = snap(cv[k].s.x, at, k, cv[k].s.x, cv[k].s.y);
          st.v[k].screen.y = snap(cv[k].s.y, at, k, cv[k].s.x, cv[k].s.y);
        }
        if (twice_area(st) != 0) out.push_back(st);
        continue;
      }
      if (behind) continue;
      poly.assign(cv, cv + 3);
      clip_side(poly, tmp, 0, 0.0, true);
      clip_side(tmp, poly, 0, cam.width, false);
      clip_side(poly, tmp, 1, 0.0, true);
      clip_side(tmp, poly, 1, cam.height, false);
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
        const ClipVertex* f[3] = {&poly[0], &poly[k], &poly[k + 1]};
        for (int j = 0; j < 3; ++j) {
          st.v[j] = {f[j]->s, f[j]->n, f[j]->w};
          st.v[j].screen.x = snap(f[j]->s.x, at, j, f[j]->s.x, f[j]->s.y);
          st.v[j].screen.y = snap(f[j]->s.y, at, j, f[j]->s.x, f[j]->s.y);
        }
        const std::int64_t a2 = twice_area(st);
        // y down: a counter-clockwise (front) face has negative twice-area.
        if (a2 == 0 || (options.cull_back_faces && a2 > 0)) continue;
        out.push_back(st);
      }
    }
  }
  return out;
}

void walk_triangle(const ScreenTriangle& triangle, int index, std::vector<Span>& out) {
  std::array<WalkVertex, 3> v;
  const TrianglePlace at{nullptr, static_cast<std::size_t>(index)};
  for (int k = 0; k < 3; ++k) {
    const ScreenVertex& sv = triangle.v[k];
    v[k].x = snap(sv.screen.x, at, k, sv.screen.x, sv.screen.y);
    v[k].y = snap(sv.screen.y, at, k, sv.screen.x, sv.screen.y);
    v[k].a = {sv.normal, sv.screen.z, sv.world};
  }
  // Fig. 4.4: sort by y (stable, so ties keep their order).
  std::stable_sort(v.begin(), v.end(), [](const WalkVertex& a, const WalkVertex& b) { return a.y < b.y; });
  const WalkVertex &top = v[0], &mid = v[1], &bottom = v[2];
  if (top.y == bottom.y) return; // no height, no pixel centre inside
  // Which side of the long edge (top → bottom) the middle vertex lies on.
  const std::int64_t cross = static_cast<std::int64_t>(mid.x - top.x) * (bottom.y - top.y) -
                             static_cast<std::int64_t>(bottom.x - top.x) * (mid.y - top.y);
  if (cross == 0) return; // collinear
  const bool short_left = cross < 0;
  const Gradient g = gradient(top, mid, bottom);

  // Fig. 4.3: the long side from the top vertex to the bottom; the first short
  // side to the middle vertex, then the second one on to the bottom.
  EdgeWalker long_side(top, bottom);
  EdgeWalker short_side = mid.y > top.y ? EdgeWalker(top, mid) : EdgeWalker(mid, bottom);
  for (int y = top.y; y < bottom.y; ++y) {
    if (y > top.y) {
      long_side.next_row();
      if (y == mid.y) short_side = EdgeWalker(mid, bottom);
      else short_side.next_row();
    }
    const EdgeWalker& left = short_left ? short_side : long_side;
    const EdgeWalker& right = short_left ? long_side : short_side;
    assert(left.y() == y && right.y() == y);
    const int xl = left.x(), xr = right.x() - 1; // right edges are exclusive
    if (xl > xr) continue;
    out.push_back(make_span(y, xl, xr, left.value_at(xl, g), right.value_at(xr, g), index));
  }
}

std::vector<Span> walk_triangles(const std::vector<ScreenTriangle>& triangles) {
  std::vector<Span> spans;
  for (std::size_t i = 0; i < triangles.size(); ++i) walk_triangle(triangles[i], static_cast<int>(i), spans);
  return spans;
}

} // namespace hwsim::render
