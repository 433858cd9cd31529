// The angular method's span set-up (angular_setup.hpp).
#include "blocks/benches/ch3/angular_setup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hwsim::schematics {

namespace angular {

using vec::cross;
using vec::norm;
using vec::scaled;

namespace {
// Unlike vec::unit, a zero vector here is a caller's error.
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

std::vector<SweepSpan> sweep_spans(std::size_t samples, std::uint64_t seed, const std::map<std::string, Range>& ranges,
                                   int max_m, double angle_min, double angle_max) {
  Range ra{0, std::numbers::pi / 2}, rm{2, double(max_m)};
  if (auto it = ranges.find("phi"); it != ranges.end()) ra = it->second;
  if (auto it = ranges.find("m"); it != ranges.end()) rm = it->second;
  rm.lo = std::clamp(std::ceil(rm.lo), 2.0, double(max_m));
  rm.hi = std::clamp(std::floor(rm.hi), rm.lo, double(max_m));
  Rng rng(seed);
  std::vector<SweepSpan> out;
  const std::size_t g = samples / 2;
  for (std::size_t k = 0; k < samples; ++k) {
    double ta, tm;
    if (k < g) {
      ta = static_cast<double>(k % 10) / 9;
      tm = static_cast<double>((k / 10) % 10) / 9;
    } else {
      ta = rng.uniform(0, 1);
      tm = rng.uniform(0, 1);
    }
    const double angle = std::clamp(ra.lo + (ra.hi - ra.lo) * ta, angle_min, angle_max);
    const int m = static_cast<int>(std::lround(rm.lo * std::pow(rm.hi / rm.lo, tm)));
    auto [na, nb] = random_pair(rng, angle);
    out.push_back({na, nb, random_unit(rng), m});
  }
  return out;
}

} // namespace angular

} // namespace hwsim::schematics
