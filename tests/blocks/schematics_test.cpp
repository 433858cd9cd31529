// The schematics against their float references within bounds derived here
// from the word formats, per-clock expectation tables for Fig. 3.3 worked out
// by integer arithmetic, and a Fig. 3.3 waveform read back by the strict VCD
// reader and by GTKWave.
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch2/fig2_4.hpp"
#include "blocks/benches/ch3/fig3_3.hpp"
#include "blocks/numerics/approx.hpp"
#include "host/cli/trace.hpp"
#include "tests/support/exact.hpp"
#include "tests/support/gtkwave.hpp"
#include "tests/support/hwsim_process.hpp"
#include "tests/support/traced_example.hpp"
#include "tests/support/vcd_reader.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::schematics;
using namespace hwsim::figures;
namespace fs = std::filesystem;

namespace {

// ---- reference arithmetic, independent of hwsim/fixed/format.cpp ----

using testing::floor_div;
using testing::quantise;
using testing::round_half_even;

// The product of two words with `frac` fraction bits each, back to `frac`
// bits, as a round-half-even multiplier does it.
long long product(long long a, long long b, int frac) { return round_half_even(a * b, 1ll << frac); }

// The low `width` bits of a raw two's-complement value (the stored word).
std::uint64_t bits_of(long long raw, int width) { return static_cast<std::uint64_t>(raw) & ((1ull << width) - 1); }

// The bits of a word as the VCD writes them, msb first.
std::string binary(long long raw, int width) {
  std::string s;
  for (int i = width - 1; i >= 0; --i) s += ((bits_of(raw, width) >> i) & 1) ? '1' : '0';
  return s;
}

long long raw(const Signal& s) { return static_cast<long long>(s.raw()); }

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("schematics_test", test); }

// ---- Fig. 2.4 ----

// The bound on |a·b − hardware| for components quantised to `frac` fraction
// bits (u = 2^−(frac+1), half an LSB, rounding half to even):
//   |a_i − â_i| ≤ u, |b_i − b̂_i| ≤ u;
//   |a·b − â·b̂| ≤ Σ (|a_i||b_i − b̂_i| + |b̂_i||a_i − â_i|) ≤ u(‖a‖₁ + ‖b̂‖₁)
//               ≤ u(‖a‖₁ + ‖b‖₁ + 3u);
//   each of the three products rounded to the same grid adds ≤ u: + 3u;
//   the saturating sum adds nothing while |sum| < 2 (always, for |a|, |b| ≤ 1).
// For unit vectors ‖·‖₁ ≤ √3, so the bound is at most u(2√3 + 3 + 3u).
double dot_bound(const std::array<double, 3>& a, const std::array<double, 3>& b, int frac) {
  const double u = std::ldexp(1.0, -(frac + 1));
  const double l1a = std::fabs(a[0]) + std::fabs(a[1]) + std::fabs(a[2]);
  const double l1b = std::fabs(b[0]) + std::fabs(b[1]) + std::fabs(b[2]);
  return u * (l1a + l1b + 3 * u + 3) + 1e-15; // + slack for the double dot product itself
}
double unit_dot_bound(int frac) {
  const double u = std::ldexp(1.0, -(frac + 1));
  return u * (2 * std::sqrt(3.0) + 3 + 3 * u) + 1e-15;
}

double exact_dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The Fig. 2.4 hardware, modelled in integers: quantise, multiply with
// round-half-even, sum, saturate to s2.frac.
long long dot_model(const std::array<double, 3>& a, const std::array<double, 3>& b, int frac) {
  long long s = 0;
  for (int i = 0; i < 3; ++i) s += product(quantise(a[i], frac), quantise(b[i], frac), frac);
  const long long hi = (1ll << (frac + 1)) - 1, lo = -(1ll << (frac + 1));
  return std::clamp(s, lo, hi);
}

