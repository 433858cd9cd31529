// The scene reader: TOML (scenes/FORMAT.md) → Scene. Every key is checked,
// so a typo is an error naming its line rather than a default silently used.
#include "host/render/scene.hpp"

#include "host/io/input.hpp"
#include "host/render/meshes.hpp"
#include "host/render/raster.hpp"
#include "host/render/toml_limits.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

namespace hwsim::render {

namespace {

std::string located(const std::string& file, int line, const std::string& problem) {
  if (file.empty()) return problem;
  return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + problem;
}

// What a message quotes of the scene's text: a key or a name of a megabyte
// would make a message of one.
std::string clip(std::string_view text, std::size_t max = 64) {
  std::size_t chars = 0, end = 0;
  for (; end < text.size(); ++end)
    if ((static_cast<unsigned char>(text[end]) & 0xC0) != 0x80 && chars++ == max) break;
  return end == text.size() ? std::string(text) : std::string(text.substr(0, end)) + "…";
}

// Optimal-string-alignment distance, for "did you mean" hints.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

using Keys = std::vector<std::string_view>;

std::string hint(std::string_view word, const Keys& candidates) {
  std::string_view best;
  std::size_t best_d = 3; // suggest only within two edits
  for (auto c : candidates) {
    // The distance is at least the difference in length: no table needed.
    if (word.size() > c.size() + 2 || c.size() > word.size() + 2) continue;
    if (const auto d = edit_distance(word, c); d < best_d) best = c, best_d = d;
  }
  return best.empty() ? std::string() : " (did you mean '" + std::string(best) + "'?)";
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
  case toml::node_type::table: return "a table";
  case toml::node_type::array: return "an array";
  case toml::node_type::string: return "a string";
  case toml::node_type::integer: return "an integer";
  case toml::node_type::floating_point: return "a float";
  case toml::node_type::boolean: return "a boolean";
  default: return "a date or time";
  }
}

std::string fmt_num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// Reads one scene; `file` names it in messages, `base` resolves OBJ paths.
class Reader {
public:
  Reader(std::string file, std::filesystem::path base) : file_(std::move(file)), base_(std::move(base)) {}

  Scene read(std::string_view text);

private:
  std::string file_;
  std::filesystem::path base_;

  [[noreturn]] void fail(int line, const std::string& problem) const { throw SceneError(file_, line, problem); }
  [[noreturn]] void fail(const toml::node& n, const std::string& problem) const {
    fail(int(n.source().begin.line), problem);
  }

  // Unknown keys are errors; `elsewhere` are keys valid in the same table for
  // another kind (a screen camera's fov), reported as not applying.
  void check_keys(const toml::table& t, const std::string& where, const Keys& allowed, const Keys& elsewhere = {},
                  const std::string& kind = {}) const {
    for (auto&& [k, v] : t) {
      (void)v;
      const std::string_view key = k.str();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const int line = int(k.source().begin.line);
      if (std::find(elsewhere.begin(), elsewhere.end(), key) != elsewhere.end())
        fail(line, "key '" + std::string(key) + "' does not apply to " + kind);
      fail(line, "unknown key '" + clip(key) + "' " + where + hint(key, allowed));
    }
  }

  double number(const toml::node& n, const std::string& key) const {
    if (!n.is_number()) fail(n, "'" + key + "' must be a number, not " + type_name(n));
    const double x = n.value<double>().value_or(0);
    if (!std::isfinite(x)) fail(n, "'" + key + "' must be finite");
    return x;
  }

  // A number with lower bound lo (strict if `open`) and optional upper bound.
  double number(const toml::table& t, const std::string& key, double def, double lo, bool open,
                double hi = INFINITY) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    const double x = number(*n, key);
    if (open ? !(x > lo) : !(x >= lo))
      fail(*n, "'" + key + "' must be " + (open ? "greater than " : "at least ") + fmt_num(lo) + ", not " + fmt_num(x));
    if (x > hi) fail(*n, "'" + key + "' must be at most " + fmt_num(hi) + ", not " + fmt_num(x));
    return x;
  }

