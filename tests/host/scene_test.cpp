// The scene side of `hwsim render`: the shipped scenes, the built-in meshes
// against their formulas (counts, Euler characteristic, normals), the thesis
// triangle of Fig. 4.9, every reader error with its file and line, and OBJ
// files with and without normals. Expected values are worked out here.
#include "host/render/meshes.hpp"
#include "host/render/scene.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace hwsim::render;
namespace fs = std::filesystem;

namespace {

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("scene_test", test); }

void write(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

// Writes `obj` as DIR/FILE and DIR/scene.toml, one object loading it with
// the TOML lines `before` and `after` its obj line; returns the scene's path.
fs::path obj_scene(const fs::path& dir, const std::string& file, const std::string& obj, const std::string& before = "",
                   const std::string& after = "") {
  write(dir / file, obj);
  write(dir / "scene.toml", "[[object]]\n" + before + "obj = \"" + file + "\"\n" + after);
  return dir / "scene.toml";
}

// The SceneError `text` raises, parsed as file "t.toml".
SceneError error_of(const std::string& text) {
  try {
    parse_scene(text, "t.toml");
  } catch (const SceneError& e) {
    return e;
  }
  FAIL("no SceneError for:\n" << text);
  return SceneError("", 0, "");
}

// The SceneError loading the scene file `path` raises.
SceneError load_error_of(const fs::path& path) {
  try {
    load_scene(path.string());
  } catch (const SceneError& e) {
    return e;
  }
  FAIL("no SceneError loading " << path.string());
  return SceneError("", 0, "");
}

// V − E + F, counting each undirected edge once.
long euler_characteristic(const Mesh& m) {
  std::set<std::pair<unsigned, unsigned>> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  return long(m.positions.size()) - long(edges.size()) + long(m.triangles.size());
}

// Every directed edge once and its reverse once: closed, consistently wound.
bool closed_and_oriented(const Mesh& m) {
  std::map<std::pair<unsigned, unsigned>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : directed) {
    auto rev = directed.find({e.second, e.first});
    if (n != 1 || rev == directed.end() || rev->second != 1) return false;
  }
  return true;
}

void check_unit_normals(const Mesh& m) {
  REQUIRE(m.normals.size() == m.positions.size());
  for (const auto& n : m.normals) REQUIRE(std::abs(glm::length(n) - 1) < 1e-12);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) REQUIRE(t[k] < m.positions.size());
}

// Non-degenerate triangles whose winding disagrees with their vertex normals.
int misoriented(const Mesh& m) {
  int bad = 0;
  for (const auto& t : m.triangles) {
    const dvec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    const dvec3 g = glm::cross(b - a, c - a);
    if (glm::length(g) < 1e-12) continue;
    if (glm::dot(g, m.normals[t[0]] + m.normals[t[1]] + m.normals[t[2]]) <= 0) ++bad;
  }
  return bad;
}

dvec3 apply(const glm::dmat4& m, dvec3 p) { return dvec3(m * glm::dvec4(p, 1)); }

bool near(dvec3 a, dvec3 b, double eps = 1e-12) { return glm::length(a - b) < eps; }

} // namespace

// ---------------------------------------------------------------- shipped

TEST_CASE("the shipped scenes are the five the renderer documents") {
  CHECK(shipped_scenes() ==
        std::vector<std::string>{"default", "spheres", "teapot", "thesis-triangle", "thesis-triangle-n50"});
}

