// Tests of the software renderer: the edge walk and its coverage rule
// (host/raster), the float reference and frame loop (host/reference), and the
// image files, heat map and metrics (host/image). Expected values come from
// independent computations written here (edge functions, barycentrics, Pick's
// theorem, hand arithmetic), never from the code under test.
#include "host/image/image.hpp"
#include "host/render/raster.hpp"
#include "host/render/reference.hpp"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <numbers>
#include <random>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace r = hwsim::render;
using glm::dvec3;

namespace {

// ---------------------------------------------------------------- helpers ----

r::ScreenTriangle screen_triangle(dvec3 a, dvec3 b, dvec3 c, dvec3 na = {0, 0, 1}, dvec3 nb = {0, 0, 1},
                                  dvec3 nc = {0, 0, 1}) {
  r::ScreenTriangle t;
  const dvec3 p[3] = {a, b, c}, n[3] = {na, nb, nc};
  for (int k = 0; k < 3; ++k) t.v[k] = {p[k], n[k], p[k]};
  return t;
}

/// The thesis's Fig. 4.9 triangle, normals normalised.
r::ScreenTriangle thesis_triangle() {
  return screen_triangle({200, 30, 20}, {100, 160, 70}, {300, 140, 40}, glm::normalize(dvec3(0.1, 0.12, 0.7)),
                         glm::normalize(dvec3(-0.13, 0.03, 0.8)), glm::normalize(dvec3(0.12, 0.14, 0.67)));
}

struct P {
  long x, y;
};

/// The coverage rule written independently: pixel centre (px, py) inside a
/// convex polygon by edge functions, a centre on an edge counted only for a
/// left edge (interior to its right) or a top edge (horizontal, interior below;
/// y is down).
bool inside_top_left(std::vector<P> poly, long px, long py) {
  long twice = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const P &a = poly[i], &b = poly[(i + 1) % poly.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  if (twice < 0) std::reverse(poly.begin(), poly.end()); // interior where E > 0
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const P &a = poly[i], &b = poly[(i + 1) % poly.size()];
    const long e = (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
    const long de_dx = -(b.y - a.y), de_dy = b.x - a.x;
    if (e > 0) continue;
    if (e == 0 && (de_dx > 0 || (de_dx == 0 && de_dy > 0))) continue;
    return false;
  }
  return true;
}

std::vector<P> corners(const r::ScreenTriangle& t) {
  std::vector<P> p;
  for (const auto& v : t.v) p.push_back({std::lround(v.screen.x), std::lround(v.screen.y)});
  return p;
}

std::set<std::pair<int, int>> pixels_of(const std::vector<r::Span>& spans) {
  std::set<std::pair<int, int>> s;
  for (const auto& sp : spans)
    for (int x = sp.xl; x <= sp.xr; ++x) s.insert({x, sp.y});
  return s;
}

/// How often each pixel of a w × h grid is covered by the spans of `tris`.
std::vector<int> coverage_counts(const std::vector<r::ScreenTriangle>& tris, int w, int h) {
  std::vector<int> count(static_cast<std::size_t>(w) * h, 0);
  for (const auto& sp : r::walk_triangles(tris))
    for (int x = sp.xl; x <= sp.xr; ++x) {
      REQUIRE((x >= 0 && x < w && sp.y >= 0 && sp.y < h));
      ++count[static_cast<std::size_t>(sp.y) * w + x];
    }
  return count;
}

/// The camera at `eye` over w × h pixels, and one quad with the corners
/// given, its normals +z, as two triangles (counter-clockwise seen from +z
/// for corners given so).
r::Scene quad_scene(dvec3 eye, int w, int h, std::vector<dvec3> corners) {
  r::Scene s;
  s.camera.position = eye;
  s.camera.width = w;
  s.camera.height = h;
  r::Object quad;
  quad.mesh.positions = std::move(corners);
  quad.mesh.normals.assign(4, {0, 0, 1});
  quad.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.objects = {quad};
  return s;
}

/// Screen-linear (barycentric) interpolation of the vertex values at (px, py).
template <class F> auto barycentric(const r::ScreenTriangle& t, double px, double py, F value) {
  const auto E = [&](int i, int j, double x, double y) {
    const dvec3 &a = t.v[i].screen, &b = t.v[j].screen;
    return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
  };
  const double l0 = E(1, 2, px, py) / E(1, 2, t.v[0].screen.x, t.v[0].screen.y);
  const double l1 = E(2, 0, px, py) / E(2, 0, t.v[1].screen.x, t.v[1].screen.y);
  const double l2 = 1 - l0 - l1;
  return value(t.v[0]) * l0 + value(t.v[1]) * l1 + value(t.v[2]) * l2;
}

/// doctest's Approx has an absolute floor of epsilon; this one is tight.
doctest::Approx exact(double v) { return doctest::Approx(v).epsilon(1e-12); }

bool near(const dvec3& a, const dvec3& b, double tol) { return glm::length(a - b) <= tol; }

/// A unit sphere as a UV mesh, outward faces counter-clockwise.
r::Mesh sphere_mesh(int stacks, int slices) {
  r::Mesh m;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      const double th = std::numbers::pi * i / stacks, ph = 2 * std::numbers::pi * j / slices;
      const dvec3 p(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  const auto id = [&](int i, int j) { return static_cast<unsigned>(i * (slices + 1) + j); };
  const auto add = [&](unsigned a, unsigned b, unsigned c) {
    const dvec3 &A = m.positions[a], &B = m.positions[b], &C = m.positions[c];
    const dvec3 n = glm::cross(B - A, C - A);
    if (glm::length(n) < 1e-12) return; // the pole's degenerate halves
    if (glm::dot(n, A + B + C) > 0) m.triangles.push_back({a, b, c});
    else m.triangles.push_back({a, c, b});
  };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      add(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      add(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

r::Scene spheres_scene(int w, int h) {
  r::Scene s;
  s.camera.position = {0.3, 0.5, 6};
  s.camera.target = {0, 0, 0};
  s.camera.width = w;
  s.camera.height = h;
  s.materials.push_back({});
  r::Material blue;
  blue.diffuse = {0.2, 0.3, 0.9};
  blue.n = 20;
  s.materials.push_back(blue);
  r::Object a;
  a.mesh = sphere_mesh(10, 16);
  a.model = glm::translate(glm::dmat4(1.0), dvec3(-0.6, 0, 0));
  r::Object b = a;
  b.model = glm::scale(glm::translate(glm::dmat4(1.0), dvec3(0.7, 0.2, 0.8)), dvec3(0.8, 0.8, 0.8));
  b.material = 1;
  s.objects = {a, b};
  r::Light point;
  point.kind = "point";
  point.position = {3, 4, 5};
  r::Light dir;
  dir.direction = glm::normalize(dvec3(-1, 0.5, 1));
  dir.colour = {0.4, 0.4, 0.3};
  s.lights = {point, dir};
  return s;
}

r::Image grey_row(std::vector<int> r_, std::vector<int> g_, std::vector<int> b_) {
  r::Image img(static_cast<int>(r_.size()), 1);
  for (std::size_t i = 0; i < r_.size(); ++i)
    img.pixels[i] = {static_cast<std::uint8_t>(r_[i]), static_cast<std::uint8_t>(g_[i]),
                     static_cast<std::uint8_t>(b_[i])};
  return img;
}

std::filesystem::path out_dir() {
  const std::filesystem::path d = std::filesystem::path(HWSIM_TEST_OUT) / "render";
  std::filesystem::create_directories(d);
  return d;
}

} // namespace

// ------------------------------------------------------------- coverage ----

TEST_CASE("the thesis triangle covers exactly the pixel centres its edge functions admit, 11990 of them") {
  const r::ScreenTriangle t = thesis_triangle();
  std::vector<r::Span> spans;
  r::walk_triangle(t, 0, spans);
  const auto got = pixels_of(spans);
  std::set<std::pair<int, int>> want;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 400; ++x)
      if (inside_top_left(corners(t), x, y)) want.insert({x, y});
  CHECK(got == want);
  // Pick's theorem: area 12000, 40 lattice points on the boundary, so 11981
  // inside; plus the 9 on the left edge AB between its ends (A lies on the
  // right edge AC, B is the bottom vertex).
  CHECK(got.size() == 11990);
}

TEST_CASE("the spans of the thesis triangle are one per row, contiguous from below A to above B") {
  std::vector<r::Span> spans;
  r::walk_triangle(thesis_triangle(), 7, spans);
  // Rows 30 and 160 hold only the vertices A and B, which the rule excludes.
  REQUIRE(spans.size() == 129);
  for (std::size_t i = 0; i < spans.size(); ++i) {
    CHECK(spans[i].y == 31 + static_cast<int>(i));
    CHECK(spans[i].xl <= spans[i].xr);
    CHECK(spans[i].triangle == 7);
  }
}

TEST_CASE("span end normals, depths and world positions are the screen-linear values at the end pixels") {
  const r::ScreenTriangle t = thesis_triangle();
  std::vector<r::Span> spans;
  r::walk_triangle(t, 0, spans);
  for (const r::Span& s : spans) {
    const auto n = [](const r::ScreenVertex& v) { return v.normal; };
    const auto z = [](const r::ScreenVertex& v) { return v.screen.z; };
    const auto w = [](const r::ScreenVertex& v) { return v.world; };
    CHECK(near(s.nl, barycentric(t, s.xl, s.y, n), 1e-9));
    CHECK(near(s.nr, barycentric(t, s.xr, s.y, n), 1e-9));
    CHECK(s.zl == doctest::Approx(barycentric(t, s.xl, s.y, z)).epsilon(1e-12));
    CHECK(s.zr == doctest::Approx(barycentric(t, s.xr, s.y, z)).epsilon(1e-12));
    CHECK(near(s.wl, barycentric(t, s.xl, s.y, w), 1e-9));
    CHECK(near(s.wr, barycentric(t, s.xr, s.y, w), 1e-9));
  }
}

TEST_CASE("the end normal at a vertex that begins a span is that vertex's normal") {
  // The thesis triangle mirrored (x → 400 − x): C' = (100, 140) is now the
  // middle vertex on the left, a left-edge pixel the rule covers.
  const r::ScreenTriangle t =
      screen_triangle({200, 30, 20}, {300, 160, 70}, {100, 140, 40}, glm::normalize(dvec3(0.1, 0.12, 0.7)),
                      glm::normalize(dvec3(-0.13, 0.03, 0.8)), glm::normalize(dvec3(0.12, 0.14, 0.67)));
  std::vector<r::Span> spans;
  r::walk_triangle(t, 0, spans);
  const auto row = std::find_if(spans.begin(), spans.end(), [](const r::Span& s) { return s.y == 140; });
  REQUIRE(row != spans.end());
  CHECK(row->xl == 100);
  CHECK(near(row->nl, t.v[2].normal, 1e-12));
  CHECK(row->zl == doctest::Approx(40));
  // A flat top: its top-left vertex is covered and begins the first span.
  const r::ScreenTriangle f =
      screen_triangle({10, 5, 1}, {40, 5, 2}, {20, 30, 3}, glm::normalize(dvec3(1, 0, 1)), {0, 0, 1}, {0, 1, 0});
  spans.clear();
  r::walk_triangle(f, 0, spans);
  REQUIRE(!spans.empty());
  CHECK(spans.front().y == 5);
  CHECK(spans.front().xl == 10);
  CHECK(spans.front().xr == 39); // (40, 5) is on the right edge: excluded
  CHECK(near(spans.front().nl, f.v[0].normal, 1e-12));
}

TEST_CASE("two triangles sharing an edge cover each pixel of their quadrilateral exactly once") {
  // The thesis triangle and its neighbour across the long side AB, and quads
  // split along either diagonal (x-major and y-major edges, both directions).
  const std::vector<std::vector<P>> quads = {{{200, 30}, {300, 140}, {100, 160}, {80, 40}},
                                             {{5, 5}, {90, 12}, {70, 60}, {8, 40}},
                                             {{50, 2}, {97, 50}, {50, 97}, {3, 50}},
                                             {{10, 10}, {90, 10}, {90, 11}, {10, 90}},
                                             {{3, 20}, {96, 3}, {80, 30}, {20, 96}}};
  for (const auto& q : quads)
    for (int diag = 0; diag < 2; ++diag) {
      const auto v = [&](int k) { return dvec3(q[(k + diag) % 4].x, q[(k + diag) % 4].y, 0); };
      const std::vector<r::ScreenTriangle> tris = {screen_triangle(v(0), v(1), v(2)),
                                                   screen_triangle(v(0), v(2), v(3))};
      const auto count = coverage_counts(tris, 400, 200);
      int wrong = 0;
      for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 400; ++x)
          wrong += count[static_cast<std::size_t>(y) * 400 + x] != (inside_top_left(q, x, y) ? 1 : 0);
      CHECK(wrong == 0);
    }
}

TEST_CASE("a jittered triangle mesh tiles its rectangle with no gap and no overlap") {
  std::mt19937 rng(12345);
  const auto jitter = [&](int j) { return static_cast<int>(rng() % (2 * j + 1)) - j; };
  struct Grid {
    int nx, ny, sx, sy, j;
  };
  for (const Grid g : {Grid{8, 8, 12, 12, 2}, Grid{4, 14, 20, 6, 2}, Grid{14, 4, 6, 20, 2}}) {
    const int x0 = 3, y0 = 4, w = x0 + g.nx * g.sx + 3, h = y0 + g.ny * g.sy + 3;
    std::vector<std::vector<dvec3>> p(g.ny + 1, std::vector<dvec3>(g.nx + 1));
    for (int i = 0; i <= g.ny; ++i)
      for (int k = 0; k <= g.nx; ++k) {
        const bool border = i == 0 || k == 0 || i == g.ny || k == g.nx;
        p[i][k] = dvec3(x0 + k * g.sx + (border ? 0 : jitter(g.j)), y0 + i * g.sy + (border ? 0 : jitter(g.j)), 0);
      }
    std::vector<r::ScreenTriangle> tris;
    for (int i = 0; i < g.ny; ++i)
      for (int k = 0; k < g.nx; ++k) {
        const dvec3 a = p[i][k], b = p[i][k + 1], c = p[i + 1][k + 1], d = p[i + 1][k];
        if ((i + k) % 2) {
          tris.push_back(screen_triangle(a, b, c));
          tris.push_back(screen_triangle(a, c, d));
        } else {
          tris.push_back(screen_triangle(a, b, d));
          tris.push_back(screen_triangle(b, c, d));
        }
      }
    const auto count = coverage_counts(tris, w, h);
    int wrong = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const bool in = x >= x0 && x < x0 + g.nx * g.sx && y >= y0 && y < y0 + g.ny * g.sy;
        wrong += count[static_cast<std::size_t>(y) * w + x] != (in ? 1 : 0);
      }
    CHECK(wrong == 0);
  }
}

TEST_CASE("random small triangles of every slope cover exactly what the edge functions admit") {
  std::mt19937 rng(777);
  int wrong = 0;
  for (int k = 0; k < 300; ++k) {
    const auto c = [&] { return static_cast<double>(rng() % 48); };
    const r::ScreenTriangle t = screen_triangle({c(), c(), 0}, {c(), c(), 0}, {c(), c(), 0});
    std::vector<r::Span> spans;
    r::walk_triangle(t, 0, spans);
    const auto got = pixels_of(spans);
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) wrong += got.count({x, y}) != (inside_top_left(corners(t), x, y) ? 1u : 0u);
  }
  CHECK(wrong == 0);
}

TEST_CASE("the pixel at the shared vertex of a closed fan belongs to exactly one triangle") {
  const dvec3 c(60, 60, 0);
  const int rim[][2] = {{100, 55}, {90, 95}, {61, 99}, {20, 90}, {25, 60}, {18, 30}, {60, 12}, {95, 20}};
  std::vector<r::ScreenTriangle> tris;
  for (int i = 0; i < 8; ++i) {
    const int j = (i + 1) % 8;
    tris.push_back(screen_triangle(c, dvec3(rim[i][0], rim[i][1], 0), dvec3(rim[j][0], rim[j][1], 0)));
  }
  const auto count = coverage_counts(tris, 120, 120);
  CHECK(count[60 * 120 + 60] == 1);
  CHECK(*std::max_element(count.begin(), count.end()) == 1);
}

TEST_CASE("a vertex outside the 12-bit screen address range is rejected with an error") {
  std::vector<r::Span> spans;
  CHECK_THROWS_AS(r::walk_triangle(screen_triangle({0, 0, 0}, {4096, 10, 0}, {5, 20, 0}), 0, spans), std::out_of_range);
  CHECK_THROWS_AS(r::walk_triangle(screen_triangle({-1, 0, 0}, {40, 10, 0}, {5, 20, 0}), 0, spans), std::out_of_range);
  CHECK_NOTHROW(r::walk_triangle(screen_triangle({0, 0, 0}, {4095, 4095, 0}, {0, 4095, 0}), 0, spans));
  r::Scene s;
  s.camera.kind = "screen";
  r::Object o;
  o.mesh.positions = {{0, 0, 0}, {5000, 0, 0}, {0, 10, 0}};
  o.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  o.mesh.triangles = {{0, 1, 2}};
  s.objects = {o};
  try {
    (void)r::transform(s);
    FAIL("expected an error");
  } catch (const std::out_of_range& e) {
    CHECK(std::string(e.what()).find("12-bit") != std::string::npos);
  }
}

// ------------------------------------------------------------- transform ----

TEST_CASE("a perspective camera culls back faces, keeps front faces and maps the target to the centre") {
  // Counter-clockwise seen from +z: front.
  r::Scene s = quad_scene({0, 0, 5}, 64, 48, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
  const auto front = r::transform(s);
  REQUIRE(front.size() == 2);
  // The quad's centre projects to the image centre, pixel address (31.5, 23.5).
  const auto covered = coverage_counts(front, 64, 48);
  CHECK(covered[23 * 64 + 31] == 1);
  CHECK(covered[0] == 0);
  for (const auto& t : front)
    for (const auto& v : t.v) {
      CHECK(v.screen.z > 0);
      CHECK(v.screen.z < 1);
      CHECK(v.screen.x == std::floor(v.screen.x)); // snapped to pixel addresses
    }
  s.objects[0].mesh.triangles = {{0, 2, 1}, {0, 3, 2}}; // clockwise: back
  CHECK(r::transform(s).empty());
  r::TransformOptions keep;
  keep.cull_back_faces = false;
  CHECK(r::transform(s, keep).size() == 2);
}

TEST_CASE("world normals go through the inverse-transpose of the model matrix") {
  r::Scene s;
  s.camera.position = {5, 10, 3};
  r::Object o;
  // A triangle in the plane spanned by (1, −1, 0) and (0, 0, 1); normal (1, 1, 0).
  o.mesh.positions = {{0, 0, 0}, {0.5, -0.5, 0}, {0, 0, 0.5}};
  o.mesh.normals.assign(3, glm::normalize(dvec3(1, 1, 0)));
  o.mesh.triangles = {{0, 1, 2}};
  o.model = glm::scale(glm::dmat4(1.0), dvec3(2, 1, 1));
  s.objects = {o};
  r::TransformOptions keep;
  keep.cull_back_faces = false;
  const auto tris = r::transform(s, keep);
  REQUIRE(!tris.empty());
  // World edges (2, −1, 0) and (0, 0, 1): the normal is (1, 2, 0)/√5.
  CHECK(near(tris[0].v[0].normal, glm::normalize(dvec3(1, 2, 0)), 1e-12));
  CHECK(near(tris[0].v[1].world, dvec3(1, -0.5, 0), 1e-12));
}

TEST_CASE("triangles larger than the viewport are clipped and cover every pixel once") {
  r::Scene s = quad_scene({0, 0, 1.5}, 40, 30, {{-3, -2, 0}, {3, -2.5, 0}, {2.5, 3, 0}, {-3.5, 2, 0}});
  const auto tris = r::transform(s);
  CHECK(tris.size() > 2);
  const auto count = coverage_counts(tris, 40, 30);
  CHECK(std::count(count.begin(), count.end(), 1) == 40 * 30);
}

// --------------------------------------------------------------- shading ----

TEST_CASE("the worked example of docs/THESIS.md §2 gives a specular term of 0.00205, not the thesis's 0.0015") {
  r::Material mat;
  mat.ka = 0.1;
  mat.kd = 0.7;
  mat.ks = 0.5;
  mat.n = 10;
  mat.ambient = mat.diffuse = mat.specular = {1, 1, 1};
  const dvec3 N(0, 0, 1), L(0.577, 0.577, 0.577), V(0, 0, 1);
  const dvec3 amb = r::ambient_term(mat, dvec3(0.2));
  const r::LightTerms lt = r::light_terms(N, L, V, mat, dvec3(0.8), dvec3(1.0), r::LightingModel::phong);
  // By hand: R = 2(N·L)N − L = (−0.577, −0.577, 0.577), R·V = 0.577,
  // 0.577^10 = 0.0040903280 (0.577² = 0.332929, ^4 = 0.110842, ^8 = 0.0122860).
  CHECK(amb.x == doctest::Approx(0.02).epsilon(1e-12));
  CHECK(lt.diffuse.x == doctest::Approx(0.7 * 0.8 * 0.577).epsilon(1e-12)); // 0.32312
  CHECK(lt.specular.x == doctest::Approx(0.0020451640).epsilon(1e-8));
  CHECK((amb + lt.diffuse + lt.specular).x == doctest::Approx(0.3451652).epsilon(1e-7));
  CHECK(std::abs(lt.specular.x - 0.0015) > 5e-4); // the thesis's value is off by a third
  // With L exactly unit, (1/√3)^10 = 1/243: specular 0.5/243 = 0.0020576.
  const dvec3 Lu = glm::normalize(dvec3(1, 1, 1));
  const r::LightTerms lu = r::light_terms(N, Lu, V, mat, dvec3(0.8), dvec3(1.0), r::LightingModel::phong);
  CHECK(lu.specular.x == doctest::Approx(0.5 / 243).epsilon(1e-12));
  // Blinn: H = (L + V)/|L + V|, N·H = (1 + 1/√3)/√(2 + 2/√3) = 0.8880738.
  const r::LightTerms lb = r::light_terms(N, Lu, V, mat, dvec3(0.8), dvec3(1.0), r::LightingModel::blinn);
  CHECK(lb.specular.x == doctest::Approx(0.5 * std::pow(0.88807383, 10)).epsilon(1e-6));
}

TEST_CASE("the reference shader's pixel under the worked example's light is 0.3454, 88 in 8 bits") {
  r::Scene s;
  s.camera.kind = "screen";
  s.camera.view_dir = {0, 0, 1};
  s.ambient_light = dvec3(0.2);
  r::Material mat;
  mat.ka = 0.1;
  mat.kd = 0.7;
  mat.ks = 0.5;
  mat.n = 10;
  mat.ambient = mat.specular = {1, 1, 1};
  mat.diffuse = dvec3(0.8); // Id = 0.8 folded into the colour; Is = 1
  s.materials = {mat};
  r::Light light;
  light.direction = {1, 1, 1}; // normalised by the shader
  s.lights = {light};
  const r::ScreenTriangle tri = screen_triangle({0, 0, 0}, {9, 0, 0}, {0, 9, 0});
  r::Span span;
  span.xl = span.xr = 0;
  span.nl = span.nr = {0, 0, 1};
  r::SpanContextBuilder builder(s, r::ViewerMode::local);
  const r::SpanContext& ctx = builder.build(span, tri);
  CHECK(ctx.m == 1);
  CHECK(near(ctx.lights[0].l[0], glm::normalize(dvec3(1, 1, 1)), 1e-15));
  CHECK(near(ctx.lights[0].h[0], glm::normalize(glm::normalize(dvec3(1, 1, 1)) + dvec3(0, 0, 1)), 1e-15));
  r::ReferenceShader phong({r::LightingModel::phong, r::NormalInterp::linear});
  dvec3 lin;
  REQUIRE(phong.shade_linear(span, ctx, std::span(&lin, 1)));
  // 0.02 + 0.7·0.8/√3 + 0.5/243 = 0.02 + 0.3233162 + 0.0020576.
  CHECK(lin.x == doctest::Approx(0.3453738).epsilon(1e-6));
  r::RGB8 px;
  phong.shade(span, ctx, std::span(&px, 1));
  CHECK(px == r::RGB8{88, 88, 88}); // 0.3453738 · 255 = 88.07
  CHECK(r::to_8bit(-0.1) == 0);
  CHECK(r::to_8bit(1.7) == 255);
  CHECK(r::to_8bit(0.5) == 128); // 127.5 rounds away from zero
}

TEST_CASE("linear interpolation normalises per pixel and slerp keeps a constant angular step") {
  CHECK(near(r::slerp({1, 0, 0}, {0, 1, 0}, 0.5), glm::normalize(dvec3(1, 1, 0)), 1e-12));
  CHECK(near(r::slerp({1, 0, 0}, {0, 1, 0}, 1.0 / 3), dvec3(std::sqrt(3) / 2, 0.5, 0), 1e-12));
  // A 3-pixel span whose walked end normals differ in length: classic Phong
  // lerps them as walked; slerp goes between the unit ends. Diffuse only.
  r::Scene s;
  s.camera.kind = "screen";
  r::Material mat;
  mat.ka = 0;
  mat.ks = 0;
  mat.kd = 1;
  mat.diffuse = {1, 1, 1};
  s.materials = {mat};
  r::Light light;
  light.direction = {1, 0, 0};
  s.lights = {light};
  const r::ScreenTriangle tri = screen_triangle({0, 0, 0}, {9, 0, 0}, {0, 9, 0});
  r::Span span;
  span.xl = 0;
  span.xr = 2;
  span.nl = {2, 0, 0};
  span.nr = {0, 1, 0};
  r::SpanContextBuilder builder(s, r::ViewerMode::local);
  const r::SpanContext& ctx = builder.build(span, tri);
  CHECK(near(ctx.n[0], {1, 0, 0}, 0));
  dvec3 lin[3], sl[3];
  r::ReferenceShader({r::LightingModel::blinn, r::NormalInterp::linear}).shade_linear(span, ctx, lin);
  r::ReferenceShader({r::LightingModel::blinn, r::NormalInterp::slerp}).shade_linear(span, ctx, sl);
  // Middle pixel: lerp gives (1, 0.5, 0)/|…| → N·L = 2/√5; slerp gives cos 45°.
  CHECK(lin[1].x == doctest::Approx(2 / std::sqrt(5.0)).epsilon(1e-12));
  CHECK(sl[1].x == doctest::Approx(std::sqrt(0.5)).epsilon(1e-12));
  CHECK(lin[0].x == doctest::Approx(1).epsilon(1e-12));
  CHECK(lin[2].x == doctest::Approx(0).epsilon(1e-12));
}

TEST_CASE("a distant viewer gives the same V at both ends of every span, a local one does not") {
  r::Scene s = spheres_scene(32, 24);
  const auto tris = r::transform(s);
  const auto spans = r::walk_triangles(tris);
  REQUIRE(!spans.empty());
  const r::Span& sp = *std::max_element(spans.begin(), spans.end(),
                                        [](const r::Span& a, const r::Span& b) { return a.xr - a.xl < b.xr - b.xl; });
  r::SpanContextBuilder distant(s, r::ViewerMode::distant), local(s, r::ViewerMode::local);
  const dvec3 toward = glm::normalize(s.camera.position - r::scene_centre(s));
  const r::SpanContext& d = distant.build(sp, tris[static_cast<std::size_t>(sp.triangle)]);
  CHECK(near(d.v[0], toward, 1e-15));
  CHECK(near(d.v[1], toward, 1e-15));
  const r::SpanContext& l = local.build(sp, tris[static_cast<std::size_t>(sp.triangle)]);
  CHECK(!near(l.v[0], l.v[1], 1e-6));
  CHECK(near(l.v[0], glm::normalize(s.camera.position - sp.wl), 1e-15));
}

// ----------------------------------------------------------------- frame ----

TEST_CASE("a frame covers exactly the pixels of its spans and hides the farther sphere") {
  r::Scene s = spheres_scene(96, 72);
  const r::Frame f = r::render_frame(s, r::reference_factory(), 1);
  CHECK(f.triangles > 0);
  // Both spheres' front faces: the near one (material 1, at z = +0.8)
  // overlaps the far one, so some pixels have two spans.
  const auto tris = r::transform(s);
  const auto spans = r::walk_triangles(tris);
  const auto count = coverage_counts(tris, 96, 72);
  int covered = 0, overlapped = 0;
  for (int c : count) {
    covered += c > 0;
    overlapped += c > 1;
  }
  CHECK(overlapped > 0);
  CHECK(f.coverage.count() == static_cast<std::size_t>(covered));
  for (std::size_t i = 0; i < count.size(); ++i) CHECK((count[i] > 0) == (f.coverage.covered[i] != 0));
  // Where the spheres overlap, the depth kept is the smallest of the spans'.
  for (const auto& sp : spans)
    for (int x = sp.xl; x <= sp.xr; ++x) {
      const double t = sp.xr > sp.xl ? double(x - sp.xl) / (sp.xr - sp.xl) : 0;
      CHECK(f.depth[static_cast<std::size_t>(sp.y) * 96 + x] <= sp.zl + (sp.zr - sp.zl) * t + 1e-15);
    }
  CHECK(f.image.at(0, 0) == r::RGB8{0, 0, 0}); // background
}

TEST_CASE("rendering on 1, 2 and 3 threads gives bit-identical frames") {
  r::Scene s = spheres_scene(80, 60);
  r::RenderOptions o;
  o.linear = true;
  o.band_rows = 3;
  const r::Frame one = r::render_frame(s, r::reference_factory(), 1, o);
  CHECK(one.coverage.count() > 500);
  for (int n : {2, 3}) {
    const r::Frame many = r::render_frame(s, r::reference_factory(), n, o);
    CHECK(many.image == one.image);
    CHECK(many.coverage.covered == one.coverage.covered);
    CHECK(many.depth == one.depth);
    CHECK(many.linear.rgb == one.linear.rgb);
    CHECK(many.shaded_pixels == one.shaded_pixels);
  }
  // And with the other viewer, model and interpolation, 1 against 2 threads.
  o.viewer = r::ViewerMode::distant;
  const auto f = r::reference_factory({r::LightingModel::phong, r::NormalInterp::slerp});
  CHECK(r::render_frame(s, f, 1, o).image == r::render_frame(s, f, 2, o).image);
}

TEST_CASE("each thread builds its own shader, and a shader that cannot be built fails the render") {
  // Built on the thread that uses it, a shader's allocations (a hardware
  // shader's simulator arrays) come from that thread's heap, not side by
  // side with another thread's.
  r::Scene s = spheres_scene(80, 60);
  r::RenderOptions o;
  o.band_rows = 3;
  std::mutex m;
  std::set<std::thread::id> built_on;
  const r::ShaderFactory inner = r::reference_factory();
  const r::ShaderFactory recording = [&] {
    {
      const std::lock_guard lock(m);
      built_on.insert(std::this_thread::get_id());
    }
    return inner();
  };
  const r::Frame two = r::render_frame(s, recording, 2, o);
  CHECK(built_on.size() == 2);
  CHECK(two.image == r::render_frame(s, inner, 1, o).image);
  // The second shader cannot be built: the render throws that error once
  // both threads have stopped.
  for (const bool null : {true, false}) {
    std::atomic<int> calls{0};
    const r::ShaderFactory second_fails = [&]() -> std::unique_ptr<r::SpanShader> {
      if (calls++ == 0) return inner();
      if (null) return nullptr;
      throw std::runtime_error("no room for a second shader");
    };
    CHECK_THROWS_WITH_AS(r::render_frame(s, second_fails, 2, o),
                         null ? "render: the shader factory returned no shader" : "no room for a second shader",
                         std::runtime_error);
    CHECK(calls == 2);
  }
}

// ----------------------------------------------------------------- image ----

TEST_CASE("metrics of tiny images match a hand computation") {
  // R: I = 10 20 40 30 (mean 25), O = 12 20 37 30. G, B identical.
  const r::Image I = grey_row({10, 20, 40, 30}, {5, 5, 5, 5}, {1, 2, 3, 4});
  const r::Image O = grey_row({12, 20, 37, 30}, {5, 5, 5, 5}, {1, 2, 3, 4});
  const r::Metrics m = r::compare(I, O);
  const r::ChannelMetrics& R = m.channel[0];
  CHECK(m.pixels == 4);
  CHECK(!m.masked);
  // (4/225 + 0 + 9/225 + 0)/4: deviations −15, −5, 15, 5.
  CHECK(R.mnse == exact((4.0 / 225 + 9.0 / 225) / 4));
  CHECK(R.mnse_skipped == 0);
  CHECK(R.nmse == exact(13.0 / 500));
  CHECK(R.mse == exact(3.25));
  CHECK(R.rmse == doctest::Approx(1.8027756).epsilon(1e-7));
  CHECK(R.psnr == doctest::Approx(43.01197).epsilon(1e-7));
  CHECK(R.max_abs == 3);
  CHECK(R.over_1 == exact(0.5));
  CHECK(R.over_4 == 0);
  CHECK(std::isinf(m.channel[1].psnr));
  // G is constant: every term of MNSE has a zero denominator.
  CHECK(std::isnan(m.channel[1].mnse));
  CHECK(m.channel[1].mnse_skipped == 4);
  CHECK(std::isnan(m.channel[1].nmse)); // 0/0
  // Overall pools 12 samples: 4 of G skipped.
  CHECK(m.overall.mnse_skipped == 4);
  // B: deviations ±1.5, ±0.5, no error. Overall MNSE = R's sum / 8.
  CHECK(m.overall.mnse == exact((4.0 / 225 + 9.0 / 225) / 8));
  CHECK(m.overall.nmse == exact(13.0 / (500 + 0 + 5)));
  CHECK(m.overall.mse == exact(13.0 / 12));
  CHECK(m.overall.over_1 == exact(0.5));
}

TEST_CASE("MNSE skips and counts the pixels whose reference equals the mean") {
  // R: I = 10 20 30 (mean 20, the middle one skipped), O = 11 25 30.
  // G: I = 0 0 90 (mean 30), O = 0 3 90. B: constant 7, identical.
  const r::Image I = grey_row({10, 20, 30}, {0, 0, 90}, {7, 7, 7});
  const r::Image O = grey_row({11, 25, 30}, {0, 3, 90}, {7, 7, 7});
  const r::Metrics m = r::compare(I, O);
  CHECK(m.channel[0].mnse_skipped == 1);
  CHECK(m.channel[0].mnse == exact((1.0 / 100 + 0) / 2));
  CHECK(m.channel[0].nmse == exact(26.0 / 200));
  CHECK(m.channel[1].mnse == exact((0 + 9.0 / 900 + 0) / 3));
  CHECK(m.channel[1].nmse == exact(9.0 / 5400));
  CHECK(m.channel[2].mnse_skipped == 3);
  CHECK(std::isnan(m.channel[2].mnse));
  CHECK(m.overall.mnse_skipped == 4);
  CHECK(m.overall.mnse == exact((0.01 + 0.01) / 5));
  CHECK(m.overall.nmse == exact(35.0 / 5600));
  CHECK(m.overall.max_abs == 5);
  CHECK(m.overall.over_1 == exact(1.0 / 3)); // worst channel: 1, 5, 0
  CHECK(m.overall.over_4 == exact(1.0 / 3));
  CHECK(m.channel[1].over_1 == exact(1.0 / 3));
  CHECK(m.channel[1].over_4 == 0);
  // A mask leaves out the middle pixel: R becomes I = 10 30 (mean 20), O = 11 30.
  r::Mask mask(3, 1, 1);
  mask.covered[1] = 0;
  const r::Metrics mm = r::compare(I, O, &mask);
  CHECK(mm.masked);
  CHECK(mm.pixels == 2);
  CHECK(mm.channel[0].mnse == exact((1.0 / 100 + 0) / 2));
  CHECK(mm.channel[0].max_abs == 1);
  CHECK(r::format_metrics(mm).find("2 covered pixels") != std::string::npos);
}

TEST_CASE("a PNG written through libpng is 8-bit RGB sRGB, reads back identical through OpenImageIO and leaves "
          "no temporary file") {
  r::Image img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      img.at(x, y) = {static_cast<std::uint8_t>(x * 36), static_cast<std::uint8_t>(y * 60),
                      static_cast<std::uint8_t>(x * y * 9)};
  const auto dir = out_dir();
  const auto path = dir / "roundtrip.png";
  std::filesystem::remove(path);
  r::write_png(img, path);
  CHECK(r::read_image(path) == img); // decoded by the other library
  // The header, byte by byte (PNG specification, 5.2 and 11.2.2): the
  // signature, then IHDR: length 13, width 7, height 5, bit depth 8, colour
  // type 2 (truecolour), compression 0, filter 0, no interlace.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const unsigned char header[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D',
                                  'R',  0,   0,   0,   7,    0,    0,    0,    5, 8, 2, 0,  0,   0};
  REQUIRE(bytes.size() > sizeof header);
  CHECK(bytes.compare(0, sizeof header, reinterpret_cast<const char*>(header), sizeof header) == 0);
  // An sRGB chunk before the image data says how to display the levels.
  CHECK(bytes.find("sRGB") < bytes.find("IDAT"));
  for (const auto& e : std::filesystem::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  // A folder that does not exist is made, once the image is written.
  r::write_png(img, dir / "new-folder" / "x.png");
  CHECK(r::read_image(dir / "new-folder" / "x.png") == img);
  // A folder where the file is to go: an error, and nothing written.
  CHECK_THROWS_AS(r::write_png(img, dir / "new-folder"), std::runtime_error);
  CHECK(std::filesystem::is_directory(dir / "new-folder"));
  // EXR of a float frame: 0 and 1 come back as 0 and 255.
  r::FloatImage fi(2, 1);
  fi.rgb = {0, 0, 0, 1, 1, 1};
  r::write_exr(fi, dir / "frame.exr");
  const r::Image back = r::read_image(dir / "frame.exr");
  CHECK(back.pixels[0] == r::RGB8{0, 0, 0});
  CHECK(back.pixels[1] == r::RGB8{255, 255, 255});
}

TEST_CASE("a PNG the file system refuses midway is an error naming why, and leaves no file") {
  // A child process whose files may not grow past 4 KiB (RLIMIT_FSIZE; the
  // signal it raises ignored, so the write fails with EFBIG) writes a
  // 64 × 64 image of noise, which no compression brings under 12 KiB.
  r::Image noise(64, 64);
  std::mt19937 rng(7);
  for (auto& p : noise.pixels)
    p = {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng())};
  const auto dir = out_dir() / "fsize";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto message = dir / "message.txt";
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    int status = 3;
    std::signal(SIGXFSZ, SIG_IGN);
    const ::rlimit limit{4096, 4096};
    if (::setrlimit(RLIMIT_FSIZE, &limit) == 0) {
      try {
        r::write_png(noise, dir / "noise.png");
        status = 1; // written: the limit did not bite
      } catch (const std::runtime_error& e) {
        if (std::FILE* f = std::fopen(message.c_str(), "w")) {
          std::fputs(e.what(), f);
          std::fclose(f);
        }
        status = 0;
      }
    }
    std::_Exit(status);
  }
  int status = -1;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  std::string what;
  {
    std::ifstream in(message);
    std::getline(in, what);
  }
  CHECK(what.find((dir / "noise.png").string()) != std::string::npos);
  CHECK(what.find(std::strerror(EFBIG)) != std::string::npos);
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir)) left.push_back(e.path().filename().string());
  CHECK(left == std::vector<std::string>{"message.txt"});
  // Without the limit the same image is written whole.
  r::write_png(noise, dir / "noise.png");
  CHECK(std::filesystem::file_size(dir / "noise.png") > 3 * 64 * 64);
  CHECK(r::read_image(dir / "noise.png") == noise);
}

