// The normalisation schematics of chapter 2 — fig2_5 (1/sqrt(2+z)), fig2_6
// (one bisection step), fig2_7 (adaptive normalisation of a span),
// baseline_norm (linear interpolation, PROM seed and Newton–Raphson) and h
// (h(r)) — against their float references within bounds derived here from
// the approximations (measured densely in double in this file) and the word
// formats; bit by bit and clock by clock against integer models written here
// from the thesis's structure and the documented formats; their clocks per
// output; and one waveform per microcoded scheme through the strict VCD reader.
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch2/baseline_norm.hpp"
#include "blocks/benches/ch2/fig2_5.hpp"
#include "blocks/benches/ch2/fig2_6.hpp"
#include "blocks/benches/ch2/fig2_7.hpp"
#include "blocks/benches/ch2/h.hpp"
#include "blocks/numerics/approx.hpp"
#include "host/cli/sweep_core.hpp"
#include "host/cli/trace.hpp"
#include "tests/support/hwsim_process.hpp"
#include "tests/support/vcd_reader.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::schematics;
using namespace hwsim::figures;
namespace fs = std::filesystem;

namespace {

// ---- integer arithmetic of the datapath, independent of hwsim/fixed/format.cpp ----

using i64 = long long;

// v·2^frac rounded to nearest, ties to even (the scaling is exact).
i64 q(double v, int frac) { return static_cast<i64>(std::nearbyint(std::ldexp(v, frac))); }
// ⌊n / 2^k⌋ for any sign of n.
i64 floor_pow2(i128 n, int k) {
  const i128 d = static_cast<i128>(1) << k;
  i128 f = n / d;
  if (n % d != 0 && n < 0) --f;
  return static_cast<i64>(f);
}
// n / 2^k rounded to nearest, ties to even (k ≥ 0): a round-half-even multiplier.
i64 rhe(i128 n, int k) {
  if (k == 0) return static_cast<i64>(n);
  const i128 d = static_cast<i128>(1) << k;
  i128 f = floor_pow2(n, k);
  const i128 r2 = 2 * (n - f * d);
  if (r2 > d || (r2 == d && (f & 1) != 0)) ++f;
  return static_cast<i64>(f);
}
// Saturation to a signed / unsigned word of `w` bits.
i64 sat(i128 v, int w) {
  const i128 hi = (static_cast<i128>(1) << (w - 1)) - 1, lo = -(static_cast<i128>(1) << (w - 1));
  return static_cast<i64>(std::clamp(v, lo, hi));
}
i64 satu(i128 v, int w) { return static_cast<i64>(std::clamp<i128>(v, 0, (static_cast<i128>(1) << w) - 1)); }

i64 raw(const Signal& s) { return static_cast<i64>(s.raw()); }
std::uint64_t bits_of(i64 r, int w) { return static_cast<std::uint64_t>(r) & ((1ull << w) - 1); }
std::string binary(i64 r, int w) {
  std::string s;
  for (int i = w - 1; i >= 0; --i) s += ((bits_of(r, w) >> i) & 1) ? '1' : '0';
  return s;
}

Params params(std::initializer_list<std::pair<const std::string, std::string>> kv) { return Params{kv, "", ""}; }

// Schematic `id` instantiated with `p`, and its bench as a B.
template <class B> struct Run {
  Instance inst;
  B& fig;
  Run(const std::string& id, const Params& p) : inst(instantiate(id, p)), fig(static_cast<B&>(*inst.top)) {}
};

// Fig. 2.5's or 2.6's parameters: the coefficient set, fraction bits and domain.
Params coeffs_params(const std::string& coeffs, int frac, const std::string& domain) {
  return params({{"coeffs", coeffs}, {"frac_bits", std::to_string(frac)}, {"domain", domain}});
}

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("ch2_norm_test", test); }

// ---- vectors in double ----

using V = std::array<double, 3>;
double dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double len(const V& a) { return std::sqrt(dot(a, a)); }
V add(const V& a, const V& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V sub(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V scale(const V& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
V unit(const V& a) { return scale(a, 1 / len(a)); }
double dist(const V& a, const V& b) { return len(sub(a, b)); }
// Angle in radians, by atan2 (accurate at small angles).
double angle(const V& a, const V& b) {
  const V c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return std::atan2(len(c), dot(a, b));
}
double deg(double rad) { return rad * 180 / std::numbers::pi; }
// The unit slerp normal at t between unit a and b.
V slerp(const V& a, const V& b, double t) {
  const double psi = angle(a, b);
  if (psi < 1e-12) return a;
  return add(scale(a, std::sin((1 - t) * psi) / std::sin(psi)), scale(b, std::sin(t * psi) / std::sin(psi)));
}

// A unit vector at `psi_deg` from unit `a`, in a random direction.
V at_angle(const V& a, double psi_deg, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  V u;
  do {
    V r{g(rng), g(rng), g(rng)};
    u = sub(r, scale(a, dot(r, a)));
  } while (len(u) < 1e-3);
  u = unit(u);
  const double p = psi_deg * std::numbers::pi / 180;
  return add(scale(a, std::cos(p)), scale(u, std::sin(p)));
}
V random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  V r;
  do r = {g(rng), g(rng), g(rng)};
  while (len(r) < 1e-6);
  return unit(r);
}

// Unit vectors arrive as F-bit words: the tests feed values already on the
// grid, so the reference and the hardware see the same numbers (the
// rounding of the inputs is the host's, not the scheme's).
using W3 = std::array<i64, 3>;
W3 qv(const V& v, int f) { return {q(v[0], f), q(v[1], f), q(v[2], f)}; }
V dv(const W3& w, int f) {
  return {std::ldexp(double(w[0]), -f), std::ldexp(double(w[1]), -f), std::ldexp(double(w[2]), -f)};
}
std::vector<double> vals(const W3& w, int f) {
  const V v = dv(w, f);
  return {v[0], v[1], v[2]};
}

// max |p − f| and max |p − f|/|f| over n uniform points of [lo, hi], ends included.
struct Err {
  double abs = 0, rel = 0, at = 0;
};
Err dense_error(const std::function<double(double)>& p, const std::function<double(double)>& f, double lo, double hi,
                int n = 200001) {
  Err e;
  for (int i = 0; i < n; ++i) {
    const double x = i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1);
    const double d = std::fabs(p(x) - f(x));
    if (d > e.abs) e.abs = d, e.at = x;
    e.rel = std::max(e.rel, d / std::fabs(f(x)));
  }
  return e;
}
double poly(const std::vector<double>& a, double x) {
  double v = 0;
  for (std::size_t k = a.size(); k-- > 0;) v = v * x + a[k];
  return v;
}
double inv_sqrt(double z) { return 1 / std::sqrt(2 + z); }
const double kSqrt2 = std::numbers::sqrt2;

// ---- the Fig. 2.5 polynomial as integers (coefficients s2.(F+4), z s3.(F+3)) ----

struct PolyModel {
  int f = 16;
  std::vector<std::vector<i64>> pieces;  // coefficient words a0..ad per piece (one piece unless wide)
  std::vector<i64> cuts;                 // z words of the boundaries 0.5, 1, √2 (wide only)
  std::vector<std::vector<double>> real; // the same pieces in double
  PolyModel(int frac, const std::vector<InvSqrtPoly::Piece>& ps) : f(frac) {
    for (const auto& p : ps) {
      std::vector<i64> w;
      for (double c : p.a) w.push_back(q(c, f + 4));
      pieces.push_back(w);
      real.push_back(p.a);
    }
    if (ps.size() > 1)
      for (double c : {0.5, 1.0, kSqrt2}) cuts.push_back(q(c, f + 3));
  }
  // The piece of a z word: the number of boundaries ≤ |z|; z < 0 takes the lowest.
  std::size_t piece_of(i64 z) const {
    if (cuts.empty() || z < 0) return 0;
    std::size_t j = 0;
    for (i64 c : cuts) j += z >= c ? 1 : 0;
    return j;
  }
  std::size_t piece_of(double z) const {
    if (cuts.empty() || z < 0) return 0;
    std::size_t j = 0;
    for (double c : {0.5, 1.0, kSqrt2}) j += z >= c ? 1 : 0;
    return j;
  }
  // Horner as Fig. 2.5 wires it: ⊗1 (c2·z) → Sm1 (+ c1) → ⊗2 (·z) → Sm3 (+ c0);
  // products z·c drop F+3 fraction bits, rounding half-even; all s(F+6).
  i64 eval(i64 z) const {
    const auto& a = pieces[piece_of(z)];
    const int w = f + 6;
    i64 v = a.back();
    for (std::size_t k = a.size() - 1; k-- > 0;) v = sat(sat(rhe(static_cast<i128>(v) * z, f + 3), w) + a[k], w);
    return v;
  }
  double eval(double z) const { return poly(real[piece_of(z)], z); }
};

// ---- the Fig. 2.6 bisection device as integers ----

struct Bisect {
  i64 dot = 0, y = 0; // N_a·N_b (s2.(F+4)), y (s2.(F+4)); z = 2·dot is the same word
  W3 n{};             // (N_a + N_b)·y, s2.F
};
Bisect bisect(const W3& a, const W3& b, const PolyModel& pm) {
  const int f = pm.f, w = f + 6;
  Bisect r;
  i64 s = 0;
  for (int i = 0; i < 3; ++i) s += sat(rhe(static_cast<i128>(a[i]) * b[i], f - 4), w); // DOTAB.MULi, F+4 bits
  r.dot = sat(s, w);                                                                   // DOTAB.Sm
  r.y = pm.eval(r.dot);                                                                // X2 is wiring: z = dot
  for (int i = 0; i < 3; ++i) r.n[i] = sat(rhe(static_cast<i128>(a[i] + b[i]) * r.y, f + 4), f + 2); // Sm2, MUL3
  return r;
}
// The same device in double (the approximation without rounding).
V bisect_real(const V& a, const V& b, const PolyModel& pm) { return scale(add(a, b), pm.eval(2 * dot(a, b))); }

// Bounds shared by the bisection schemes, for F fraction bits (LSB 2^−F):
//   u_c = 2^−(F+5), half an LSB of the s2.(F+4) coefficient words;
//   the polynomial's datapath: |y − p(ẑ)| ≤ u_c(2 + 2z + z²) ≤ 10·u_c at z ≤ 2
//     (degree 2; degree 1: u_c(2 + z) — fig2_5.cpp has the derivation);
//   z: the three DOT products round to F+4 bits (≤ 2^−(F+5) each; the sum and
//     the ×2 are exact), so |ẑ − z| ≤ 6·2^−(F+5);
//   y's error from ẑ: ≤ L_p·6·2^−(F+5), L_p = max |p'| (measured below);
//   MUL3 rounds each component: ≤ ½ LSB, √3/2 LSB as a vector.
double y_datapath(int f, int degree) { return std::ldexp(degree == 2 ? 10.0 : 4.0, -(f + 5)); }
double z_rounding(int f) { return 6 * std::ldexp(1.0, -(f + 5)); }
// max |p'| of the pieces over [lo, hi] (p' is linear: its ends).
double slope_max(const PolyModel& pm, double lo, double hi) {
  double m = 0;
  for (const auto& a : pm.real) {
    const double c1 = a.size() > 1 ? a[1] : 0, c2 = a.size() > 2 ? a[2] : 0;
    m = std::max({m, std::fabs(c1 + 2 * c2 * lo), std::fabs(c1 + 2 * c2 * hi)});
  }
  return m;
}

const std::vector<approx::CoeffSet>& inv_sqrt_sets() {
  static const std::vector<approx::CoeffSet> sets = approx::inv_sqrt_sets();
  return sets;
}
const std::vector<double>& set_coeffs(const std::string& name) { return approx::find_set(inv_sqrt_sets(), name).a; }

} // namespace

