// The scene reader's class, shared by its two files: scene.cpp (the top
// level, camera, lights, materials) and scene_objects.cpp (objects, their
// transforms and meshes). Not an interface: scene.hpp is.
#pragma once

#include "host/cli/cli_support.hpp"
#include "host/render/meshes.hpp"
#include "host/render/raster.hpp"
#include "host/render/scene.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hwsim::render::scene_detail {

using host::clip;
using Keys = std::vector<std::string_view>;

/// " (did you mean 'KEY'?)" for the candidate within two edits, or "".
std::string hint(std::string_view word, const Keys& candidates);
/// "a table", "a string", … for a message.
std::string type_name(const toml::node& n);
std::string fmt_num(double x);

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

} // namespace hwsim::render::scene_detail
