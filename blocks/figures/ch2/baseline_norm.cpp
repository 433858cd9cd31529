// Baseline netlist: Newton–Raphson step, normaliser, and the span device.
//
// Seed and steps (defaults seed_bits = 6, nr = 2). The seed's relative error
// is at most (√b − √a)/(√b + √a) on its cell, worst at x' = 1/4:
// 2^−6/(4·0.25 + 2^−6) ≈ 1/65 = 1.5 %; each step maps ε to (3/2)ε² (plus its
// rounding, a few 2^−G): 3.5·10⁻⁴, then 1.9·10⁻⁷ — 0.01 LSB of a 16-bit
// component. One step leaves 3.5·10⁻⁴ (23 LSB) and needs a 2^10-word table
// to get under an LSB; two steps from 64 words is the cheaper pair. The
// count is a parameter (nr) and `hwsim sweep baseline_norm` compares 1–3.
#include "blocks/figures/ch2/baseline_norm.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::figures {

// ---- NewtonStep ----

NewtonStep::NewtonStep(Module& parent, std::string name, const Signal& clk, const Signal& y, const Signal& x, int g)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      c15(*this, "C15", Format::u(g + 3, g + 1), blocks::Constant::bits_for(Format::u(g + 3, g + 1), 1.5)),
      mul1(*this, "MUL1", y.format(), y.format(), Format::u(g + 3, g), Quant::round_half_even, Overflow::saturate),
      mul2(*this, "MUL2", x.format(), mul1.p.format(), Format::u(g + 3, g), Quant::round_half_even, Overflow::saturate),
      h(*this, "H", mul2.p.format(), -1), sm(*this, "Sm", h.y.format(), h.y.format(), Format::s(g + 5, g + 1)),
      mul3(*this, "MUL3", y.format(), sm.sum.format(), y.format(), Quant::round_half_even, Overflow::saturate) {
  // clang-format off
  mul1.clk(clk); mul1.a(y); mul1.b(y);
  mul2.clk(clk); mul2.a(x); mul2.b(mul1.p);
  h.x(mul2.p);
  sm.a(c15.y); sm.b(h.y); sm.subtracts(one.y);
  mul3.clk(clk); mul3.a(y); mul3.b(sm.sum);
  // clang-format on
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
      lzs(*this, "LZS", lz.code.format(), 0, Format::u(3, 0)), mxx(*this, "MXX", Format::u(frac + 8, frac + 8), 6),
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
    ys.push_back(
        std::make_unique<blocks::WiredShift>(*this, fmt::format("Y{}", c), y->format(), kShift[c], mxy.y.format()));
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

// ---- the device ----

BaselineNorm::BaselineNorm(const Placement& at, std::string name, const Config& c)
    : SpanNormals(at, std::move(name), c.frac), zero(*this, "ZERO", Format::bit(), 0),
      one(*this, "ONE", Format::bit(), 1), seq(*this, "SEQ", c.program), one9(*this, "ONE9", Format::u(9, 0), 1),
      decm(*this, "DECM", Format::u(9, 0)), prom(*this, "PROM", Format::u(9, 0), t_format(c.frac),
                                                 reciprocal_words(t_format(c.frac)), blocks::PastEnd::last_word),
      ct(*this, "CT", 9), smd(*this, "SmD", unit(c.frac), unit(c.frac), Format::s(c.frac + 3, c.frac)),
      muld(*this, "MULD", Format::s(c.frac + 3, c.frac), t_format(c.frac), v_format(c.frac), Quant::round_half_even,
           Overflow::saturate),
      naw(*this, "NAW", unit(c.frac), 0, v_format(c.frac)), va(*this, "VA", v_format(c.frac), Overflow::saturate),
      vt(*this, "VT", v_format(c.frac), 0, Format::s(c.frac + 7, c.frac + 4)),
      norm(*this, "NORM", clk, {&vt.x.y, &vt.y.y, &vt.z.y}, c.frac, c.seed_bits, c.nr),
      out(*this, "OUT", unit(c.frac)) {
  seq.clk(clk);
  seq.start(this->start());
  wire_delta_t_and_count(*this, seq.control("CT.en"));
  wire_interpolator(*this, seq.control("VA.en"));
  for (std::size_t i = 0; i < 3; ++i) {
    out[i].clk(clk);
    out[i].d(norm.n(i));
    out[i].valid(seq.control("OUT.valid"));
  }
  streams_into({&out.x, &out.y, &out.z}, seq.done);
  seq.status("CT.tc")(ct.tc);
}

} // namespace hwsim::figures