// =============================================================================
// The thesis's printed 1/sqrt(2+z) sets
// =============================================================================

TEST_CASE("the thesis's printed 1/sqrt(2+z) sets err by 1.13e-3 (first order) and 1.0e-3 (second order) on [√2, 2]") {
  // Dense measurement here (200001 points), independent of approx.cpp.
  const std::vector<double> t1{0.64, -0.07}, t2{0.681, -0.119, 0.014};
  auto p1 = [&](double z) { return poly(t1, z); };
  auto p2 = [&](double z) { return poly(t2, z); };
  const Err e1 = dense_error(p1, inv_sqrt, kSqrt2, 2), e2 = dense_error(p2, inv_sqrt, kSqrt2, 2);
  MESSAGE("thesis-1: max abs " << e1.abs << " at z = " << e1.at << ", max rel " << e1.rel);
  MESSAGE("thesis-2: max abs " << e2.abs << " at z = " << e2.at << ", max rel " << e2.rel);
  // As the README states: 1.13e-3 and 1.0e-3 (to the printed digits).
  CHECK(std::fabs(e1.abs - 1.13e-3) < 5e-6);
  CHECK(std::fabs(e2.abs - 1.0e-3) < 5e-5);
  // The second-order set's worst point is z = 2, where it gives 0.499 for 0.5 exactly.
  CHECK(poly(t2, 2.0) == doctest::Approx(0.499).epsilon(1e-12));
  CHECK(e2.at == doctest::Approx(2.0));
  // Against the claims C1 (abs ≤ 5e-4, rel ≤ 0.12 %) and C2 (abs ≤ 2e-5, rel ≤ 0.004 %):
  CHECK(e1.abs > 2 * 5e-4);
  CHECK(e1.rel > 0.0012);
  CHECK(e2.abs / 2e-5 == doctest::Approx(50).epsilon(0.01)); // "fifty times the claim"
  CHECK(e2.rel > 0.00004 * 40);
  // approx's table (which `hwsim sweep fig2_5` prints) agrees with this measurement.
  CHECK(approx::find_set(inv_sqrt_sets(), "thesis-1").err.max_abs == doctest::Approx(e1.abs).epsilon(1e-4));
  CHECK(approx::find_set(inv_sqrt_sets(), "thesis-2").err.max_abs == doctest::Approx(e2.abs).epsilon(1e-4));
}

TEST_CASE(
    "the printed 1/sqrt(2+z) sets are the Chebyshev interpolants rounded to 1e-3, and no straight line meets 5e-4") {
  // Chebyshev interpolation at the d+1 zeros of T_{d+1} mapped to [√2, 2],
  // solved here by Lagrange's formula in the power basis.
  auto cheb = [](int d) {
    std::vector<double> x(d + 1), a(d + 1, 0.0);
    const double mid = (kSqrt2 + 2) / 2, half = (2 - kSqrt2) / 2;
    for (int k = 0; k <= d; ++k) x[k] = mid + half * std::cos((2 * k + 1) * std::numbers::pi / (2 * (d + 1)));
    for (int k = 0; k <= d; ++k) {
      std::vector<double> basis{1.0}; // ∏_{j≠k} (z − x_j)/(x_k − x_j)
      for (int j = 0; j <= d; ++j) {
        if (j == k) continue;
        std::vector<double> next(basis.size() + 1, 0.0);
        for (std::size_t i = 0; i < basis.size(); ++i) {
          next[i + 1] += basis[i] / (x[k] - x[j]);
          next[i] -= basis[i] * x[j] / (x[k] - x[j]);
        }
        basis = next;
      }
      for (int i = 0; i <= d; ++i) a[i] += inv_sqrt(x[k]) * basis[i];
    }
    return a;
  };
  const std::vector<double> printed[] = {{0.64, -0.07}, {0.681, -0.119, 0.014}};
  for (int d : {1, 2}) {
    CAPTURE(d);
    const auto a = cheb(d);
    for (int i = 0; i <= d; ++i)
      CHECK(std::round(a[i] * 1000) / 1000 == doctest::Approx(printed[d - 1][i]).epsilon(1e-12));
    // The claims are the unrounded interpolants' errors: 0.12 % and 2e-5 / 0.004 %.
    const Err e = dense_error([&](double z) { return poly(a, z); }, inv_sqrt, kSqrt2, 2);
    MESSAGE("Chebyshev degree " << d << " unrounded: abs " << e.abs << ", rel " << e.rel);
    if (d == 1) CHECK(std::round(e.rel * 1e4) / 1e4 == doctest::Approx(0.0012));
    if (d == 2) CHECK(std::round(e.abs * 1e5) / 1e5 == doctest::Approx(2e-5));
  }
  // No line meets C1's 5e-4 (de la Vallée Poussin): the minimax line's error
  // alternates in sign at √2, z*, 2 (f is convex, z* where f' = a1), so every
  // line errs by at least the smallest of those three magnitudes somewhere.
  const auto& mm = set_coeffs("minimax-abs-1");
  const double zs = std::pow(-2 * mm[1], -2.0 / 3) - 2; // f'(z) = −½(2+z)^−3/2 = a1
  REQUIRE(zs > kSqrt2);
  REQUIRE(zs < 2);
  const double e[3] = {poly(mm, kSqrt2) - inv_sqrt(kSqrt2), poly(mm, zs) - inv_sqrt(zs), poly(mm, 2) - inv_sqrt(2)};
  CHECK(e[0] * e[1] < 0);
  CHECK(e[1] * e[2] < 0);
  const double floor_err = std::min({std::fabs(e[0]), std::fabs(e[1]), std::fabs(e[2])});
  MESSAGE("every straight line errs by at least " << floor_err << " on [√2, 2]");
  CHECK(floor_err > 6e-4);
}

// =============================================================================
// Fig. 2.5
// =============================================================================

namespace {

struct Fig25Run : Run<Fig2_5Bench> {
  explicit Fig25Run(const std::string& coeffs, int frac = 16, const std::string& domain = "thesis")
      : Run("fig2_5", coeffs_params(coeffs, frac, domain)) {}
};

} // namespace

TEST_CASE("Fig. 2.5 follows its one-clock program: Rg1 takes z on the edge and y is the integer Horner model's word") {
  for (const std::string set : {"thesis-1", "thesis-2", "minimax-abs-2"}) {
    CAPTURE(set);
    Fig25Run hw(set);
    Fig2_5Bench& fig = hw.fig;
    const int F = 16;
    REQUIRE(fig.dev.z.format() == Format::s(F + 6, F + 3));
    REQUIRE(fig.dev.poly.y().format() == Format::s(F + 6, F + 4));
    const PolyModel pm(F, fig.dev.poly.piece_list());
    REQUIRE(pm.pieces.size() == 1);
    // The wired coefficients are the set's values rounded to F+4 bits.
    const auto& a = set_coeffs(set);
    for (std::size_t j = 0; j < a.size(); ++j) CHECK(raw(fig.dev.poly.coef(static_cast<int>(j))) == q(a[j], F + 4));
    i64 before = 0; // Rg1 keeps the last z between runs (0 after elaboration)
    for (double zv : {1.5, kSqrt2, 2.0, 1.7071, 1.41421356 + 3e-6}) {
      CAPTURE(zv);
      const i64 z = q(zv, F + 3);
      fig.begin({{"z", {zv}}});
      // Clock 0: start raised, nothing loaded yet; the chain shows p of the old z.
      CHECK(raw(fig.dev.poly.rg1.q) == before);
      CHECK(fig.dev.seq.upc.read() == 0);
      CHECK(fig.dev.seq.busy.read() == 0);
      CHECK(raw(fig.dev.poly.y()) == pm.eval(before));
      const auto c0 = fig.clock().cycles();
      fig.step_clock();
      CHECK(fig.clock().cycles() == c0 + 1);
      before = z;
      // Clock 1: Rg1 = ẑ, y = the model's word, done.
      CHECK(raw(fig.dev.poly.rg1.q) == z);
      CHECK(raw(fig.dev.poly.y()) == pm.eval(z));
      if (fig.dev.poly.degree() == 2)
        CHECK(raw(fig.dev.poly.mul1->p) == rhe(static_cast<i128>(pm.pieces[0][2]) * z, F + 3));
      CHECK(fig.dev.seq.done.read() == 1);
      CHECK(fig.dev.seq.busy.read() == 0);
      CHECK(fig.finished());
    }
    // One clock per result, run after run.
    for (double zv : {1.42, 1.8, 2.0}) CHECK(fig.run({{"z", {zv}}}) == 1);
  }
}

TEST_CASE("Fig. 2.5 gives 1/sqrt(2+z) within each set's own error plus the datapath's rounding, at 16 and 10 bits") {
  // For z on the input grid (z = ẑ), |y − f(z)| ≤ |p(z) − f(z)| + |y − p(z)|:
  //   |p − f| ≤ E_set, measured densely here on [√2, 2];
  //   |y − p(z)| ≤ u_c(2 + 2z + z²) (degree 2) or u_c(2 + z) (degree 1),
  //   u_c = 2^−(F+5) (fig2_5.cpp).
  // The hardware must also show the set's error: at E_set's worst point it is
  // within the rounding bound of E_set.
  std::mt19937_64 rng(25);
  for (int F : {16, 10})
    for (const std::string set :
         {"thesis-1", "thesis-2", "chebyshev-1", "minimax-abs-1", "minimax-abs-2", "minimax-rel-2", "best-abs-2-r3"}) {
      CAPTURE(F);
      CAPTURE(set);
      Fig25Run hw(set, F);
      const auto& a = set_coeffs(set);
      const int d = static_cast<int>(a.size()) - 1;
      const Err e = dense_error([&](double z) { return poly(a, z); }, inv_sqrt, kSqrt2, 2);
      const double uc = std::ldexp(1.0, -(F + 5));
      auto bound = [&](double z) { return e.abs + (d == 2 ? uc * (2 + 2 * z + z * z) : uc * (2 + z)) + 1e-15; };
      const double grid = std::ldexp(1.0, -(F + 3));
      std::vector<double> zs{std::ceil(kSqrt2 / grid) * grid, 2.0, std::round(e.at / grid) * grid};
      std::uniform_real_distribution<double> u(kSqrt2, 2);
      for (int k = 0; k < 400; ++k) zs.push_back(std::clamp(std::round(u(rng) / grid) * grid, zs[0], 2.0));
      double worst = 0;
      for (double z : zs) {
        CAPTURE(z);
        hw.fig.run({{"z", {z}}});
        const double y = hw.fig.outputs().at("y")[0];
        REQUIRE(hw.fig.reference({{"z", {z}}}).at("y")[0] == inv_sqrt(z));
        const double err = std::fabs(y - inv_sqrt(z));
        REQUIRE(err <= bound(z));
        worst = std::max(worst, err);
      }
      // (Rounding E_set's point to the grid moves the error by ≤ |p' − f'|·grid/2 ≤ 0.1·grid.)
      CHECK(worst >= e.abs - (d == 2 ? 10 : 4) * uc - grid * 0.1);
    }
}

