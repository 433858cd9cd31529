// Fig. 3.5 netlist, the thesis's step-cosine approximation, and the analyses.
//
// Formats (F = frac_bits, default 29):
//  - intensities I (RG1, RG3, Sm, MUL's product, the I(0)/I(1) buses):
//    s3.F. A dot product of unit vectors lies in [−1, 1], but 2I·cos θ
//    reaches ±2 and the adder's operands share its format: two integer bits
//    and the sign.
//  - cos θ (RG2): u1.F, θ ∈ [0, 90°].
//  - MUL rounds half-even; Sm saturates (it cannot overflow in the domain).
//
// Why F = 29 (32-bit words, a 32×30 multiplier): the recurrence amplifies
// rounding. Let u = 2^−(F+1), x(t) the exact recurrence through the exact
// I(0), I(1), cos θ, with |x(t)| ≤ A (A ≤ 1 for a dot product of unit
// vectors), and e(t) the hardware's error. Then
//   e(t+1) = 2ĉ·e(t) − e(t−1) + r(t),  r(t) = MUL's rounding + 2(ĉ − c)·x(t),
// |MUL's rounding| ≤ u, |ĉ − c| ≤ u, e(0), e(1) the inputs' roundings (≤ u).
// A disturbance at step k reaches step t as r(k)·U_{t−k−1}(ĉ), U the Chebyshev
// polynomial of the second kind, |U_n| ≤ n + 1; e(0), e(1) reach it through
// −U_{t−2} and U_{t−1}. Summed:
//   |e(t)| ≤ u·(t(t−1)/2 + 2A·t(t−1)/2 + 2t − 1) ≤ u·(1.5·t(t−1) + 2t − 1).
// Against the thesis's approximation ĉ − c is (cos φ − 1)/(m−1)² + 1 −
// cos(φ/(m−1)) ≈ θ²φ²/24 (θ = φ/(m−1)) in place of u: at the last pixel that
// term alone is up to A·φ⁴/24, 0.25 at φ = 90°, whatever m is — the
// endpoint drift, which extra bits cannot remove.
// For the last pixel of a 1024-pixel span the bound is 1.57·10⁶·u: F = 29
// keeps it under 2^−9, half an 8-bit colour step, over the whole domain
// (the bound allows m ≤ 209 at F = 24, 836 at 28; F = 24 is measured 3·10⁻²
// off at m = 1024). `hwsim sweep fig3_5` tabulates the measured error against
// F and m beside the F the bound asks for; tests/blocks/ch3_angular_test.cpp checks
// the bound pixel by pixel.
//
// Where the thesis (§3.3, Fig. 3.5) is unclear or silent, and what is built:
//  - It writes cos(φ/m) and CT ← m − 2 for a half-open span of m steps; the
//    span here includes both ends, so θ = φ/(m − 1), and the approximation
//    is (cos φ − 1)/(m − 1)² + 1 (cos=thesis). CT ← m − 2 stays right: the two
//    software pixels plus m − 2 computed ones are m.
//  - It loads RG1, RG3 "with the first two pixels' intensities" without a
//    path: multiplexers MS1, MS3 pick the host's I(0), I(1) on the load clock
//    and RG3, Sm afterwards.
//  - It does not say where the intensities leave: the frame buffer takes RG1,
//    the oldest value, every clock, so I(0) and I(1) leave the same way and
//    the block writes m values in m + 1 clocks.
//  - Its approximation of cos(φ/m) is only the first two Taylor terms of
//    cos φ scaled; the endpoint drift it causes (below) is not mentioned.
//
// The same block serves N·H (thesis §3.3, last paragraph; its OCR reads
// "H·L", a constant along the span — the paragraph before names H·N): the
// recurrence N(t+1) = 2N(t)·cos θ − N(t−1) holds for the slerp normal, and a
// dot product with a constant vector V is linear, so N(t)·V obeys it too,
// whatever V is. Load I(0) = N_a·H, I(1) = N(θ)·H (inputs_for does that for
// any V); the outputs are then cos γ per pixel, as Fig. 3.2 gives. The thesis
// runs both products on one block with RG2 (cos θ) shared: a second bank
// RG1, RG3, MUL, Sm beside this one. `hwsim sweep fig3_5` compares the two on
// the same N·H spans.
#include "blocks/figures/ch3/fig3_5.hpp"

