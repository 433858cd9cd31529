// Fig. 3.2's bench.
#include "blocks/benches/ch3/fig3_2.hpp"

#include "blocks/benches/catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace hwsim::schematics {

namespace {

constexpr double pi = std::numbers::pi;
constexpr int max_m = figures::Fig3_2::max_m;

} // namespace

figures::Fig3_2::Config Fig3_2Bench::config(ParamReader& r) {
  figures::Fig3_2::Config c;
  c.frac = r.whole("frac_bits", 16, 8, 24);
  c.addr_bits = r.whole("prom_addr_bits", 14, 4, 20);
  c.data_bits = r.whole("prom_data_bits", c.frac + 2, 6, 30);
  c.program = r.program("fig3_2");
  return c;
}

std::string Fig3_2Bench::overrun() const {
  const std::size_t k = dev.fbx.words().size();
  if (k <= static_cast<std::size_t>(m_)) return {};
  return fmt::format("FB holds {} values of cos γ for a span of {} pixels", k, m_);
}

std::vector<PortSpec> Fig3_2Bench::ports() const {
  const Format fa = dev.dphi.format();
  return {
      // clang-format off
      {"dphi", true, Shape::scalar, fa, "Δφ = φ/(m−1), the angle between neighbouring pixels' normals (rad) → RG1", 0,
       pi, "[0, π]", {1.0 / 15}},
      {"cos_beta", true, Shape::scalar, dev.cos_beta.format(), "cos β, H's angle to the circle N_a N_b → RG2", -1, 1,
       "[−1, 1]", {0.9}},
      {"psi", true, Shape::scalar, fa, "ψ, arc from N_a to the foot of H (rad) → PSm; also ψ ≥ φ − π", -pi, pi,
       "[−π, π] and ≥ φ − π", {0.4}},
      {"phi", true, Shape::scalar, fa, "φ, angle between N_a and N_b (rad), = (m−1)·Δφ → Sm", 0, pi, "[0, π]", {1.0}},
      {"m", true, Shape::scalar, Format::u(11, 0), "span length in pixels (m − 1 → CT)", 2, max_m,
       fmt::format("whole numbers 2–{}", max_m), {16}},
      {"cos_gamma", false, Shape::span, dev.mul.p.format(), "cos γ per pixel, pixel i at t = i/(m−1) (frame buffer FB)", 0,
       0, "", {}},
      // clang-format on
  };
}

std::map<std::string, std::string> Fig3_2Bench::parameters() const {
  auto m = Bench::parameters(); // frac_bits, prom_addr_bits, prom_data_bits
  m["prom_words"] = std::to_string(dev.prom.words().size());
  return m;
}

void Fig3_2Bench::load(const Values& in) {
  const int m = get_whole(in, "m", 2, figures::Fig3_2::max_m);
  load_span(dev, get(in, "dphi", 1)[0], get(in, "cos_beta", 1)[0], get(in, "psi", 1)[0], get(in, "phi", 1)[0], m);
  m_ = m;
}

void Fig3_2Bench::load_span(figures::Fig3_2& dev, double d, double cb, double ps, double ph, int m) {
  // Each check is what keeps every pixel's angle in the PROM's [0, π] and
  // both loops finite (a negative Δφ would walk PSm away from its stop).
  if (d < 0) throw InputError(fmt::format("input dphi = {} is negative: Δφ = φ/(m−1) ≥ 0", d));
  if (std::fabs(ph - (m - 1) * d) > 1e-6)
    throw InputError(fmt::format("input phi = {} must be (m−1)·dphi = {} (Δφ = φ/(m−1): the span includes both ends)",
                                 ph, (m - 1) * d));
  if (ps > pi + 1e-9)
    throw InputError(fmt::format("input psi = {} > π: the first pixel's angle would pass π, past the PROM", ps));
  if (ps < ph - pi - 1e-9)
    throw InputError(fmt::format("input psi = {} < phi − π: some pixel's arc to the foot would pass π; use the "
                                 "antipodal foot (psi + π with −cos_beta), as the set-up does",
                                 ps));
  put(dev.dphi, "dphi", d);
  put(dev.psi, "psi", ps);
  put(dev.cos_beta, "cos_beta", cb);
  // φ's word is (m−1) times Δφ's word, exactly (see the top of the file).
  // Δφ's word is quantised here again, not read back from the dphi bus: a
  // write is committed only at the next update phase, so dphi.read() would
  // still hold the previous span's Δφ. (Reading it back was the cause of the
  // sweep's "no 'done'" hang: a degenerate span, Δφ = 0, after one with
  // Δφ > 0 got φ > 0, entered the left loop and PSm never went negative.)
  const Format fa = dev.phi.format();
  const i128 phi_raw = static_cast<i128>(m - 1) * fa.raw(from_double(d, fa).bits);
  if (phi_raw > fa.raw_max()) throw InputError(fmt::format("input phi = {} does not fit {}", ph, fa.str()));
  dev.phi.write(fa.bits_of(phi_raw));
  dev.m1.write(static_cast<std::uint64_t>(m - 1));
  dev.fbx.clear(m);
  dev.fbd.clear(m);
}

