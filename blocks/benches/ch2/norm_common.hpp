// What the benches of the normalisation devices (fig2_5, fig2_6, fig2_7,
// baseline_norm, and the other span benches) share: vector arithmetic in
// double for the references, the 1/sqrt(2+z) coefficient sets, input
// checks, and the sweeps' inputs (unit pairs at chosen angles, spans of
// 2–256 pixels at 0–90°).
#pragma once

#include "blocks/benches/ports.hpp"
#include "blocks/benches/vec3.hpp"
#include "blocks/numerics/approx.hpp"
#include "blocks/primitives/sink.hpp"

#include <array>
#include <string>
#include <vector>

namespace hwsim::schematics::normc {

using Vec = vec::Vec3;

using vec::dot;
using vec::lerp; // a + t(b − a), not normalised
using vec::norm;
using vec::random_unit;
Vec normalize(const Vec& a);
/// The angle between two non-zero vectors in degrees (atan2 of |a × b| and
/// a·b, accurate at small angles where acos is not).
double angle_deg(const Vec& a, const Vec& b);
/// The unit slerp normal at t between unit a and b (a for a ≈ b).
Vec slerp(const Vec& a, const Vec& b, double t);
/// A unit vector at `deg` degrees from unit `a`, in a random direction.
Vec at_angle(const Vec& a, double deg, Rng& rng);
/// The three values of vector port `name` (InputError if absent or not three).
Vec vec_of(const Values& in, const std::string& name);

/// approx::inv_sqrt_sets(), fitted once per process.
const std::vector<approx::CoeffSet>& inv_sqrt_sets();
/// Warnings for vector inputs that are not unit length (| |v| − 1 | > 1e−3):
/// every scheme here assumes unit end normals.
std::vector<std::string> unit_warnings(const Values& in, std::initializer_list<const char*> names);
/// Warning if the angle between na and nb exceeds `max_deg`.
std::vector<std::string> angle_warnings(const Values& in, double max_deg, const std::string& why);

/// Sweep inputs for a pair schematic: random unit na, nb at angles from 0 to
/// `max_deg` — half a grid of angles (ends included), half random.
std::vector<Values> pair_sweep_inputs(std::size_t samples, std::uint64_t seed, double max_deg);
/// Sweep inputs for a span schematic: the documented worst cases first (the
/// longest span at the widest angle, then the other corners of m = 2–256 and
/// angles `angle_lo`–`angle_hi` degrees), then a grid over (m, angle), then
/// random spans; `ranges` may narrow m ("--param m=LO:HI").
std::vector<Values> span_sweep_inputs(std::size_t samples, std::uint64_t seed,
                                      const std::map<std::string, Range>& ranges, double angle_lo, double angle_hi);

/// The span length m: a whole number (InputError otherwise).
int span_length(const Values& in);

/// The m pixel normals from three sinks, x y z per pixel; missing words read
/// as 0 so the result always has 3·m values.
std::vector<double> interleave(const blocks::Sink& x, const blocks::Sink& y, const blocks::Sink& z, std::size_t m);

} // namespace hwsim::schematics::normc