  int integer(const toml::table& t, const std::string& key, int def, int lo, int hi) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (!n->is_integer()) fail(*n, "'" + key + "' must be an integer, not " + type_name(*n));
    const int64_t x = n->as_integer()->get();
    if (x < lo || x > hi)
      fail(*n, "'" + key + "' must be in " + std::to_string(lo) + " … " + std::to_string(hi) + ", not " +
                   std::to_string(x));
    return int(x);
  }

  std::string str(const toml::table& t, const std::string& key, const std::string& def) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (!n->is_string()) fail(*n, "'" + key + "' must be a string, not " + type_name(*n));
    return std::string(n->as_string()->get());
  }

  dvec3 vec3(const toml::node& n, const std::string& key) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(n, "'" + key + "' must be an array of three numbers");
    dvec3 v;
    for (int i = 0; i < 3; ++i) v[i] = number(*a->get(std::size_t(i)), key);
    return v;
  }

  std::optional<dvec3> vec3(const toml::table& t, const std::string& key) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    return vec3(*n, key);
  }

  dvec3 vec3(const toml::table& t, const std::string& key, dvec3 def) const { return vec3(t, key).value_or(def); }

  dvec3 direction(const toml::table& t, const std::string& key, dvec3 def) const {
    const dvec3 v = vec3(t, key, def);
    if (glm::length(v) < 1e-12) fail(*t.get(key), "'" + key + "' must not be the zero vector");
    return glm::normalize(v);
  }

  // A colour: three components in [0, hi].
  dvec3 colour(const toml::table& t, const std::string& key, dvec3 def, double hi) const {
    const dvec3 c = vec3(t, key, def);
    for (int i = 0; i < 3; ++i)
      if (c[i] < 0 || c[i] > hi)
        fail(*t.get(key), "'" + key + "' components must be " +
                              (std::isinf(hi) ? "non-negative" : "in [0, " + fmt_num(hi) + "]") + ", not " +
                              fmt_num(c[i]));
    return c;
  }

  // Screen addresses are 12 bits wide in the thesis's hardware: a screen
  // camera's image is up to 4096 pixels a side, a perspective one's up to
  // 4095 (its clip edge x = width is itself an address).
  int screen_size(const toml::table& t, const std::string& key, int def, bool perspective) const {
    const toml::node* n = t.get(key);
    if (!n) return def;
    if (!n->is_integer()) fail(*n, "'" + key + "' must be an integer, not " + type_name(*n));
    const int64_t x = n->as_integer()->get();
    if (x < 1) fail(*n, key + " must be at least 1, not " + std::to_string(x));
    const int max_screen = perspective ? kMaxScreenAddress : kMaxScreenAddress + 1;
    if (x > max_screen)
      fail(*n, key + " " + std::to_string(x) + " exceeds the 12-bit screen address limit (" +
                   std::to_string(max_screen) + (perspective ? " for a perspective camera" : "") + ")");
    return int(x);
  }

  // An array of tables ([[light]]); a lone [light] table is a likely slip.
  std::vector<const toml::table*> tables(const toml::table& root, const std::string& key) const {
    std::vector<const toml::table*> out;
    const toml::node* n = root.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(*n, "'" + key + "' must be an array of tables: write [[" + key + "]]");
    for (const toml::node& e : *a) {
      if (!e.is_table()) fail(e, "each '" + key + "' must be a table ([[" + key + "]])");
      out.push_back(e.as_table());
    }
    return out;
  }

  Camera camera(const toml::table& t) const;
  Light light(const toml::table& t) const;
  Material material(const toml::table& t) const;
  Object object(const toml::table& t, const std::vector<Material>& materials, std::size_t index);
  Mesh builtin_mesh(const toml::table& t, const std::string& kind) const;
  glm::dmat4 transform(const toml::table& t) const;
  ObjMesh obj_mesh(const toml::table& t, std::string& shown) const;
  void check_normals(const toml::table& t, const Object& o, const std::string& obj,
                     const std::vector<int>& obj_lines) const;

  std::size_t triangles_ = 0; // so far, against kMaxTriangles
};

