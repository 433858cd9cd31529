// Fig. 2.5 netlist: Rg1 and the Horner chain, and the figure around it.
//
// Formats (F = frac_bits, default 16):
//   z        s3.(F+3)  as Fig. 2.6 makes it: 2·(N_a·N_b), the dot product's
//                      s2.(F+4) word shifted by wiring (no bit lost); 3
//                      integer bits hold z ∈ [−2, 2] (negative outside the
//                      domain: spans over 90°)
//   c_j, y   s2.(F+4)  coeff_format(): every coefficient and partial sum is
//                      below 2 in magnitude; products round half-even and
//                      sums saturate (a z outside the domain must not wrap
//                      into a plausible y)
// Rounding (u = 2^−(F+5), half an LSB of the coefficient words): with ĉ_j
// the coefficients rounded to nearest (|ĉ_j − c_j| ≤ u) and e1, e2 the
// roundings of ⊗1 and ⊗2 (≤ u each; the adders are exact in range),
//   y = ĉ0 + (ĉ1 + ĉ2·ẑ + e1)·ẑ + e2
//     = p(ẑ) + (ĉ0 − c0) + (ĉ1 − c1)ẑ + (ĉ2 − c2)ẑ² + e1·ẑ + e2,
//   |y − p(ẑ)| ≤ u(1 + ẑ + ẑ²) + u(ẑ + 1) = u(2 + 2ẑ + ẑ²) ≤ 10u at ẑ = 2
// for degree 2, and u(1 + ẑ) + u = u(2 + ẑ) ≤ 4u for degree 1: at most
// 0.31 LSB of an F-bit normal (tests/blocks/ch2_norm_test.cpp checks it bit by bit).
#include "blocks/figures/ch2/fig2_5.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <numbers>

namespace hwsim::figures {

namespace {

// Boundaries of the wide device's pieces: [0, 0.5), [0.5, 1), [1, √2), [√2, 2].
const double kCuts[] = {0.0, 0.5, 1.0, std::numbers::sqrt2};

const std::vector<InvSqrtPoly::Piece>& fitted_pieces(int degree) {
  // Fitted once per process (a Remez exchange each).
  static std::map<int, std::vector<InvSqrtPoly::Piece>> cache;
  auto it = cache.find(degree);
  if (it != cache.end()) return it->second;
  std::vector<InvSqrtPoly::Piece> v;
  for (int i = 0; i < 3; ++i)
    v.push_back(
        {kCuts[i], kCuts[i + 1],
         approx::minimax_fit(approx::inv_sqrt_2pz, kCuts[i], kCuts[i + 1], degree, approx::ErrorKind::relative)});
  return cache.emplace(degree, std::move(v)).first->second;
}

std::vector<std::uint64_t> piece_words(const std::vector<InvSqrtPoly::Piece>& pieces, int j, Format f) {
  // Address = CmpZ's code {neg, piece}: 0–3 for z ≥ 0, 4–7 for z < 0, which
  // get the lowest piece (extrapolated: outside the domain, and warned).
  std::vector<std::uint64_t> w(8);
  for (std::size_t a = 0; a < 8; ++a) {
    const auto& pc = pieces[a < 4 ? a : 0];
    const double v = static_cast<std::size_t>(j) < pc.a.size() ? pc.a[static_cast<std::size_t>(j)] : 0.0;
    w[a] = from_double(v, f).bits;
  }
  return w;
}

} // namespace

std::vector<InvSqrtPoly::Piece> InvSqrtPoly::pieces(const std::vector<double>& main, bool wide) {
  std::vector<Piece> out;
  if (wide) out = fitted_pieces(static_cast<int>(main.size()) - 1);
  out.push_back({std::numbers::sqrt2, 2.0, main});
  return out;
}

InvSqrtPoly::InvSqrtPoly(Module& parent, std::string name, const Signal& clk, const Signal& z, const Signal& en,
                         const std::vector<double>& main, bool wide, int frac)
    : Module(parent, std::move(name)), degree_(static_cast<int>(main.size()) - 1), pieces_(pieces(main, wide)),
      zero(*this, "ZERO", Format::bit(), 0), rg1(*this, "Rg1", z.format()) {
  if (degree_ < 1 || degree_ > 2) throw std::invalid_argument("InvSqrtPoly: degree 1 or 2 (the structure of Fig. 2.5)");
  const Format fz = z.format(), fc = coeff_format(frac);
  rg1.clk(clk);
  rg1.d(z);
  rg1.en(en);
  rg1.clr(zero.y);
  if (wide) {
    std::vector<i128> b;
    for (int i = 1; i < 4; ++i) b.push_back(fz.raw(from_double(kCuts[i], fz).bits));
    cmpz = std::make_unique<blocks::IntervalComparator>(*this, "CmpZ", fz, b);
    cmpz->x(rg1.q);
    for (int j = 0; j <= degree_; ++j) {
      kc.push_back(std::make_unique<blocks::Prom>(*this, fmt::format("KC{}", j), cmpz->code.format(), fc,
                                                  piece_words(pieces_, j, fc)));
      kc.back()->addr(cmpz->code);
    }
  } else {
    for (int j = 0; j <= degree_; ++j)
      c.push_back(std::make_unique<blocks::Constant>(
          *this, fmt::format("C{}", j), fc, blocks::Constant::bits_for(fc, main[static_cast<std::size_t>(j)])));
  }
  // Horner: degree 2 is ⊗1 → Sm1 → ⊗2 → Sm3 as in the figure; degree 1
  // needs only the outer step, ⊗2 → Sm3.
  const Signal* inner = &coef(degree_);
  if (degree_ == 2) {
    mul1 = std::make_unique<blocks::Multiplier>(*this, "MUL1", fc, fz, fc, Quant::round_half_even, Overflow::saturate);
    mul1->clk(clk);
    mul1->a(coef(2));
    mul1->b(rg1.q);
    sm1 = std::make_unique<blocks::Adder>(*this, "Sm1", fc, Overflow::saturate);
    sm1->a(mul1->p);
    sm1->b(coef(1));
    sm1->adds(zero.y);
    inner = &sm1->sum;
  }
  mul2 = std::make_unique<blocks::Multiplier>(*this, "MUL2", fc, fz, fc, Quant::round_half_even, Overflow::saturate);
  mul2->clk(clk);
  mul2->a(*inner);
  mul2->b(rg1.q);
  sm3 = std::make_unique<blocks::Adder>(*this, "Sm3", fc, Overflow::saturate);
  sm3->a(mul2->p);
  sm3->b(coef(0));
  sm3->adds(zero.y);
}

const Signal& InvSqrtPoly::coef(int j) const {
  const auto k = static_cast<std::size_t>(j);
  return kc.empty() ? c.at(k)->y : kc.at(k)->data;
}

// ---- the figure ----

Fig2_5::Fig2_5(Simulator& sim, std::string name, const Config& c)
    : Device(sim, std::move(name)), z(*this, "z", Format::s(c.frac + 6, c.frac + 3)), seq(*this, "SEQ", c.program),
      poly(*this, "POLY", clk, z, seq.control("Rg1.en"), c.coeffs, c.wide, c.frac) {
  z.set_external();
  seq.clk(clk);
  seq.start(start());
}

} // namespace hwsim::figures
