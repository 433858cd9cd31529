// The scene reader's objects: a built-in mesh or an OBJ file each, its
// transform, and the checks of its normals against what the renderer makes
// of them.
#include "host/io/input.hpp"
#include "host/render/scene_reader.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace hwsim::render::scene_detail {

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
      if (minor >= major)
        fail(*(t.get("minor") ? t.get("minor") : t.get("major")),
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
  for (char& c : shown) // a message is one line: a name's control characters shown as '?'
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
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
    return SceneError(
        file_, int((t.get("normals") ? t.get("normals") : &static_cast<const toml::node&>(t))->source().begin.line),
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
      {"sphere", {"radius", "segments", "rings"}}, {"torus", {"major", "minor", "segments", "sides"}},
      {"plane", {"size", "subdivisions"}},         {"teapot", {"tessellation"}},
      {"triangle", {"vertices", "normals"}},       {"obj", {}}};
  auto k = std::find_if(kinds.begin(), kinds.end(), [&](const auto& c) { return c.first == kind; });
  if (k == kinds.end() || (has_mesh && kind == "obj"))
    fail(*t.get("mesh"),
         "unknown mesh '" + clip(kind) + "'" + hint(kind, {"sphere", "torus", "plane", "teapot", "triangle"}) +
             ": the built-ins are sphere, torus, plane, teapot and triangle; or use obj = \"file.obj\"");
  Keys allowed = {"name", "mesh", "obj", "material", "translate", "rotate", "scale"};
  allowed.insert(allowed.end(), k->second.begin(), k->second.end());
  Keys elsewhere;
  for (const auto& c : kinds) elsewhere.insert(elsewhere.end(), c.second.begin(), c.second.end());
  check_keys(t, "in [[object]]", allowed, elsewhere, kind == "obj" ? "an OBJ object" : "a " + kind);

  Object o;
  o.name = str(t, "name",
               kind == "obj" ? std::filesystem::path(str(t, "obj", "")).stem().string()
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

} // namespace hwsim::render::scene_detail