Camera Reader::camera(const toml::table& t) const {
  Camera c;
  c.kind = str(t, "kind", c.kind);
  if (c.kind == "perspective") {
    check_keys(t, "in [camera]", {"kind", "width", "height", "position", "target", "up", "fov"}, {"view_dir"},
               "a perspective camera");
    c.position = vec3(t, "position", c.position);
    c.target = vec3(t, "target", c.target);
    c.up = direction(t, "up", c.up);
    c.fov_deg = number(t, "fov", c.fov_deg, 0, true, 179);
    const dvec3 forward = c.target - c.position;
    if (glm::length(forward) < 1e-12) fail(t, "camera position and target coincide");
    if (glm::length(glm::cross(glm::normalize(forward), c.up)) < 1e-9)
      fail(t, "camera 'up' is parallel to the view direction");
  } else if (c.kind == "screen") {
    check_keys(t, "in [camera]", {"kind", "width", "height", "view_dir"}, {"position", "target", "up", "fov"},
               "a screen camera");
    c.view_dir = direction(t, "view_dir", c.view_dir);
  } else {
    fail(*t.get("kind"), "camera kind must be \"perspective\" or \"screen\", not \"" + clip(c.kind) + "\"");
  }
  c.width = screen_size(t, "width", c.width, c.kind == "perspective");
  c.height = screen_size(t, "height", c.height, c.kind == "perspective");
  return c;
}

Light Reader::light(const toml::table& t) const {
  Light l;
  l.kind = str(t, "kind", l.kind);
  if (l.kind == "directional") {
    check_keys(t, "in [[light]]", {"kind", "direction", "colour"}, {"position"}, "a directional light");
    if (!t.get("direction")) fail(t, "a directional light needs 'direction' (toward the light)");
    l.direction = direction(t, "direction", l.direction);
  } else if (l.kind == "point") {
    check_keys(t, "in [[light]]", {"kind", "position", "colour"}, {"direction"}, "a point light");
    if (!t.get("position")) fail(t, "a point light needs 'position'");
    l.position = *vec3(t, "position");
  } else {
    fail(*t.get("kind"), "light kind must be \"directional\" or \"point\", not \"" + clip(l.kind) + "\"");
  }
  l.colour = colour(t, "colour", l.colour, INFINITY);
  l.line = int(t.source().begin.line);
  return l;
}

Material Reader::material(const toml::table& t) const {
  check_keys(t, "in [[material]]", {"name", "ka", "kd", "ks", "n", "ambient", "diffuse", "specular"});
  Material m;
  if (!t.get("name")) fail(t, "a material needs a 'name'");
  m.name = str(t, "name", "");
  if (m.name.empty()) fail(*t.get("name"), "a material name must not be empty");
  m.ka = number(t, "ka", m.ka, 0, false);
  m.kd = number(t, "kd", m.kd, 0, false);
  m.ks = number(t, "ks", m.ks, 0, false);
  m.n = number(t, "n", m.n, 0, true);
  m.ambient = colour(t, "ambient", m.ambient, 1);
  m.diffuse = colour(t, "diffuse", m.diffuse, 1);
  m.specular = colour(t, "specular", m.specular, 1);
  m.line = int(t.source().begin.line);
  return m;
}