#include "blocks/figures/ch3/fig3_2.hpp"
#include "microcode/assembler.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics {

namespace {

constexpr double pi = std::numbers::pi;

int frac_of(const Params& p) {
  auto it = p.values.find("frac_bits");
  if (it == p.values.end()) return 29;
  try {
    std::size_t used = 0;
    int f = std::stoi(it->second, &used);
    if (used != it->second.size() || f < 8 || f > 48) throw std::invalid_argument("");
    return f;
  } catch (...) {
    throw InputError(fmt::format("frac_bits must be a whole number from 8 to 48, not '{}'", it->second));
  }
}

bool thesis_of(const Params& p) {
  auto it = p.values.find("cos");
  const std::string s = it == p.values.end() ? "exact" : it->second;
  if (s != "exact" && s != "thesis") throw InputError(fmt::format("cos must be 'exact' or 'thesis', not '{}'", s));
  return s == "thesis";
}

Format value_format(int f) { return Format::s(f + 3, f); }
Format cos_format(int f) { return Format::u(f + 1, f); }

microcode::Program program_of(const Params& p) {
  if (p.microcode_text.empty())
    return microcode::assemble(microcode::builtin("fig3_5"), "builtin:microcode/fig3_5.uc", Fig3_5::control_fields(),
                               Fig3_5::status_inputs());
  return microcode::assemble(p.microcode_text, p.microcode_file, Fig3_5::control_fields(), Fig3_5::status_inputs());
}

int whole(double v, const char* port, int lo, int hi) {
  if (!(v == std::floor(v)) || v < lo || v > hi)
    throw InputError(fmt::format("input {} must be a whole number from {} to {}, not {}", port, lo, hi, v));
  return static_cast<int>(v);
}

// θ of the reference: the exact step the inputs describe.
double theta_of(const Values& in, bool thesis, int m) {
  return thesis ? in.at("phi")[0] / (m - 1) : std::acos(std::clamp(in.at("cos_step")[0], -1.0, 1.0));
}

// K(t): the derived bound on pixel t's error in units of u = 2^−(F+1), for
// |x| ≤ 1 and an exact step cosine (the top of the file).
double bound_factor(int t) { return 1.5 * t * (t - 1.0) + 2.0 * t - 1; }

double closed_form_theta(double i0, double i1, double theta, int t) {
  const double s = std::sin(theta);
  const double u = s > 0 ? std::sin(t * theta) / s : t; // U_{t−1}(cos θ) → t as θ → 0
  return i0 * std::cos(t * theta) + (i1 - std::cos(theta) * i0) * u;
}

} // namespace

const Info& Fig3_5::static_info() {
  static const Info i{"fig3_5", "Fig. 3.5",
                      "diffuse N·L by the spherical-angular recurrence (serves N·H too: it is linear), microcoded"};
  return i;
}

std::vector<microcode::ControlField> Fig3_5::control_fields() {
  return {
      {"MS.sel", 1, "MS1/MS3 pass the host's I(0), I(1) (set-up) instead of RG3, Sm"},
      {"RG1.en", 1, "load RG1 from MS1"},
      {"RG2.en", 1, "load RG2 ← cos θ"},
      {"RG3.en", 1, "load RG3 from MS3"},
      {"CT.load", 1, "load CT ← m − 2"},
      {"CT.en", 1, "count CT down"},
      {"FB.we", 1, "write RG1 to the frame buffer (next pixel)"},
  };
}

std::vector<microcode::StatusInput> Fig3_5::status_inputs() { return {{"CT.tc", "Kin: CT = 0"}}; }

double Fig3_5::thesis_cos(double phi, int m) { return (std::cos(phi) - 1) / ((m - 1.0) * (m - 1.0)) + 1; }

double Fig3_5::closed_form(double i0, double i1, double c, int t) {
  return closed_form_theta(i0, i1, std::acos(std::clamp(c, -1.0, 1.0)), t);
}

