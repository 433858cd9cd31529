// The angular method's span set-up (angular_setup.hpp).
#include "blocks/benches/ch3/angular_setup.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hwsim::schematics {

namespace angular {

namespace {
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 scaled(const Vec3& a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
Vec3 unit(const Vec3& a) {
  const double n = norm(a);
  if (!(n > 0)) throw std::invalid_argument("a zero vector has no direction");
  return scaled(a, 1 / n);
}
} // namespace

SpanSetup span_setup(const Vec3& na_in, const Vec3& nb_in, const Vec3& h_in, int m) {
  if (m < 2) throw std::invalid_argument("a span has at least two pixels");
  const Vec3 na = unit(na_in), nb = unit(nb_in), h = unit(h_in);
  SpanSetup s;
  const Vec3 c = cross(na, nb);
  const double sin_phi = norm(c);
  const double cos_phi = dot(na, nb);
  if (sin_phi < 1e-9) {
    if (cos_phi < 0) throw std::invalid_argument("N_a and N_b are opposite: the interpolation is undefined");
    s.degenerate = true;
    s.cos_beta = dot(na, h);
    return s;
  }
  // atan2 keeps φ accurate near 0 and π, where acos loses half its digits.
  s.phi = std::atan2(sin_phi, cos_phi);
  s.dphi = s.phi / (m - 1);
  const Vec3 u = scaled(c, 1 / sin_phi);
  const double sin_beta = dot(h, u);
  const Vec3 f = {h[0] - sin_beta * u[0], h[1] - sin_beta * u[1], h[2] - sin_beta * u[2]};
  s.cos_beta = norm(f);
  // F need not be normalised for atan2; with H = ±u (cos β = 0) ψ is 0.
  const Vec3 e = cross(u, na); // the tangent at N_a toward N_b
  s.psi = s.cos_beta > 0 ? std::atan2(dot(f, e), dot(f, na)) : 0.0;
  if (s.psi < s.phi - std::numbers::pi) {
    s.psi += std::numbers::pi;
    s.cos_beta = -s.cos_beta;
  }
  return s;
}

Vec3 slerp(const Vec3& na, const Vec3& nb, double t) {
  const Vec3 c = cross(na, nb);
  const double phi = std::atan2(norm(c), dot(na, nb));
  if (phi < 1e-12) return na;
  const double ka = std::sin((1 - t) * phi) / std::sin(phi), kb = std::sin(t * phi) / std::sin(phi);
  return {ka * na[0] + kb * nb[0], ka * na[1] + kb * nb[1], ka * na[2] + kb * nb[2]};
}

Vec3 random_unit(Rng& rng) {
  for (;;) {
    const Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double n2 = dot(v, v);
    if (n2 > 1e-6 && n2 <= 1) return scaled(v, 1 / std::sqrt(n2));
  }
}

std::pair<Vec3, Vec3> random_pair(Rng& rng, double angle) {
  const Vec3 a = random_unit(rng);
  Vec3 p;
  do {
    const Vec3 r = random_unit(rng);
    p = cross(a, r);
  } while (norm(p) < 1e-3);
  const Vec3 t = unit(p); // a unit vector perpendicular to a
  const Vec3 b{std::cos(angle) * a[0] + std::sin(angle) * t[0], std::cos(angle) * a[1] + std::sin(angle) * t[1],
               std::cos(angle) * a[2] + std::sin(angle) * t[2]};
  return {a, b};
}

} // namespace angular

} // namespace hwsim::schematics
