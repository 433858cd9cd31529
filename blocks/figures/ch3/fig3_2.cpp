// Fig. 3.2 netlist, its microprogram's controls, and the span set-up.
//
// Formats (F = frac_bits, default 16):
//  - cos β, cos γ: s2.F (formats::unit: an 18-bit multiplier operand).
//  - angles (Δφ, ψ, φ, PSm, Sm): s3.(F+10), radians. Two integer bits hold
//    |angle| ≤ π < 4; the 10 guard bits keep the drift of PSm — it adds Δφ's
//    rounding (≤ ½ LSB) once per pixel — below ½ LSB of cos γ for spans up to
//    1024 pixels: 1024 · 2^−(F+11) = 2^−(F+1).
//  - PROM: prom_addr_bits A (default 14) address the top bits of |angle| in
//    [0, 4) rad, step s = 2^(2−A); only addresses up to π are stored. Data
//    s2.(D−2), D = prom_data_bits (default F + 2, the unit format). The
//    address truncation costs ≤ s/2 = 2^(1−A) (each word is its cell's
//    midrange); A = 14 gives 1.2·10⁻⁴ for 12 868 words × 18 bits (232 kbit).
//    `hwsim sweep fig3_2` tabulates the error against A and D.
//
// Set-up contract (the software part, thesis Fig. 3.1): Δφ = φ/(m−1) and the
// φ word is (m−1)·Δφ's word exactly. The right part starts from φ − ψ, and
// only then does its sign stop land on the left part's pixel grid: the two
// parts tile the span with no pixel missing or written twice. load() builds
// φ's word that way and rejects a φ that is not (m−1)·Δφ.
//
// Why Sm subtracts in one's complement (b inverted, carry-in 0): it gives
// φ − ψ − 1 LSB. The missing LSB makes the right part's sign stop strict: the
// left part writes the pixels with iΔφ ≤ ψ, the right part those with
// jΔφ > ψ, so a pixel exactly on the foot is written once. And Sm's sign is
// then exactly "ψ ≥ φ" (foot at or past N_b), which the first microinstruction
// needs. The right part's angles are 2^−(F+10) rad short: below every other error.
//
// Where the thesis (§3.2, Fig. 3.2) is unclear or silent, and what is built:
//  - Its formula (3.23) for cos β and ψ is lost in the OCR; angular::span_setup
//    is a reconstruction (docs/THESIS.md §4.2.1), exact for the slerp normal.
//  - It divides by m (a half-open span); here Δφ = φ/(m − 1), both ends included.
//  - It reads the stop "by the sign of the output carry P" of PSm. For an
//    accumulator that starts ≥ 0 and subtracts Δφ > 0, the borrow of the
//    crossing subtraction (carry out 0) and the sign of its result coincide.
//    But a load leaves the carry 0 whatever it loads, so on the right part's
//    first clock (PSm = φ − ψ − 1 LSB ≥ 0) the carry would end the part at
//    once; the sign bit is right on every clock and is what the microprogram
//    tests. PSm's sub input (P) is wired to 1: it never adds.
//  - It says the right part is done "the same way" from ψ' = φ − ψ, not where
//    its pixels go: it runs from N_b back toward the foot, so counter CT,
//    the frame-buffer address, counts up in the left part and down in the
//    right. Who forms φ − ψ is not said: adder Sm does, from the φ and ψ buses.
//  - Feet of H outside the span (ψ < 0, ψ ≥ φ) are not covered: the
//    microprogram then runs only the right part or only the left (which Cmp,
//    shown in the figure's text, ends at pixel m − 1).
//  - The PROM's size, resolution and contents are not given: the address and
//    data widths are parameters, the words each cell's midrange.
#include "blocks/figures/ch3/fig3_2.hpp"

#include "blocks/figures/formats.hpp"
#include "microcode/assembler.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace hwsim::schematics {

