// Baseline netlist: Newton–Raphson step, normaliser, and the span schematic.
//
// Seed and steps (defaults seed_bits = 6, nr = 2). The seed's relative error
// is at most (√b − √a)/(√b + √a) on its cell, worst at x' = 1/4:
// 2^−6/(4·0.25 + 2^−6) ≈ 1/65 = 1.5 %; each step maps ε to (3/2)ε² (plus its
// rounding, a few 2^−G): 3.5·10⁻⁴, then 1.9·10⁻⁷ — 0.01 LSB of a 16-bit
// component. One step leaves 3.5·10⁻⁴ (23 LSB) and needs a 2^10-word table
// to get under an LSB; two steps from 64 words is the cheaper pair. The
// count is a parameter (nr) and `hwsim sweep baseline_norm` compares 1–3.
#include "blocks/figures/ch2/baseline_norm.hpp"

#include "blocks/figures/ch2/norm_common.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

// ---- NewtonStep ----

NewtonStep::NewtonStep(Module& parent, std::string name, const Signal& clk, const Signal& y, const Signal& x, int g)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      c15(*this, "C15", Format::u(g + 3, g + 1), blocks::Constant::bits_for(Format::u(g + 3, g + 1), 1.5)),
      mul1(*this, "MUL1", y.format(), y.format(), Format::u(g + 3, g), Quant::round_half_even, Overflow::saturate),
      mul2(*this, "MUL2", x.format(), mul1.p.format(), Format::u(g + 3, g), Quant::round_half_even,
           Overflow::saturate),
      h(*this, "H", mul2.p.format(), -1), sm(*this, "Sm", h.y.format(), h.y.format(), Format::s(g + 5, g + 1)),
      mul3(*this, "MUL3", y.format(), sm.sum.format(), y.format(), Quant::round_half_even, Overflow::saturate) {
  mul1.clk(clk); mul1.a(y); mul1.b(y);
  mul2.clk(clk); mul2.a(x); mul2.b(mul1.p);
  h.x(mul2.p);
  sm.a(c15.y); sm.b(h.y); sm.sub(one.y); sm.cin(one.y);
  mul3.clk(clk); mul3.a(y); mul3.b(sm.sum);
}

// ---- Normaliser ----

double Normaliser::seed_value(int k, std::size_t i) {
  const double a = std::ldexp(static_cast<double>(i), -k), b = std::ldexp(static_cast<double>(i + 1), -k);
  return 2 / (std::sqrt(a) + std::sqrt(b));
}

namespace {

std::vector<std::uint64_t> seed_words(int k, Format f) {
  std::vector<std::uint64_t> w(std::size_t{1} << k);
  for (std::size_t i = 0; i < w.size(); ++i)
    w[i] = from_double(Normaliser::seed_value(k, i), f, Quant::round_half_even, Overflow::saturate).bits;
  return w;
}

std::vector<i128> lz_bounds(Format fx) {
  // x' = x·4^j ∈ [1/4, 1): boundaries 1/64, 1/16, 1/4, 1, 4 pick j = 3 … −2
  // (x below 1/256 is outside: v nearly zero, x' < 1/4, a worse seed).
  std::vector<i128> b;
  for (int e : {-6, -4, -2, 0, 2}) b.push_back(fx.raw(from_double(std::ldexp(1.0, e), fx).bits));
  return b;
}

} // namespace