TEST_CASE("Fig. 2.5 warns outside [√2, 2] and its sweep counts the samples outside; domain=wide extends it to [0, 2]") {
  Fig25Run hw("thesis-2");
  CHECK(hw.fig.domain_warnings({{"z", {1.7}}}).empty());
  CHECK(hw.fig.domain_warnings({{"z", {1.0}}}).size() == 1);
  Fig25Run wide("thesis-2", 16, "wide");
  CHECK(wide.fig.domain_warnings({{"z", {1.0}}}).empty());
  CHECK(wide.fig.domain_warnings({{"z", {-0.1}}}).size() == 1);
  // The sweep: z over [0, 2] with the thesis's domain — the samples below √2
  // are counted (a grid of 100 over [0, 2] puts 70 of them below √2, and the
  // random half about as many).
  host::RunOptions run;
  run.id = "fig2_5";
  const auto outside =
      host::sweep_variant(run, {"coeffs=thesis-2"}, "coeffs=thesis-2", 200, 1, {{"z", {0, 2}}}, nullptr);
  CHECK(outside.runs == 200);
  CHECK(outside.outside >= 100);
  CHECK(outside.outside <= 180);
  const auto inside = host::sweep_variant(run, {"coeffs=thesis-2"}, "coeffs=thesis-2", 200, 1, {}, nullptr);
  CHECK(inside.outside == 0);
  // And the wide pieces hold on [0, √2): within their own fitted error plus rounding.
  const PolyModel pm(16, wide.fig.dev.poly.piece_list());
  REQUIRE(pm.pieces.size() == 4);
  for (double z : {0.0, 0.25, 0.5, 0.75, 1.0, 1.2, 1.414}) {
    CAPTURE(z);
    const double zq = std::ldexp(double(q(z, 19)), -19);
    wide.fig.run({{"z", {zq}}});
    CHECK(raw(wide.fig.dev.poly.y()) == pm.eval(q(zq, 19)));
    const std::size_t j = pm.piece_of(zq);
    const auto& pc = wide.fig.dev.poly.piece_list()[j];
    const Err e = dense_error([&](double x) { return poly(pc.a, x); }, inv_sqrt, pc.lo, pc.hi, 20001);
    CHECK(std::fabs(wide.fig.outputs().at("y")[0] - inv_sqrt(zq)) <= e.abs + y_datapath(16, 2));
  }
}

TEST_CASE("hwsim sweep fig2_5 compares every distinct coefficient set: the printed ones beside the fitted ones") {
  Fig25Run hw("thesis-2");
  const auto [name, values] = hw.fig.sweep_variants();
  CHECK(name == "coeffs");
  REQUIRE(values.size() >= 4);
  CHECK(values[0] == "thesis-1");
  CHECK(values[1] == "thesis-2");
  for (const std::string fitted : {"minimax-abs-1", "minimax-rel-1", "chebyshev-2", "minimax-abs-2", "minimax-rel-2"})
    CHECK(std::find(values.begin(), values.end(), fitted) != values.end());
  // A fit that rounds to a printed set is that set, and is not swept twice.
  CHECK(std::find(values.begin(), values.end(), "chebyshev-2-r3") == values.end());
  // The analysis table lists every set with its measured error beside the claim.
  const auto tables = hw.fig.sweep_analysis(100);
  REQUIRE(!tables.empty());
  const auto& t = tables[0];
  bool saw_thesis2 = false;
  for (const auto& row : t.rows)
    if (row[0] == "thesis-2") {
      saw_thesis2 = true;
      CHECK(row[5] == "2.0e-05");   // claimed abs
      CHECK(row[6] == "1.000e-03"); // measured
    }
  CHECK(saw_thesis2);
}

// =============================================================================
// Fig. 2.6
// =============================================================================

namespace {

struct Fig26Run : Run<Fig2_6Bench> {
  explicit Fig26Run(const std::string& coeffs, int frac = 16, const std::string& domain = "thesis")
      : Run("fig2_6", coeffs_params(coeffs, frac, domain)) {}
  V run(const W3& a, const W3& b, int f) {
    fig.run({{"na", vals(a, f)}, {"nb", vals(b, f)}});
    const auto n = fig.outputs().at("n");
    return {n[0], n[1], n[2]};
  }
};

// max |sqrt(2+z)·p(z) − 1| over [lo, hi]: the length error of an exact bisection step with p.
double length_error(const PolyModel& pm, double lo, double hi) {
  double m = 0;
  const int n = 100001;
  for (int i = 0; i < n; ++i) {
    const double z = i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1);
    m = std::max(m, std::fabs(std::sqrt(2 + z) * pm.eval(z) - 1));
  }
  return m;
}

} // namespace

TEST_CASE("Fig. 2.6 loads Rg3, Rg2, Rg1 in its one clock and gives the integer model's words for N") {
  const int F = 16;
  std::mt19937_64 rng(26);
  for (const std::string set : {"thesis-2", "thesis-1", "minimax-rel-2"}) {
    CAPTURE(set);
    Fig26Run hw(set);
    Fig2_6Bench& fig = hw.fig;
    const PolyModel pm(F, fig.dev.norm.poly.piece_list());
    std::vector<std::pair<V, V>> pairs{{{0.6, 0.8, 0}, {0.48, 0.64, 0.6}}, {{1, 0, 0}, {1, 0, 0}}};
    for (double psi : {45.0, 30.0, 7.0, 0.5}) {
      const V a = random_unit(rng);
      pairs.push_back({a, at_angle(a, psi, rng)});
    }
    W3 before{0, 0, 0}; // Rg3 keeps the last N_a between runs (0 after elaboration)
    for (const auto& [av, bv] : pairs) {
      const W3 a = qv(av, F), b = qv(bv, F);
      const Bisect m = bisect(a, b, pm);
      fig.begin({{"na", vals(a, F)}, {"nb", vals(b, F)}});
      // Clock 0: the registers still hold the last pair; DOT already sees the new one.
      CHECK(raw(fig.dev.norm.dot.dot()) == m.dot);
      for (std::size_t i = 0; i < 3; ++i) CHECK(raw(fig.dev.norm.rg3[i].q) == before[i]);
      const auto c0 = fig.clock().cycles();
      fig.step_clock();
      CHECK(fig.finished());
      CHECK(fig.clock().cycles() == c0 + 1);
      before = a;
      for (std::size_t i = 0; i < 3; ++i) {
        CHECK(raw(fig.dev.norm.rg3[i].q) == a[i]);
        CHECK(raw(fig.dev.norm.rg2[i].q) == b[i]);
        CHECK(raw(fig.dev.norm.sm2[i].sum) == a[i] + b[i]);
        CHECK(raw(fig.dev.norm.n(i)) == m.n[i]);
      }
      CHECK(raw(fig.dev.norm.poly.rg1.q) == m.dot); // z = 2·dot by wiring: the same bits
      CHECK(fig.dev.norm.poly.rg1.q.format().frac == fig.dev.norm.dot.dot().format().frac - 1);
      CHECK(raw(fig.dev.norm.poly.y()) == m.y);
    }
  }
}

namespace {
// n/2^k is exactly halfway and its floor is even: half-even rounds down
// where half-up would round up — the inputs that tell the two apart.
bool even_tie(i128 n, int k) {
  const i128 d = static_cast<i128>(1) << k;
  const i128 f = floor_pow2(n, k);
  return 2 * (n - f * d) == d && (f & 1) == 0;
}
} // namespace

TEST_CASE("Fig. 2.5 and Fig. 2.6 round exact ties of their products to even") {
  // Random inputs almost never land on a tie (1 in 2^(F+3) per product), so
  // search for them with the integer model and check the hardware there.
  const int F = 16;
  {
    Fig25Run hw("thesis-2");
    const PolyModel pm(F, hw.fig.dev.poly.piece_list());
    const auto& c = pm.pieces[0];
    int ties = 0;
    for (i64 z = q(kSqrt2, F + 3) + 1; z <= q(2.0, F + 3) && ties < 20; ++z) {
      const i64 p1 = sat(rhe(static_cast<i128>(c[2]) * z, F + 3), F + 6), s1 = sat(p1 + c[1], F + 6);
      if (!even_tie(static_cast<i128>(c[2]) * z, F + 3) && !even_tie(static_cast<i128>(s1) * z, F + 3)) continue;
      ++ties;
      const double zv = std::ldexp(double(z), -(F + 3));
      CAPTURE(zv);
      hw.fig.run({{"z", {zv}}});
      CHECK(raw(hw.fig.dev.poly.y()) == pm.eval(z));
    }
    CHECK(ties >= 5); // six on the whole grid of [√2, 2]
  }
  {
    // N_a = (¼ + δ, ·, 0), N_b = (¼ − δ, ·, 0): S_x = ½ exactly, so S_x·y
    // is a tie whenever y's word ends in 10000 (binary).
    Fig26Run hw("thesis-2");
    const PolyModel pm(F, hw.fig.dev.norm.poly.piece_list());
    int ties = 0;
    for (int k = 1; k < 4000 && ties < 10; ++k) {
      const double dx = std::ldexp(double(k), -F - 2);
      const double ax = 0.25 + dx, bx = 0.25 - dx;
      const W3 a = qv({ax, std::sqrt(1 - ax * ax), 0}, F), b = qv({bx, std::sqrt(1 - bx * bx), 0}, F);
      const Bisect m = bisect(a, b, pm);
      REQUIRE(a[0] + b[0] == i64{1} << (F - 1));
      if (!even_tie(static_cast<i128>(a[0] + b[0]) * m.y, F + 4)) continue;
      ++ties;
      CAPTURE(k);
      hw.fig.run({{"na", vals(a, F)}, {"nb", vals(b, F)}});
      for (std::size_t i = 0; i < 3; ++i) CHECK(raw(hw.fig.dev.norm.n(i)) == m.n[i]);
    }
    CHECK(ties == 10);
  }
}

