// The rasteriser of the software Phong renderer (thesis §4.1, Figs. 4.3–4.7):
// scene → screen triangles → one span per scanline. Pure functions, no state.
//
// Coverage rule (documented here once; tests/host/render_test.cpp checks it):
//   * Screen x, y are pixel addresses: pixel (px, py) has its centre at the
//     integer point (px, py), as in the thesis's SetPixel(x, y). Vertices are
//     snapped to the nearest integer (the thesis's hardware takes 12-bit
//     integer vertex addresses, 0…4095).
//   * A pixel is covered when its centre is inside the triangle; a centre on an
//     edge is covered only on a left edge or a top edge (Direct3D's top-left
//     rule). Per scanline: rows y_top ≤ y < y_bottom, pixels ⌈x_L(y)⌉ ≤ px <
//     ⌈x_R(y)⌉ where x_L, x_R are where the left and right edges cross row y.
//   Two triangles sharing an edge therefore split its pixels with neither
//   overlap nor gap, and a vertex shared by a fan belongs to exactly one.
#pragma once

#include "host/render/render_types.hpp"

#include <vector>

namespace hwsim::render {

/// The thesis's 12-bit vertex address limit: screen x and y lie in 0…4095.
inline constexpr int kMaxScreenAddress = 4095;

struct TransformOptions {
  /// Drop triangles facing away from a perspective camera (front faces are
  /// counter-clockwise as the camera sees them, OpenGL's convention). Screen
  /// cameras never cull: their triangles have no "front".
  bool cull_back_faces = true;
};

/// Model, view and projection of every object (GLM lookAt and perspective,
/// vertical field of view `fov_deg`; near and far planes fitted to the scene),
/// world-space normals by the inverse-transpose of the model matrix, back
/// faces culled, triangles clipped to the viewport [0, width] × [0, height]
/// (screen-linear attributes, so a clipped triangle shades as the unclipped
/// one), x and y snapped to integers. Screen x right, y down; z is the window
/// depth in [0, 1], smaller is nearer. Triangles with a vertex behind the near
/// plane are dropped (no near-plane clipping). For camera kind "screen" the
/// model-transformed vertices pass through as screen coordinates and as world
/// positions. Throws std::invalid_argument on a malformed scene and
/// std::out_of_range when a screen vertex is outside 0…4095.
std::vector<ScreenTriangle> transform(const Scene& scene, const TransformOptions& options = {});

/// The thesis's edge walk of one triangle, appending its non-empty spans (top
/// to bottom) to `out`, each tagged with `index`. Sorts the vertices by y
/// (Fig. 4.4); walks the long side (top → bottom) and the short sides (top →
/// middle, then middle → bottom) with Bresenham's error function step_OF
/// (Figs. 4.5–4.6), z, normal and world position stepping by Δ/major along
/// each edge (Fig. 4.7). Span ends hold the values at the centres of the end
/// pixels xl and xr. Throws std::out_of_range if a vertex, rounded, is outside
/// 0…4095.
void walk_triangle(const ScreenTriangle& triangle, int index, std::vector<Span>& out);

/// walk_triangle over all triangles, in order (triangle i gets index i).
std::vector<Span> walk_triangles(const std::vector<ScreenTriangle>& triangles);

} // namespace hwsim::render