Fig3_5::Fig3_5(Simulator& sim, const Params& p)
    : Schematic(sim, "fig3_5"), frac_(frac_of(p)), thesis_(thesis_of(p)), i0(*this, "i0", value_format(frac_)),
      i1(*this, "i1", value_format(frac_)), cos_bus(*this, "cos", cos_format(frac_)), m2(*this, "m2", Format::u(10, 0)),
      zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      ms1(*this, "MS1", value_format(frac_), 2), ms3(*this, "MS3", value_format(frac_), 2),
      rg1(*this, "RG1", value_format(frac_)), rg2(*this, "RG2", cos_format(frac_)),
      rg3(*this, "RG3", value_format(frac_)), x2(*this, "X2", value_format(frac_), 1),
      mul(*this, "MUL", x2.y.format(), cos_format(frac_), value_format(frac_), Quant::round_half_even,
          Overflow::saturate),
      sm(*this, "Sm", value_format(frac_), Overflow::saturate), ct(*this, "CT", 10),
      fb(*this, "FB", value_format(frac_)), seq(*this, "SEQ", program_of(p)) {
  check_params(p, {"frac_bits", "cos"}, "fig3_5");
  for (Signal* s : {&i0, &i1, &cos_bus, &m2}) s->set_external();
  ms1.in(0)(rg3.q); ms1.in(1)(i0); ms1.sel(seq.control("MS.sel"));
  ms3.in(0)(sm.sum); ms3.in(1)(i1); ms3.sel(seq.control("MS.sel"));
  rg1.clk(clk); rg1.d(ms1.y); rg1.en(seq.control("RG1.en")); rg1.clr(zero.y);
  rg2.clk(clk); rg2.d(cos_bus); rg2.en(seq.control("RG2.en")); rg2.clr(zero.y);
  rg3.clk(clk); rg3.d(ms3.y); rg3.en(seq.control("RG3.en")); rg3.clr(zero.y);
  x2.x(rg3.q);
  mul.clk(clk); mul.a(x2.y); mul.b(rg2.q);
  // Sm = MUL − RG1: the subtractor is an adder with b inverted and carry-in 1.
  sm.a(mul.p); sm.b(rg1.q); sm.sub(one.y); sm.cin(one.y);
  ct.clk(clk); ct.ld(m2); ct.load(seq.control("CT.load")); ct.clr(zero.y); ct.en(seq.control("CT.en"));
  ct.up(zero.y);
  fb.clk(clk); fb.d(rg1.q); fb.valid(seq.control("FB.we"));
  seq.clk(clk); seq.start(start); seq.status("CT.tc")(ct.tc);
}

std::vector<PortSpec> Fig3_5::ports() const {
  const Format fv = i0.format();
  std::vector<PortSpec> p{
      {"i0", true, Shape::scalar, fv, "I(0) = N_a·L (or N_a·H), from software → RG1", -1, 1, "[−1, 1]", {0.6}},
      {"i1", true, Shape::scalar, fv, "I(1) = N(1/(m−1))·L, the second pixel, from software → RG3", -1, 1, "[−1, 1]",
       {0.6 * std::cos(0.1) + 0.8 * std::sin(0.1)}},
  };
  if (thesis_)
    p.push_back({"phi", true, Shape::scalar, Format::u(2 + frac_, frac_),
                 "φ between N_a and N_b (rad); the set-up puts (cos φ − 1)/(m−1)² + 1 into RG2", 0, pi / 2,
                 "[0, π/2]", {1.5}});
  else
    p.push_back({"cos_step", true, Shape::scalar, cos_bus.format(), "cos θ, θ = φ/(m−1) the per-pixel angle → RG2", 0,
                 1, "[0, 1] (θ ≤ 90°)", {std::cos(0.1)}});
  p.push_back({"m", true, Shape::scalar, Format::u(11, 0), "span length in pixels (m − 2 → CT)", 2, max_m,
               fmt::format("whole numbers 2–{}", max_m), {16}});
  p.push_back({"i", false, Shape::span, fb.d.format(), "I per pixel, pixel i at t = i/(m−1) (frame buffer FB)", 0, 0,
               "", {}});
  return p;
}

std::map<std::string, std::string> Fig3_5::parameters() const {
  return {{"frac_bits", std::to_string(frac_)}, {"cos", thesis_ ? "thesis" : "exact"}};
}