struct Fig24Run {
  Instance inst;
  Fig2_4Bench& fig;
  explicit Fig24Run(int frac)
      : inst(instantiate("fig2_4", Params{{{"frac_bits", std::to_string(frac)}}, "", ""})),
        fig(static_cast<Fig2_4Bench&>(*inst.top)) {}
  double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    fig.run({{"a", {a[0], a[1], a[2]}}, {"b", {b[0], b[1], b[2]}}});
    return fig.outputs().at("dot").at(0);
  }
};

// Random unit vectors, uniform on the sphere, from a fixed seed.
std::vector<std::array<double, 3>> unit_vectors(std::size_t n) {
  std::mt19937_64 rng(20250601);
  std::uniform_real_distribution<double> z(-1.0, 1.0), phi(0.0, 2 * std::numbers::pi);
  std::vector<std::array<double, 3>> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double zz = z(rng), p = phi(rng), r = std::sqrt(1 - zz * zz);
    out.push_back({r * std::cos(p), r * std::sin(p), zz});
  }
  return out;
}

} // namespace

TEST_CASE("Fig. 2.4 gives the dot product within the format's bound at its worst cases, ties rounding to even") {
  Fig24Run hw(16);
  REQUIRE(hw.fig.dev.a[0]->format() == Format::s(18, 16));
  const double s = 1 / std::sqrt(3.0), lsb = std::ldexp(1.0, -16);
  struct Case {
    const char* what;
    std::array<double, 3> a, b;
  };
  const Case cases[] = {
      {"a = b = x axis", {1, 0, 0}, {1, 0, 0}},
      {"a = −b on an axis", {1, 0, 0}, {-1, 0, 0}},
      {"a = −b, (0.6, 0.8, 0)", {0.6, 0.8, 0}, {-0.6, -0.8, 0}},
      {"orthogonal", {0, 0, 1}, {0, 1, 0}},
      {"all components 1/√3", {s, s, s}, {s, s, s}},
      {"all components ±1/√3, a = −b", {s, -s, s}, {-s, s, -s}},
      {"±1/√3 mixed", {s, s, s}, {-s, s, -s}},
      // Inputs on exact ties of the LSB grid: 1.5, 2.5 and −0.5 LSB round to 2, 2, −0.
      {"input ties", {1.5 * lsb, 2.5 * lsb, -0.5 * lsb}, {0.75, -0.5, 1 - 0.5 * lsb}},
      // Products on exact ties: 0.5 · k LSB = k/2 LSB, k odd: 1.5 → 2, 2.5 → 2, −3.5 → −4.
      {"product ties", {0.5, 0.5, 0.5}, {3 * lsb, 5 * lsb, -7 * lsb}},
      {"near-unit with odd LSBs", {1 - lsb, 0, 0}, {1 - 3 * lsb, 0, 0}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const double got = hw.dot(c.a, c.b);
    const double ref = exact_dot(c.a, c.b);
    CHECK(std::fabs(got - ref) <= dot_bound(c.a, c.b, 16));
    // And the exact word the round-half-even datapath must produce.
    CHECK(raw(hw.fig.dev.sm->sum) == dot_model(c.a, c.b, 16));
  }
  // Worked by hand: the product ties give 2 + 2 − 4 = 0 LSB (round-half-up would give 2 + 3 − 3 = 2).
  CHECK(hw.dot({0.5, 0.5, 0.5}, {3 * lsb, 5 * lsb, -7 * lsb}) == 0.0);
  // Input ties: â = (2, 2, 0) LSB, so only ax·bx and ay·by are non-zero:
  // 2·0.75 = 1.5 → 2 LSB, 2·(−0.5) = −1 LSB; total 1 LSB.
  CHECK(hw.dot({1.5 * lsb, 2.5 * lsb, -0.5 * lsb}, {0.75, -0.5, 1 - 0.5 * lsb}) == lsb);
  CHECK(hw.dot({1, 0, 0}, {1, 0, 0}) == 1.0);
  CHECK(hw.dot({1, 0, 0}, {-1, 0, 0}) == -1.0);
}

TEST_CASE(
    "Fig. 2.4 gives the dot product of 1000 random pairs of unit vectors within u(2√3 + 3 + 3u), at 16 and 10 bits") {
  const auto v = unit_vectors(2001);
  for (int frac : {16, 10}) {
    CAPTURE(frac);
    Fig24Run hw(frac);
    REQUIRE(hw.fig.dev.a[0]->format() == Format::s(frac + 2, frac));
    double worst = 0;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
      const double got = hw.dot(v[i], v[i + 1]);
      const double err = std::fabs(got - exact_dot(v[i], v[i + 1]));
      CAPTURE(i);
      REQUIRE(err <= dot_bound(v[i], v[i + 1], frac));
      worst = std::max(worst, err);
    }
    CHECK(worst <= unit_dot_bound(frac));
    if (frac == 10) {
      // The width took effect: 10-bit words are far outside the 16-bit bound.
      CHECK(worst > unit_dot_bound(16));
    }
  }
}

