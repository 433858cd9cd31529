// The software half of the angular method (thesis Fig. 3.1: arccos,
// division, the geometry of H stay in software): from a span's end normals
// and H to Fig. 3.2's φ, Δφ, cos β, ψ (docs/THESIS.md §4.2.1), in double, and the
// sweeps' random unit vectors.
#pragma once

#include "blocks/benches/ports.hpp"
#include "blocks/benches/vec3.hpp"

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hwsim::schematics {

namespace angular {

using vec::Vec3;

/// What the software computes per span for Fig. 3.2 (thesis Fig. 3.1: arccos,
/// division and the geometry of H stay in software).
struct SpanSetup {
  double phi = 0;          ///< angle between N_a and N_b (radians)
  double dphi = 0;         ///< Δφ = φ/(m−1): the span includes both ends (the thesis's φ/m is half-open)
  double cos_beta = 0;     ///< cos of H's angle to the great circle N_a N_b (negative if the antipodal foot is used)
  double psi = 0;          ///< arc from N_a to the foot of H on the circle, toward N_b; in [φ − π, π]
  bool degenerate = false; ///< N_a ∥ N_b: no circle, every pixel is N_a·H (φ = Δφ = ψ = 0)
};

/// The set-up of docs/THESIS.md §4.2.1: u = N_a×N_b/|N_a×N_b|, sin β = H·u,
/// F = H − (H·u)u, cos β = |F|, ψ = atan2(F·(u×N_a), F·N_a). Then
/// cos γ(t) = cos β · cos(ψ − tΔφ) = N(t)·H for the slerp normal N(t), exactly.
/// Cases the thesis leaves out:
///  - the foot outside the span (ψ < 0 or ψ > φ) needs nothing here (Fig. 3.2's
///    microprogram runs only a right or only a left part);
///  - ψ < φ − π would make some pixel's arc to the foot pass π (the PROM
///    holds [0, π]): the antipodal foot is used instead, ψ + π with −cos β,
///    since cos β·cos x = (−cos β)·cos(x − π);
///  - N_a ≈ N_b (sin φ < 1e−9): no circle; φ = Δφ = ψ = 0, cos β = N_a·H
///    (the error of ignoring φ is below 1e−9);
///  - N_a ≈ −N_b (φ ≈ π): the slerp itself is undefined; throws
///    std::invalid_argument.
/// `m` ≥ 2. The vectors need not be exactly unit: they are normalised first.
SpanSetup span_setup(const Vec3& na, const Vec3& nb, const Vec3& h, int m);

/// The slerp normal at t ∈ [0, 1] (the equal-angle interpolation the scheme models).
Vec3 slerp(const Vec3& na, const Vec3& nb, double t);

using vec::dot;

/// A random unit vector, and a random unit pair at angle `angle` (radians):
/// the sweeps' end normals.
Vec3 random_unit(Rng& rng);
std::pair<Vec3, Vec3> random_pair(Rng& rng, double angle);

/// One span of an angular sweep: end normals, a random unit third vector
/// (H or V) and the length.
struct SweepSpan {
  Vec3 na, nb, h;
  int m;
};
/// The spans the angular benches (Figs. 3.2, 3.5) sweep: end normals at an
/// angle over `ranges`' "phi" (default [0, π/2], kept within [angle_min,
/// angle_max]), a random unit H, m over 2–`max_m` (narrowed by "m") spread
/// geometrically as spans in a frame are. The first half is a 10 × 10 grid
/// over angle × length, the rest random.
std::vector<SweepSpan> sweep_spans(std::size_t samples, std::uint64_t seed, const std::map<std::string, Range>& ranges,
                                   int max_m, double angle_min, double angle_max);

} // namespace angular

} // namespace hwsim::schematics
