// baseline_specular netlist, reference and analyses.
//
// Formats (F = frac_bits, default 16; g = guard_bits, default 0):
//  - N_a, N_b, H: s2.F; the interpolator as baseline_norm's (v, Δv s3.(F+10),
//    Δt u1.(F+10), v cut to s3.(F+4) for the normaliser); N = v/|v| s2.F.
//  - MULH rounds each N_i·H_i half-even to s2.F; SmH sums them, saturating
//    (|N·H| ≤ 1 plus a few LSB).
//  - cos γ = max(0, N·H): CMP compares N·H with 0, BK passes it or zero.
//  - COSN: X and P in s2.(F+g), n u8.0 (exponents 0–255); W = RGP.
//  - ks u1.F; MUL3–MUL5 round W·ks half-even to u1.F.
//
// Timing: COSN samples cos γ and n on its start clock, so the interpolator
// steps to the next pixel on that same edge and the normaliser and N·H settle
// while COSN works. WG and WO hold the span's GO and OUT.we off while COSN is
// busy (a control gated by a status, as Fig. 3.2's WG): the `pix` instruction
// repeats until COSN is idle, then in one clock writes the last pixel's W
// (still in RGP during COSN's load clock) and starts the next pixel. A pixel
// every k = CosnUnit::clocks(n) clocks, m·k + 3 a span. A pixel a clock would
// take the powering unrolled into 8 pipelined passes of two multipliers (n ≤
// 255): 16 multipliers instead of 2 — the price of exact cos^n at full rate.
//
// The error, derived in tests/blocks/ch3_angular_test.cpp: N is off by a few LSB,
// cos γ by about √3 times that, and W = cos^n γ by up to n times cos γ's
// error (d(c^n)/dc = n·c^(n−1) ≤ n), plus COSN's own ½(n + bit length) LSB
// of s2.(F+g). Exact cos^n costs log2(n) bits of the cos γ word's accuracy.
#include "blocks/figures/ch3/baseline_specular.hpp"

#include "blocks/figures/ch2/norm_common.hpp"
#include "blocks/figures/ch3/specular_model.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

namespace {

Format unit_f(int f) { return Format::s(f + 2, f); }
Format ks_f(int f) { return Format::u(f + 1, f); }

// The lobe probe: with cos_gamma given, a flat two-pixel span N_a = N_b = z
// and H = (sin γ, 0, cos γ), so N·H = cos γ and every pixel's W is cos^n γ
// through the whole path (interpolator, normaliser, N·H, COSN) — how
// `hwsim models` sweeps it over γ beside the specular models. Otherwise the
// inputs as given.
Values span_of(const Values& in) {
  auto it = in.find("cos_gamma");
  if (it == in.end()) return in;
  if (it->second.size() != 1)
    throw InputError(fmt::format("input cos_gamma takes 1 value, got {}", it->second.size()));
  const double c = it->second[0];
  if (!(c >= -1 && c <= 1)) throw InputError(fmt::format("input cos_gamma = {} is not a cosine", c));
  Values out = in;
  out.erase("cos_gamma");
  out["na"] = out["nb"] = {0, 0, 1};
  out["h"] = {std::sqrt(1 - c * c), 0, c};
  out["m"] = {2};
  return out;
}

int whole(double v, const char* port, int lo, int hi) {
  if (!(v == std::floor(v)) || v < lo || v > hi)
    throw InputError(fmt::format("input {} must be a whole number from {} to {}, not {}", port, lo, hi, v));
  return static_cast<int>(v);
}

} // namespace

const Info& BaselineSpecular::static_info() {
  static const Info i{"baseline_specular", "baseline",
                      "conventional specular: interpolated normal normalised per pixel, N·H, exact cos^n, microcoded"};
  return i;
}

std::vector<microcode::ControlField> BaselineSpecular::control_fields() {
  return {
      {"VA.load", 1, "load VA with N_a"},
      {"CT.load", 1, "load CT with m − 1"},
      {"GO", 1, "start COSN on this pixel's cos γ, VA += Δv, CT−− (held off while COSN is busy: WG)"},
      {"OUT.we", 1, "write COSN's W and the R, G, B products (held off while COSN is busy: WO)"},
  };
}