// ---- Fig. 3.3 ----

namespace {

// Table 3.1 as printed (docs/THESIS.md §4.2.3): interval, then the three values in print order.
struct Printed {
  double lo, hi, v1, v2, v3;
};
const Printed kTable31[] = {
    {0.0, 0.5, 1.57, -0.972, -0.144},   {0.5, 0.75, 1.439, -0.447, -0.677},    {0.75, 0.9, 0.454, 2.154, -2.397},
    {0.9, 0.96, -5.529, 15.47, -9.806}, {0.96, 1.0, -33.838, 74.547, -40.535},
};

// A x² + B x + C.
double quadratic(const Fig3_3::Row& r, double x) { return (r.a * x + r.b) * x + r.c; }

// max |p − arccos| on `n` uniform points of [lo, hi] (both ends).
double max_poly_error(const Fig3_3::Row& r, double lo, double hi, int n = 100001) {
  double m = 0;
  for (int i = 0; i < n; ++i) {
    const double x = i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1);
    m = std::max(m, std::fabs(quadratic(r, x) - std::acos(x)));
  }
  return m;
}

struct Fig33Run {
  Instance inst;
  Fig3_3Bench& fig;
  explicit Fig33Run(const std::string& coeffs, int frac = 16)
      : inst(instantiate("fig3_3", Params{{{"coeffs", coeffs}, {"frac_bits", std::to_string(frac)}}, "", ""})),
        fig(static_cast<Fig3_3Bench&>(*inst.top)) {}
  double acos(double x, std::uint64_t* clocks = nullptr) {
    const auto n = fig.run({{"x", {x}}});
    if (clocks) *clocks = n;
    return fig.outputs().at("y").at(0);
  }
};

// The coefficient word: `frac` fraction bits and 2 + ⌈log2 max(π, |coeff|)⌉
// integer bits (sign, and one bit of headroom for the partial sum C + A x²).
// For the thesis set, max |coeff| = 74.547 < 2^7: s9.frac.
Format expected_coeff_format(const std::vector<Fig3_3::Row>& rows, int frac) {
  double m = std::numbers::pi;
  for (const auto& r : rows) m = std::max({m, std::fabs(r.a), std::fabs(r.b), std::fabs(r.c)});
  const int int_bits = 2 + static_cast<int>(std::ceil(std::log2(m)));
  return Format::s(int_bits + frac, frac);
}