Normaliser::Normaliser(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> v, int frac,
                       int seed_bits, int nr_steps)
    : Module(parent, std::move(name)), seed_bits_(seed_bits),
      sq(*this, "SQ", v[0]->format(), v[0]->format(), Format::u(frac + 7, frac + 4), Quant::round_half_even,
         Overflow::saturate),
      sm(*this, "Sm", Format::u(frac + 7, frac + 4), 3, Format::u(frac + 7, frac + 4), Overflow::saturate),
      lz(*this, "LZ", sm.sum.format(), lz_bounds(sm.sum.format())),
      lzs(*this, "LZS", lz.code.format(), 0, Format::u(3, 0)),
      mxx(*this, "MXX", Format::u(frac + 8, frac + 8), 6),
      adr(*this, "ADR", mxx.y.format(), seed_bits, Format::u(seed_bits, 0)),
      prom(*this, "PROM", Format::u(seed_bits, 0), Format::u(frac + 6, frac + 4),
           seed_words(seed_bits, Format::u(frac + 6, frac + 4))),
      mxy(*this, "MXY", Format::u(frac + 11, frac + 6), 6),
      mul(*this, "MUL", v[0]->format(), mxy.y.format(), Format::s(frac + 2, frac), Quant::round_half_even,
          Overflow::saturate) {
  const int g = frac + 4;
  for (std::size_t i = 0; i < 3; ++i) {
    sq[i].clk(clk);
    sq[i].a(*v[i]);
    sq[i].b(*v[i]);
    sm.in(static_cast<unsigned>(i))(sq[i].p);
  }
  lz.x(sm.sum);
  lzs.x(lz.code);
  // LZ's code c counts the boundaries ≤ x: c = 0 is the smallest x (×4³),
  // c = 5 the largest (÷16).
  for (int c = 0; c < 6; ++c) {
    xs.push_back(std::make_unique<blocks::WiredShift>(*this, fmt::format("X{}", c), sm.sum.format(), 2 * kShift[c],
                                                      mxx.y.format()));
    xs.back()->x(sm.sum);
    mxx.in(static_cast<unsigned>(c))(xs.back()->y);
  }
  mxx.sel(lzs.y);
  adr.x(mxx.y);
  prom.addr(adr.y);
  const Signal* y = &prom.data;
  for (int s = 0; s < nr_steps; ++s) {
    nr.push_back(std::make_unique<NewtonStep>(*this, fmt::format("NR{}", s + 1), clk, *y, mxx.y, g));
    y = &nr.back()->y_next();
  }
  for (int c = 0; c < 6; ++c) {
    ys.push_back(std::make_unique<blocks::WiredShift>(*this, fmt::format("Y{}", c), y->format(), kShift[c],
                                                      mxy.y.format()));
    ys.back()->x(*y);
    mxy.in(static_cast<unsigned>(c))(ys.back()->y);
  }
  mxy.sel(lzs.y);
  for (std::size_t i = 0; i < 3; ++i) {
    mul[i].clk(clk);
    mul[i].a(*v[i]);
    mul[i].b(mxy.y);
  }
}

// ---- the schematic ----

const Info& BaselineNorm::static_info() {
  static const Info i{"baseline_norm", "baseline",
                      "conventional: linear interpolation, then 1/sqrt by PROM seed and Newton–Raphson"};
  return i;
}

std::vector<microcode::ControlField> BaselineNorm::control_fields() {
  return {
      {"VA.load", 1, "load VA with N_a"},
      {"VA.en", 1, "VA += Δv"},
      {"CT.load", 1, "load CT with m − 1"},
      {"CT.en", 1, "count CT down"},
      {"OUT.valid", 1, "write the normal to the sinks"},
  };
}

std::vector<microcode::StatusInput> BaselineNorm::status_inputs() { return {{"CT.tc", "the last pixel (CT = 0)"}}; }

BaselineNorm::BaselineNorm(Simulator& sim, const Params& p)
    : Schematic(sim, "baseline_norm"), frac_(normc::frac_bits(p)), seed_bits_(normc::int_param(p, "seed_bits", 6, 3, 12)),
      nr_(normc::int_param(p, "nr", 2, 0, 4)), nax(*this, "nax", unit(frac_)), nay(*this, "nay", unit(frac_)),
      naz(*this, "naz", unit(frac_)), nbx(*this, "nbx", unit(frac_)), nby(*this, "nby", unit(frac_)),
      nbz(*this, "nbz", unit(frac_)), m(*this, "m", Format::u(9, 0)), zero(*this, "ZERO", Format::bit(), 0),
      one(*this, "ONE", Format::bit(), 1),
      seq(*this, "SEQ", normc::program_of(p, "baseline_norm", control_fields(), status_inputs())),
      one9(*this, "ONE9", Format::u(9, 0), 1), decm(*this, "DECM", Format::u(9, 0)),
      prom(*this, "PROM", Format::u(9, 0), t_format(frac_), normc::reciprocal_words(t_format(frac_)),
           blocks::PastEnd::last_word),
      ct(*this, "CT", 9), smd(*this, "SmD", unit(frac_), unit(frac_), Format::s(frac_ + 3, frac_)),
      muld(*this, "MULD", Format::s(frac_ + 3, frac_), t_format(frac_), v_format(frac_), Quant::round_half_even,
           Overflow::saturate),
      naw(*this, "NAW", unit(frac_), 0, v_format(frac_)), va(*this, "VA", v_format(frac_), Overflow::saturate),
      vt(*this, "VT", v_format(frac_), 0, Format::s(frac_ + 7, frac_ + 4)),
      norm(*this, "NORM", clk, {&vt.x.y, &vt.y.y, &vt.z.y}, frac_, seed_bits_, nr_), out(*this, "OUT", unit(frac_)) {
  check_params(p, {"frac_bits", "seed_bits", "nr"}, "baseline_norm");
  for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz, &m}) s->set_external();
  seq.clk(clk);
  seq.start(start);
  decm.a(m); decm.b(one9.y); decm.sub(one.y); decm.cin(one.y);
  prom.addr(decm.sum);
  ct.clk(clk); ct.ld(decm.sum); ct.load(seq.control("CT.load")); ct.en(seq.control("CT.en"));
  ct.up(zero.y); ct.clr(zero.y);
  const Signal* na[] = {&nax, &nay, &naz};
  const Signal* nb[] = {&nbx, &nby, &nbz};
  for (std::size_t i = 0; i < 3; ++i) {
    smd[i].a(*nb[i]); smd[i].b(*na[i]); smd[i].sub(one.y); smd[i].cin(one.y);
    muld[i].clk(clk); muld[i].a(smd[i].sum); muld[i].b(prom.data);
    naw[i].x(*na[i]);
    va[i].clk(clk); va[i].d(muld[i].p); va[i].ld(naw[i].y);
    va[i].load(seq.control("VA.load")); va[i].en(seq.control("VA.en"));
    va[i].clr(zero.y); va[i].sub(zero.y);
    vt[i].x(va[i].q);
    out[i].clk(clk); out[i].d(norm.n(i)); out[i].valid(seq.control("OUT.valid"));
  }
  seq.status("CT.tc")(ct.tc);
}