std::vector<microcode::StatusInput> BaselineSpecular::status_inputs() {
  return {{"more", "CT ≠ 0 or COSN busy (MSL): a pixel is still to start"}, {"COSN.busy", "COSN is computing"}};
}

BaselineSpecular::BaselineSpecular(Simulator& sim, const Params& p)
    : Schematic(sim, "baseline_specular"), frac_(normc::frac_bits(p)),
      seed_bits_(normc::int_param(p, "seed_bits", 6, 3, 12)), nr_(normc::int_param(p, "nr", 2, 0, 4)),
      guard_(normc::int_param(p, "guard_bits", 0, 0, 16)), nax(*this, "nax", unit_f(frac_)),
      nay(*this, "nay", unit_f(frac_)), naz(*this, "naz", unit_f(frac_)), nbx(*this, "nbx", unit_f(frac_)),
      nby(*this, "nby", unit_f(frac_)), nbz(*this, "nbz", unit_f(frac_)), hx(*this, "hx", unit_f(frac_)),
      hy(*this, "hy", unit_f(frac_)), hz(*this, "hz", unit_f(frac_)), ksr(*this, "ksr", ks_f(frac_)),
      ksg(*this, "ksg", ks_f(frac_)), ksb(*this, "ksb", ks_f(frac_)), n(*this, "n", Format::u(8, 0)),
      m(*this, "m", Format::u(9, 0)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      zc(*this, "ZC", unit_f(frac_), 0),
      seq(*this, "SEQ", normc::program_of(p, "baseline_specular", control_fields(), status_inputs())),
      one9(*this, "ONE9", Format::u(9, 0), 1), decm(*this, "DECM", Format::u(9, 0)),
      prom(*this, "PROM", Format::u(9, 0), BaselineNorm::t_format(frac_),
           normc::reciprocal_words(BaselineNorm::t_format(frac_)), blocks::PastEnd::last_word),
      ct(*this, "CT", 9), smd(*this, "SmD", unit_f(frac_), unit_f(frac_), Format::s(frac_ + 3, frac_)),
      muld(*this, "MULD", Format::s(frac_ + 3, frac_), BaselineNorm::t_format(frac_), BaselineNorm::v_format(frac_),
           Quant::round_half_even, Overflow::saturate),
      naw(*this, "NAW", unit_f(frac_), 0, BaselineNorm::v_format(frac_)),
      va(*this, "VA", BaselineNorm::v_format(frac_), Overflow::saturate),
      vt(*this, "VT", BaselineNorm::v_format(frac_), 0, Format::s(frac_ + 7, frac_ + 4)),
      norm(*this, "NORM", clk, {&vt.x.y, &vt.y.y, &vt.z.y}, frac_, seed_bits_, nr_),
      mulh(*this, "MULH", unit_f(frac_), unit_f(frac_), unit_f(frac_), Quant::round_half_even, Overflow::saturate),
      smh(*this, "SmH", unit_f(frac_), 3, unit_f(frac_), Overflow::saturate), cmp(*this, "CMP", unit_f(frac_)),
      bk(*this, "BK", unit_f(frac_)),
      cosn(*this, "COSN", unit_f(frac_), unit_f(frac_ + guard_), n.format(), CosnUnit::program()),
      wg(*this, "WG", Format::bit(), 2), wo(*this, "WO", Format::bit(), 2), msl(*this, "MSL", Format::bit(), 2),
      mul3(*this, "MUL3", unit_f(frac_ + guard_), ks_f(frac_), ks_f(frac_), Quant::round_half_even,
           Overflow::saturate),
      mul4(*this, "MUL4", unit_f(frac_ + guard_), ks_f(frac_), ks_f(frac_), Quant::round_half_even,
           Overflow::saturate),
      mul5(*this, "MUL5", unit_f(frac_ + guard_), ks_f(frac_), ks_f(frac_), Quant::round_half_even,
           Overflow::saturate),
      out(*this, "OUT", unit_f(frac_ + guard_)), outs(*this, "OUTS", ks_f(frac_)) {
  check_params(p, {"frac_bits", "seed_bits", "nr", "guard_bits"}, "baseline_specular");
  for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz, &hx, &hy, &hz, &ksr, &ksg, &ksb, &n, &m}) s->set_external();
  seq.clk(clk);
  seq.start(start);
  // The gates: a control passes only while COSN is idle (sel = busy picks ZERO).
  const Signal& busy = cosn.seq.busy;
  wg.in(0)(seq.control("GO")); wg.in(1)(zero.y); wg.sel(busy);
  wo.in(0)(seq.control("OUT.we")); wo.in(1)(zero.y); wo.sel(busy);
  // The span's interpolator, as baseline_norm's.
  decm.a(m); decm.b(one9.y); decm.sub(one.y); decm.cin(one.y);
  prom.addr(decm.sum);
  ct.clk(clk); ct.ld(decm.sum); ct.load(seq.control("CT.load")); ct.en(wg.y);
  ct.up(zero.y); ct.clr(zero.y);
  const Signal* na[] = {&nax, &nay, &naz};
  const Signal* nb[] = {&nbx, &nby, &nbz};
  const Signal* h[] = {&hx, &hy, &hz};
  for (std::size_t i = 0; i < 3; ++i) {
    smd[i].a(*nb[i]); smd[i].b(*na[i]); smd[i].sub(one.y); smd[i].cin(one.y);
    muld[i].clk(clk); muld[i].a(smd[i].sum); muld[i].b(prom.data);
    naw[i].x(*na[i]);
    va[i].clk(clk); va[i].d(muld[i].p); va[i].ld(naw[i].y);
    va[i].load(seq.control("VA.load")); va[i].en(wg.y);
    va[i].clr(zero.y); va[i].sub(zero.y);
    vt[i].x(va[i].q);
    mulh[i].clk(clk); mulh[i].a(norm.n(i)); mulh[i].b(*h[i]);
    smh.in(static_cast<unsigned>(i))(mulh[i].p);
  }
  cmp.a(smh.sum); cmp.b(zc.y);
  bk.d(smh.sum); bk.open(cmp.gt);
  cosn.connect(clk, wg.y, bk.y, n);
  // `more`: with CT = 0 (the last pixel to start) it is COSN's busy, else 1.
  msl.in(0)(one.y); msl.in(1)(busy); msl.sel(ct.tc);
  const Signal* ks[] = {&ksr, &ksg, &ksb};
  blocks::Multiplier* mul[] = {&mul3, &mul4, &mul5};
  for (std::size_t i = 0; i < 3; ++i) {
    mul[i]->clk(clk); mul[i]->a(cosn.result()); mul[i]->b(*ks[i]);
    outs[i].clk(clk); outs[i].d(mul[i]->p); outs[i].valid(wo.y);
  }
  out.clk(clk); out.d(cosn.result()); out.valid(wo.y);
  seq.status("more")(msl.y);
  seq.status("COSN.busy")(busy);
}