namespace {

constexpr double pi = std::numbers::pi;

int int_param(const Params& p, const char* name, int dflt, int lo, int hi) {
  auto it = p.values.find(name);
  if (it == p.values.end()) return dflt;
  try {
    std::size_t used = 0;
    int v = std::stoi(it->second, &used);
    if (used != it->second.size() || v < lo || v > hi) throw std::invalid_argument("");
    return v;
  } catch (...) {
    throw InputError(fmt::format("{} must be a whole number from {} to {}, not '{}'", name, lo, hi, it->second));
  }
}

Format angle_format(int frac) { return Format::s(frac + 13, frac + 10); }
Format prom_data_format(int bits) { return Format::s(bits, bits - 2); }

microcode::Program program_of(const Params& p) {
  if (p.microcode_text.empty())
    return microcode::assemble(microcode::builtin("fig3_2"), "builtin:microcode/fig3_2.uc", Fig3_2::control_fields(),
                               Fig3_2::status_inputs());
  return microcode::assemble(p.microcode_text, p.microcode_file, Fig3_2::control_fields(), Fig3_2::status_inputs());
}

std::vector<std::uint64_t> cos_table(int addr_bits, int data_bits) {
  const Format fd = prom_data_format(data_bits);
  std::vector<std::uint64_t> w(Fig3_2::prom_words(addr_bits));
  for (std::size_t a = 0; a < w.size(); ++a)
    w[a] = from_double(Fig3_2::prom_value(a, addr_bits), fd, Quant::round_half_even, Overflow::saturate).bits;
  return w;
}

int whole(double v, const char* port, int lo, int hi) {
  if (!(v == std::floor(v)) || v < lo || v > hi)
    throw InputError(fmt::format("input {} must be a whole number from {} to {}, not {}", port, lo, hi, v));
  return static_cast<int>(v);
}

} // namespace

// ---------------------------------------------------------------- set-up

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

// ---------------------------------------------------------------- the scheme

const Info& Fig3_2::static_info() {
  static const Info i{"fig3_2", "Fig. 3.2", "cos γ = cos β·cos(ψ − tΔφ) along a span (PSm, PROM of cosines), microcoded"};
  return i;
}

std::vector<microcode::ControlField> Fig3_2::control_fields() {
  return {
      {"RG1.en", 1, "load RG1 ← Δφ"},
      {"RG2.en", 1, "load RG2 ← cos β"},
      {"MS.sel", 1, "PSm's load value: 0 ψ, 1 φ − ψ (Sm)"},
      {"PSm.load", 1, "load PSm from MS"},
      {"PSm.en", 1, "PSm −= RG1 (PSm's sub input, the carry-in P, is wired to 1)"},
      {"CT.clr", 1, "clear CT (address of pixel 0)"},
      {"CT.load", 1, "load CT ← m − 1 (address of the last pixel)"},
      {"CT.up", 1, "CT counts up (left part); down otherwise"},
      {"WE", 1, "write MUL's cos γ at address CT and count CT (gated off by PSm.sign)"},
  };
}

std::vector<microcode::StatusInput> Fig3_2::status_inputs() {
  return {{"PSm.sign", "PSm < 0: the part has passed the foot of H"},
          {"Sm.sign", "φ − ψ − 1 LSB < 0: ψ ≥ φ, the foot at or past N_b"},
          {"CT.tc", "CT = 0 counting down (Kin)"},
          {"Cmp.eq", "CT = m − 1"}};
}

double Fig3_2::prom_value(std::size_t a, int addr_bits) {
  const double s = std::ldexp(1.0, 2 - addr_bits);
  const double lo = std::min(static_cast<double>(a) * s, pi), hi = std::min(static_cast<double>(a + 1) * s, pi);
  return (std::cos(lo) + std::cos(hi)) / 2; // cos decreases on [0, π]: its midrange on the cell
}

std::size_t Fig3_2::prom_words(int addr_bits) {
  return static_cast<std::size_t>(std::floor(std::ldexp(pi, addr_bits - 2))) + 1;
}