TEST_CASE("every shipped scene loads with valid meshes, materials and lights") {
  for (const auto& name : shipped_scenes()) {
    CAPTURE(name);
    const Scene s = load_scene(name);
    CHECK(s.name == name);
    CHECK(s.file == "builtin:scenes/" + name + ".toml");
    CHECK_FALSE(s.description.empty());
    CHECK_FALSE(s.objects.empty());
    CHECK_FALSE(s.lights.empty());
    CHECK(s.camera.width <= 4096);
    CHECK(s.camera.height <= 4096);
    for (const auto& o : s.objects) {
      CAPTURE(o.name);
      CHECK(o.material >= 0);
      CHECK(o.material < int(s.materials.size()));
      CHECK_FALSE(o.mesh.triangles.empty());
      check_unit_normals(o.mesh);
    }
    // The thesis's angular schemes assume directional lights; only the
    // thesis triangle keeps its point light.
    for (const auto& l : s.lights) CHECK(l.kind == (name.starts_with("thesis-triangle") ? "point" : "directional"));
  }
}

TEST_CASE("the default scene is 640 by 480 with curved objects of several materials") {
  const Scene s = load_scene("default");
  CHECK(s.camera.kind == "perspective");
  CHECK(s.camera.width == 640);
  CHECK(s.camera.height == 480);
  std::set<int> materials;
  for (const auto& o : s.objects) materials.insert(o.material);
  CHECK(materials.size() >= 4);
  CHECK(s.lights.size() >= 1);
  CHECK(s.lights.size() <= 2);
}

TEST_CASE("the spheres scene has exponents from 5 to 200") {
  const Scene s = load_scene("spheres");
  std::vector<double> n;
  for (const auto& o : s.objects) n.push_back(s.materials[std::size_t(o.material)].n);
  CHECK(n == std::vector<double>{5, 10, 20, 50, 100, 200});
}

TEST_CASE("shipped scenes load from any working directory") {
  const fs::path dir = out_dir("cwd");
  const fs::path old = fs::current_path();
  fs::current_path(dir);
  CHECK_NOTHROW(load_scene("teapot"));
  fs::current_path(old);
}

TEST_CASE("an unknown scene name lists the shipped scenes") {
  try {
    load_scene("teapots");
    FAIL("no error");
  } catch (const SceneError& e) {
    const std::string what = e.what();
    CHECK(what.find("unknown scene 'teapots'") != std::string::npos);
    for (const auto& n : shipped_scenes()) CHECK(what.find(n) != std::string::npos);
  }
}

// ---------------------------------------------------------------- thesis

TEST_CASE("the thesis triangle has Fig. 4.9's screen coordinates and normalised normals") {
  const Scene s = load_scene("thesis-triangle");
  CHECK(s.camera.kind == "screen");
  CHECK(s.camera.width == 400);
  CHECK(s.camera.height == 200);
  CHECK(s.camera.view_dir == dvec3(0, 0, 1));
  REQUIRE(s.objects.size() == 1);
  const Object& o = s.objects[0];
  CHECK(o.model == glm::dmat4(1.0));
  REQUIRE(o.mesh.positions.size() == 3);
  // Pixel (x, y) of the image is the figure's point (x, y).
  CHECK(o.mesh.positions[0] == dvec3(200, 30, 20));
  CHECK(o.mesh.positions[1] == dvec3(100, 160, 70));
  CHECK(o.mesh.positions[2] == dvec3(300, 140, 40));
  // |A| = √(0.01 + 0.0144 + 0.49), |B| = √(0.0169 + 0.0009 + 0.64), |C| = √(0.0144 + 0.0196 + 0.4489).
  CHECK(near(o.mesh.normals[0], dvec3(0.1, 0.12, 0.7) / std::sqrt(0.5144)));
  CHECK(near(o.mesh.normals[1], dvec3(-0.13, 0.03, 0.8) / std::sqrt(0.6578)));
  CHECK(near(o.mesh.normals[2], dvec3(0.12, 0.14, 0.67) / std::sqrt(0.4829)));
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].kind == "point");
  CHECK(s.lights[0].position == dvec3(200, 140, 200));
  const Material& m = s.materials[std::size_t(o.material)];
  CHECK(m.n == 100);
  CHECK(m.ka == 0); // calcColor has no ambient term
  CHECK(load_scene("thesis-triangle-n50").materials[0].n == 50);
  CHECK(load_scene("thesis-triangle-n50").objects[0].mesh.positions == o.mesh.positions);
}