void Fig3_5::load(const Values& in) {
  const int m = whole(get(in, "m", 1)[0], "m", 2, max_m);
  const double a = get(in, "i0", 1)[0], b = get(in, "i1", 1)[0];
  const double c = thesis_ ? thesis_cos(get(in, "phi", 1)[0], m) : get(in, "cos_step", 1)[0];
  put(i0, "i0", a);
  put(i1, "i1", b);
  put(cos_bus, thesis_ ? "phi" : "cos_step", c);
  // The recurrence's values with the word RG2 will hold: a sinusoid of
  // amplitude |(i0, (i1 − c·i0)/sin θ)|. Past ±2, 2I·cos θ leaves MUL's range;
  // true dot products never get there, so such inputs are not a span's.
  // The words as the registers will hold them, quantised here: the buses'
  // writes are committed only at the next update phase, so reading them back
  // (i0.to_double()) would give the previous span's values.
  const double cq = cos_bus.format().to_double(from_double(c, cos_bus.format()).bits);
  const double i0q = i0.format().to_double(from_double(a, i0.format()).bits);
  const double i1q = i1.format().to_double(from_double(b, i1.format()).bits);
  double peak = 0;
  for (int t = 0; t < m; ++t) peak = std::max(peak, std::fabs(closed_form(i0q, i1q, cq, t)));
  if (peak > 1.9)
    throw InputError(fmt::format("inputs i0 = {}, i1 = {} with cos θ = {} make values up to {:.3g} over {} pixels, "
                                 "beyond the datapath's ±2: i1 is not the next pixel of a span through i0",
                                 a, b, c, peak, m));
  m2.write(static_cast<std::uint64_t>(m - 2));
  m_ = m;
  fb.clear(m);
}

Values Fig3_5::outputs() const { return {{"i", fb.values()}}; }

Values Fig3_5::reference(const Values& in) const {
  const int m = static_cast<int>(in.at("m")[0]);
  const double th = theta_of(in, thesis_, m);
  std::vector<double> out(m);
  for (int t = 0; t < m; ++t) out[t] = closed_form_theta(in.at("i0")[0], in.at("i1")[0], th, t);
  return {{"i", out}};
}

Values Fig3_5::inputs_for(const std::array<double, 3>& na, const std::array<double, 3>& nb,
                          const std::array<double, 3>& v, int m, bool thesis) {
  const double phi = std::atan2(std::sqrt(std::max(0.0, 1 - angular::dot(na, nb) * angular::dot(na, nb))),
                                angular::dot(na, nb));
  Values in{{"i0", {angular::dot(na, v)}},
            {"i1", {angular::dot(angular::slerp(na, nb, 1.0 / (m - 1)), v)}},
            {"m", {static_cast<double>(m)}}};
  if (thesis) in["phi"] = {phi};
  else in["cos_step"] = {std::cos(phi / (m - 1))};
  return in;
}

std::vector<SweepDimension> Fig3_5::sweep_dimensions() const {
  // The span's angle φ (not an input: i0, i1 and cos_step are set up from
  // it) and m; φ up to 90°, cos_step's domain.
  auto d = scalar_dimensions({"m"});
  d.insert(d.begin(), SweepDimension{"phi", 0, pi / 2, "[0, π/2] (the angle between the span's end normals, rad)"});
  return d;
}

std::vector<Values> Fig3_5::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                         const std::map<std::string, Range>& ranges) const {
  // End normals at an angle in [0, 90°] (phi's range under cos=thesis), a
  // random light direction, m over its whole domain 2–1024, spread
  // geometrically. The same seed gives the same spans under both cos variants.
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
    // Just inside 90°: φ is recomputed from the vectors, and a rounding past
    // π/2 would leave phi's documented domain.
    const double angle = std::clamp(ra.lo + (ra.hi - ra.lo) * ta, 0.0, pi / 2 - 1e-12);
    const int m = static_cast<int>(std::lround(rm.lo * std::pow(rm.hi / rm.lo, tm)));
    auto [na, nb] = angular::random_pair(rng, angle);
    out.push_back(inputs_for(na, nb, angular::random_unit(rng), m, thesis_));
  }
  return out;
}