TEST_CASE("Fig. 2.6 keeps N's direction to rounding and its length to the polynomial's own error, up to 45°") {
  // Inputs on the F-bit grid: N̂_a, N̂_b, S = N̂_a + N̂_b (Sm2, exact), reference
  // r = S/|S|. The hardware gives n = round(S·ŷ), ŷ = p(z) + ε_y, z = 2N̂_a·N̂_b:
  //   |ε_y| ≤ 10·u_c + L_p·6·2^−(F+5)              (the chain; ẑ's rounding)
  //   |S|·p(z) = sqrt(|S|²/(2+z))·sqrt(2+z)p(z), |S|² = 2 + z + δ,
  //   δ = |N̂_a|² + |N̂_b|² − 2, |δ| ≤ 2(√3·2^−F + ¾·2^−2F) (grid unit vectors),
  //   so | |S|p(z) − 1 | ≤ (1 + ρ)(1 + |δ|/(2+z)) − 1, ρ = max |sqrt(2+z)p(z) − 1|
  //   (measured densely here on the z the pairs reach, [√2 − 0.001, 2]);
  //   length:   | |n| − 1 | ≤ | |S|p − 1 | + |S||ε_y| + (√3/2)·2^−F;
  //   direction: n = S·ŷ + rounding, so ∠(n, r) ≤ asin((√3/2)·2^−F / (|S|ŷ));
  //   per component: |n_i − r_i| ≤ |r_i|·| |S|p − 1 | + |S_i||ε_y| + ½·2^−F.
  std::mt19937_64 rng(2026);
  for (int F : {16, 12})
    for (const std::string set : {"thesis-2", "thesis-1", "minimax-rel-2", "minimax-rel-1"}) {
      CAPTURE(F);
      CAPTURE(set);
      Fig26Run hw(set, F);
      const PolyModel pm(F, hw.fig.dev.norm.poly.piece_list());
      const double rho = length_error(pm, kSqrt2 - 1e-3, 2);
      const double lsb = std::ldexp(1.0, -F);
      const double eps_y =
          y_datapath(F, static_cast<int>(pm.real[0].size()) - 1) + slope_max(pm, kSqrt2 - 1e-3, 2) * z_rounding(F);
      const double delta = 2 * (std::sqrt(3.0) * lsb + 0.75 * lsb * lsb);
      double worst_len = 0, worst_ang = 0;
      for (int k = 0; k < 300; ++k) {
        const double psi = k < 3 ? 45.0 * k / 2 : std::uniform_real_distribution<double>(0, 45)(rng);
        const V av = random_unit(rng);
        const W3 a = qv(av, F), b = qv(at_angle(av, psi, rng), F);
        const V A = dv(a, F), B = dv(b, F), S = add(A, B), r = unit(S);
        const double z = 2 * dot(A, B);
        const double lenerr = (1 + rho) * (1 + delta / (2 + z)) - 1;
        const V n = hw.run(a, b, F);
        CAPTURE(psi);
        const auto ref = hw.fig.reference({{"na", vals(a, F)}, {"nb", vals(b, F)}}).at("n");
        for (int i = 0; i < 3; ++i) {
          REQUIRE(ref[i] == doctest::Approx(r[i]).epsilon(1e-14));
          REQUIRE(std::fabs(n[i] - r[i]) <= std::fabs(r[i]) * lenerr + std::fabs(S[i]) * eps_y + lsb / 2 + 1e-15);
        }
        REQUIRE(std::fabs(len(n) - 1) <= lenerr + len(S) * eps_y + std::sqrt(3.0) / 2 * lsb + 1e-15);
        const double yq = pm.eval(z);
        REQUIRE(angle(n, r) <= std::asin(std::sqrt(3.0) / 2 * lsb / (len(S) * (yq - eps_y))) + 1e-12);
        worst_len = std::max(worst_len, std::fabs(len(n) - 1));
        worst_ang = std::max(worst_ang, deg(angle(n, r)));
      }
      MESSAGE(set << " F=" << F << ": max | |N| − 1 | " << worst_len << " (ρ = " << rho << "), max angle " << worst_ang
                  << "°");
      CHECK(worst_ang < 0.1);
      // The length error is the polynomial's, not the formats': ρ ± 2 LSB.
      CHECK(worst_len <= rho + 2 * lsb);
      CHECK(worst_len >= rho * 0.8 - 2 * lsb);
    }
}

TEST_CASE("Fig. 2.6 beyond 45°: run warns; the thesis's polynomial shortens N by 3.7 % at 90°, domain=wide does not") {
  const int F = 16;
  const W3 a = qv({1, 0, 0}, F), b = qv({0, 1, 0}, F);
  Fig26Run thesis("thesis-2");
  const Values in{{"na", vals(a, F)}, {"nb", vals(b, F)}};
  CHECK(thesis.fig.domain_warnings(in).size() == 1);
  CHECK(thesis.fig.domain_warnings({{"na", {1, 0, 0}}, {"nb", {0.8, 0.6, 0}}}).empty()); // 36.9°
  // At 90°, z = 0: |N| = √2·p(0) = √2·0.681 = 0.9631.
  const V n = thesis.run(a, b, F);
  CHECK(std::fabs(len(n) - kSqrt2 * 0.681) <=
        len({1, 1, 0}) * y_datapath(F, 2) + std::sqrt(3.0) / 2 * std::ldexp(1.0, -F));
  CHECK(1 - len(n) > 0.036);
  // The sweep's by-angle table marks the pairs past the domain.
  const auto t = thesis.fig.sweep_analysis(200);
  REQUIRE(!t.empty());
  for (const auto& row : t[0].rows) CHECK(row.back() == (std::stod(row[0]) <= 45 ? "yes" : "no"));
  Fig26Run wide("thesis-2", F, "wide");
  CHECK(wide.fig.domain_warnings(in).empty());
  const PolyModel pm(F, wide.fig.dev.norm.poly.piece_list());
  const V nw = wide.run(a, b, F);
  CHECK(std::fabs(len(nw) - 1) <= length_error(pm, 0, 2) + 2 * std::ldexp(1.0, -F));
  CHECK(std::fabs(len(nw) - 1) < 1e-3);
}

// =============================================================================
// Fig. 2.7
// =============================================================================

namespace {

// Fig. 2.7 as integers: the functional algorithm with the documented words
// (fig2_7.cpp's format table), not the microprogram.
//   E₀ = 5(2 − z₀) in s2.(F+8) units of 2^−(F+8), z₀ in units of 2^−(F+3)
//     ((2 − z₀)/8 + (2 − z₀)/32 by wiring: exact); each level E ← ⌊E/4⌋;
//   Δt = 1/(m − 1) rounded to T = F + 10 bits; Du = Δt·2^K;
//   K: the first level where E < d (d rounded to F+8 bits), or Du = 1;
//   segment ends: depth-first halving of (N_a, N_b) K times by the bisector;
//   pixels: s from 0 by Du; a segment takes pixels while s < 1, then s ← s − 1;
//   the last segment takes the rest (m in all);
//   a pixel: ŝ = s cut to F + 4 bits (truncation), N = L + rhe((R − L)·ŝ).
struct Span27 {
  int K = 0;
  i64 e0 = 0, e = 0, dt = 0, du = 0;
  std::vector<std::pair<W3, W3>> segs;
  std::vector<W3> pix;
  std::vector<std::size_t> seg_of; // the segment each pixel was interpolated in
};

Span27 model27(const W3& na, const W3& nb, int m, double d, const PolyModel& pm) {
  const int F = pm.f, T = F + 10;
  Span27 r;
  const i64 z0 = bisect(na, nb, pm).dot;
  r.e0 = r.e = 5 * ((i64{2} << (F + 3)) - z0);
  r.dt = r.du = q(1.0 / (m - 1), T);
  const i64 dq = q(d, F + 8);
  while ((r.du == (i64{1} << T) ? 0 : r.e) >= dq) {
    r.e = floor_pow2(r.e, 2);
    r.du *= 2;
    ++r.K;
  }
  std::function<void(const W3&, const W3&, int)> tree = [&](const W3& l, const W3& rr, int h) {
    if (h == 0) {
      r.segs.push_back({l, rr});
      return;
    }
    const W3 mid = bisect(l, rr, pm).n;
    tree(l, mid, h - 1);
    tree(mid, rr, h - 1);
  };
  tree(na, nb, r.K);
  auto emit = [&](std::size_t j, i64 s) {
    const i64 sn = floor_pow2(s, 6) & ((i64{1} << (F + 5)) - 1);
    W3 n;
    for (int i = 0; i < 3; ++i) {
      const i64 dl = r.segs[j].second[i] - r.segs[j].first[i];
      n[i] = sat(r.segs[j].first[i] + sat(rhe(static_cast<i128>(dl) * sn, F + 4), F + 2), F + 2);
    }
    r.pix.push_back(n);
    r.seg_of.push_back(j);
  };
  i64 s = 0;
  const i64 one = i64{1} << T;
  for (std::size_t j = 0; j + 1 < r.segs.size(); ++j) {
    while (s < one) {
      emit(j, s);
      s += r.du;
    }
    s -= one;
  }
  while (static_cast<int>(r.pix.size()) < m) {
    emit(r.segs.size() - 1, s);
    s += r.du;
  }
  return r;
}

// The same algorithm in double: exact z, E, t = i/(m − 1), the polynomial
// without rounding, linear interpolation without rounding — the scheme's
// approximation alone. K is given (the hardware's; checked separately).
struct Real27 {
  std::vector<std::pair<V, V>> segs;
  std::vector<V> pix;
};
Real27 real27(const V& na, const V& nb, int m, int K, const PolyModel& pm) {
  Real27 r;
  std::function<void(const V&, const V&, int)> tree = [&](const V& l, const V& rr, int h) {
    if (h == 0) {
      r.segs.push_back({l, rr});
      return;
    }
    const V mid = bisect_real(l, rr, pm);
    tree(l, mid, h - 1);
    tree(mid, rr, h - 1);
  };
  tree(na, nb, K);
  const double nseg = std::ldexp(1.0, K);
  for (int i = 0; i < m; ++i) {
    const double u = nseg * i / (m - 1);
    const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(u), r.segs.size() - 1);
    const double s = u - static_cast<double>(j);
    r.pix.push_back(add(r.segs[j].first, scale(sub(r.segs[j].second, r.segs[j].first), s)));
  }
  return r;
}