// ---------------------------------------------------------------- meshes

TEST_CASE("sphere normals are the normalised positions and the mesh is a closed sphere") {
  for (auto [segments, rings] : {std::pair{3, 2}, {8, 5}, {32, 16}, {17, 9}}) {
    CAPTURE(segments);
    CAPTURE(rings);
    const Mesh m = make_sphere(2.5, segments, rings);
    check_unit_normals(m);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      CHECK(glm::length(m.normals[i] - glm::normalize(m.positions[i])) < 1e-12);
      CHECK(std::abs(glm::length(m.positions[i]) - 2.5) < 1e-12);
    }
    // Two poles and rings − 1 circles; a fan at each pole and two triangles
    // per quad between circles: 2s + 2s(r − 2).
    CHECK(m.positions.size() == std::size_t(2 + segments * (rings - 1)));
    CHECK(m.triangles.size() == std::size_t(2 * segments * (rings - 1)));
    CHECK(euler_characteristic(m) == 2);
    CHECK(closed_and_oriented(m));
    CHECK(misoriented(m) == 0);
  }
}

TEST_CASE("a torus is closed with Euler characteristic 0 and normals off its core circle") {
  for (auto [segments, sides] : {std::pair{3, 3}, {48, 24}, {10, 7}}) {
    CAPTURE(segments);
    CAPTURE(sides);
    const double R = 2, r = 0.5;
    const Mesh m = make_torus(R, r, segments, sides);
    check_unit_normals(m);
    CHECK(m.positions.size() == std::size_t(segments * sides));
    CHECK(m.triangles.size() == std::size_t(2 * segments * sides));
    CHECK(euler_characteristic(m) == 0);
    CHECK(closed_and_oriented(m));
    CHECK(misoriented(m) == 0);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      const dvec3 p = m.positions[i];
      // The nearest point of the core circle (radius R in the xz-plane).
      const dvec3 core = R * glm::normalize(dvec3(p.x, 0, p.z));
      CHECK(std::abs(glm::length(p - core) - r) < 1e-12);
      CHECK(glm::length(m.normals[i] - (p - core) / r) < 1e-12);
    }
  }
}

TEST_CASE("a plane is a subdivided square facing +y") {
  const Mesh m = make_plane(4, 3);
  check_unit_normals(m);
  CHECK(m.positions.size() == 16u);    // (3 + 1)²
  CHECK(m.triangles.size() == 18u);    // 2·3²
  CHECK(euler_characteristic(m) == 1); // a disc
  CHECK(misoriented(m) == 0);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    CHECK(m.normals[i] == dvec3(0, 1, 0));
    CHECK(m.positions[i].y == 0);
    CHECK(std::abs(m.positions[i].x) <= 2);
    CHECK(std::abs(m.positions[i].z) <= 2);
  }
}

TEST_CASE("the teapot has 32 patches of tessellation squared by two triangles, normals outward") {
  for (int t : {1, 2, 5, 8}) {
    CAPTURE(t);
    const Mesh m = make_teapot(t);
    CHECK(m.triangles.size() == std::size_t(32 * t * t * 2));
    CHECK(m.positions.size() == std::size_t(32 * (t + 1) * (t + 1)));
    check_unit_normals(m);
    // Coarser cuts of the handle and spout have facets that turn away from
    // their corner normals; from 4 on every facet agrees.
    if (t >= 4) CHECK(misoriented(m) == 0);
    double lo = 1e9, hi = -1e9;
    dvec3 centre(0);
    for (const auto& p : m.positions) lo = std::min(lo, p.y), hi = std::max(hi, p.y), centre += p;
    centre /= double(m.positions.size());
    CHECK(lo == doctest::Approx(0).epsilon(1e-12));
    CHECK(hi == doctest::Approx(3.15).epsilon(1e-12));
    // Outward on average: the normals lean away from the centre of mass.
    double outward = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i)
      outward += glm::dot(m.normals[i], glm::normalize(m.positions[i] - centre));
    CHECK(outward / double(m.positions.size()) > 0.3);
  }
}

