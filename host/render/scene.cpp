// The scene reader: TOML (scenes/FORMAT.md) → Scene. Every key is checked,
// so a typo is an error naming its line rather than a default silently used.
#include "host/render/scene.hpp"

#include "host/io/input.hpp"
#include "host/render/raster.hpp"
#include "host/render/scene_reader.hpp"
#include "host/render/toml_limits.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace hwsim::render {

namespace {

std::string located(const std::string& file, int line, const std::string& problem) {
  if (file.empty()) return problem;
  return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + problem;
}

} // namespace

namespace scene_detail {

namespace {

// Optimal-string-alignment distance, for "did you mean" hints.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

} // namespace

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

} // namespace scene_detail

using host::clip;
using scene_detail::Reader;

// A scene's message quotes what the file holds (a key, a name), which may
// hold a newline; the message stays one line.
SceneError::SceneError(std::string file_, int line_, std::string problem_)
    : std::runtime_error(located(host::printable(file_), line_, host::printable(problem_))), file(std::move(file_)),
      line(line_), problem(host::printable(std::move(problem_))) {}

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
  const bool is_path =
      name_or_path.find('/') != std::string::npos || (name_or_path.size() >= 5 && name_or_path.ends_with(".toml"));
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
  throw SceneError("", 0,
                   "unknown scene '" + clip(name_or_path) + "'; the shipped scenes are " + list +
                       " (or give the path of a .toml file)");
}

} // namespace hwsim::render