glm::dmat4 Reader::transform(const toml::table& t) const {
  const dvec3 translate = vec3(t, "translate", dvec3(0));
  const dvec3 rotate = vec3(t, "rotate", dvec3(0));
  dvec3 scale(1);
  if (const toml::node* n = t.get("scale")) {
    scale = n->is_number() ? dvec3(number(*n, "scale")) : vec3(*n, "scale");
    if (!(scale.x > 0 && scale.y > 0 && scale.z > 0)) fail(*n, "'scale' must be positive");
  }
  // Scale, then rotate about x, y and z in that order, then translate.
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
  m = glm::rotate(m, glm::radians(rotate.z), dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotate.y), dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotate.x), dvec3(1, 0, 0));
  return glm::scale(m, scale);
}

Mesh Reader::builtin_mesh(const toml::table& t, const std::string& kind) const {
  try {
    if (kind == "sphere")
      return make_sphere(number(t, "radius", 1, 0, true), integer(t, "segments", 32, 3, 1024),
                         integer(t, "rings", 16, 2, 1024));
    if (kind == "torus") {
      const double major = number(t, "major", 1, 0, true);
      const double minor = number(t, "minor", 0.35, 0, true);
      if (minor >= major) fail(*(t.get("minor") ? t.get("minor") : t.get("major")),
                               "torus 'minor' (" + fmt_num(minor) + ") must be less than 'major' (" + fmt_num(major) + ")");
      return make_torus(major, minor, integer(t, "segments", 48, 3, 1024), integer(t, "sides", 24, 3, 1024));
    }
    if (kind == "plane") return make_plane(number(t, "size", 2, 0, true), integer(t, "subdivisions", 1, 1, 1024));
    if (kind == "teapot") return make_teapot(integer(t, "tessellation", 8, 1, 64));
    // triangle
    std::array<dvec3, 3> v, n;
    for (const char* key : {"vertices", "normals"}) {
      const toml::node* node = t.get(key);
      if (!node) fail(t, std::string("a triangle needs '") + key + "' (three [x, y, z])");
      const toml::array* a = node->as_array();
      if (!a || a->size() != 3) fail(*node, std::string("'") + key + "' must be an array of three [x, y, z]");
      for (std::size_t i = 0; i < 3; ++i) (key[0] == 'v' ? v : n)[i] = vec3(*a->get(i), key);
    }
    for (std::size_t i = 0; i < 3; ++i)
      if (glm::length(n[i]) < 1e-12) fail(*t.get("normals")->as_array()->get(i), "a triangle normal must not be zero");
    return make_triangle(v, n);
  } catch (const std::invalid_argument& e) {
    fail(t, e.what()); // the loader checks first; this is a backstop
  }
}

// An OBJ file, read whole (up to the limit), its mesh by read_obj; a
// problem on one of its lines names that line of it.
ObjMesh Reader::obj_mesh(const toml::table& t, std::string& shown) const {
  const toml::node& node = *t.get("obj");
  const std::string name = str(t, "obj", "");
  const std::filesystem::path path = base_ / name; // an absolute name replaces base_
  shown = path.lexically_normal().string();
  std::string text;
  try {
    text = host::io::read_input(path.string(), host::io::kObjLimit, "OBJ file");
  } catch (const host::io::InputFileError& e) {
    fail(node, "OBJ file '" + clip(shown, 200) + "' " + e.problem);
  }
  try {
    return read_obj(text, kMaxTriangles - triangles_);
  } catch (const ObjError& e) {
    if (e.line > 0) throw SceneError(shown, e.line, e.problem);
    fail(node, "OBJ file '" + clip(shown, 200) + "' " + e.problem);
  }
}