// Checks the Fig. 3.3 hardware against arccos over every interval of its
// coefficient set, at both signs, and returns the largest datapath error
// |hw − p(x̂)| it saw. With u = 2^−(frac+1) (half an LSB):
//   x̂ = x rounded: |x − x̂| ≤ u; Â, B̂, Ĉ (and Ĉ' = π − C) rounded: each off by ≤ u;
//   r1 = Â x̂ + e1, r2 = r1 x̂ + e2, r3 = B̂ x̂ + e3 with |e_i| ≤ u;
//   hw = Ĉ ± r2 + r3 = p(x̂) + (Ĉ − C) + (Â − A)x̂² + (B̂ − B)x̂ + e1 x̂ + e2 + e3,
//     so |hw − p(x̂)| ≤ u(3 + 2|x̂| + x̂²)                                (datapath)
//   |p(x̂) − p(x)| ≤ u · max |p'| = u · max |B + 2A ξ| (linear: at the ends) (x quantised)
//   |p(x) − arccos x| ≤ E, the polynomial's own max error, measured densely (for x < 0
//     the scheme computes π − p(|x|) and arccos x = π − arccos |x|: the same E).
// The interval is the one Cmp picks for x̂ (boundaries quantised like x), so E
// and max |p'| are taken over the interval widened by 2u on each side.
double check_against_acos(Fig33Run& hw, int frac) {
  const double u = std::ldexp(1.0, -(frac + 1));
  const auto& rows = hw.fig.dev.rows();
  std::vector<long long> bounds; // Cmp's boundaries as raw words
  for (std::size_t i = 1; i < rows.size(); ++i) bounds.push_back(quantise(rows[i].lo, frac));
  std::vector<double> e(rows.size()), slope(rows.size());
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const double lo = std::max(0.0, rows[j].lo - 2 * u), hi = std::min(1.0, rows[j].hi + 2 * u);
    e[j] = max_poly_error(rows[j], lo, hi);
    slope[j] = std::max(std::fabs(rows[j].b + 2 * rows[j].a * lo), std::fabs(rows[j].b + 2 * rows[j].a * hi));
  }
  double worst_datapath = 0;
  for (const auto& row : rows) {
    std::vector<double> xs{row.lo, row.hi};
    const int n = 150;
    for (int i = 0; i < n; ++i) xs.push_back(row.lo + (row.hi - row.lo) * (i + 0.37) / n); // mostly off the grid
    for (double mag : xs)
      for (double x : {mag, -mag}) {
        const long long xr = quantise(x, frac);
        const long long m = xr < 0 ? -xr : xr;
        // Cmp: the interval number is the count of boundaries ≤ |x̂|.
        std::size_t j = 0;
        for (long long b : bounds) j += m >= b ? 1 : 0;
        const double xq = std::ldexp(static_cast<double>(xr), -frac);
        const double ax = std::fabs(xq);
        const double datapath = u * (3 + 2 * ax + ax * ax);
        const double got = hw.acos(x);
        const double p_xq = x < 0 ? std::numbers::pi - quadratic(rows[j], ax) : quadratic(rows[j], ax);
        CAPTURE(x);
        CAPTURE(j);
        REQUIRE(std::fabs(got - p_xq) <= datapath + 1e-12); // slack: the test's own double arithmetic
        REQUIRE(std::fabs(got - std::acos(x)) <= e[j] + datapath + u * slope[j] + 1e-12);
        worst_datapath = std::max(worst_datapath, std::fabs(got - p_xq));
      }
  }
  return worst_datapath;
}

// One row of a per-clock expectation table: the state once clock `clock`'s
// rising edge has settled (clock 0: start raised, before any edge).
struct ClockRow {
  int clock;
  long long ct2, ms_y, rg, psm, upc, busy, done;
};

void check_clocks(Fig3_3Bench& fig, double x, const std::vector<ClockRow>& table) {
  const int w = fig.dev.psm.q.format().width;
  fig.begin({{"x", {x}}});
  for (const ClockRow& r : table) {
    CAPTURE(r.clock);
    if (r.clock > 0) fig.step_clock();
    CHECK(fig.clock().cycles() == static_cast<std::uint64_t>(r.clock));
    CHECK(fig.dev.ct2.q.read() == static_cast<std::uint64_t>(r.ct2));
    CHECK(fig.dev.ms.y.read() == bits_of(r.ms_y, w));
    CHECK(fig.dev.rg.q.read() == bits_of(r.rg, w));
    CHECK(fig.dev.psm.q.read() == bits_of(r.psm, w));
    CHECK(fig.dev.seq.upc.read() == static_cast<std::uint64_t>(r.upc));
    CHECK(fig.dev.seq.busy.read() == static_cast<std::uint64_t>(r.busy));
    CHECK(fig.dev.seq.done.read() == static_cast<std::uint64_t>(r.done));
  }
  CHECK(fig.finished());
}

} // namespace