// The depth the error estimate picks, in double: E_K = (5/32)(2 − z₀)/4^K < d,
// or sooner if m − 1 = 2^K (every pixel a segment end).
int depth_real(double z0, int m, double d) {
  int K = 0;
  double E = 5.0 / 32 * (2 - z0);
  while (!(E < d) && std::ldexp(1.0, K) != m - 1) E /= 4, ++K;
  return K;
}

// Clocks of microcode/fig2_7.uc for depth K and m pixels, counted from its
// listing: set-up 1; the depth loop 2K + 1 (a test and a shift per level, one
// last test); `tree` 1; one `desc` per inner node of the segment tree,
// 2^K − 1; per segment but the last `leaf` + `Sge1` + `segend` = 3, plus a
// `goto desc` after each `segend` whose next segment is not a leaf — one per
// inner node of height ≥ 2, 2^(K−1) − 1; the last segment `leaf` + `done` = 2;
// and one clock per pixel. K = 0 (no inner node): 1 + 1 + 1 + 1 + m + 1.
std::uint64_t clocks27(int K, int m) {
  if (K == 0) return static_cast<std::uint64_t>(m) + 5;
  const std::uint64_t n = std::uint64_t{1} << K;
  return 1 + (2 * K + 1) + 1 + (n - 1) + 3 * (n - 1) + (n / 2 - 1) + 2 + static_cast<std::uint64_t>(m);
}

struct Fig27Run : Run<Fig2_7Bench> {
  explicit Fig27Run(const std::string& coeffs = "thesis-2", double d = 0.02, int frac = 16,
                    const std::string& domain = "wide")
      // clang-format off
      : Run("fig2_7", params({{"coeffs", coeffs},
                              {"frac_bits", std::to_string(frac)},
                              {"d", std::to_string(d)},
                              {"domain", domain}})) {}
  Values in(const W3& a, const W3& b, int m, int f) const {
    return {{"na", vals(a, f)}, {"nb", vals(b, f)}, {"m", {double(m)}}};
  }
};
// clang-format on

// Words of the span's pixels as the OUT sinks (of Fig. 2.7 or
// baseline_norm) stored them.
std::vector<W3> pixels(const Trio<blocks::Sink>& out) {
  std::vector<W3> p;
  for (std::size_t i = 0; i < out.x.words().size(); ++i)
    p.push_back({static_cast<i64>(out.x.d.format().raw(out.x.words()[i])),
                 static_cast<i64>(out.y.d.format().raw(out.y.words()[i])),
                 static_cast<i64>(out.z.d.format().raw(out.z.words()[i]))});
  return p;
}

} // namespace

TEST_CASE("Fig. 2.7 for m = 3 follows microcode/fig2_7.uc clock by clock, with the integer model's words") {
  // N_a = (0.6, 0.8, 0), N_b = (0, 0.6, 0.8): 61.3°, z₀ = 0.96, E₀ = 0.1625 ≥
  // d; Δt = 1/2, one shift gives Du = 1, so the depth stops at K = 1 by CMPD
  // (every pixel a segment end): pixels N_a, the bisector M, N_b.
  // Program addresses: 0 set-up, 1 depth, 2 shift, 3 tree, 4 desc, 5 leaf,
  // 6 the Sge1 test, 7 pmid, 8 segend, 9 goto desc, 10 plast, 11 done.
  const int F = 16, T = F + 10, m = 3;
  Fig27Run hw;
  Fig2_7Bench& fig = hw.fig;
  const PolyModel pm(F, fig.dev.norm.poly.piece_list());
  const W3 na = qv({0.6, 0.8, 0}, F), nb = qv({0, 0.6, 0.8}, F);
  const Span27 sp = model27(na, nb, m, 0.02, pm);
  REQUIRE(sp.K == 1);
  const Bisect first = bisect(na, nb, pm);
  const W3 M = first.n;
  const Bisect second = bisect(na, M, pm), third = bisect(M, nb, pm);
  const W3 zero{0, 0, 0};
  const i64 one = i64{1} << T, half = one / 2;
  struct Row {
    int clock, upc, busy, done;
    W3 rg3, rg2;
    i64 rg1, rge, rgdu, ct, ctl, cts, rgs;
    std::size_t pixels;
  };
  const i64 e0 = sp.e0, e1 = floor_pow2(e0, 2);
  // clk uPC busy done  Rg3 Rg2  Rg1          RgE RgDu  CT   CTL CTS RgS   pixels
  const std::vector<Row> table{
      {0, 0, 0, 0, zero, zero, 0, 0, 0, 0, 0, 0, 0, 0},
      {1, 1, 1, 0, na, nb, first.dot, e0, half, 2, 0, 0, 0, 0},         // set-up
      {2, 2, 1, 0, na, nb, first.dot, e0, half, 2, 0, 0, 0, 0},         // depth: E₀ ≥ d
      {3, 1, 1, 0, na, nb, first.dot, e1, one, 2, 1, 0, 0, 0},          // E/4, 2·Du, K = 1
      {4, 3, 1, 0, na, nb, first.dot, e1, one, 2, 1, 0, 0, 0},          // depth: Du = 1 → stop
      {5, 4, 1, 0, na, nb, first.dot, e1, one, 2, 1, 0, 0, 0},          // tree: CTL = 1, not a leaf
      {6, 5, 1, 0, na, M, second.dot, e1, one, 2, 0, 1, 0, 0},          // desc: push N_b, R ← M
      {7, 6, 1, 0, na, M, second.dot, e1, one, 2, 0, 1, 0, 0},          // leaf: stack not empty
      {8, 7, 1, 0, na, M, second.dot, e1, one, 2, 0, 1, 0, 0},          // s = 0 < 1
      {9, 8, 1, 0, na, M, second.dot, e1, one, 1, 0, 1, one, 1},        // pmid: pixel 0; s + Du = 1
      {10, 5, 1, 0, M, nb, third.dot, e1, one, 1, 0, 0, 0, 1},          // segend: pop, s − 1; a leaf
      {11, 10, 1, 0, M, nb, third.dot, e1, one, 1, 0, 0, 0, 1},         // leaf: the last segment
      {12, 10, 1, 0, M, nb, third.dot, e1, one, 0, 0, 0, one, 2},       // plast: pixel 1
      {13, 11, 1, 0, M, nb, third.dot, e1, one, 511, 0, 0, 2 * one, 3}, // plast: pixel 2, CT wraps
      {14, 0, 0, 1, M, nb, third.dot, e1, one, 511, 0, 0, 2 * one, 3},  // done
  };
  fig.begin(hw.in(na, nb, m, F));
  for (const Row& r : table) {
    CAPTURE(r.clock);
    if (r.clock > 0) fig.step_clock();
    CHECK(fig.clock().cycles() == static_cast<std::uint64_t>(r.clock));
    CHECK(fig.dev.seq.upc.read() == static_cast<std::uint64_t>(r.upc));
    CHECK(fig.dev.seq.busy.read() == static_cast<std::uint64_t>(r.busy));
    CHECK(fig.dev.seq.done.read() == static_cast<std::uint64_t>(r.done));
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(raw(fig.dev.norm.rg3[i].q) == r.rg3[i]);
      CHECK(raw(fig.dev.norm.rg2[i].q) == r.rg2[i]);
    }
    CHECK(raw(fig.dev.norm.poly.rg1.q) == r.rg1);
    CHECK(raw(fig.dev.rge.q) == r.rge);
    CHECK(raw(fig.dev.rgdu.q) == r.rgdu);
    CHECK(raw(fig.dev.ct.q) == r.ct);
    CHECK(raw(fig.dev.ctl.q) == r.ctl);
    CHECK(raw(fig.dev.cts.q) == r.cts);
    CHECK(raw(fig.dev.rgs.q) == r.rgs);
    CHECK(fig.dev.out.x.words().size() == r.pixels);
    if (r.clock == 6) {
      // The stack's top holds N_b with no halvings left.
      for (std::size_t i = 0; i < 3; ++i) CHECK(raw(fig.dev.stk.top(i)) == nb[i]);
      CHECK(raw(fig.dev.stk.top_level()) == 0);
    }
  }
  CHECK(fig.finished());
  // The pixels: N_a exactly, the bisector, N_b exactly (s = 1: R − L whole).
  const auto p = pixels(fig.dev.out);
  REQUIRE(p.size() == 3);
  CHECK(p[0] == na);
  CHECK(p[1] == M);
  CHECK(p[2] == nb);
  CHECK(p == sp.pix);
  CHECK(clocks27(1, 3) == 14);
}

TEST_CASE("Fig. 2.7 equals its integer model bit for bit, at the depth the estimate picks and the designed clocks") {
  struct Case {
    double psi;
    int m;
    const char* coeffs;
    double d;
    int frac;
    const char* domain;
  };
  // clang-format off
  const Case cases[] = {
      {30, 2, "thesis-2", 0.02, 16, "wide"},      {90, 3, "thesis-2", 0.02, 16, "wide"},
      {45, 5, "thesis-2", 0.02, 16, "wide"},      {90, 9, "thesis-2", 0.02, 16, "wide"},   // m − 1 = 2³
      {61, 16, "thesis-2", 0.02, 16, "wide"},     {90, 17, "thesis-2", 0.02, 16, "wide"},  // m − 1 = 2⁴
      {90, 100, "thesis-2", 0.02, 16, "wide"},    {10, 256, "thesis-2", 0.02, 16, "wide"},
      {90, 256, "thesis-2", 0.02, 16, "wide"},    {80, 7, "thesis-2", 0.02, 16, "wide"},   // segments shorter than a pixel
      {70, 64, "thesis-1", 0.005, 16, "wide"},    {90, 200, "minimax-rel-2", 0.0005, 16, "wide"},
      {40, 33, "thesis-2", 0.02, 16, "thesis"},   {85, 50, "thesis-2", 0.02, 12, "wide"},
      {90, 129, "minimax-rel-2", 0.0001, 16, "wide"},
  };
  // clang-format on
  std::mt19937_64 rng(27);
  for (const Case& c : cases) {
    CAPTURE(c.psi);
    CAPTURE(c.m);
    CAPTURE(std::string(c.coeffs));
    CAPTURE(c.d);
    CAPTURE(c.frac);
    Fig27Run hw(c.coeffs, c.d, c.frac, c.domain);
    const int F = c.frac;
    const PolyModel pm(F, hw.fig.dev.norm.poly.piece_list());
    const V av = random_unit(rng);
    const W3 a = qv(av, F), b = qv(at_angle(av, c.psi, rng), F);
    const Span27 sp = model27(a, b, c.m, c.d, pm);
    // The estimate's depth, in double, is the same (no case sits on a threshold).
    CHECK(sp.K == depth_real(2 * dot(dv(a, F), dv(b, F)), c.m, c.d));
    const std::uint64_t clocks = hw.fig.run(hw.in(a, b, c.m, F));
    CHECK(raw(hw.fig.dev.rgdu.q) == sp.dt << sp.K); // the depth reached: Du = Δt·2^K
    CHECK(clocks == clocks27(sp.K, c.m));
    const auto p = pixels(hw.fig.dev.out);
    REQUIRE(p.size() == static_cast<std::size_t>(c.m));
    for (int i = 0; i < c.m; ++i) {
      CAPTURE(i);
      CHECK(p[i] == sp.pix[i]);
    }
    // n[0] is N_a exactly; n[m − 1] is N_b to within an LSB per component.
    CHECK(p.front() == a);
    for (int i = 0; i < 3; ++i) CHECK(std::llabs(p.back()[i] - b[i]) <= 1);
  }
}

