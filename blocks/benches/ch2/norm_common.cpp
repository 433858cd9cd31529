// Shared helpers of the normalisation benches (see norm_common.hpp).
#include "blocks/benches/ch2/norm_common.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics::normc {

Vec normalize(const Vec& a) {
  const double n = norm(a);
  if (n == 0) return a;
  return {a[0] / n, a[1] / n, a[2] / n};
}

double angle_deg(const Vec& a, const Vec& b) {
  const Vec c = vec::cross(a, b);
  return std::atan2(norm(c), dot(a, b)) * 180 / std::numbers::pi;
}

Vec slerp(const Vec& a, const Vec& b, double t) {
  const double psi = angle_deg(a, b) * std::numbers::pi / 180;
  if (psi < 1e-12) return a;
  const double s = std::sin(psi), wa = std::sin((1 - t) * psi) / s, wb = std::sin(t * psi) / s;
  return {wa * a[0] + wb * b[0], wa * a[1] + wb * b[1], wa * a[2] + wb * b[2]};
}

Vec at_angle(const Vec& a, double deg, Rng& rng) {
  // A random unit u ⊥ a (Gram–Schmidt), then cos ψ·a + sin ψ·u.
  Vec u;
  double n;
  do {
    const Vec v = random_unit(rng);
    const double d = dot(v, a);
    u = {v[0] - d * a[0], v[1] - d * a[1], v[2] - d * a[2]};
    n = norm(u);
  } while (n < 1e-3);
  const double psi = deg * std::numbers::pi / 180, c = std::cos(psi), s = std::sin(psi);
  return {c * a[0] + s * u[0] / n, c * a[1] + s * u[1] / n, c * a[2] + s * u[2] / n};
}

Vec vec_of(const Values& in, const std::string& name) {
  auto it = in.find(name);
  if (it == in.end()) throw InputError(fmt::format("input {} is missing", name));
  if (it->second.size() != 3) throw InputError(fmt::format("input {} is a vector x,y,z", name));
  return {it->second[0], it->second[1], it->second[2]};
}

const std::vector<approx::CoeffSet>& inv_sqrt_sets() {
  static const std::vector<approx::CoeffSet> sets = approx::inv_sqrt_sets();
  return sets;
}

std::vector<std::string> unit_warnings(const Values& in, std::initializer_list<const char*> names) {
  std::vector<std::string> w;
  for (const char* n : names) {
    auto it = in.find(n);
    if (it == in.end() || it->second.size() != 3) continue;
    const double len = norm({it->second[0], it->second[1], it->second[2]});
    if (std::fabs(len - 1) > 1e-3)
      w.push_back(fmt::format("{} has length {:.6g}, not 1: the scheme assumes unit end normals", n, len));
  }
  return w;
}

std::vector<std::string> angle_warnings(const Values& in, double max_deg, const std::string& why) {
  auto a = in.find("na"), b = in.find("nb");
  if (a == in.end() || b == in.end() || a->second.size() != 3 || b->second.size() != 3) return {};
  const Vec va{a->second[0], a->second[1], a->second[2]}, vb{b->second[0], b->second[1], b->second[2]};
  if (norm(va) == 0 || norm(vb) == 0) return {};
  const double ang = angle_deg(va, vb);
  if (ang <= max_deg + 1e-9) return {};
  return {fmt::format("the angle between na and nb is {:.3f}°, beyond the scheme's {}°: {}", ang, max_deg, why)};
}

std::vector<Values> pair_sweep_inputs(std::size_t samples, std::uint64_t seed, double max_deg) {
  Rng rng(seed);
  std::vector<Values> out;
  const std::size_t g = samples / 2;
  for (std::size_t k = 0; k < samples; ++k) {
    const double ang = k < g ? (g > 1 ? max_deg * static_cast<double>(k) / static_cast<double>(g - 1) : max_deg)
                             : rng.uniform(0, max_deg);
    const Vec a = random_unit(rng), b = at_angle(a, ang, rng);
    out.push_back({{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}});
  }
  return out;
}

std::vector<Values> span_sweep_inputs(std::size_t samples, std::uint64_t seed,
                                      const std::map<std::string, Range>& ranges, double angle_lo, double angle_hi) {
  Rng rng(seed);
  double mlo = 2, mhi = 256;
  if (auto it = ranges.find("m"); it != ranges.end()) {
    mlo = std::clamp(std::ceil(it->second.lo), 2.0, 511.0);
    mhi = std::clamp(std::floor(it->second.hi), mlo, 511.0);
  }
  auto sample = [&](double mv, double ang) {
    const Vec a = random_unit(rng), b = at_angle(a, ang, rng);
    return Values{{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"m", {std::round(mv)}}};
  };
  std::vector<Values> out;
  const std::pair<double, double> corners[] = {{mhi, angle_hi}, {mlo, angle_hi}, {mhi, angle_lo}, {mlo, angle_lo}};
  for (const auto& [mv, ang] : corners)
    if (out.size() < samples) out.push_back(sample(mv, ang));
  const std::size_t g = samples / 2 > out.size() ? samples / 2 - out.size() : 0;
  const auto nm = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(g))));
  const std::size_t na = nm ? (g + nm - 1) / nm : 0;
  for (std::size_t k = 0; k < g; ++k) {
    const double u = nm > 1 ? static_cast<double>(k % nm) / static_cast<double>(nm - 1) : 0.5;
    const double v = na > 1 ? static_cast<double>(k / nm) / static_cast<double>(na - 1) : 0.5;
    out.push_back(sample(mlo + (mhi - mlo) * u, angle_lo + (angle_hi - angle_lo) * v));
  }
  while (out.size() < samples)
    out.push_back(sample(std::floor(rng.uniform(mlo, mhi + 1 - 1e-9)), rng.uniform(angle_lo, angle_hi)));
  return out;
}

int span_length(const Values& in) {
  auto it = in.find("m");
  if (it == in.end() || it->second.size() != 1) throw InputError("input m (the span length) is missing");
  const double m = it->second[0];
  if (!(m == std::floor(m)) || m < 0 || m > 511)
    throw InputError(fmt::format("input m: the span length is a whole number of pixels 0–511, not {}", m));
  return static_cast<int>(m);
}

std::vector<double> interleave(const blocks::Sink& x, const blocks::Sink& y, const blocks::Sink& z, std::size_t m) {
  const auto vx = x.values(), vy = y.values(), vz = z.values();
  std::vector<double> out(3 * m, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    if (i < vx.size()) out[3 * i] = vx[i];
    if (i < vy.size()) out[3 * i + 1] = vy[i];
    if (i < vz.size()) out[3 * i + 2] = vz[i];
  }
  return out;
}

} // namespace hwsim::schematics::normc