std::vector<PortSpec> BaselineSpecular::ports() const {
  const Format f = unit_f(frac_);
  return {
      {"na", true, Shape::vector3, f, "left end normal N_a (x,y,z)", -1, 1, "unit vectors at most 90° apart",
       {0.6, 0.8, 0.0}},
      {"nb", true, Shape::vector3, f, "right end normal N_b (x,y,z)", -1, 1, "unit vectors at most 90° apart",
       {0.0, 0.6, 0.8}},
      {"h", true, Shape::vector3, f, "unit halfway vector H = (L + V)/|L + V|", -1, 1, "a unit vector",
       {0.0, 0.8, 0.6}},
      {"n", true, Shape::scalar, n.format(), "specular exponent (COSN.RGN)", 0, 255, "whole numbers 0–255", {50}},
      {"ks", true, Shape::vector3, ksr.format(), "ks·I_light for R, G, B", 0, 1, "components in [0, 1]",
       {0.9, 0.7, 0.5}},
      {"m", true, Shape::scalar, m.format(), "span length in pixels, both ends included", 2, max_m,
       fmt::format("whole numbers 2–{}", max_m), {16}},
      {"cos_gamma", true, Shape::scalar, f,
       "optional, in place of na, nb, h, m: a flat 2-pixel span with N·H = cos γ (N = z, H = (sin γ, 0, cos γ))", 0,
       1, "[0, 1]", {}},
      {"w", false, Shape::span, out.d.format(), "W = max(0, N·H)^n per pixel, pixel i at t = i/(m−1) (OUT)", 0, 0,
       "", {}},
      {"spec", false, Shape::vector_span, outs.x.d.format(), "ks·W for R, G, B per pixel (MUL3–MUL5 → OUTS)", 0, 0,
       "", {}, true},
  };
}

