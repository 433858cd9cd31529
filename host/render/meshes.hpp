// Built-in meshes of the scene format: tessellated in object space with one
// unit normal per vertex, triangles wound counter-clockwise seen from the side
// the normals point to. Bad parameters throw std::invalid_argument.
#pragma once

#include "host/render/render_types.hpp"

#include <array>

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

namespace detail {
/// The teapot's control data, 1-based indices as published.
extern const double teapot_points[306][3];
extern const int teapot_patches[32][16];
} // namespace detail

} // namespace hwsim::render