TEST_CASE("the thesis set is Table 3.1 read as C = v1, B = v2, A = v3, the best of the six orders on rows 1–4") {
  const auto analysis = approx::analyse_table31();
  REQUIRE(analysis.size() == 5);
  const auto rows = Fig3_3::coefficient_rows("thesis");
  REQUIRE(rows.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) {
    CAPTURE(i);
    const Printed& p = kTable31[i];
    const std::array<double, 3> v{p.v1, p.v2, p.v3};
    // Our own dense check of all six orders: the printed order (a0, a1, a2) = (v1, v2, v3) is best.
    std::array<int, 3> perm{0, 1, 2};
    double best_err = INFINITY;
    std::array<int, 3> best{};
    do {
      const Fig3_3::Row r{p.lo, p.hi, v[perm[2]], v[perm[1]], v[perm[0]]};
      const double err = max_poly_error(r, p.lo, p.hi, 20001);
      if (err < best_err) {
        best_err = err;
        best = perm;
      }
    } while (std::next_permutation(perm.begin(), perm.end()));
    if (i < 4) {
      CHECK(best == std::array<int, 3>{0, 1, 2});
      // approx::analyse_table31 agrees.
      CHECK(analysis[i].orders[analysis[i].best].perm == std::array<int, 3>{0, 1, 2});
    }
    // The schematic wires exactly the printed values in that order.
    CHECK(rows[i].lo == p.lo);
    CHECK(rows[i].hi == p.hi);
    CHECK(rows[i].c == p.v1);
    CHECK(rows[i].b == p.v2);
    CHECK(rows[i].a == p.v3);
  }
}

TEST_CASE("Fig. 3.3 for x = 0.3 follows the sequence of docs/THESIS.md §4.2.3 clock by clock, in exact bits") {
  Fig33Run hw("thesis");
  Fig3_3Bench& fig = hw.fig;
  REQUIRE(fig.dev.psm.q.format() == Format::s(25, 16)); // s9.16: see expected_coeff_format
  CHECK(fig.dev.psm.q.format() == expected_coeff_format(fig.dev.rows(), 16));
  // Row 1 of Table 3.1 (0 ≤ x < 0.5): C = 1.57, B = −0.972, A = −0.144.
  const long long C = quantise(1.57, 16);   // 102891.52 → 102892
  const long long B = quantise(-0.972, 16); // −63700.99 → −63701
  const long long A = quantise(-0.144, 16); // −9437.18 → −9437
  const long long X = quantise(0.3, 16);    // 19660.8 → 19661
  CHECK(C == 102892);
  CHECK(X == 19661);
  const long long r1 = product(A, X, 16);  // A·x into RG
  const long long r2 = product(r1, X, 16); // A·x² added
  const long long r3 = product(B, X, 16);  // B·x added
  const std::vector<ClockRow> table{
      //  clk CT2 MS.y  RG  PSm              uPC busy done
      {0, 0, C, 0, 0, 0, 0, 0},
      {1, 1, A, 0, C, 1, 1, 0},
      {2, 2, r1, r1, C, 2, 1, 0},
      {3, 3, B, r1, C + r2, 3, 1, 0},
      {4, 0, C, r1, C + r2 + r3, 0, 0, 1},
  };
  check_clocks(fig, 0.3, table);
  CHECK(fig.dev.cmp.code.read() == 0); // interval 0, positive
  CHECK(fig.outputs().at("y")[0] == std::ldexp(static_cast<double>(C + r2 + r3), -16));
}