std::map<std::string, std::string> BaselineSpecular::parameters() const {
  return {{"frac_bits", std::to_string(frac_)},
          {"seed_bits", std::to_string(seed_bits_)},
          {"nr", std::to_string(nr_)},
          {"guard_bits", std::to_string(guard_)}};
}

void BaselineSpecular::load(const Values& given) {
  const Values in = span_of(given);
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  const auto& hv = get(in, "h", 3);
  const auto& ks = get(in, "ks", 3);
  const int mv = whole(get(in, "m", 1)[0], "m", 2, max_m);
  const int nv = whole(get(in, "n", 1)[0], "n", 0, 255);
  put(nax, "na", a[0]); put(nay, "na", a[1]); put(naz, "na", a[2]);
  put(nbx, "nb", b[0]); put(nby, "nb", b[1]); put(nbz, "nb", b[2]);
  put(hx, "h", hv[0]); put(hy, "h", hv[1]); put(hz, "h", hv[2]);
  put(ksr, "ks", ks[0]); put(ksg, "ks", ks[1]); put(ksb, "ks", ks[2]);
  put(n, "n", nv);
  put(m, "m", mv);
  m_ = static_cast<std::size_t>(mv);
  out.clear(m_);
  for (std::size_t i = 0; i < 3; ++i) outs[i].clear(m_);
}

Values BaselineSpecular::outputs() const {
  std::vector<double> w = out.values();
  w.resize(m_, 0.0);
  return {{"w", w}, {"spec", normc::interleave(outs.x, outs.y, outs.z, m_)}};
}

Values BaselineSpecular::reference(const Values& given) const {
  const Values in = span_of(given);
  // The conventional method in double: N(t) = normalize(N_a + t(N_b − N_a)),
  // W = max(0, N(t)·H)^n, spec = ks·W, at t = i/(m − 1).
  const normc::Vec a = normc::vec_of(in, "na"), b = normc::vec_of(in, "nb"), h = normc::vec_of(in, "h");
  const normc::Vec ks = normc::vec_of(in, "ks");
  const int mv = static_cast<int>(in.at("m").at(0));
  const double nv = in.at("n").at(0);
  std::vector<double> w, spec;
  for (int i = 0; i < mv; ++i) {
    const normc::Vec v = normc::normalize(normc::lerp(a, b, static_cast<double>(i) / (mv - 1)));
    const double wi = specular::phong(normc::dot(v, h), nv);
    w.push_back(wi);
    for (double k : ks) spec.push_back(k * wi);
  }
  return {{"w", w}, {"spec", spec}};
}

std::vector<std::string> BaselineSpecular::domain_warnings(const Values& given) const {
  auto w = Schematic::domain_warnings(given);
  const Values in = span_of(given);
  for (auto& s : normc::unit_warnings(in, {"na", "nb", "h"})) w.push_back(s);
  for (auto& s : normc::angle_warnings(in, 90, "the interpolator's domain (as baseline_norm's)")) w.push_back(s);
  return w;
}