std::vector<Table> Fig3_5::sweep_analysis(std::size_t samples) {
  std::vector<Table> tables;
  auto make = [&](int frac, bool thesis) {
    Params p;
    p.values = {{"frac_bits", std::to_string(frac)}, {"cos", thesis ? "thesis" : "exact"}};
    return legacy::instantiate("fig3_5", p);
  };
  // 1. The thesis's cos(φ/(m−1)) ≈ (cos φ − 1)/(m−1)² + 1 is cos's Taylor
  // series with the φ⁴ term divided by (m−1)² instead of (m−1)⁴: it is high
  // by ≈ φ⁴/(24(m−1)²), so each step's angle is short by ≈ φ³/(24(m−1)²)
  // and the span's end by ≈ φ³/24 whatever m is. The hardware rows run
  // I(t) = cos(tθ) and sin(tθ) (L = N_a and L along the span's tangent).
  {
    Table t;
    t.title = fmt::format("fig3_5: endpoint drift of the thesis's cos(φ/(m−1)) ≈ (cos φ − 1)/(m−1)² + 1 (frac_bits {})",
                          frac_);
    t.columns = {"φ°", "m", "cos θ exact", "thesis", "end angle drift°", "φ³/24 (°)", "end err thesis", "end err exact",
                 "max err thesis"};
    auto thesis_hw = make(frac_, true), exact_hw = make(frac_, false);
    for (double deg : {15.0, 30.0, 45.0, 60.0, 75.0, 90.0})
      for (int m : {4, 16, 64, 256, 1024}) {
        const double phi = deg * pi / 180, th = phi / (m - 1);
        const double ct = thesis_cos(phi, m);
        const double drift = (m - 1) * (th - std::acos(ct));
        double end_t = 0, end_e = 0, max_t = 0;
        for (int phase = 0; phase < 2; ++phase) {
          const double a = phase ? 0.0 : 1.0, b = phase ? std::sin(th) : std::cos(th);
          Values vt{{"i0", {a}}, {"i1", {b}}, {"phi", {phi}}, {"m", {double(m)}}};
          Values ve{{"i0", {a}}, {"i1", {b}}, {"cos_step", {std::cos(th)}}, {"m", {double(m)}}};
          thesis_hw.top->run(vt);
          exact_hw.top->run(ve);
          const auto ht = thesis_hw.top->outputs().at("i"), he = exact_hw.top->outputs().at("i");
          const auto rt = thesis_hw.top->reference(vt).at("i");
          end_t = std::max(end_t, std::fabs(ht.back() - rt.back()));
          end_e = std::max(end_e, std::fabs(he.back() - rt.back()));
          for (std::size_t i = 0; i < ht.size(); ++i) max_t = std::max(max_t, std::fabs(ht[i] - rt[i]));
        }
        t.rows.push_back({fmt::format("{:.0f}", deg), std::to_string(m), fmt::format("{:.9f}", std::cos(th)),
                          fmt::format("{:.9f}", ct), fmt::format("{:.4f}", drift * 180 / pi),
                          fmt::format("{:.4f}", std::pow(phi, 3) / 24 * 180 / pi), fmt::format("{:.3e}", end_t),
                          fmt::format("{:.3e}", end_e), fmt::format("{:.3e}", max_t)});
      }
    tables.push_back(std::move(t));
  }
  // 2. Fraction bits against span length (cos=exact, so only the fixed
  // point counts): max abs error over random spans, φ 0–90°.
  {
    const std::size_t n = std::clamp<std::size_t>(samples / 20, 4, 24);
    const std::vector<int> lengths{16, 64, 256, 1024};
    const std::vector<int> fracs{12, 16, 20, 24, 28, 32, 36, 40};
    Table t;
    t.title = fmt::format("fig3_5: max abs error against frac_bits (cos=exact, {} spans per cell, φ 0–90°)", n);
    t.columns = {"frac_bits"};
    for (int m : lengths) t.columns.push_back(fmt::format("m={}", m));
    std::vector<std::vector<double>> err(fracs.size(), std::vector<double>(lengths.size(), 0));
    for (std::size_t fi = 0; fi < fracs.size(); ++fi) {
      auto inst = make(fracs[fi], false);
      for (std::size_t li = 0; li < lengths.size(); ++li) {
        const Range r{double(lengths[li]), double(lengths[li])};
        for (const auto& in : inst.top->sweep_inputs(n, 11, {{"m", r}})) {
          inst.top->run(in);
          const auto hw = inst.top->outputs().at("i"), ref = inst.top->reference(in).at("i");
          for (std::size_t i = 0; i < hw.size(); ++i) err[fi][li] = std::max(err[fi][li], std::fabs(hw[i] - ref[i]));
        }
      }
      std::vector<std::string> row{std::to_string(fracs[fi])};
      for (double e : err[fi]) row.push_back(fmt::format("{:.2e}", e));
      t.rows.push_back(row);
    }
    // The bits a span needs for a given error: the error halves per bit, so
    // read it off the first row at or below the target.
    for (double target : {1.0 / 512, 1e-4}) {
      std::vector<std::string> row{target > 1e-3 ? "measured: F for ≤2^−9" : "measured: F for ≤1e−4"};
      for (std::size_t li = 0; li < lengths.size(); ++li) {
        std::string cell = fmt::format(">{}", fracs.back());
        for (std::size_t fi = 0; fi < fracs.size(); ++fi)
          if (err[fi][li] <= target) {
            const double need = fracs[fi] - std::floor(std::log2(target / std::max(err[fi][li], 1e-300)));
            const int floor_bits = fi ? fracs[fi - 1] + 1 : fracs.front(); // the row above did not reach it
            cell = std::to_string(std::max(floor_bits, static_cast<int>(need)));
            break;
          }
        row.push_back(cell);
      }
      t.rows.push_back(row);
    }
    // What the derived bound (the top of the file) guarantees: the smallest F
    // with u·K(m − 1) ≤ target, u = 2^−(F+1).
    for (double target : {1.0 / 512, 1e-4}) {
      std::vector<std::string> row{target > 1e-3 ? "bound: F for ≤2^−9" : "bound: F for ≤1e−4"};
      for (int m : lengths)
        row.push_back(std::to_string(static_cast<int>(std::ceil(std::log2(bound_factor(m - 1) / target) - 1))));
      t.rows.push_back(row);
    }
    tables.push_back(std::move(t));
  }
  // 3. The same block on N·H (cos=exact, this instance's F): the recurrence
  // through N_a·H and N(θ)·H against N(t)·H on the slerp, beside Fig. 3.2's
  // cos γ on the same spans (its default formats), and the bound's u·K.
  {
    const std::size_t n = std::clamp<std::size_t>(samples / 20, 4, 24);
    Table t;
    t.title = fmt::format("fig3_5 on N·H: max |I(t) − N(t)·H| against fig3_2's cos γ on the same spans "
                          "({} spans per row, φ 0–90°, H random; fig3_5 frac_bits {})",
                          n, frac_);
    t.columns = {"m", "fig3_5 N·H", "bound u·K(m−1)", "fig3_2 cos γ", "fig3_5 clk/px", "fig3_2 clk/px"};
    auto rec = make(frac_, false);
    auto f32 = legacy::instantiate("fig3_2");
    for (int m : {16, 64, 256, 1024}) {
      Rng rng(29 + static_cast<std::uint64_t>(m));
      double e5 = 0, e2 = 0;
      std::uint64_t c5 = 0, c2 = 0;
      for (std::size_t k = 0; k < n; ++k) {
        auto [na, nb] = angular::random_pair(rng, rng.uniform(0, pi / 2 - 1e-12));
        const angular::Vec3 h = angular::random_unit(rng);
        const Values in5 = inputs_for(na, nb, h, m, false), in2 = Fig3_2::inputs_for(na, nb, h, m);
        c5 += rec.top->run(in5);
        c2 += f32.top->run(in2);
        const auto o5 = rec.top->outputs().at("i"), o2 = f32.top->outputs().at("cos_gamma");
        for (int i = 0; i < m; ++i) {
          const double ref = angular::dot(angular::slerp(na, nb, double(i) / (m - 1)), h);
          e5 = std::max(e5, std::fabs(o5[i] - ref));
          e2 = std::max(e2, std::fabs(o2[i] - ref));
        }
      }
      const double px = double(n) * m;
      t.rows.push_back({std::to_string(m), fmt::format("{:.2e}", e5),
                        fmt::format("{:.2e}", std::ldexp(bound_factor(m - 1), -(frac_ + 1))),
                        fmt::format("{:.2e}", e2), fmt::format("{:.3f}", double(c5) / px),
                        fmt::format("{:.3f}", double(c2) / px)});
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

std::unique_ptr<Schematic> make_fig3_5(Simulator& sim, const Params& p) { return std::make_unique<Fig3_5>(sim, p); }

} // namespace hwsim::schematics