TEST_CASE("the teapot's lid knob and bottom poles get the vertical limit normal") {
  const Mesh m = make_teapot(4);
  int top = 0, bottom = 0;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    if (near(m.positions[i], {0, 3.15, 0})) {
      ++top;
      CHECK(near(m.normals[i], {0, 1, 0}, 1e-9));
    }
    if (near(m.positions[i], {0, 0, 0})) {
      ++bottom;
      CHECK(near(m.normals[i], {0, -1, 0}, 1e-9));
    }
  }
  CHECK(top == 4 * 5);    // four lid patches, a collapsed row of t + 1 vertices each
  CHECK(bottom == 4 * 5); // likewise the four bottom patches
}

TEST_CASE("the teapot's control points are mirror-symmetric in the published y") {
  std::set<std::tuple<long, long, long>> points;
  auto key = [](double x, double y, double z) {
    return std::tuple{std::lround(x * 1e4), std::lround(y * 1e4), std::lround(z * 1e4)};
  };
  for (const auto& p : detail::teapot_points) points.insert(key(p[0], p[1], p[2]));
  for (const auto& p : detail::teapot_points) CHECK(points.count(key(p[0], -p[1], p[2])) == 1);
  for (const auto& patch : detail::teapot_patches)
    for (int i : patch) CHECK((i >= 1 && i <= 306));
}

TEST_CASE("a triangle keeps its vertices and normalises its normals") {
  const Mesh m = make_triangle({dvec3(0, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0)},
                               {dvec3(0, 0, 2), dvec3(3, 0, 4), dvec3(0, 0.5, 0)});
  CHECK(m.triangles.size() == 1u);
  CHECK(m.positions[1] == dvec3(1, 0, 0));
  CHECK(near(m.normals[0], {0, 0, 1}));
  CHECK(near(m.normals[1], {0.6, 0, 0.8}));
  CHECK(near(m.normals[2], {0, 1, 0}));
  CHECK_THROWS_AS(make_triangle({dvec3(0), dvec3(1), dvec3(2)}, {dvec3(0), dvec3(1), dvec3(1)}), std::invalid_argument);
}

TEST_CASE("mesh builders reject parameters that make no mesh") {
  CHECK_THROWS_AS(make_sphere(0, 8, 4), std::invalid_argument);
  CHECK_THROWS_AS(make_sphere(1, 2, 4), std::invalid_argument);
  CHECK_THROWS_AS(make_sphere(1, 8, 1), std::invalid_argument);
  CHECK_THROWS_AS(make_torus(1, 1, 8, 8), std::invalid_argument);
  CHECK_THROWS_AS(make_torus(1, 0.5, 2, 8), std::invalid_argument);
  CHECK_THROWS_AS(make_plane(1, 0), std::invalid_argument);
  CHECK_THROWS_AS(make_teapot(0), std::invalid_argument);
}

// ---------------------------------------------------------------- format

namespace {
const char* minimal = R"(
[[object]]
mesh = "sphere"
)";
}

TEST_CASE("a minimal scene takes the documented defaults") {
  const Scene s = parse_scene(minimal, "scenes/minimal.toml");
  CHECK(s.name == "minimal");
  CHECK(s.camera.kind == "perspective");
  CHECK(s.camera.width == 640);
  CHECK(s.camera.height == 480);
  CHECK(s.lights.empty());
  REQUIRE(s.materials.size() == 1);
  CHECK(s.materials[0].name == "default");
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].name == "sphere 1");
  CHECK(s.objects[0].mesh.triangles.size() == std::size_t(2 * 32 * 15));
}