std::vector<Values> BaselineSpecular::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                                   const std::map<std::string, Range>& ranges) const {
  // baseline_norm's spans (corners, a grid over m × angle, random), each with
  // an H near the span half the time (so the highlight is on it), an exponent
  // from a ladder on the first half and any whole n of 0–255 on the rest (the
  // squaring chain's rounding depends on n's bits), and ks = 1 on the first
  // half, random on the rest.
  auto spans = normc::span_sweep_inputs(samples, seed, ranges, 90);
  Rng rng(seed ^ 0x5bd1e995u);
  static constexpr double ladder[] = {1, 5, 10, 20, 50, 100, 200, 255};
  for (std::size_t k = 0; k < spans.size(); ++k) {
    Values& v = spans[k];
    v["m"][0] = std::clamp(v["m"][0], 2.0, double(max_m));
    const normc::Vec a = normc::vec_of(v, "na"), b = normc::vec_of(v, "nb");
    normc::Vec h = normc::random_unit(rng);
    if (k % 2 == 0) {
      const normc::Vec s = normc::slerp(a, b, rng.uniform(0, 1)), r = normc::random_unit(rng);
      const double e = rng.uniform(0, 0.3);
      h = normc::normalize({s[0] + e * r[0], s[1] + e * r[1], s[2] + e * r[2]});
    }
    v["h"] = {h[0], h[1], h[2]};
    if (k < spans.size() / 2) {
      v["n"] = {ladder[k % std::size(ladder)]};
      v["ks"] = {1, 1, 1};
    } else {
      v["n"] = {std::min(255.0, std::floor(rng.uniform(0, 256)))};
      v["ks"] = {rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)};
    }
  }
  return spans;
}

std::vector<Table> BaselineSpecular::sweep_analysis(std::size_t samples) {
  // Per exponent: the peak |W − cos^n| over spans whose H lies near the span
  // (the highlight on it), clocks per pixel, against this instance's formats.
  const std::size_t spans = std::clamp<std::size_t>(samples / 20, 4, 40);
  Table t;
  t.title = fmt::format("baseline_specular: W against max(0, N(t)·H)^n by exponent ({} spans of 64 pixels each, "
                        "0–90°, H near the span; frac_bits {}, guard_bits {})",
                        spans, frac_, guard_);
  t.columns = {"n", "max abs W", "mean abs W", "max W LSB", "clk/px", "clocks (m=64)"};
  const double lsb = std::ldexp(1.0, -frac_);
  for (unsigned nn : specular::analysis_n) {
    Rng rng(nn);
    double mx = 0, sum = 0;
    std::size_t cnt = 0;
    std::uint64_t clocks = 0;
    for (std::size_t k = 0; k < spans; ++k) {
      const normc::Vec a = normc::random_unit(rng), b = normc::at_angle(a, rng.uniform(0, 90), rng);
      const normc::Vec s = normc::slerp(a, b, rng.uniform(0, 1)), r = normc::random_unit(rng);
      const double e = rng.uniform(0, 0.2);
      const normc::Vec h = normc::normalize({s[0] + e * r[0], s[1] + e * r[1], s[2] + e * r[2]});
      const Values in{{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"h", {h[0], h[1], h[2]}},
                      {"n", {double(nn)}},          {"ks", {1, 1, 1}},          {"m", {64}}};
      clocks = run(in);
      const auto hw = outputs().at("w"), ref = reference(in).at("w");
      for (std::size_t i = 0; i < hw.size(); ++i) {
        const double d = std::fabs(hw[i] - ref[i]);
        mx = std::max(mx, d);
        sum += d;
        ++cnt;
      }
    }
    t.rows.push_back({std::to_string(nn), fmt::format("{:.3e}", mx), fmt::format("{:.3e}", cnt ? sum / cnt : 0.0),
                      fmt::format("{:.1f}", mx / lsb), fmt::format("{:.3f}", double(clocks) / 64),
                      std::to_string(clocks)});
  }
  return {t};
}

std::unique_ptr<Schematic> make_baseline_specular(Simulator& sim, const Params& p) {
  return std::make_unique<BaselineSpecular>(sim, p);
}

} // namespace hwsim::schematics