std::vector<PortSpec> BaselineNorm::ports() const {
  const Format f = unit(frac_);
  return {
      {"na", true, Shape::vector3, f, "left end normal N_a (x,y,z)", -1, 1, "unit vectors at most 90° apart", {0.6, 0.8, 0.0}},
      {"nb", true, Shape::vector3, f, "right end normal N_b (x,y,z)", -1, 1, "unit vectors at most 90° apart", {0.0, 0.6, 0.8}},
      {"m", true, Shape::scalar, m.format(), "span length in pixels, both ends included", 2, 256, "2–256", {16}},
      {"n", false, Shape::vector_span, f, "the m pixel normals, x y z per pixel (OUT)", 0, 0, "", {}},
  };
}

std::map<std::string, std::string> BaselineNorm::parameters() const {
  return {{"frac_bits", std::to_string(frac_)}, {"seed_bits", std::to_string(seed_bits_)}, {"nr", std::to_string(nr_)}};
}

void BaselineNorm::load(const Values& in) {
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  const int mv = normc::span_length(in);
  put(nax, "na", a[0]); put(nay, "na", a[1]); put(naz, "na", a[2]);
  put(nbx, "nb", b[0]); put(nby, "nb", b[1]); put(nbz, "nb", b[2]);
  put(m, "m", mv);
  m_ = static_cast<std::size_t>(mv);
  for (std::size_t i = 0; i < 3; ++i) out[i].clear(m_ + 1);
}

Values BaselineNorm::outputs() const { return {{"n", normc::interleave(out.x, out.y, out.z, m_)}}; }

Values BaselineNorm::reference(const Values& in) const {
  // Classic normalised linear interpolation, normalize(N_a + t(N_b − N_a)) at
  // t = i/(m − 1): what this hardware computes, without its rounding. (Its
  // distance from the slerp normal is the method's, not the hardware's: at
  // 90° it is |atan(t/(1 − t)) − t·90°|, at most 4.07° where 1/((1 − t)² + t²)
  // = π/2, t = (1 ± √(4/π − 1))/2 ≈ 0.24, 0.76; see docs/THESIS.md §3.1 and fig2_7's reference.)
  const normc::Vec a = normc::vec_of(in, "na"), b = normc::vec_of(in, "nb");
  const int mv = normc::span_length(in);
  std::vector<double> n;
  for (int i = 0; i < mv; ++i) {
    const normc::Vec v = normc::normalize(normc::lerp(a, b, mv > 1 ? static_cast<double>(i) / (mv - 1) : 0.0));
    n.insert(n.end(), v.begin(), v.end());
  }
  return {{"n", n}};
}

std::vector<std::string> BaselineNorm::domain_warnings(const Values& in) const {
  auto w = Schematic::domain_warnings(in);
  for (auto& s : normc::unit_warnings(in, {"na", "nb"})) w.push_back(s);
  for (auto& s : normc::angle_warnings(in, 90, "the sweep's domain; the hardware itself works up to about 170°"))
    w.push_back(s);
  return w;
}

std::vector<Values> BaselineNorm::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                               const std::map<std::string, Range>& ranges) const {
  return normc::span_sweep_inputs(samples, seed, ranges, 90);
}

std::unique_ptr<Schematic> make_baseline_norm(Simulator& sim, const Params& p) {
  return std::make_unique<BaselineNorm>(sim, p);
}

} // namespace hwsim::schematics
