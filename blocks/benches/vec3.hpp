// Vector arithmetic in double for the benches' references and sweeps and the
// software set-up of spans: one 3-vector and the sums, products and random
// directions every bench would otherwise write for itself. Each function
// keeps one order of operations, so every caller rounds alike.
#pragma once

#include "blocks/benches/ports.hpp"

#include <array>
#include <cmath>

namespace hwsim::schematics::vec {

using Vec3 = std::array<double, 3>;

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scaled(const Vec3& a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
/// a scaled by 1/|a|; the zero vector stays zero.
inline Vec3 unit(const Vec3& a) {
  const double l = norm(a);
  return l > 0 ? scaled(a, 1 / l) : Vec3{0, 0, 0};
}
/// a + (b − a)t, not normalised.
inline Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return add(a, scaled(sub(b, a), t)); }

/// A uniformly random unit vector: a point drawn in the cube [−1, 1]³ until
/// it falls inside the unit ball (and not at its centre), then divided by
/// its length.
inline Vec3 random_unit(Rng& rng) {
  double x, y, z, n2;
  do {
    x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
    n2 = x * x + y * y + z * z;
  } while (n2 < 1e-6 || n2 > 1);
  const double n = std::sqrt(n2);
  return {x / n, y / n, z / n};
}

} // namespace hwsim::schematics::vec