TEST_CASE(
    "Fig. 2.7 is within its approximation's error plus the derived rounding of the slerp normal, m a power of two or not") {
  // The scheme's approximation alone (real27: the same depth, the polynomial
  // and the interpolation in double) against slerp is measured per pixel; the
  // hardware must be within B of that model:
  //   a bisection step's rounding: r = |S|·ε_y + (√3/2)·2^−F, |S| ≤ 2,
  //     ε_y = 10u_c + L_p·6·2^−(F+5) (see Fig. 2.6), L_p over [0, 2];
  //   an error e in each input end grows by at most g = 2(p + 2|S||p'|) ≤
  //     2(p_max + 4L_p) (δN = p(δL + δR) + S·p'·2(δL·R + L·δR)); p_max, L_p
  //     on [√2 − 0.01, 2], where every halving but the first lies; the first
  //     starts from the exact inputs, so e₁ = r, e_k = g·e_{k−1} + r;
  //   a pixel: the ends' error ≤ e_K (weights 1 − s, s), LI's rounding
  //     (√3/2)·2^−F, and the position: s is off by ≤ (m − 1)2^K·2^−(T+1)
  //     (Δt rounded to T = F + 10 bits, added m − 1 times) and cut to F + 4
  //     bits (≤ 2^−(F+4)), times |R − L|.
  // The approximation itself: the angle within 0.1° and the length within
  // E_K + 2.42ρ of 1 (a segment of angle θ falls short by ≤ 1 − cos(θ/2) ≤ E_K;
  // an end's length error obeys a_k ≤ ρ + a_{k−1}·2/(2 + z), 2/(2 + √2) =
  // 0.586, so a_K ≤ ρ/(1 − 0.586)), ρ the step's own length error.
  std::mt19937_64 rng(2027);
  const int F = 16, T = F + 10;
  const double lsb = std::ldexp(1.0, -F);
  for (const std::string coeffs : {"thesis-2", "minimax-rel-2"})
    for (double d : {0.02, 0.001}) {
      CAPTURE(coeffs);
      CAPTURE(d);
      Fig27Run hw(coeffs, d);
      const PolyModel pm(F, hw.fig.dev.norm.poly.piece_list());
      const double Lp = slope_max(pm, 0, 2), pmax = pm.eval(kSqrt2 - 0.01), Lp2 = slope_max(pm, kSqrt2 - 0.01, 2);
      const double g = 2 * (pmax + 4 * Lp2);
      const double r = 2 * (y_datapath(F, 2) + Lp * z_rounding(F)) + std::sqrt(3.0) / 2 * lsb;
      const double rho = std::max(length_error(pm, 0, 2), 0.0);
      double worst_ang = 0, worst_len = 0, worst_round = 0;
      const int ms[] = {2, 3, 4, 8, 9, 16, 17, 33, 64, 65, 100, 129, 200, 256};
      for (int k = 0; k < 40; ++k) {
        const int m = ms[k % 14];
        const double psi = k < 14 ? 90.0 : std::uniform_real_distribution<double>(0, 90)(rng);
        const V av = random_unit(rng);
        const W3 a = qv(av, F), b = qv(at_angle(av, psi, rng), F);
        const V A = dv(a, F), B = dv(b, F);
        hw.fig.run(hw.in(a, b, m, F));
        const int K =
            static_cast<int>(std::lround(std::log2(hw.fig.dev.rgdu.q.to_double() / hw.fig.dev.prom.data.to_double())));
        const Real27 model = real27(A, B, m, K, pm);
        double e = 0;
        for (int lvl = 1; lvl <= K; ++lvl) e = lvl == 1 ? r : g * e + r;
        const auto n = hw.fig.outputs().at("n");
        const auto ref = hw.fig.reference(hw.in(a, b, m, F)).at("n");
        const double EK = 5.0 / 32 * (2 - 2 * dot(A, B)) / std::ldexp(1.0, 2 * K);
        CAPTURE(m);
        CAPTURE(psi);
        CAPTURE(K);
        for (int i = 0; i < m; ++i) {
          CAPTURE(i);
          const V h{n[3 * i], n[3 * i + 1], n[3 * i + 2]}, s{ref[3 * i], ref[3 * i + 1], ref[3 * i + 2]};
          REQUIRE(dist(s, slerp(A, B, double(i) / (m - 1))) < 1e-12);
          const V& mod = model.pix[i];
          double chord = 0;
          for (const auto& sg : model.segs) chord = std::max(chord, dist(sg.first, sg.second));
          const double pos = (m - 1) * std::ldexp(1.0, K) * std::ldexp(1.0, -(T + 1)) + std::ldexp(1.0, -(F + 4));
          const double B_round = e + std::sqrt(3.0) / 2 * lsb + pos * chord + 1e-12;
          REQUIRE(dist(h, mod) <= B_round);
          REQUIRE(dist(h, s) <= dist(mod, s) + B_round);
          // The approximation's own error, a priori.
          REQUIRE(deg(angle(mod, s)) < 0.1);
          REQUIRE(std::fabs(len(mod) - 1) <= EK + 2.42 * rho + std::sqrt(3.0) / 2 * lsb); // + the inputs' grid
          worst_round = std::max(worst_round, dist(h, mod) / lsb);
          worst_ang = std::max(worst_ang, deg(angle(h, s)));
          worst_len = std::max(worst_len, std::fabs(len(h) - 1));
        }
      }
      MESSAGE(coeffs << " d=" << d << ": max angle " << worst_ang << "°, max | |N| − 1 | " << worst_len
                     << ", max |hw − model| " << worst_round << " LSB");
      CHECK(worst_ang < 0.1);
      CHECK(worst_len <= d + 2.42 * rho + 3 * lsb);
    }
}

TEST_CASE("Fig. 2.7 warns past 90° and past 256 pixels, and its sweep counts spans outside the domain") {
  Fig27Run hw;
  const Values ok{{"na", {1, 0, 0}}, {"nb", {0, 1, 0}}, {"m", {16}}};
  CHECK(hw.fig.domain_warnings(ok).empty());
  CHECK(hw.fig.domain_warnings({{"na", {1, 0, 0}}, {"nb", {-0.6, 0.8, 0}}, {"m", {16}}}).size() == 1);
  CHECK(hw.fig.domain_warnings({{"na", {1, 0, 0}}, {"nb", {0, 1, 0}}, {"m", {300}}}).size() == 1);
  CHECK(hw.fig.domain_warnings({{"na", {1, 0, 0}}, {"nb", {0, 0.9, 0}}, {"m", {16}}}).size() == 1); // not unit
  Fig27Run thesis("thesis-2", 0.02, 16, "thesis");
  CHECK(thesis.fig.domain_warnings({{"na", {1, 0, 0}}, {"nb", {0, 1, 0}}, {"m", {16}}}).size() == 1); // z₀ < √2
  host::RunOptions run;
  run.id = "fig2_7";
  const auto out = host::sweep_variant(run, {"d=0.02"}, "d=0.02", 60, 1, {{"m", {200, 400}}}, nullptr);
  CHECK(out.outside > 20);
  CHECK(out.outside < 60);
  CHECK(host::sweep_variant(run, {"d=0.02"}, "d=0.02", 60, 1, {}, nullptr).outside == 0);
}

// =============================================================================
// baseline_norm
// =============================================================================

namespace {

// The Normaliser alone, with v driven directly, to read its Newton–Raphson stages.
struct NormBench {
  struct Top final : Module {
    Top(Simulator& s, int f, int k, int nr)
        : Module(s, "bench"), clk(*this, "clk", Format::bit()), vx(*this, "vx", Format::s(f + 7, f + 4)),
          vy(*this, "vy", vx.format()), vz(*this, "vz", vx.format()),
          norm(*this, "NORM", clk, {&vx, &vy, &vz}, f, k, nr) {
      for (Signal* s2 : {&clk, &vx, &vy, &vz}) s2->set_external();
    }
    Signal clk, vx, vy, vz;
    Normaliser norm;
  };
  Simulator sim;
  Top top;
  NormBench(int f, int k, int nr) : top(sim, f, k, nr) { sim.elaborate(); }
  void drive(i64 x, i64 y, i64 z) {
    top.vx.write_raw(x);
    top.vy.write_raw(y);
    top.vz.write_raw(z);
    sim.settle();
  }
};

// The baseline normaliser as integers (G = F + 4; the Normaliser's format table in baseline_norm.hpp):
//   v̂ = v cut to F + 4 bits; x = Σ rhe(v̂_i²) (u3.G, saturating);
//   LZ: c = #{2^−6, 2^−4, 2^−2, 1, 4 ≤ x}, j = 3 − c, x' = x·4^j (exact);
//   y₀ = PROM[⌊x'·2^k⌋] = 2/(√a + √b) rounded to G bits, cell [a, b);
//   a step: w = rhe(y²), v₂ = rhe(x'·w), y ← rhe(y·(3/2 − v₂/2)), all to G bits;
//   y·2^j exact; n_i = rhe(v̂_i·y) to F bits, saturating.
struct NormOut {
  i64 x = 0, xp = 0, y0 = 0;
  std::vector<i64> y; // after each step
  W3 n{};
};
NormOut normalise(const W3& v10, int F, int k, int steps) { // v10: v in units of 2^−(F+10)
  const int G = F + 4;
  NormOut o;
  W3 vt;
  i64 x = 0;
  for (int i = 0; i < 3; ++i) {
    vt[i] = floor_pow2(v10[i], 6);
    x += satu(rhe(static_cast<i128>(vt[i]) * vt[i], F + 4), F + 7);
  }
  o.x = x = satu(x, F + 7);
  int c = 0;
  for (int e : {-6, -4, -2, 0, 2}) c += x >= (i64{1} << (F + 4 + e)) ? 1 : 0;
  const int j = 3 - c;
  o.xp = x << (4 + 2 * j); // F + 4 → F + 8 fraction bits, times 4^j
  const i64 cell = o.xp >> (F + 8 - k);
  const double a = std::ldexp(double(cell), -k), b = std::ldexp(double(cell + 1), -k);
  i64 y = o.y0 = satu(q(2 / (std::sqrt(a) + std::sqrt(b)), G), G + 2);
  for (int s = 0; s < steps; ++s) {
    const i64 w = satu(rhe(static_cast<i128>(y) * y, G), G + 3);
    const i64 v2 = satu(rhe(static_cast<i128>(o.xp) * w, G + 4), G + 3);
    const i64 smv = (i64{3} << G) - v2; // 3/2 − v₂/2 in units of 2^−(G+1)
    y = satu(rhe(static_cast<i128>(y) * smv, G + 1), G + 2);
    o.y.push_back(y);
  }
  const i64 yy = y << (2 + j); // y·2^j, G + 2 fraction bits
  for (int i = 0; i < 3; ++i) o.n[i] = sat(rhe(static_cast<i128>(vt[i]) * yy, F + 10), F + 2);
  return o;
}

struct BaseRun : Run<BaselineNormBench> {
  explicit BaseRun(int nr = 2, int frac = 16)
      // clang-format off
      : Run("baseline_norm", params({{"nr", std::to_string(nr)}, {"frac_bits", std::to_string(frac)}})) {}
  Values in(const W3& a, const W3& b, int m, int f) const {
    return {{"na", vals(a, f)}, {"nb", vals(b, f)}, {"m", {double(m)}}};
  }
};
// clang-format on

} // namespace