TEST_CASE("the heat map paints differences on a ramp and draws a legend with labels") {
  r::Image a(10, 10, {100, 100, 100}), b = a;
  b.at(3, 3) = {100, 120, 100}; // 20 levels off: at or above 16, the hot end
  b.at(4, 4) = {101, 100, 100}; // 1 level off
  const r::Image h = r::heat_map(a, b, 16);
  CHECK(h.width == 120);
  CHECK(h.height == 10 + r::legend_height(10));
  CHECK(r::legend_height(10) == 28);
  CHECK(h.at(0, 0) == r::RGB8{0, 0, 0});
  CHECK(h.at(3, 3) == r::RGB8{252, 255, 164});
  CHECK(h.at(4, 4) != r::RGB8{0, 0, 0});
  CHECK(h.at(4, 4).r < 60);
  // The bar: black at its left end (x = 8), the hot colour at its right end.
  const int bar = 10 + 4;
  CHECK(h.at(8, bar) == r::RGB8{0, 0, 0});
  CHECK(h.at(120 - 9, bar) == r::RGB8{252, 255, 164});
  // The label "0" under the left end: its top row is .###. from x = 6.
  const int label = bar + 13;
  const r::RGB8 white{255, 255, 255};
  CHECK(h.at(6, label) != white);
  CHECK(h.at(7, label) == white);
  CHECK(h.at(9, label) == white);
  CHECK(h.at(10, label) != white);
  int lit = 0;
  for (int y = label; y < label + 7; ++y)
    for (int x = 0; x < h.width; ++x) lit += h.at(x, y) == white;
  CHECK(lit > 60); // five labels: 0 4 8 12 16+
  // With a mask, uncovered pixels are grey, not black.
  r::Mask mask(10, 10, 1);
  mask.covered[0] = 0;
  CHECK(r::heat_map(a, b, 16, &mask).at(0, 0) == r::RGB8{48, 48, 48});
  CHECK_THROWS_AS(r::heat_map(a, r::Image(3, 3), 16), std::invalid_argument);
}