Values Fig3_2Bench::outputs() const {
  // The frame buffer: each write lands at its address; a pixel never written
  // reads NaN (it cannot happen within the set-up contract).
  refuse_overrun();
  std::vector<double> out(m_, std::numeric_limits<double>::quiet_NaN());
  const auto& x = dev.fbx.words();
  const auto v = dev.fbd.values();
  for (std::size_t k = 0; k < x.size() && k < v.size(); ++k)
    if (x[k] < out.size()) out[x[k]] = v[k];
  return {{"cos_gamma", out}};
}

Values Fig3_2Bench::reference(const Values& in) const {
  const int m = static_cast<int>(in.at("m")[0]);
  const double d = in.at("dphi")[0], ps = in.at("psi")[0], cb = in.at("cos_beta")[0];
  std::vector<double> out(m);
  for (int i = 0; i < m; ++i) out[i] = cb * std::cos(ps - i * d);
  return {{"cos_gamma", out}};
}

Values Fig3_2Bench::inputs_for(const angular::Vec3& na, const angular::Vec3& nb, const angular::Vec3& h, int m) {
  const auto s = angular::span_setup(na, nb, h, m);
  // clang-format off
  return {{"dphi", {s.dphi}}, {"cos_beta", {s.cos_beta}}, {"psi", {s.psi}}, {"phi", {s.phi}},
          {"m", {static_cast<double>(m)}}};
  // clang-format on
}

std::vector<Values> Fig3_2Bench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                              const std::map<std::string, Range>& ranges) const {
  // Spans as the renderer makes them: end normals at an angle in [0, 90°], H
  // random, m over its whole domain 2–1024 (--param m=LO:HI narrows it). The
  // first half is a grid over angle × length, the rest random.
  std::vector<Values> out;
  for (const auto& sp : angular::sweep_spans(samples, seed, ranges, figures::Fig3_2::max_m,
                                             -std::numeric_limits<double>::infinity(), pi - 1e-6))
    out.push_back(inputs_for(sp.na, sp.nb, sp.h, sp.m));
  return out;
}

std::vector<Table> Fig3_2Bench::sweep_analysis(std::size_t samples) {
  // Error against PROM size: the address width sets the angle resolution
  // (bound 2^(1−A)), the data width the word rounding (2^−(D−1)). Each row
  // is a fresh instance at this one's frac_bits.
  const std::size_t n = std::clamp<std::size_t>(samples / 4, 20, 250);
  Table t;
  t.title = fmt::format("fig3_2: error against PROM size ({} spans per row, frac_bits {}, angles 0–90°, m 2–{})", n,
                        cfg_.frac, figures::Fig3_2::max_m);
  t.columns = {"addr bits", "data bits", "words", "PROM kbit", "max abs err", "mean abs err", "bound", "max LSB"};
  std::vector<std::pair<int, int>> rows;
  for (int a : {8, 10, 12, 14, 16, 18}) rows.push_back({a, cfg_.frac + 2});
  for (int d : {8, 10, 12, 14, 16, 20}) rows.push_back({cfg_.addr_bits, d});
  for (auto [a, d] : rows) {
    Params p;
    // clang-format off
    p.values = {{"frac_bits", std::to_string(cfg_.frac)},
                {"prom_addr_bits", std::to_string(a)},
                {"prom_data_bits", std::to_string(d)}};
    // clang-format on
    auto inst = instantiate("fig3_2", p);
    auto& s = *inst.top;
    double max_err = 0, sum_err = 0;
    std::size_t count = 0;
    for (const auto& in : s.sweep_inputs(n, 7, {})) {
      s.run(in);
      const auto hw = s.outputs().at("cos_gamma");
      const auto ref = s.reference(in).at("cos_gamma");
      for (std::size_t i = 0; i < hw.size(); ++i) {
        const double e = std::fabs(hw[i] - ref[i]);
        max_err = std::max(max_err, e);
        sum_err += e;
        ++count;
      }
    }
    const double lsb = std::ldexp(1.0, -cfg_.frac);
    // Derived bound (the top of the file; tests/blocks/ch3_angular_test.cpp checks it
    // span by span): PROM cell + PROM word rounding + cos β and MUL rounding +
    // the angle's drift, (m + 2) half angle LSBs, at the largest m.
    const double bound = std::ldexp(1.0, 1 - a) + std::ldexp(1.0, -(d - 1)) + lsb +
                         (figures::Fig3_2::max_m + 2) * std::ldexp(1.0, -(cfg_.frac + 11));
    const std::size_t words = figures::Fig3_2::prom_words(a);
    t.rows.push_back({std::to_string(a), std::to_string(d), std::to_string(words),
                      fmt::format("{:.1f}", double(words * d) / 1000), fmt::format("{:.3e}", max_err),
                      fmt::format("{:.3e}", count ? sum_err / count : 0.0), fmt::format("{:.3e}", bound),
                      fmt::format("{:.1f}", max_err / lsb)});
  }
  return {t};
}

} // namespace hwsim::schematics