TEST_CASE(
    "baseline_norm's Newton–Raphson steps square the PROM seed's error: 1.5e-2, 3.5e-4, 1.8e-7, then the rounding floor") {
  // The seed: x' ∈ [1/4, 1), 2^6 cells; cell [a, b) holds 2/(√a + √b), whose
  // relative error |y₀√x − 1| is largest at the cell's ends,
  // (√b − √a)/(√a + √b), worst in the first cell [1/4, 1/4 + 1/64): 1.516e-2
  // (plus the word's rounding, 2^−(G+1)·√b).
  // A step with y = (1 + ε)/√x gives y' = y(3 − x y²)/2 = (1 − (3/2)ε² − ε³/2)/√x:
  //   ε' = −(3/2)ε² − ε³/2 exactly, for the y and x' words the stage sees;
  // its roundings (w = y² + e1, v₂ = x'w + e2, y' = y(3/2 − v₂/2) + e3, each
  // |e| ≤ 2^−(G+1)) move ε' by ≤ √x(y(x + 1)/2 + 1)·2^−(G+1) ≤ (1 + |ε|/2)·2^−G.
  // So from ε₀ = 1.516e-2: ε₁ ≤ 3.45e-4, ε₂ ≤ 1.8e-7 + 2^−G, ε₃ ≤ 2^−G + … .
  // At F = 28 the rounding floor (2^−32) is far below ε₂, so the second
  // step shows its square too.
  for (int F : {16, 28}) {
    CAPTURE(F);
    const int G = F + 4, k = 6;
    NormBench bench(F, k, 3);
    const auto& nz = bench.top.norm;
    REQUIRE(nz.steps() == 3);
    const double ulp = std::ldexp(1.0, -G);
    const double a0 = 0.25, b0 = 0.25 + 1.0 / 64;
    const double seed_err = (std::sqrt(b0) - std::sqrt(a0)) / (std::sqrt(a0) + std::sqrt(b0));
    CHECK(seed_err == doctest::Approx(1.516e-2).epsilon(1e-3));
    double emax[4] = {0, 0, 0, 0};
    std::mt19937_64 rng(31);
    std::vector<i64> vs;
    // v = (v_x, 0, 0), v_x ∈ [1/2, 1): x = v_x² lands in [1/4, 1), j = 0, x' = x.
    // Worst seeds: just below each cell's top (x' → b), and at its bottom.
    for (int cell = 16; cell < 64; ++cell) {
      const double top = std::ldexp(double(cell + 1), -k), bot = std::ldexp(double(cell), -k);
      vs.push_back(q(std::sqrt(top), F + 4) - 1);
      vs.push_back(q(std::sqrt(bot), F + 4) + 1);
    }
    for (int i = 0; i < 2000; ++i) vs.push_back(q(std::uniform_real_distribution<double>(0.5, 1)(rng), F + 4));
    for (i64 vx : vs) {
      CAPTURE(vx);
      bench.drive(vx, 0, 0);
      const double xp = nz.mxx.y.to_double();
      REQUIRE(xp >= 0.25);
      REQUIRE(xp < 1);
      // The model's words (v in units of 2^−(F+10): v_x·2^6).
      const NormOut mo = normalise({vx << 6, 0, 0}, F, k, 3);
      REQUIRE(raw(nz.mxx.y) == mo.xp);
      REQUIRE(raw(nz.prom.data) == mo.y0);
      double eps = nz.prom.data.to_double() * std::sqrt(xp) - 1;
      const double cell_lo = std::floor(xp * 64) / 64, cell_hi = cell_lo + 1.0 / 64;
      REQUIRE(std::fabs(eps) <= (std::sqrt(cell_hi) - std::sqrt(cell_lo)) / (std::sqrt(cell_lo) + std::sqrt(cell_hi)) +
                                    std::sqrt(cell_hi) * ulp / 2 + 1e-15);
      emax[0] = std::max(emax[0], std::fabs(eps));
      for (int s = 0; s < 3; ++s) {
        CAPTURE(s);
        REQUIRE(raw(nz.nr[s]->y_next()) == mo.y[s]);
        const double next = nz.nr[s]->y_next().to_double() * std::sqrt(xp) - 1;
        const double predicted = -1.5 * eps * eps - 0.5 * eps * eps * eps;
        REQUIRE(std::fabs(next - predicted) <= (1 + std::fabs(eps) / 2) * ulp + 1e-15);
        eps = next;
        emax[s + 1] = std::max(emax[s + 1], std::fabs(eps));
      }
    }
    MESSAGE("max |ε| seed " << emax[0] << ", after NR1 " << emax[1] << ", NR2 " << emax[2] << ", NR3 " << emax[3]);
    CHECK(emax[0] <= seed_err + ulp);
    CHECK(emax[0] >= 0.99 * seed_err); // the worst cell is reached
    const double e1 = 1.5 * seed_err * seed_err + 0.5 * seed_err * seed_err * seed_err;
    CHECK(emax[1] <= e1 + ulp);
    CHECK(emax[1] >= 0.97 * 1.5 * seed_err * seed_err); // quadratic, not better
    CHECK(emax[2] <= 1.5 * emax[1] * emax[1] + 1.01 * ulp);
    CHECK(emax[2] >= 1.5 * 0.97 * emax[1] * emax[1] - 1.01 * ulp);
    CHECK(emax[3] <= 1.5 * emax[2] * emax[2] + 1.01 * ulp);
  }
}

TEST_CASE("baseline_norm for m = 3 follows microcode/baseline_norm.uc clock by clock, one pixel a clock") {
  // v ← N_a (VA, in s3.(F+10)), then each clock a pixel n(v) and v += Δv,
  // Δv = rhe((N_b − N_a)·Δt), Δt = 1/(m − 1) to F + 10 bits; the last pixel's
  // instruction falls through to `done`: m + 2 clocks.
  const int F = 16, m = 3;
  BaseRun hw;
  BaselineNormBench& fig = hw.fig;
  const W3 na = qv({0.6, 0.8, 0}, F), nb = qv({0, 0.6, 0.8}, F);
  const i64 dt = q(1.0 / (m - 1), F + 10);
  W3 dvv, v0;
  for (int i = 0; i < 3; ++i) {
    dvv[i] = rhe(static_cast<i128>(nb[i] - na[i]) * dt, F);
    v0[i] = na[i] << 10;
  }
  auto v_at = [&](int k) { return W3{v0[0] + k * dvv[0], v0[1] + k * dvv[1], v0[2] + k * dvv[2]}; };
  struct Row {
    int clock, upc, busy, done;
    W3 va;
    i64 ct;
    std::size_t pixels;
  };
  const std::vector<Row> table{
      {0, 0, 0, 0, {0, 0, 0}, 0, 0}, {1, 1, 1, 0, v_at(0), 2, 0},   {2, 1, 1, 0, v_at(1), 1, 1},
      {3, 1, 1, 0, v_at(2), 0, 2},   {4, 2, 1, 0, v_at(3), 511, 3}, {5, 0, 0, 1, v_at(3), 511, 3},
  };
  fig.begin(hw.in(na, nb, m, F));
  for (const Row& r : table) {
    CAPTURE(r.clock);
    if (r.clock > 0) fig.step_clock();
    CHECK(fig.dev.seq.upc.read() == static_cast<std::uint64_t>(r.upc));
    CHECK(fig.dev.seq.busy.read() == static_cast<std::uint64_t>(r.busy));
    CHECK(fig.dev.seq.done.read() == static_cast<std::uint64_t>(r.done));
    for (std::size_t i = 0; i < 3; ++i) CHECK(raw(fig.dev.va[i].q) == r.va[i]);
    CHECK(raw(fig.dev.ct.q) == r.ct);
    CHECK(fig.dev.out.x.words().size() == r.pixels);
  }
  const auto p = pixels(hw.fig.dev.out);
  REQUIRE(p.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(p[i] == normalise(v_at(i), F, 6, 2).n);
  }
  for (int m2 : {2, 5, 16, 100, 256}) CHECK(hw.fig.run(hw.in(na, nb, m2, F)) == static_cast<std::uint64_t>(m2) + 2);
}