TEST_CASE("transforms scale, then rotate about x, y and z in turn, then translate") {
  const Scene s = parse_scene(R"(
[[object]]
mesh = "sphere"
scale = 2
rotate = [90, 0, 0]
translate = [1, 2, 3]

[[object]]
mesh = "sphere"
rotate = [90, 90, 0]

[[object]]
mesh = "sphere"
scale = [1, 2, 3]
)",
                              "t.toml");
  // (0, 1, 0) → ×2 → (0, 2, 0) → 90° about x → (0, 0, 2) → + (1, 2, 3).
  CHECK(near(apply(s.objects[0].model, {0, 1, 0}), {1, 2, 5}));
  // x first: (0, 1, 0) → (0, 0, 1); then y: (0, 0, 1) → (1, 0, 0).
  CHECK(near(apply(s.objects[1].model, {0, 1, 0}), {1, 0, 0}));
  CHECK(near(apply(s.objects[2].model, {1, 1, 1}), {1, 2, 3}));
}

TEST_CASE("directions are normalised and materials are found by name") {
  const Scene s = parse_scene(R"(
ambient_light = [0.1, 0.2, 0.3]
[camera]
kind = "screen"
width = 4096
height = 1
view_dir = [0, 0, 5]
[[light]]
kind = "directional"
direction = [3, 0, 4]
[[material]]
name = "a"
[[material]]
name = "b"
n = 7
[[object]]
mesh = "plane"
material = "b"
[[object]]
mesh = "plane"
)",
                              "t.toml");
  CHECK(s.camera.width == 4096);
  CHECK(s.camera.view_dir == dvec3(0, 0, 1));
  CHECK(near(s.lights[0].direction, {0.6, 0, 0.8}));
  CHECK(s.ambient_light == dvec3(0.1, 0.2, 0.3));
  CHECK(s.objects[0].material == 1);
  CHECK(s.objects[1].material == 0); // the first, when none is named
  CHECK(s.materials[1].n == 7);
}

// ---------------------------------------------------------------- errors

TEST_CASE("an unknown key is an error naming its line and the likely key") {
  const SceneError e = error_of("[camera]\nkind = \"perspective\"\nfvo = 40\n");
  CHECK(e.file == "t.toml");
  CHECK(e.line == 3);
  CHECK(std::string(e.what()) == "t.toml:3: unknown key 'fvo' in [camera] (did you mean 'fov'?)");
}

TEST_CASE("an undefined material is an error on the line that names it") {
  const SceneError e =
      error_of("[[material]]\nname = \"silver\"\n\n[[object]]\nmesh = \"torus\"\nmaterial = \"gold\"\n");
  CHECK(std::string(e.what()) == "t.toml:6: material 'gold' is not defined");
}

TEST_CASE("a screen wider than 12-bit addresses reach is an error") {
  const SceneError e = error_of("[camera]\nkind = \"screen\"\nwidth = 5000\n[[object]]\nmesh = \"plane\"\n");
  CHECK(std::string(e.what()) == "t.toml:3: width 5000 exceeds the 12-bit screen address limit (4096)");
  CHECK(error_of("[camera]\nheight = 4097\n[[object]]\nmesh = \"plane\"\n").line == 2);
}

