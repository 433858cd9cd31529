// The data the software half of the renderer passes between its stages:
// scene → (model/view/projection) → screen triangles → spans → shading.
// Doubles throughout: this is the host, not the hardware.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hwsim::render {

using dvec3 = glm::dvec3;

struct Camera {
  /// "perspective": position/target/up/fov; "screen": vertices are already
  /// screen coordinates (x, y in pixels, z depth) as in the thesis's Fig. 4.9.
  std::string kind = "perspective";
  dvec3 position{0, 0, 5};
  dvec3 target{0, 0, 0};
  dvec3 up{0, 1, 0};
  double fov_deg = 45;
  int width = 640, height = 480;
  /// For screen cameras: the viewer direction used for V (toward the viewer).
  dvec3 view_dir{0, 0, 1};
};

struct Light {
  std::string kind = "directional"; ///< "directional" or "point"
  dvec3 direction{0, 0, 1};         ///< directional: unit vector TOWARD the light
  dvec3 position{0, 0, 10};         ///< point: position
  dvec3 colour{1, 1, 1};
  int line = 0; ///< its [[light]] line in the scene file (0: none)
};

struct Material {
  std::string name;
  double ka = 0.1, kd = 0.7, ks = 0.5, n = 50;
  dvec3 ambient{1, 1, 1}; ///< colour of the ambient term
  dvec3 diffuse{0.8, 0.2, 0.2};
  dvec3 specular{1, 1, 1};
  int line = 0; ///< its [[material]] line in the scene file (0: the default material)
};

/// A triangle mesh with one normal per vertex (smooth shading).
struct Mesh {
  std::vector<dvec3> positions;
  std::vector<dvec3> normals; ///< unit, same count as positions
  std::vector<glm::uvec3> triangles;
};

struct Object {
  std::string name;
  Mesh mesh; ///< in object space
  glm::dmat4 model{1.0};
  int material = 0; ///< index into Scene::materials
};

struct Scene {
  std::string name;        ///< e.g. "spheres"
  std::string file;        ///< where it was read from
  std::string description; ///< one line from the scene file (may be empty)
  Camera camera;
  std::vector<Light> lights;
  std::vector<Material> materials;
  std::vector<Object> objects;
  dvec3 ambient_light{0.2, 0.2, 0.2}; ///< Ia
  int ambient_line = 0;               ///< the line of `ambient_light` (0: the default)
  dvec3 background{0, 0, 0};
};

/// A triangle after transformation: screen position (x, y in pixels with
/// y down, z depth — smaller is nearer), world-space unit normal, and the
/// world-space position (for point lights and the view vector).
struct ScreenVertex {
  dvec3 screen;
  dvec3 normal;
  dvec3 world;
};

struct ScreenTriangle {
  ScreenVertex v[3];
  int material = 0;
  int object = 0;
};

/// One scanline span produced by the edge walk: pixels xl … xr inclusive on
/// row y, with the end normals (as walked along the edges, not renormalised),
/// depths and world positions at both ends.
struct Span {
  int y = 0;
  int xl = 0, xr = 0;
  dvec3 nl, nr; ///< edge normals at the two ends
  double zl = 0, zr = 0;
  dvec3 wl, wr; ///< world positions at the two ends
  int triangle = 0;
};

} // namespace hwsim::render
