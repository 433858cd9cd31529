// h(r) netlists: the Horner chain, the centre-normal device, and the
// device `h`; and the coefficient sets by name.
#include "blocks/figures/ch2/h_block.hpp"

#include "blocks/figures/formats.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::figures {

// ---- HPoly ----

HPoly::HPoly(Module& parent, std::string name, const Signal& clk, const Signal& r, const std::vector<double>& a,
             Format fw)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1) {
  if (a.size() < 2) throw std::invalid_argument("HPoly: a polynomial of degree 1 or more");
  const std::size_t d = a.size() - 1;
  for (std::size_t k = 0; k <= d; ++k) {
    // A coefficient outside the word would be a design error, not an input error.
    c.push_back(
        std::make_unique<blocks::Constant>(*this, fmt::format("C{}", k), fw, blocks::Constant::bits_for(fw, a[k])));
  }
  // Horner: v_d = a_d; v_k = v_{k+1}·r + a_k. Stage j (1…d) forms v_{d−j}.
  const Signal* v = &c[d]->y;
  for (std::size_t j = 1; j <= d; ++j) {
    mul.push_back(std::make_unique<blocks::Multiplier>(*this, fmt::format("MUL{}", j), fw, r.format(), fw,
                                                       Quant::round_half_even, Overflow::saturate));
    auto& m = *mul.back();
    m.clk(clk);
    m.a(*v);
    m.b(r);
    sm.push_back(std::make_unique<blocks::Adder>(*this, fmt::format("Sm{}", j), fw, Overflow::saturate));
    auto& s = *sm.back();
    s.a(m.p);
    s.b(c[d - j]->y);
    s.adds(zero.y);
    v = &s.sum;
  }
}

// ---- CentreNormal ----

namespace {
// Formats of the centre-normal device, from the inputs' format s2.F and X.
Format word_of(int int_bits, int frac) { return Format::s(int_bits + frac, frac); }
} // namespace

CentreNormal::CentreNormal(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> nl,
                           std::array<const Signal*, 3> np, const std::vector<double>& a, int inner_frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      // Products of unit components are in [−1, 1]: s2.X holds them and their
      // rounding; saturation only matters for non-unit inputs.
      mul1(*this, "MUL1", nl[0]->format(), np[0]->format(), word_of(2, inner_frac), Quant::round_half_even,
           Overflow::saturate),
      mul2(*this, "MUL2", nl[1]->format(), np[1]->format(), word_of(2, inner_frac), Quant::round_half_even,
           Overflow::saturate),
      mul3(*this, "MUL3", nl[2]->format(), np[2]->format(), word_of(2, inner_frac), Quant::round_half_even,
           Overflow::saturate),
      sm(*this, "Sm", word_of(2, inner_frac), 3, word_of(2, inner_frac), Overflow::saturate),
      // h ∈ [0.5, 0.71] on the domain; s3.X leaves room for the polynomial
      // extrapolated to r < 0 (≤ 1.3 at r = −1) before it saturates.
      h(*this, "H", clk, sm.sum, a, word_of(3, inner_frac)),
      // |N_l,i + N_p,i| ≤ 2: s3.F holds the sum exactly.
      smx(*this, "SmX", nl[0]->format(), np[0]->format(), word_of(3, nl[0]->format().frac)),
      smy(*this, "SmY", nl[1]->format(), np[1]->format(), word_of(3, nl[1]->format().frac)),
      smz(*this, "SmZ", nl[2]->format(), np[2]->format(), word_of(3, nl[2]->format().frac)) {
  blocks::Multiplier* m[3] = {&mul1, &mul2, &mul3};
  blocks::Adder* s[3] = {&smx, &smy, &smz};
  const char* names[3] = {"MULX", "MULY", "MULZ"};
  for (int i = 0; i < 3; ++i) {
    m[i]->clk(clk);
    m[i]->a(*nl[static_cast<std::size_t>(i)]);
    m[i]->b(*np[static_cast<std::size_t>(i)]);
    sm.in(static_cast<unsigned>(i))(m[i]->p);
    s[i]->a(*nl[static_cast<std::size_t>(i)]);
    s[i]->b(*np[static_cast<std::size_t>(i)]);
    s[i]->adds(zero.y);
    // |N_c,i| ≤ 1 for unit inputs; s2.X, rounded half-even, saturating.
    auto& mc = mulc[static_cast<std::size_t>(i)];
    mc = std::make_unique<blocks::Multiplier>(*this, names[i], h.h().format(), s[i]->sum.format(),
                                              word_of(2, inner_frac), Quant::round_half_even, Overflow::saturate);
    mc->clk(clk);
    mc->a(h.h());
    mc->b(s[i]->sum);
  }
}

// ---- the device `h` ----

HBlock::HBlock(Simulator& sim, std::string name, const std::vector<double>& a, int frac)
    : Device(sim, std::move(name)), r(*this, "r", formats::unit(frac)),
      h(*this, "H", clk, r, a, Format::s(3 + frac + quad::kGuardBits, frac + quad::kGuardBits)) {
  r.set_external();
}

} // namespace hwsim::figures