// The normals at a triangle's corners, as the renderer takes them to the
// world (the inverse transpose of the model matrix, normalised), must leave
// the origin out of their convex hull: where their interpolation is zero the
// triangle has no direction to shade with, and the hardware's set-up of a
// span between opposite normals is undefined.
void Reader::check_normals(const toml::table& t, const Object& o, const std::string& obj,
                           const std::vector<int>& obj_lines) const {
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(o.model)));
  std::vector<dvec3> world(o.mesh.normals.size());
  const auto at = [&](std::size_t tri) -> SceneError {
    const std::string problem =
        "the normals at the triangle's corners cancel inside it (opposite normals): no direction to shade with there";
    if (!obj_lines.empty()) return SceneError(obj, obj_lines[tri], problem);
    return SceneError(file_, int((t.get("normals") ? t.get("normals") : &static_cast<const toml::node&>(t))->source().begin.line),
                      problem);
  };
  for (std::size_t i = 0; i < world.size(); ++i) {
    const dvec3 n = normal_matrix * o.mesh.normals[i];
    const double m = std::max({std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)});
    if (!(m > 0) || !std::isfinite(m)) fail(t, "the object's transform takes its normals beyond a double's range");
    world[i] = glm::normalize(n / m);
  }
  for (std::size_t k = 0; k < o.mesh.triangles.size(); ++k) {
    const glm::uvec3 tri = o.mesh.triangles[k];
    if (normals_cancel(world[tri[0]], world[tri[1]], world[tri[2]])) throw at(k);
  }
}

Object Reader::object(const toml::table& t, const std::vector<Material>& materials, std::size_t index) {
  const bool has_mesh = t.get("mesh"), has_obj = t.get("obj");
  if (has_mesh == has_obj) fail(t, "an object needs exactly one of 'mesh' (a built-in) and 'obj' (a file)");
  const std::string kind = has_mesh ? str(t, "mesh", "") : "obj";
  // The parameters each kind of mesh takes, besides the common keys.
  static const std::vector<std::pair<std::string, Keys>> kinds = {
      {"sphere", {"radius", "segments", "rings"}},  {"torus", {"major", "minor", "segments", "sides"}},
      {"plane", {"size", "subdivisions"}},          {"teapot", {"tessellation"}},
      {"triangle", {"vertices", "normals"}},        {"obj", {}}};
  auto k = std::find_if(kinds.begin(), kinds.end(), [&](const auto& c) { return c.first == kind; });
  if (k == kinds.end() || (has_mesh && kind == "obj"))
    fail(*t.get("mesh"), "unknown mesh '" + clip(kind) + "'" + hint(kind, {"sphere", "torus", "plane", "teapot", "triangle"}) +
                             ": the built-ins are sphere, torus, plane, teapot and triangle; or use obj = \"file.obj\"");
  Keys allowed = {"name", "mesh", "obj", "material", "translate", "rotate", "scale"};
  allowed.insert(allowed.end(), k->second.begin(), k->second.end());
  Keys elsewhere;
  for (const auto& c : kinds) elsewhere.insert(elsewhere.end(), c.second.begin(), c.second.end());
  check_keys(t, "in [[object]]", allowed, elsewhere, kind == "obj" ? "an OBJ object" : "a " + kind);

  Object o;
  o.name = str(t, "name", kind == "obj" ? std::filesystem::path(str(t, "obj", "")).stem().string()
                                           : kind + " " + std::to_string(index + 1));
  if (const toml::node* n = t.get("material")) {
    const std::string name = str(t, "material", "");
    auto it = std::find_if(materials.begin(), materials.end(), [&](const Material& m) { return m.name == name; });
    if (it == materials.end()) fail(*n, "material '" + clip(name) + "' is not defined");
    o.material = int(it - materials.begin());
  }
  o.model = transform(t);
  std::vector<int> obj_lines;
  std::string obj;
  if (kind == "obj") {
    ObjMesh m = obj_mesh(t, obj);
    o.mesh = std::move(m.mesh);
    obj_lines = std::move(m.lines);
  } else {
    o.mesh = builtin_mesh(t, kind);
  }
  if (o.mesh.triangles.size() > kMaxTriangles - triangles_)
    fail(t, "the scene's meshes hold more than " + std::to_string(kMaxTriangles) + " triangles, the limit");
  triangles_ += o.mesh.triangles.size();
  if (kind == "obj" || kind == "triangle") check_normals(t, o, obj, obj_lines);
  return o;
}