TEST_CASE("Fig. 3.3 for x = −0.7 loads π − C, subtracts A·x² and adds B·x, clock by clock") {
  Fig33Run hw("thesis");
  Fig3_3Bench& fig = hw.fig;
  // |x| = 0.7 is in row 2 (0.5 ≤ |x| < 0.75): C = 1.439, B = −0.447, A = −0.677;
  // arccos x = π − arccos|x| = (π − C) − A x² + B x (microcode/fig3_3.uc, branch `neg`).
  const long long Cn = quantise(std::numbers::pi - 1.439, 16);
  const long long B = quantise(-0.447, 16);
  const long long A = quantise(-0.677, 16);
  const long long X = quantise(-0.7, 16); // −45875.2 → −45875
  CHECK(X == -45875);
  const long long r1 = product(A, X, 16);
  const long long r2 = product(r1, X, 16);
  const long long r3 = product(B, X, 16);
  const std::vector<ClockRow> table{
      //  clk CT2 MS.y  RG  PSm                uPC busy done   (neg: is pc 4)
      {0, 0, Cn, 0, 0, 0, 0, 0},
      {1, 1, A, 0, Cn, 4, 1, 0},
      {2, 2, r1, r1, Cn, 5, 1, 0},
      {3, 3, B, r1, Cn - r2, 6, 1, 0},
      {4, 0, Cn, r1, Cn - r2 + r3, 0, 0, 1},
  };
  check_clocks(fig, -0.7, table);
  CHECK(fig.dev.cmp.neg.read() == 1);
  CHECK(fig.dev.cmp.code.read() == 8 + 1); // sign bit (bit 3 of the 4-bit code) + interval 1
  const double y = fig.outputs().at("y")[0];
  CHECK(y == std::ldexp(static_cast<double>(Cn - r2 + r3), -16));
  CHECK(std::fabs(y - std::acos(-0.7)) < 0.002);
}

TEST_CASE("Fig. 3.3 takes 4 clocks per result for either sign, at every interval, run after run") {
  Fig33Run hw("thesis");
  for (double x : {0.0, 0.3, 0.5, 0.8, 0.95, 1.0, -0.1, -0.6, -0.97, -1.0}) {
    CAPTURE(x);
    std::uint64_t clocks = 0;
    hw.acos(x, &clocks);
    CHECK(clocks == 4);
  }
}

TEST_CASE("Fig. 3.3 gives arccos within the polynomial's own error plus the rounding bound, thesis and fitted sets") {
  for (const char* set : {"thesis", "fitted"}) {
    CAPTURE(set);
    Fig33Run hw(set);
    CHECK(hw.fig.dev.psm.q.format() == expected_coeff_format(hw.fig.dev.rows(), 16));
    check_against_acos(hw, 16);
  }
}

TEST_CASE("finding: Table 3.1's printed row [0.96, 1] does not fit arccos — 0.174 rad off at x = 1") {
  Fig33Run thesis("thesis");
  // At x = 1 the products are exact (x̂ = 1.0): hw = Ĉ + Â + B̂, whatever the order
  // of the printed values, since 1 = x = x²: −33.838 + 74.547 − 40.535 = 0.174.
  const long long sum = quantise(-33.838, 16) + quantise(74.547, 16) + quantise(-40.535, 16);
  const double y1 = thesis.acos(1.0);
  CHECK(y1 == std::ldexp(static_cast<double>(sum), -16));
  CHECK(std::fabs(y1 - std::acos(1.0)) > 0.01);
  CHECK(std::fabs(y1 - 0.174) < 1e-4);
  // x = −1: π − 0.174 against arccos(−1) = π.
  CHECK(std::fabs(thesis.acos(-1.0) - std::numbers::pi) > 0.01);
  // A fitted quadratic does better on the same interval, by a wide margin (no
  // polynomial follows arccos's square-root singularity at 1, so it is not small either).
  const auto fitted_rows = Fig3_3::coefficient_rows("fitted");
  const double printed_err = max_poly_error(thesis.fig.dev.rows()[4], 0.96, 1.0);
  const double fitted_err = max_poly_error(fitted_rows[4], 0.96, 1.0);
  MESSAGE("max |p − arccos| on [0.96, 1]: printed " << printed_err << " rad, fitted " << fitted_err << " rad");
  CHECK(printed_err > 5 * fitted_err);
}