TEST_CASE("each reader error names the file and the right line") {
  struct Case {
    const char* text;
    int line;
    const char* says;
  };
  const Case cases[] = {
      {"[camera]\nfov = 40\nfov = 50\n", 3, "syntax error"},
      {"[camera]\nkind = \"orthographic\"\n", 2, "camera kind must be"},
      {"[camera]\nkind = \"screen\"\nfov = 40\n", 3, "key 'fov' does not apply to a screen camera"},
      {"[camera]\nfov = \"wide\"\n", 2, "'fov' must be a number, not a string"},
      {"[camera]\nfov = 0\n", 2, "'fov' must be greater than 0"},
      {"[camera]\nwidth = 640.5\n", 2, "'width' must be an integer"},
      {"[camera]\nposition = [0, 0]\n", 2, "'position' must be an array of three numbers"},
      {"[camera]\nposition = [0, 0, 0]\ntarget = [0, 0, 0]\n", 1, "camera position and target coincide"},
      {"colour = [1, 1, 1]\n", 1, "unknown key 'colour' at the top level"},
      {"ambient_light = [0.1, -0.2, 0]\n", 1, "must be non-negative"},
      {"background = [0, 0, 2]\n", 1, "'background' components must be in [0, 1]"},
      {"[light]\nkind = \"point\"\n", 1, "write [[light]]"},
      {"\n[[light]]\nkind = \"point\"\n", 2, "a point light needs 'position'"},
      {"[[light]]\nkind = \"directional\"\ndirection = [0, 0, 0]\n", 3, "must not be the zero vector"},
      {"[[light]]\nkind = \"directional\"\ndirection = [0, 0, 1]\nposition = [1, 2, 3]\n", 4,
       "key 'position' does not apply to a directional light"},
      {"[[light]]\nkind = \"spot\"\n", 2, "light kind must be"},
      {"[[material]]\nka = 0.1\n", 1, "a material needs a 'name'"},
      {"[[material]]\nname = \"a\"\n[[material]]\nname = \"a\"\n", 4, "material 'a' is defined twice"},
      {"[[material]]\nname = \"a\"\nn = -1\n", 3, "'n' must be greater than 0"},
      {"[[material]]\nname = \"a\"\ndiffuse = [1, 1, 1.5]\n", 3, "'diffuse' components must be in [0, 1]"},
      {"[[material]]\nname = \"a\"\nshininess = 3\n", 3, "unknown key 'shininess' in [[material]]"},
      {"\n\n[[object]]\nname = \"x\"\n", 3, "exactly one of 'mesh'"},
      {"[[object]]\nmesh = \"spere\"\n", 2, "unknown mesh 'spere' (did you mean 'sphere'?): the built-ins are"},
      {"[[object]]\nmesh = \"sphere\"\nmajor = 2\n", 3, "key 'major' does not apply to a sphere"},
      {"[[object]]\nmesh = \"sphere\"\nradius = 1\nsegmnets = 8\n", 4,
       "unknown key 'segmnets' in [[object]] (did you "
       "mean 'segments'?)"},
      {"[[object]]\nmesh = \"sphere\"\nsegments = 2\n", 3, "'segments' must be in 3 … 1024, not 2"},
      {"[[object]]\nmesh = \"torus\"\nmajor = 1\nminor = 1\n", 4, "torus 'minor' (1) must be less than 'major' (1)"},
      {"[[object]]\nmesh = \"teapot\"\ntessellation = 0\n", 3, "'tessellation' must be in 1 … 64, not 0"},
      {"[[object]]\nmesh = \"plane\"\nscale = 0\n", 3, "'scale' must be positive"},
      {"[[object]]\nmesh = \"plane\"\nscale = [1, -1, 1]\n", 3, "'scale' must be positive"},
      {"\n[[object]]\nmesh = \"triangle\"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n", 2,
       "a triangle needs 'normals'"},
      {"[[object]]\nmesh = \"triangle\"\nvertices = [[0, 0, 0], [1, 0, 0]]\nnormals = []\n", 3,
       "'vertices' must be an array of three [x, y, z]"},
      {"[[object]]\nmesh = \"triangle\"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
       "normals = [[0, 0, 1],\n  [0, 0, 0],\n  [0, 0, 1]]\n",
       5, "a triangle normal must not be zero"},
      {"[[object]]\nobj = \"nowhere.obj\"\n", 2, "OBJ file 'nowhere.obj' cannot be opened: No such file"},
      {"[[object]]\nobj = \"a.obj\"\nmesh = \"plane\"\n", 1, "exactly one of 'mesh'"},
      {"[[object]]\nobj = \"a.obj\"\nradius = 1\n", 3, "key 'radius' does not apply to an OBJ object"},
  };
  for (const Case& c : cases) {
    const std::string text = c.text;
    CAPTURE(text);
    const SceneError e = error_of(text);
    CHECK(e.file == "t.toml");
    CHECK(e.line == c.line);
    CHECK_MESSAGE(e.problem.find(c.says) != std::string::npos, e.problem);
    CHECK(std::string(e.what()) == "t.toml:" + std::to_string(c.line) + ": " + e.problem);
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

TEST_CASE("a scene without objects is an error naming the file") {
  const SceneError e = error_of("[camera]\nfov = 30\n");
  CHECK(e.line == 0);
  CHECK(std::string(e.what()) == "t.toml: the scene has no objects (add an [[object]])");
}

TEST_CASE("errors in a scene file on disk name its path and line") {
  const fs::path dir = out_dir("disk");
  write(dir / "bad.toml", "# a comment\n\n[[object]]\nmesh = \"sphere\"\nmaterial = \"gold\"\n");
  const std::string path = (dir / "bad.toml").string();
  try {
    load_scene(path);
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(std::string(e.what()) == path + ":5: material 'gold' is not defined");
  }
  try {
    load_scene((dir / "missing.toml").string());
    FAIL("no error");
  } catch (const SceneError& e) {
    CHECK(e.file == (dir / "missing.toml").string());
    CHECK(std::string(e.what()).find("cannot be opened: No such file") != std::string::npos);
  }
}

// ---------------------------------------------------------------- OBJ

TEST_CASE("an OBJ file with normals keeps them, relative to the scene file") {
  const fs::path dir = out_dir("obj_normals");
  fs::create_directories(dir / "models");
  // A unit square as one quad (triangulated on load) with a normal per corner.
  const fs::path scene = obj_scene(dir, "models/quad.obj",
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                   "vn 0 0 2\nvn 0 0.6 0.8\n"
                                   "f 1//1 2//1 3//2 4//1\n",
                                   "", "translate = [0, 0, 1]\n");
  const Scene s = load_scene(scene.string());
  REQUIRE(s.objects.size() == 1);
  const Object& o = s.objects[0];
  CHECK(o.name == "quad");
  CHECK(o.mesh.triangles.size() == 2u);
  CHECK(o.mesh.positions.size() == 4u);
  check_unit_normals(o.mesh);
  for (std::size_t i = 0; i < 4; ++i) {
    const dvec3 expect = o.mesh.positions[i] == dvec3(1, 1, 0) ? dvec3(0, 0.6, 0.8) : dvec3(0, 0, 1);
    CHECK(near(o.mesh.normals[i], expect, 1e-7)); // OBJ values are read as float
  }
  CHECK(near(apply(o.model, {0, 0, 0}), {0, 0, 1}));
}

TEST_CASE("an OBJ file without normals gets area-weighted smooth normals") {
  const fs::path dir = out_dir("obj_plain");
  // Two faces sharing the edge v1–v2: 1 2 3 in z = 0, (b − a) × (c − a) =
  // (0, 0, 1); 1 4 2 in y = 0, (0, 0, 2) × (1, 0, 0) = (0, 2, 0).
  const fs::path scene = obj_scene(dir, "tent.obj",
                                   "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 2\n"
                                   "f 1 2 3\nf 1 4 2\n",
                                   "name = \"tent\"\n");
  const Scene s = load_scene(scene.string());
  const Mesh& m = s.objects[0].mesh;
  REQUIRE(m.positions.size() == 4u);
  CHECK(m.triangles.size() == 2u);
  check_unit_normals(m);
  CHECK(misoriented(m) == 0);
  for (std::size_t i = 0; i < 4; ++i) {
    const dvec3 p = m.positions[i];
    CAPTURE(p.x);
    CAPTURE(p.y);
    CAPTURE(p.z);
    // Shared corners: (0, 0, 1) + (0, 2, 0) — an unweighted mean would give (0, 1, 1)/√2.
    if (p == dvec3(0, 0, 0) || p == dvec3(1, 0, 0)) CHECK(near(m.normals[i], dvec3(0, 2, 1) / std::sqrt(5.0)));
    if (p == dvec3(0, 1, 0)) CHECK(near(m.normals[i], {0, 0, 1}));
    if (p == dvec3(0, 0, 2)) CHECK(near(m.normals[i], {0, 1, 0}));
  }
}

TEST_CASE("a broken OBJ file is an error on the scene line that names it") {
  const fs::path dir = out_dir("obj_broken");
  const SceneError e = load_error_of(obj_scene(dir, "empty.obj", "v 0 0 0\nv 1 0 0\n", "name = \"x\"\n"));
  CHECK(e.line == 3);
  CHECK(e.problem.find("has no faces") != std::string::npos);
}

TEST_CASE("OBJ faces of no area are left out, so a repeated pole without a normal loads") {
  // A cone as a UV sphere's top would be written: the pole repeated once
  // per segment (vertices 1–4), a ring of four below (5–8), a quad per
  // segment. Whichever diagonal splits a quad, one half has two corners at
  // the pole and no area; the other is the segment's face: four in all.
  const fs::path dir = out_dir("obj_pole");
  std::string obj;
  for (int j = 0; j < 4; ++j) obj += "v 0 1 0\n";
  obj += "v 1 0 0\nv 0 0 -1\nv -1 0 0\nv 0 0 1\n";
  for (int j = 0; j < 4; ++j) obj += fmt::format("f {} {} {} {}\n", 1 + j, 1 + (j + 1) % 4, 5 + (j + 1) % 4, 5 + j);
  const Mesh m = load_scene(obj_scene(dir, "cone.obj", obj).string()).objects.at(0).mesh;
  CHECK(m.triangles.size() == 4u);
  check_unit_normals(m);
  // Only degenerate faces: nothing to draw.
  const SceneError e = load_error_of(obj_scene(dir, "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"));
  CHECK(e.line == 2);
  CHECK(e.problem.find("has no faces with an area") != std::string::npos);
}

TEST_CASE("an OBJ face with an index past the vertices is an error on its line, not a face dropped") {
  // tinyobjloader's triangulation dropped such a face and only warned; a
  // scene that silently lost faces would render holes. A missing .mtl
  // (materials are ignored) is no error.
  const fs::path dir = out_dir("obj_index");
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\n";
  const struct {
    std::string file, faces;
  } bad[] = {{"quad.obj", "f 1 3 4 5\n"}, {"tri.obj", "f 1 2 9\n"}, {"neg.obj", "f -1 -2 -7\n"}};
  for (const auto& b : bad) {
    CAPTURE(b.file);
    const SceneError e = load_error_of(obj_scene(dir, b.file, square + b.faces));
    CHECK(e.file == (dir / b.file).string());
    CHECK(e.line == 6);
    CHECK(e.problem == "a corner's vertex index is out of range (the file has 4 vertices)");
  }
  const fs::path scene = obj_scene(dir, "mtl.obj", "mtllib none.mtl\nusemtl gold\n" + square);
  CHECK(load_scene(scene.string()).objects.at(0).mesh.triangles.size() == 1u);
}

TEST_CASE("the examples in scenes/FORMAT.md load") {
  std::ifstream doc(fs::path(HWSIM_SOURCE_DIR) / "scenes" / "FORMAT.md");
  REQUIRE(doc);
  std::vector<std::string> examples;
  std::string line, block;
  bool in = false;
  while (std::getline(doc, line)) {
    if (line == "```toml") in = true, block.clear();
    else if (in && line == "```") in = false, examples.push_back(block);
    else if (in) block += line + "\n";
  }
  REQUIRE(examples.size() == 2);
  const fs::path dir = out_dir("format_examples");
  fs::create_directories(dir / "models");
  write(dir / "models" / "bunny.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  for (std::size_t i = 0; i < examples.size(); ++i) {
    CAPTURE(i);
    write(dir / "example.toml", examples[i]);
    CHECK_NOTHROW(load_scene((dir / "example.toml").string()));
  }
}