Scene Reader::read(std::string_view text) {
  // Bounded before the parser sees the text: its size, and how deep it nests.
  if (text.size() > host::io::kSceneLimit)
    fail(0, "the scene is larger than " + host::io::size_text(host::io::kSceneLimit) + ", the limit for a scene file");
  if (const auto deep = toml_too_deep(text)) fail(deep->line, deep->problem);
  toml::table root;
  try {
    root = toml::parse(text, file_);
  } catch (const toml::parse_error& e) {
    std::string why(e.description());
    std::replace(why.begin(), why.end(), '\n', ' ');
    fail(int(e.source().begin.line),
         "syntax error at column " + std::to_string(e.source().begin.column) + ": " + clip(why, 200));
  }
  check_keys(root, "at the top level",
             {"name", "description", "ambient_light", "background", "camera", "light", "material", "object"});
  Scene s;
  s.file = file_;
  s.name = str(root, "name", std::filesystem::path(file_).stem().string());
  s.description = str(root, "description", "");
  s.ambient_light = colour(root, "ambient_light", s.ambient_light, INFINITY);
  if (const toml::node* n = root.get("ambient_light")) s.ambient_line = int(n->source().begin.line);
  s.background = colour(root, "background", s.background, 1);
  if (const toml::node* n = root.get("camera")) {
    if (!n->is_table()) fail(*n, "'camera' must be a table: write [camera]");
    s.camera = camera(*n->as_table());
  }
  for (const toml::table* t : tables(root, "light")) s.lights.push_back(light(*t));
  for (const toml::table* t : tables(root, "material")) {
    Material m = material(*t);
    for (const Material& other : s.materials)
      if (other.name == m.name) fail(*t->get("name"), "material '" + clip(m.name) + "' is defined twice");
    s.materials.push_back(std::move(m));
  }
  const auto objects = tables(root, "object");
  if (objects.empty()) fail(0, "the scene has no objects (add an [[object]])");
  // Objects without a material take the first; with none defined, a default.
  if (s.materials.empty()) {
    s.materials.push_back(Material{});
    s.materials.back().name = "default";
  }
  for (std::size_t i = 0; i < objects.size(); ++i) s.objects.push_back(object(*objects[i], s.materials, i));
  return s;
}

} // namespace

SceneError::SceneError(std::string file_, int line_, std::string problem_)
    : std::runtime_error(located(file_, line_, problem_)), file(std::move(file_)), line(line_),
      problem(std::move(problem_)) {}

Scene parse_scene(std::string_view text, const std::string& file) {
  return Reader(file, std::filesystem::path(file).parent_path()).read(text);
}

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> names;
  for (const auto& e : detail::embedded_scenes()) names.emplace_back(e.name);
  std::sort(names.begin(), names.end());
  return names;
}

Scene load_scene(const std::string& name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() >= 5 && name_or_path.ends_with(".toml"));
  if (is_path) {
    std::string text;
    try {
      text = host::io::read_input(name_or_path, host::io::kSceneLimit, "scene file");
    } catch (const host::io::InputFileError& e) {
      throw SceneError(name_or_path, 0, e.problem);
    }
    return parse_scene(text, name_or_path);
  }
  for (const auto& e : detail::embedded_scenes())
    if (name_or_path == e.name) {
      // Shipped scenes name their source as the microprograms do; they use
      // no OBJ files, so the base directory does not matter.
      Scene s = Reader("builtin:scenes/" + name_or_path + ".toml", ".").read(e.text);
      return s;
    }
  std::string list;
  for (const auto& n : shipped_scenes()) list += (list.empty() ? "" : ", ") + n;
  throw SceneError("", 0, "unknown scene '" + clip(name_or_path) + "'; the shipped scenes are " + list +
                              " (or give the path of a .toml file)");
}

} // namespace hwsim::render