TEST_CASE("Fig. 3.3 with 12 fraction bits stays within the bound rescaled to 2^−13, and its rounding grows") {
  for (const char* set : {"thesis", "fitted"}) {
    CAPTURE(set);
    Fig33Run hw(set, 12);
    REQUIRE(hw.fig.dev.x.format() == Format::s(14, 12));
    CHECK(hw.fig.dev.psm.q.format() == expected_coeff_format(hw.fig.dev.rows(), 12));
    const double worst = check_against_acos(hw, 12);
    // The 16-bit datapath bound, u(3 + 2 + 1) with u = 2^−17, is exceeded: the width took effect.
    CHECK(worst > 6 * std::ldexp(1.0, -17));
  }
}

TEST_CASE(
    "a VCD of a Fig. 3.3 run has the sequence of docs/THESIS.md §4.2.3 per clock, and GTKWave shows it with its save file") {
  const fs::path dir = out_dir("fig3_3_vcd");
  const std::string vcd = (dir / "fig3_3.vcd").string();
  Fig33Run hw("thesis");
  Fig3_3Bench& fig = hw.fig;
  const Values in{{"x", {0.3}}};
  host::VcdRequest req;
  req.path = vcd;
  {
    // As `hwsim run --vcd` does: load, start tracing, run, one more clock, close.
    fig.load(in);
    fig.sim().settle();
    host::Trace trace(*hw.inst.top, req);
    CHECK(fig.run(in) == 4);
    fig.clock().step();
    trace.close();
  }
  const std::string gtkw = host::gtkw_path_for(vcd);
  CHECK(gtkw == (dir / "fig3_3.gtkw").string());
  REQUIRE(fs::exists(gtkw));

  const testing::VcdFile f = testing::read_vcd_file(vcd); // strict: throws on any violation
  for (const char* v : {"fig3_3.CT2.q", "fig3_3.MS.y", "fig3_3.RG.q", "fig3_3.PSm.q", "fig3_3.SEQ.uPC"}) {
    CAPTURE(v);
    CHECK(testing::find_var(f, v) != nullptr);
  }
  // Expected words, as in the x = 0.3 table above.
  const long long C = quantise(1.57, 16), B = quantise(-0.972, 16), A = quantise(-0.144, 16), X = quantise(0.3, 16);
  const long long r1 = product(A, X, 16), r2 = product(r1, X, 16), r3 = product(B, X, 16);
  // The clock (period 10000 ps, first rise at half a period) rises at 5000 + (k−1)·10000 ps;
  // time 0 holds the state with start raised, before clock 1.
  struct At {
    std::uint64_t t;
    long long ct2, ms, rg, psm, upc;
  };
  const At seq[] = {
      {0, 0, C, 0, 0, 0},
      {5000, 1, A, 0, C, 1},
      {15000, 2, r1, r1, C, 2},
      {25000, 3, B, r1, C + r2, 3},
      {35000, 0, C, r1, C + r2 + r3, 0},
  };
  for (const At& a : seq) {
    CAPTURE(a.t);
    CHECK(testing::value_at(f, "fig3_3.CT2.q", a.t) == binary(a.ct2, 2));
    CHECK(testing::value_at(f, "fig3_3.MS.y", a.t) == binary(a.ms, 25));
    CHECK(testing::value_at(f, "fig3_3.RG.q", a.t) == binary(a.rg, 25));
    CHECK(testing::value_at(f, "fig3_3.PSm.q", a.t) == binary(a.psm, 25));
    CHECK(testing::value_at(f, "fig3_3.SEQ.uPC", a.t) == binary(a.upc, 3));
    // Nothing changes in the picosecond before an edge.
    if (a.t > 0) CHECK(testing::value_at(f, "fig3_3.CT2.q", a.t - 1) == binary((a.ct2 + 3) % 4, 2));
  }

  // GTKWave, headless: the facilities are exactly the declared vars, and the
  // save file opens the datapath with fixed-point words shown as decimals.
  // Markers: 10000 ps (after clock 1) and 40000 ps (after clock 4).
  const testing::GtkwaveView view = testing::probe_with_gtkwave(vcd, gtkw, {10000, 40000});
  if (!testing::gtkwave_ran(view)) return;
  CHECK(testing::gtkwave_base_names(view.facs) == testing::var_paths(f));
  CHECK(view.save_file.find("fig3_3.gtkw") != std::string::npos);

  // Signal rows (no blank/group flag 0x200) pair up with `shown`, in order.
  std::map<std::string, std::size_t> row_of;
  std::size_t k = 0;
  for (const auto& t : view.traces)
    if ((t.flags & 0x200) == 0 && k < view.shown.size()) row_of[testing::gtkwave_base_name(view.shown[k++])] = t.index;
  CHECK(k == view.shown.size());
  for (const char* s : {"fig3_3.CT2.q", "fig3_3.MS.y", "fig3_3.RG.q", "fig3_3.PSm.q", "fig3_3.SEQ.uPC"}) {
    CAPTURE(s);
    REQUIRE(row_of.count(s) == 1);
  }
  REQUIRE(view.values.count(10000) == 1);
  REQUIRE(view.values.count(40000) == 1);
  const auto& at1 = view.values.at(10000);
  const auto& at4 = view.values.at(40000);
  auto decimal = [](const std::string& s) { return std::stod(s); };
  // PSm.q after clock 1 is C = 102892 / 2^16 = 1.5700073…, shown as that decimal.
  CHECK(decimal(at1.at(row_of["fig3_3.PSm.q"])) == std::ldexp(static_cast<double>(C), -16));
  CHECK(at1.at(row_of["fig3_3.PSm.q"]).rfind("1.57", 0) == 0);
  CHECK(decimal(at1.at(row_of["fig3_3.MS.y"])) == std::ldexp(static_cast<double>(A), -16));
  CHECK(at1.at(row_of["fig3_3.CT2.q"]) == "1");
  CHECK(decimal(at4.at(row_of["fig3_3.PSm.q"])) == std::ldexp(static_cast<double>(C + r2 + r3), -16));
  CHECK(decimal(at4.at(row_of["fig3_3.RG.q"])) == std::ldexp(static_cast<double>(r1), -16));
  CHECK(at4.at(row_of["fig3_3.CT2.q"]) == "0");
}