Fig3_2::Fig3_2(Simulator& sim, const Params& p)
    : Schematic(sim, "fig3_2"), frac_(int_param(p, "frac_bits", 16, 8, 24)),
      addr_bits_(int_param(p, "prom_addr_bits", 14, 4, 20)), data_bits_(int_param(p, "prom_data_bits", frac_ + 2, 6, 30)),
      dphi(*this, "dphi", angle_format(frac_)), cos_beta(*this, "cos_beta", formats::unit(frac_)),
      psi(*this, "psi", angle_format(frac_)), phi(*this, "phi", angle_format(frac_)),
      m1(*this, "m1", Format::u(10, 0)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      rg1(*this, "RG1", dphi.format()), rg2(*this, "RG2", cos_beta.format()),
      sm(*this, "Sm", dphi.format()), ms(*this, "MS", dphi.format(), 2), psm(*this, "PSm", dphi.format()),
      aw(*this, "AW", dphi.format(), addr_bits_ - 2, Format::u(addr_bits_, 0)),
      prom(*this, "PROM", Format::u(addr_bits_, 0), prom_data_format(data_bits_), cos_table(addr_bits_, data_bits_),
           blocks::PastEnd::last_word),
      mul(*this, "MUL", cos_beta.format(), prom_data_format(data_bits_), formats::unit(frac_), Quant::round_half_even,
          Overflow::saturate),
      ct(*this, "CT", 10), cmp(*this, "Cmp", Format::u(10, 0)), wg(*this, "WG", Format::bit(), 2),
      fbx(*this, "FBx", Format::u(10, 0)), fbd(*this, "FBd", formats::unit(frac_)), seq(*this, "SEQ", program_of(p)) {
  check_params(p, {"frac_bits", "prom_addr_bits", "prom_data_bits"}, "fig3_2");
  for (Signal* s : {&dphi, &cos_beta, &psi, &phi, &m1}) s->set_external();
  rg1.clk(clk); rg1.d(dphi); rg1.en(seq.control("RG1.en")); rg1.clr(zero.y);
  rg2.clk(clk); rg2.d(cos_beta); rg2.en(seq.control("RG2.en")); rg2.clr(zero.y);
  // Sm = φ + ~ψ (carry-in 0): φ − ψ − 1 LSB, see the top of the file.
  sm.a(phi); sm.b(psi); sm.sub(one.y); sm.cin(zero.y);
  ms.in(0)(psi); ms.in(1)(sm.sum); ms.sel(seq.control("MS.sel"));
  psm.clk(clk); psm.d(rg1.q); psm.ld(ms.y); psm.load(seq.control("PSm.load")); psm.clr(zero.y);
  // Subtract mode for good, as the thesis has it: the addend inverted and the
  // carry input P held at logic 1 (two's complement), no control line.
  psm.en(seq.control("PSm.en")); psm.sub(one.y);
  aw.x(psm.q);
  prom.addr(aw.y);
  mul.clk(clk); mul.a(rg2.q); mul.b(prom.data);
  // WG: a negative PSm means the angle has passed the foot — this pixel
  // belongs to the other part, so neither write it nor count it.
  wg.in(0)(seq.control("WE")); wg.in(1)(zero.y); wg.sel(psm.sign);
  ct.clk(clk); ct.ld(m1); ct.load(seq.control("CT.load")); ct.clr(seq.control("CT.clr")); ct.en(wg.y);
  ct.up(seq.control("CT.up"));
  cmp.a(ct.q); cmp.b(m1);
  fbx.clk(clk); fbx.d(ct.q); fbx.valid(wg.y);
  fbd.clk(clk); fbd.d(mul.p); fbd.valid(wg.y);
  seq.clk(clk); seq.start(start);
  seq.status("PSm.sign")(psm.sign); seq.status("Sm.sign")(sm.sign); seq.status("CT.tc")(ct.tc);
  seq.status("Cmp.eq")(cmp.eq);
}

std::vector<PortSpec> Fig3_2::ports() const {
  const Format fa = dphi.format();
  return {
      {"dphi", true, Shape::scalar, fa, "Δφ = φ/(m−1), the angle between neighbouring pixels' normals (rad) → RG1", 0,
       pi, "[0, π]", {1.0 / 15}},
      {"cos_beta", true, Shape::scalar, cos_beta.format(), "cos β, H's angle to the circle N_a N_b → RG2", -1, 1,
       "[−1, 1]", {0.9}},
      {"psi", true, Shape::scalar, fa, "ψ, arc from N_a to the foot of H (rad) → PSm; also ψ ≥ φ − π", -pi, pi,
       "[−π, π] and ≥ φ − π", {0.4}},
      {"phi", true, Shape::scalar, fa, "φ, angle between N_a and N_b (rad), = (m−1)·Δφ → Sm", 0, pi, "[0, π]", {1.0}},
      {"m", true, Shape::scalar, Format::u(11, 0), "span length in pixels (m − 1 → CT)", 2, max_m,
       fmt::format("whole numbers 2–{}", max_m), {16}},
      {"cos_gamma", false, Shape::span, mul.p.format(), "cos γ per pixel, pixel i at t = i/(m−1) (frame buffer FB)", 0,
       0, "", {}},
  };
}

std::map<std::string, std::string> Fig3_2::parameters() const {
  return {{"frac_bits", std::to_string(frac_)},
          {"prom_addr_bits", std::to_string(addr_bits_)},
          {"prom_data_bits", std::to_string(data_bits_)},
          {"prom_words", std::to_string(prom.words().size())}};
}

void Fig3_2::load(const Values& in) {
  const int m = whole(get(in, "m", 1)[0], "m", 2, max_m);
  const double d = get(in, "dphi", 1)[0], ps = get(in, "psi", 1)[0], ph = get(in, "phi", 1)[0];
  const double cb = get(in, "cos_beta", 1)[0];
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
  put(dphi, "dphi", d);
  put(psi, "psi", ps);
  put(cos_beta, "cos_beta", cb);
  // φ's word is (m−1) times Δφ's word, exactly (see the top of the file).
  // Δφ's word is quantised here again, not read back from the dphi bus: a
  // write is committed only at the next update phase, so dphi.read() would
  // still hold the previous span's Δφ. (Reading it back was the cause of the
  // sweep's "no 'done'" hang: a degenerate span, Δφ = 0, after one with
  // Δφ > 0 got φ > 0, entered the left loop and PSm never went negative.)
  const Format fa = phi.format();
  const i128 phi_raw = static_cast<i128>(m - 1) * fa.raw(from_double(d, fa).bits);
  if (phi_raw > fa.raw_max()) throw InputError(fmt::format("input phi = {} does not fit {}", ph, fa.str()));
  phi.write(fa.bits_of(phi_raw));
  m1.write(static_cast<std::uint64_t>(m - 1));
  m_ = m;
  fbx.clear(m);
  fbd.clear(m);
}

Values Fig3_2::outputs() const {
  // The frame buffer: each write lands at its address; a pixel never written
  // reads NaN (it cannot happen within the set-up contract).
  std::vector<double> out(m_, std::numeric_limits<double>::quiet_NaN());
  const auto& x = fbx.words();
  const auto v = fbd.values();
  for (std::size_t k = 0; k < x.size() && k < v.size(); ++k)
    if (x[k] < out.size()) out[x[k]] = v[k];
  return {{"cos_gamma", out}};
}

Values Fig3_2::reference(const Values& in) const {
  const int m = static_cast<int>(in.at("m")[0]);
  const double d = in.at("dphi")[0], ps = in.at("psi")[0], cb = in.at("cos_beta")[0];
  std::vector<double> out(m);
  for (int i = 0; i < m; ++i) out[i] = cb * std::cos(ps - i * d);
  return {{"cos_gamma", out}};
}

Values Fig3_2::inputs_for(const angular::Vec3& na, const angular::Vec3& nb, const angular::Vec3& h, int m) {
  const auto s = angular::span_setup(na, nb, h, m);
  return {{"dphi", {s.dphi}}, {"cos_beta", {s.cos_beta}}, {"psi", {s.psi}}, {"phi", {s.phi}},
          {"m", {static_cast<double>(m)}}};
}

std::vector<Values> Fig3_2::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                         const std::map<std::string, Range>& ranges) const {
  // Spans as the renderer makes them: end normals at an angle in [0, 90°], H
  // random, m over its whole domain 2–1024 (--param m=LO:HI narrows it). The
  // first half is a grid over angle × length, the rest random.
  Range ra{0, pi / 2}, rm{2, double(max_m)};
  if (auto it = ranges.find("phi"); it != ranges.end()) ra = it->second;
  if (auto it = ranges.find("m"); it != ranges.end()) rm = it->second;
  rm.lo = std::clamp(std::ceil(rm.lo), 2.0, double(max_m));
  rm.hi = std::clamp(std::floor(rm.hi), rm.lo, double(max_m));
  Rng rng(seed);
  std::vector<Values> out;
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
    const double angle = std::min(ra.lo + (ra.hi - ra.lo) * ta, pi - 1e-6);
    // Span lengths spread geometrically, as spans in a frame are.
    const int m = static_cast<int>(std::lround(rm.lo * std::pow(rm.hi / rm.lo, tm)));
    auto [na, nb] = angular::random_pair(rng, angle);
    out.push_back(inputs_for(na, nb, angular::random_unit(rng), m));
  }
  return out;
}