TEST_CASE(
    "baseline_norm gives the normalised linear interpolation within the Newton–Raphson error and rounding, nr = 1, 2, 3") {
  // Inputs on the grid; reference r = (v/|v|), v = N̂_a + t(N̂_b − N̂_a), t = i/(m − 1).
  //   v's words: Δv rounded (≤ 2^−(F+11) per component, plus Δt's rounding
  //   ≤ 2^−(F+11) times |N̂_b − N̂_a| ≤ 2), added up to 255 times: ≤ 765·2^−(F+11)
  //   per component; cut to F + 4 bits (≤ 2^−(F+4)): |v̂ − v| ≤ √3(0.374 + 0.0625)·2^−F;
  //   x = |v̂|² + δ, |δ| ≤ 3·2^−(F+5) (three squares rounded), y = (1 + ε)/√x,
  //   ε ≤ ε_nr of the previous test case; |v̂|·y = (1 + ε)(1 − δ/(2|v̂|²) + …);
  //   the outputs round: (√3/2)·2^−F. With |v| ≥ cos 45° (spans up to 90°):
  //   | |n| − 1 | ≤ ε_nr + 3·2^−(F+5)/(2|v|²) + (√3/2)·2^−F,
  //   ∠(n, r) ≤ (|v̂ − v| + (√3/2)·2^−F)/|v| (sines of small angles).
  const int F = 16;
  const double lsb = std::ldexp(1.0, -F), ulp = std::ldexp(1.0, -(F + 4));
  // ε_nr from the seed's 1.5165e-2 (the previous test case's derivation).
  const double e0 = 1.5165e-2, e1 = 1.5 * e0 * e0 + 0.5 * e0 * e0 * e0 + 1.01 * ulp;
  const double e2 = 1.5 * e1 * e1 + 1.01 * ulp, e3 = 1.5 * e2 * e2 + 1.01 * ulp;
  std::mt19937_64 rng(41);
  double measured[4] = {0, 0, 0, 0};
  for (int nr : {1, 2, 3}) {
    CAPTURE(nr);
    BaseRun hw(nr);
    const double e_nr = nr == 1 ? e1 : nr == 2 ? e2 : e3;
    for (int k = 0; k < 30; ++k) {
      const int m = 2 + static_cast<int>(rng() % 255);
      const double psi = k < 5 ? 90.0 : std::uniform_real_distribution<double>(0, 90)(rng);
      const V av = random_unit(rng);
      const W3 a = qv(av, F), b = qv(at_angle(av, psi, rng), F);
      const V A = dv(a, F), B = dv(b, F);
      const Values in = hw.in(a, b, m, F);
      CHECK(hw.fig.run(in) == static_cast<std::uint64_t>(m) + 2);
      const auto n = hw.fig.outputs().at("n");
      const auto ref = hw.fig.reference(in).at("n");
      for (int i = 0; i < m; ++i) {
        CAPTURE(i);
        const V h{n[3 * i], n[3 * i + 1], n[3 * i + 2]}, rr{ref[3 * i], ref[3 * i + 1], ref[3 * i + 2]};
        const V v = add(A, scale(sub(B, A), double(i) / (m - 1)));
        REQUIRE(dist(rr, unit(v)) < 1e-12);
        const double vlen = len(v);
        const double lenb = e_nr + 3 * std::ldexp(1.0, -(F + 5)) / (2 * vlen * vlen) + std::sqrt(3.0) / 2 * lsb;
        const double angb = (std::sqrt(3.0) * (0.374 + 0.0625) * lsb + std::sqrt(3.0) / 2 * lsb) / vlen;
        REQUIRE(std::fabs(len(h) - 1) <= lenb + 1e-12);
        REQUIRE(angle(h, rr) <= angb * 1.001 + 1e-12);
        measured[nr] = std::max(measured[nr], std::fabs(len(h) - 1));
      }
    }
  }
  MESSAGE("max | |n| − 1 |: nr=1 " << measured[1] << ", nr=2 " << measured[2] << ", nr=3 " << measured[3]);
  CHECK(measured[1] > 10 * lsb); // one step is not enough at F = 16
  CHECK(measured[2] <= 1.1 * lsb);
  CHECK(measured[3] <= 1.1 * lsb);
}

// =============================================================================
// h
// =============================================================================

TEST_CASE("h gives h(r) within each set's own error plus (2d + 1) half-LSBs, bit-exact with an integer Horner chain") {
  // H: coefficients and partial sums s3.(F+6), r s2.F; v_d = ĉ_d,
  // v_k = rhe(v_{k+1}·r) + ĉ_k. With u = 2^−(F+7) and r ∈ [0, 1]:
  //   |h − p(r)| ≤ u·Σ_{k≤d} r^k (coefficients) + u·Σ_{k<d} r^k (products) ≤ (2d + 1)u.
  std::mt19937_64 rng(55);
  for (const std::string set : {"thesis-3", "minimax-abs-2", "minimax-rel-2", "minimax-abs-3"}) {
    CAPTURE(set);
    const int F = 16, X = F + 6;
    auto inst = instantiate("h", params({{"coeffs", set}}));
    auto& hb = static_cast<HBench&>(*inst.top);
    const auto& a = hb.set().a;
    const int d = static_cast<int>(a.size()) - 1;
    REQUIRE(hb.dev.h.h().format() == Format::s(X + 3, X));
    const Err e =
        dense_error([&](double r) { return poly(a, r); }, [](double r) { return 1 / std::sqrt(2 * (1 + r)); }, 0, 1);
    std::vector<double> rs{0, 1, std::round(e.at * 65536) / 65536};
    for (int i = 0; i < 300; ++i)
      rs.push_back(std::round(std::uniform_real_distribution<double>(0, 1)(rng) * 65536) / 65536);
    for (double r : rs) {
      CAPTURE(r);
      CHECK(hb.run({{"r", {r}}}) == 0);
      i64 v = q(a[d], X);
      for (int k = d - 1; k >= 0; --k) v = sat(sat(rhe(static_cast<i128>(v) * q(r, F), F), X + 3) + q(a[k], X), X + 3);
      REQUIRE(raw(hb.dev.h.h()) == v);
      const double got = hb.outputs().at("h")[0];
      REQUIRE(std::fabs(got - 1 / std::sqrt(2 * (1 + r))) <= e.abs + (2 * d + 1) * std::ldexp(1.0, -(X + 1)) + 1e-15);
    }
    if (std::string(set) == "thesis-3") {
      // The printed third-order set misses C5's 3.8e-4: 6.2e-4, as the README says.
      CHECK(std::fabs(e.abs - 6.2e-4) < 1e-5);
      CHECK(hb.domain_warnings({{"r", {-0.5}}}).size() == 1);
      CHECK(hb.domain_warnings({{"r", {0.5}}}).empty());
    }
  }
}

// =============================================================================
// Waveforms
// =============================================================================

namespace {

// Runs `s` on `in` with a VCD as `hwsim run --vcd` does; returns the parsed file.
testing::VcdFile trace_run(Bench& s, const Values& in, const fs::path& vcd, std::uint64_t* clocks) {
  host::VcdRequest req;
  req.path = vcd.string();
  s.load(in);
  s.sim().settle();
  host::Trace trace(s, req);
  *clocks = s.run(in);
  s.clock().step();
  trace.close();
  REQUIRE(fs::exists(host::gtkw_path_for(vcd.string())));
  return testing::read_vcd_file(vcd.string()); // strict: throws on any violation
}
// Clock k's rising edge (period 10 ns, first rise at 5 ns).
std::uint64_t edge(int k) { return 5000 + static_cast<std::uint64_t>(k - 1) * 10000; }

} // namespace

TEST_CASE("the VCDs of fig2_5, fig2_6, fig2_7 and baseline_norm pass the strict reader and show the clocked words") {
  const fs::path dir = out_dir("vcd");
  const int F = 16;
  {
    Fig25Run hw("thesis-2");
    std::uint64_t clocks = 0;
    const auto f = trace_run(*hw.inst.top, {{"z", {1.5}}}, dir / "fig2_5.vcd", &clocks);
    CHECK(clocks == 1);
    const PolyModel pm(F, hw.fig.dev.poly.piece_list());
    CHECK(testing::value_at(f, "fig2_5.POLY.Rg1.q", 0) == binary(0, F + 6));
    CHECK(testing::value_at(f, "fig2_5.POLY.Rg1.q", edge(1)) == binary(q(1.5, F + 3), F + 6));
    CHECK(testing::value_at(f, "fig2_5.POLY.Sm3.sum", edge(1)) == binary(pm.eval(q(1.5, F + 3)), F + 6));
    CHECK(testing::value_at(f, "fig2_5.SEQ.done", edge(1)) == "1");
  }
  {
    Fig26Run hw("thesis-2");
    const W3 a = qv({0.6, 0.8, 0}, F), b = qv({0.48, 0.64, 0.6}, F);
    std::uint64_t clocks = 0;
    const auto f = trace_run(*hw.inst.top, {{"na", vals(a, F)}, {"nb", vals(b, F)}}, dir / "fig2_6.vcd", &clocks);
    CHECK(clocks == 1);
    const Bisect m = bisect(a, b, PolyModel(F, hw.fig.dev.norm.poly.piece_list()));
    const char* comp[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      CHECK(testing::value_at(f, std::string("fig2_6.NORM.Rg3.") + comp[i] + ".q", edge(1)) == binary(a[i], F + 2));
      CHECK(testing::value_at(f, std::string("fig2_6.NORM.MUL3.") + comp[i] + ".p", edge(1)) == binary(m.n[i], F + 2));
      CHECK(testing::value_at(f, std::string("fig2_6.NORM.Rg3.") + comp[i] + ".q", edge(1) - 1) == binary(0, F + 2));
    }
  }
  {
    // The m = 3 span of the clock-by-clock test: the uPC sequence and Rg2.
    Fig27Run hw;
    const W3 na = qv({0.6, 0.8, 0}, F), nb = qv({0, 0.6, 0.8}, F);
    std::uint64_t clocks = 0;
    const auto f = trace_run(*hw.inst.top, hw.in(na, nb, 3, F), dir / "fig2_7.vcd", &clocks);
    CHECK(clocks == 14);
    const W3 M = bisect(na, nb, PolyModel(F, hw.fig.dev.norm.poly.piece_list())).n;
    const int upc[] = {1, 2, 1, 3, 4, 5, 6, 7, 8, 5, 10, 10, 11, 0};
    const int wpc = hw.fig.dev.seq.upc.format().width;
    for (int k = 1; k <= 14; ++k) {
      CAPTURE(k);
      CHECK(testing::value_at(f, "fig2_7.SEQ.uPC", edge(k)) == binary(upc[k - 1], wpc));
    }
    CHECK(testing::value_at(f, "fig2_7.NORM.Rg2.x.q", edge(1)) == binary(nb[0], F + 2));
    CHECK(testing::value_at(f, "fig2_7.NORM.Rg2.x.q", edge(6)) == binary(M[0], F + 2));
    CHECK(testing::value_at(f, "fig2_7.NORM.Rg2.x.q", edge(10)) == binary(nb[0], F + 2));
    CHECK(testing::value_at(f, "fig2_7.SEQ.OUT_valid", edge(8)) == "1"); // during clock 9: pixel 0
  }
  {
    BaseRun hw;
    const W3 na = qv({0.6, 0.8, 0}, F), nb = qv({0, 0.6, 0.8}, F);
    std::uint64_t clocks = 0;
    const auto f = trace_run(*hw.inst.top, hw.in(na, nb, 3, F), dir / "baseline_norm.vcd", &clocks);
    CHECK(clocks == 5);
    const int wv = BaselineNorm::v_format(F).width;
    CHECK(testing::value_at(f, "baseline_norm.VA.x.q", edge(1)) == binary(na[0] << 10, wv));
    const NormOut n0 = normalise({na[0] << 10, na[1] << 10, na[2] << 10}, F, 6, 2);
    CHECK(testing::value_at(f, "baseline_norm.NORM.MUL.y.p", edge(1)) == binary(n0.n[1], F + 2));
    CHECK(testing::value_at(f, "baseline_norm.SEQ.OUT_valid", edge(1)) == "1");
    CHECK(testing::value_at(f, "baseline_norm.SEQ.OUT_valid", edge(4)) == "0");
  }
}
