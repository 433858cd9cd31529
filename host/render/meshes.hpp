// Built-in meshes of the scene format: tessellated in object space with one
// unit normal per vertex, triangles wound counter-clockwise seen from the side
// the normals point to. Bad parameters throw std::invalid_argument.
#pragma once

#include "host/render/render_types.hpp"

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hwsim::render {

/// A UV sphere about the origin, poles on ±y: `segments` around y (≥ 3),
/// `rings` from pole to pole (≥ 2). One vertex per pole and no seam, so the
/// mesh is closed: 2 + segments·(rings − 1) vertices, 2·segments·(rings − 1)
/// triangles. Normals are the exact unit directions.
Mesh make_sphere(double radius = 1, int segments = 32, int rings = 16);

/// A ring torus about the y axis (0 < minor < major): `segments` around the
/// ring, `sides` around the tube (each ≥ 3). Closed: segments·sides vertices,
/// 2·segments·sides triangles.
Mesh make_torus(double major = 1, double minor = 0.35, int segments = 48, int sides = 24);

/// A square of side `size` in the xz-plane centred on the origin, normal +y,
/// cut into subdivisions² squares: (subdivisions + 1)² vertices,
/// 2·subdivisions² triangles.
Mesh make_plane(double size = 2, int subdivisions = 1);

/// The Utah teapot (Newell's 32 bicubic Bézier patches, with Crow's bottom),
/// each patch cut into tessellation² squares: 32·(tessellation + 1)² vertices
/// (patches are not welded), 2·32·tessellation² triangles — those touching the
/// lid and bottom poles are degenerate (two corners coincide) and kept so the
/// count follows the formula. Normals are analytic (∂P/∂u × ∂P/∂v), with the
/// limit normal at the poles. Converted to y-up: it stands on y = 0, 3.15
/// high, spout toward +x, handle toward −x.
Mesh make_teapot(int tessellation = 8);

/// One triangle as given; the normals are normalised (none may be zero).
Mesh make_triangle(const std::array<dvec3, 3>& vertices, const std::array<dvec3, 3>& normals);

/// The most triangles a scene's meshes may hold together (a 1024 × 1024
/// sphere has 2,093,056): about 1 GB once transformed.
inline constexpr std::size_t kMaxTriangles = std::size_t{1} << 22;

/// Whether the origin lies within 1e-6 of the triangle (a, b, c): for the
/// unit normals at a triangle's corners, whether their interpolation
/// vanishes (or all but) somewhere inside it.
bool normals_cancel(const dvec3& a, const dvec3& b, const dvec3& c);

/// A problem in an OBJ file: `line` is its 1-based line (0: the file as a
/// whole); what() is "line N: problem".
class ObjError : public std::runtime_error {
public:
  ObjError(int line, std::string problem);
  int line;
  std::string problem;
};

/// An OBJ mesh and the line of the face each of its triangles came from.
struct ObjMesh {
  Mesh mesh;
  std::vector<int> lines; ///< one per triangle
};

/// The mesh of a Wavefront OBJ text: every group and shape merged, each
/// polygon cut into a fan from its first corner, materials ignored. Normals
/// (`vn`) are used where given (normalised); a vertex without one gets the
/// area-weighted sum of its faces' normals, Σ (b − a) × (c − a), normalised.
/// Faces of no area are left out. Throws ObjError for text tinyobjloader
/// cannot read, an index out of range, a coordinate or normal that is not a
/// finite number (`vn -1e400 0 1`), a zero normal, more than
/// `max_triangles` triangles, or no face with an area.
ObjMesh read_obj(std::string_view text, std::size_t max_triangles);

namespace detail {
/// The teapot's control data, 1-based indices as published.
extern const double teapot_points[306][3];
extern const int teapot_patches[32][16];
} // namespace detail

} // namespace hwsim::render