std::vector<Table> Fig3_2::sweep_analysis(std::size_t samples) {
  // Error against PROM size: the address width sets the angle resolution
  // (bound 2^(1−A)), the data width the word rounding (2^−(D−1)). Each row
  // is a fresh instance at this one's frac_bits.
  const std::size_t n = std::clamp<std::size_t>(samples / 4, 20, 250);
  Table t;
  t.title = fmt::format("fig3_2: error against PROM size ({} spans per row, frac_bits {}, angles 0–90°, m 2–{})", n,
                        frac_, max_m);
  t.columns = {"addr bits", "data bits", "words", "PROM kbit", "max abs err", "mean abs err", "bound", "max LSB"};
  std::vector<std::pair<int, int>> rows;
  for (int a : {8, 10, 12, 14, 16, 18}) rows.push_back({a, frac_ + 2});
  for (int d : {8, 10, 12, 14, 16, 20}) rows.push_back({addr_bits_, d});
  for (auto [a, d] : rows) {
    Params p;
    p.values = {{"frac_bits", std::to_string(frac_)},
                {"prom_addr_bits", std::to_string(a)},
                {"prom_data_bits", std::to_string(d)}};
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
    const double lsb = std::ldexp(1.0, -frac_);
    // Derived bound (the top of the file; tests/blocks/ch3_angular_test.cpp checks it
    // span by span): PROM cell + PROM word rounding + cos β and MUL rounding +
    // the angle's drift, (m + 2) half angle LSBs, at the largest m.
    const double bound = std::ldexp(1.0, 1 - a) + std::ldexp(1.0, -(d - 1)) + lsb +
                         (max_m + 2) * std::ldexp(1.0, -(frac_ + 11));
    const std::size_t words = prom_words(a);
    t.rows.push_back({std::to_string(a), std::to_string(d), std::to_string(words),
                      fmt::format("{:.1f}", double(words * d) / 1000), fmt::format("{:.3e}", max_err),
                      fmt::format("{:.3e}", count ? sum_err / count : 0.0), fmt::format("{:.3e}", bound),
                      fmt::format("{:.1f}", max_err / lsb)});
  }
  return {t};
}

std::unique_ptr<Schematic> make_fig3_2(Simulator& sim, const Params& p) { return std::make_unique<Fig3_2>(sim, p); }

} // namespace hwsim::schematics
