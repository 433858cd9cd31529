// Tessellation of the analytic built-in meshes; the teapot is in teapot.cpp.
#include "host/render/meshes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hwsim::render {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// Vertex counts stay far below 2³² for any parameter the loader accepts;
// this guards direct callers of the API.
void require_size(double vertices) { require(vertices < 1e8, "mesh too large (more than 10⁸ vertices)"); }

} // namespace

Mesh make_sphere(double radius, int segments, int rings) {
  require(radius > 0, "sphere radius must be positive");
  require(segments >= 3, "sphere segments must be at least 3");
  require(rings >= 2, "sphere rings must be at least 2");
  require_size(double(segments) * rings);
  const double pi = std::numbers::pi;
  Mesh m;
  auto add = [&](dvec3 dir) {
    m.positions.push_back(radius * dir);
    m.normals.push_back(dir);
  };
  add({0, 1, 0});
  for (int i = 1; i < rings; ++i) {
    const double theta = pi * i / rings; // polar angle from +y
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * pi * j / segments;
      add({std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
    }
  }
  add({0, -1, 0});
  const unsigned south = unsigned(m.positions.size() - 1);
  auto at = [&](int i, int j) { return unsigned(1 + (i - 1) * segments + j % segments); };
  // ∂P/∂φ × ∂P/∂θ points outward, so (φ, then θ) order is counter-clockwise.
  for (int j = 0; j < segments; ++j) m.triangles.push_back({0u, at(1, j + 1), at(1, j)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (int j = 0; j < segments; ++j) m.triangles.push_back({south, at(rings - 1, j), at(rings - 1, j + 1)});
  return m;
}

Mesh make_torus(double major, double minor, int segments, int sides) {
  require(major > 0 && minor > 0, "torus radii must be positive");
  require(minor < major, "torus minor radius must be less than the major radius");
  require(segments >= 3 && sides >= 3, "torus segments and sides must be at least 3");
  require_size(double(segments) * sides);
  const double pi = std::numbers::pi;
  Mesh m;
  for (int i = 0; i < segments; ++i) {
    const double phi = 2 * pi * i / segments; // around the ring (y axis)
    for (int j = 0; j < sides; ++j) {
      const double psi = 2 * pi * j / sides; // around the tube
      const dvec3 n{std::cos(psi) * std::cos(phi), std::sin(psi), std::cos(psi) * std::sin(phi)};
      m.positions.push_back(dvec3{major * std::cos(phi), 0, major * std::sin(phi)} + minor * n);
      m.normals.push_back(n);
    }
  }
  auto at = [&](int i, int j) { return unsigned((i % segments) * sides + j % sides); };
  // ∂P/∂ψ × ∂P/∂φ points outward.
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  return m;
}

Mesh make_plane(double size, int subdivisions) {
  require(size > 0, "plane size must be positive");
  require(subdivisions >= 1, "plane subdivisions must be at least 1");
  require_size(double(subdivisions + 1) * (subdivisions + 1));
  Mesh m;
  const int n = subdivisions;
  for (int i = 0; i <= n; ++i)     // along x
    for (int j = 0; j <= n; ++j) { // along z
      m.positions.push_back({size * (double(i) / n - 0.5), 0, size * (double(j) / n - 0.5)});
      m.normals.push_back({0, 1, 0});
    }
  auto at = [&](int i, int j) { return unsigned(i * (n + 1) + j); };
  // ẑ × x̂ = ŷ: (z step, then x step) is counter-clockwise seen from +y.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  return m;
}

bool normals_cancel(const dvec3& a, const dvec3& b, const dvec3& c) {
  constexpr double eps = 1e-6;
  // The nearest point of each edge, then of the inside if the origin's
  // projection on the triangle's plane falls within it.
  const auto segment = [](const dvec3& p, const dvec3& q) {
    const dvec3 d = q - p;
    const double dd = glm::dot(d, d);
    const double t = dd > 0 ? std::clamp(-glm::dot(p, d) / dd, 0.0, 1.0) : 0.0;
    return glm::length(p + t * d);
  };
  double best = std::min({segment(a, b), segment(b, c), segment(c, a)});
  const dvec3 n = glm::cross(b - a, c - a);
  const double nn = glm::dot(n, n);
  if (nn > 0) {
    const dvec3 q = (glm::dot(n, a) / nn) * n; // the origin projected on the plane
    if (glm::dot(glm::cross(b - a, q - a), n) >= 0 && glm::dot(glm::cross(c - b, q - b), n) >= 0 &&
        glm::dot(glm::cross(a - c, q - c), n) >= 0)
      best = std::min(best, std::fabs(glm::dot(n, a)) / std::sqrt(nn));
  }
  return !(best >= eps);
}

Mesh make_triangle(const std::array<dvec3, 3>& vertices, const std::array<dvec3, 3>& normals) {
  Mesh m;
  for (int k = 0; k < 3; ++k) {
    const double len = glm::length(normals[k]);
    require(std::isfinite(len) && len > 0, "triangle normal " + std::to_string(k + 1) + " is zero");
    m.positions.push_back(vertices[k]);
    m.normals.push_back(normals[k] / len);
  }
  m.triangles.push_back({0u, 1u, 2u});
  return m;
}

} // namespace hwsim::render