// ---- the two schedules ------------------------------------------------------

TEST_CASE("every schematic settles to the same words and writes the same VCD under delta and levelised scheduling") {
  // The levelised schedule runs each combinational process once a pass in a
  // static order and commits clocked outputs at the edge; the delta schedule
  // is the reference. For an acyclic netlist
  // of pure processes both reach the same fixed point at every time step, so
  // the outputs and every sampled value — the VCD text — must be identical.
  const fs::path dir = out_dir("schedules");
  for (const auto& e : schematics::catalogue()) {
    const std::string id = e.info.id;
    CAPTURE(id);
    std::string vcd[2];
    schematics::Values out[2];
    std::uint64_t clocks[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const Scheduling sch = k == 0 ? Scheduling::delta : Scheduling::levelised;
      auto [inst, in] = testing::example_under(id, sch);
      REQUIRE(inst.sim->scheduling() == sch);
      auto& s = *inst.top;
      s.load(in);
      s.sim().settle();
      vcd[k] = testing::traced_vcd(s, dir / (id + (k == 0 ? ".delta.vcd" : ".levelised.vcd")), [&] {
        clocks[k] = s.run(in);
        s.clock().step();
      });
      out[k] = s.outputs();
      if (k == 1) {
        // Every combinational process of these netlists is outside loops.
        CHECK(inst.sim->schedule_stats().in_loops.empty());
        CHECK(inst.sim->schedule_stats().static_processes > 0);
        // Every clocked block declares its reads and no two read each other,
        // so every clocked output commits at the edge under levelised (and
        // two-phase under delta): this comparison covers edge commits too.
        CHECK(inst.sim->schedule_stats().edge_commits_off.empty());
        for (const auto& c : inst.sim->schedule_stats().clocks) CHECK(c.two_phase == 0);
      }
    }
    CHECK(clocks[0] == clocks[1]);
    CHECK(out[0] == out[1]);
    CHECK(vcd[0].size() > 200);
    CHECK(vcd[0] == vcd[1]);
  }
}
