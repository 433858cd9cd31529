// The specular models of chapter 3 (Figs. 3.6, 3.7; Lyon's, exact cos^n,
// Schlick's) against integer models worked out here and float references
// within bounds derived from the formats; the clamp boundary to the LSB; the
// cos^n microprogram clock by clock; the lobe measurements against closed
// forms; and a `hwsim run fig3_6 … --json` example.
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/cosn.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "blocks/benches/ch3/schlick.hpp"
#include "tests/support/exact.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::schematics;
using namespace hwsim::figures;
namespace fs = std::filesystem;

namespace {

// ---- integer arithmetic, independent of hwsim/fixed/format.cpp ----

using namespace testing; // floor_div, ceil_div, quantise, round_half_even; hwsim_shell, test_dir

long long raw(const Signal& s) { return static_cast<long long>(s.raw()); }

struct Family {
  Fig3_6::Variant v;
  const char* id;
  int k, num, shift; // W = max(0, 1 − (n·num/2^shift)(1 − c))^k
};
const Family families[] = {
    {Fig3_6::Variant::fig3_6, "fig3_6", 2, 1, 1},
    {Fig3_6::Variant::fig3_7, "fig3_7", 2, 7, 4},
    {Fig3_6::Variant::lyon4, "lyon4", 4, 1, 2},
    {Fig3_6::Variant::lyon8, "lyon8", 8, 1, 3},
};

// The smallest cos γ word (raw, F fraction bits) with 1 − a(n)(1 − c) ≥ 0:
// c ≥ 1 − 2^shift/(num·n), i.e. c_raw ≥ ⌈(2^F·num·n − 2^(F+shift))/(num·n)⌉.
long long first_valid(const Family& f, long long n, int frac) {
  const long long one = 1ll << frac;
  return ceil_div(one * f.num * n - (one << f.shift), f.num * n);
}

// The datapath of the family worked out in integers: MUL1 truncates and
// saturates at −2, Sm2 adds 1, each square rounds to nearest even; W = 0
// where t < 0.
struct FamilyWord {
  long long t, w;
};
FamilyWord family_word(const Family& f, long long c_raw, long long n, int frac) {
  const long long one = 1ll << frac;
  long long p = floor_div((c_raw - one) * (n * f.num), 1ll << f.shift);
  p = std::max(p, -2 * one);
  const long long t = p + one;
  long long w = round_half_even(t * t, one);
  for (int k = 2; k < f.k; k *= 2) w = round_half_even(w * w, one);
  return {t, t < 0 ? 0 : w};
}

struct Built {
  Instance inst;
  SpecularBench& s;
};
Built build(const std::string& id, std::map<std::string, std::string> params = {}) {
  Params p;
  p.values = std::move(params);
  Instance inst = instantiate(id, p);
  auto& s = static_cast<SpecularBench&>(*inst.top);
  return {std::move(inst), s};
}

double run_w(SpecularBench& s, double c, double n, std::vector<double> ks = {1, 1, 1}) {
  s.run({{"cos_gamma", {c}}, {"n", {n}}, {"ks", ks}});
  return s.outputs().at("w")[0];
}

// ---- the shell ----

// Runs `hwsim ARGS`; returns its exit status and standard output.
std::pair<int, std::string> hwsim_cli(const std::string& args, const std::string& test) {
  const auto r = hwsim::testing::hwsim_shell(hwsim::testing::test_dir("ch3_specular_test", test), args);
  return {r.status, r.out};
}

} // namespace

// ---- the family's clamp ----

TEST_CASE("The clamp PROM holds, for every n, the largest cos γ word below 1 − 2/n (Fig. 3.7: 1 − 16/(7n))") {
  const int frac = 16;
  for (const auto& f : {families[0], families[1]}) {
    auto b = build(f.id);
    auto& fig = dynamic_cast<Fig3_6Bench&>(b.s).dev;
    REQUIRE(fig.prom);
    const auto& words = fig.prom->words();
    REQUIRE(words.size() == 256);
    const Format fc = fig.cos_gamma.format();
    CHECK(fc.raw(words[0]) == fc.raw_min()); // n = 0: a = 0, every cos γ valid
    for (long long n = 1; n < 256; ++n) {
      const long long expect = std::max(first_valid(f, n, frac) - 1, -(2ll << frac));
      INFO(std::string(f.id) << " n=" << n);
      CHECK(static_cast<long long>(fc.raw(words[n])) == expect);
    }
  }
  // Spot values by hand: n = 2 → boundary 0 → stored −1 LSB; n = 50 → 0.96
  // is not a word: ⌈0.96·2^16⌉ = 62915 → 62914; Fig. 3.7, n = 8 →
  // 1 − 2/7: ⌈(5/7)·2^16⌉ = 46812 → 46811.
  CHECK(first_valid(families[0], 2, 16) - 1 == -1);
  CHECK(first_valid(families[0], 50, 16) - 1 == 62914);
  CHECK(first_valid(families[1], 8, 16) - 1 == 46811);
}

TEST_CASE("At every n, one LSB below the boundary word W is 0 and at it W = t²: CMP and Sm2's sign agree to the LSB") {
  const int frac = 16;
  for (const auto& f : families) {
    auto prom = build(f.id, {{"clamp", "prom"}});
    auto sign = build(f.id, {{"clamp", "sign"}});
    auto& fp = dynamic_cast<Fig3_6Bench&>(prom.s).dev;
    for (long long n = 1; n < 256; ++n) {
      const long long b = first_valid(f, n, frac);
      for (long long c_raw = b - 2; c_raw <= b + 2; ++c_raw) {
        if (c_raw < -(1ll << frac) || c_raw > (1ll << frac)) continue;
        const double c = std::ldexp(static_cast<double>(c_raw), -frac);
        const auto e = family_word(f, c_raw, n, frac);
        INFO(std::string(f.id) << " n=" << n << " cos γ word " << c_raw << " (boundary word " << b << ")");
        const double wp = run_w(prom.s, c, static_cast<double>(n));
        const double ws = run_w(sign.s, c, static_cast<double>(n));
        CHECK(fp.cmp->gt.bit() == (c_raw >= b));
        CHECK(fp.sm2.sign.bit() == (c_raw < b));
        CHECK(fp.sm2.sign.bit() == !fp.cmp->gt.bit());
        CHECK(raw(fp.sm2.sum) == e.t);
        CHECK(quantise(wp, frac) == e.w);
        CHECK(quantise(ws, frac) == e.w);
        if (c_raw < b) CHECK(wp == 0);
      }
    }
  }
}

TEST_CASE(
    "Exhaustively at F = 6, the PROM clamp and the sign clamp give the integer model's W for every n and cos γ word") {
  const int frac = 6;
  for (const auto& f : {families[0], families[1]}) {
    auto prom = build(f.id, {{"clamp", "prom"}, {"frac_bits", "6"}});
    auto sign = build(f.id, {{"clamp", "sign"}, {"frac_bits", "6"}});
    auto& fp = dynamic_cast<Fig3_6Bench&>(prom.s).dev;
    int mismatches = 0;
    for (long long n = 0; n < 256; ++n)
      for (long long c_raw = -(1ll << frac); c_raw <= (1ll << frac); ++c_raw) {
        const double c = std::ldexp(static_cast<double>(c_raw), -frac);
        const long long e = family_word(f, c_raw, n, frac).w;
        const long long wp = quantise(run_w(prom.s, c, static_cast<double>(n)), frac);
        const bool cmp_says = fp.cmp->gt.bit(), sign_says = !fp.sm2.sign.bit();
        const long long ws = quantise(run_w(sign.s, c, static_cast<double>(n)), frac);
        if (wp != e || ws != e || cmp_says != sign_says) {
          ++mismatches;
          INFO(std::string(f.id) << " n=" << n << " c_raw=" << c_raw);
          CHECK(wp == e);
          CHECK(ws == e);
          CHECK(cmp_says == sign_says);
        }
      }
    CHECK(mismatches == 0);
  }
}

// ---- the family against its formula ----

// The bound on |W_hw − W(c)| for the formula at the input word c, in LSBs
// of W (2^−F): t_hw = ⌊p⌋ + 1 with p exact, so t − 1 LSB < t_hw ≤ t and
// |t_hw² − t²| = |t_hw − t|·|t_hw + t| < 2 LSB (|t| ≤ 1); MUL2 rounds: + ½.
// Each further squaring doubles the error so far (|x̂² − x²| ≤ |x̂ − x|(x̂ + x),
// x, x̂ ≤ 1) and rounds: e₂ = 2.5, e₄ = 2e₂ + ½ = 5.5, e₈ = 11.5. Where
// t < 0 both are 0; at t ∈ [0, 1 LSB) the formula's t^k < 1 LSB too.
// The colour products round W·ks once more: + ½ against W_hw·ks exactly.
TEST_CASE(
    "The family's W is its formula at the input word within the derived LSB bound, at worst cases and random points") {
  const int frac = 16;
  const double lsb = std::ldexp(1.0, -frac);
  for (const auto& f : families) {
    auto b = build(f.id);
    const double bound = f.k == 2 ? 2.5 : f.k == 4 ? 5.5 : 11.5;
    std::vector<std::pair<double, double>> cases{{1.0, 1}, {1.0, 255}, {0.0, 1}, {0.0, 2}, {0.5, 1}, {0.999, 255}};
    std::mt19937_64 rng(36);
    std::uniform_int_distribution<long long> cw(0, 1ll << frac);
    std::uniform_int_distribution<int> nd(1, 255);
    for (int i = 0; i < 400; ++i) cases.push_back({std::ldexp(double(cw(rng)), -frac), double(nd(rng))});
    double worst = 0;
    for (auto [c0, n] : cases) {
      const double c = std::ldexp(static_cast<double>(quantise(c0, frac)), -frac); // the input word
      const std::vector<double> ks{std::ldexp(double(cw(rng)), -frac), 0.75, 1.0};
      b.s.run({{"cos_gamma", {c}}, {"n", {n}}, {"ks", ks}});
      const auto out = b.s.outputs();
      const double w = out.at("w")[0];
      const double model = b.s.model(c, n);
      INFO(std::string(f.id) << " c=" << c << " n=" << n);
      CHECK(std::fabs(w - model) <= bound * lsb);
      worst = std::max(worst, std::fabs(w - model) / lsb);
      for (int i = 0; i < 3; ++i) CHECK(std::fabs(out.at("spec")[i] - w * ks[i]) <= 0.5 * lsb);
      if (c == 1.0) CHECK(w == 1.0); // t = 1 exactly: the peak is exact
    }
    MESSAGE(std::string(f.id) << ": worst |W_hw − formula| = " << worst << " LSB (bound " << bound << ")");
  }
}

TEST_CASE("fig3_7's 7n/16 is n/2 − n/16 from two wired shifts and Sm3, exact for every n") {
  auto b = build("fig3_7");
  auto& fig = dynamic_cast<Fig3_6Bench&>(b.s).dev;
  REQUIRE(fig.sm3);
  REQUIRE(fig.n16);
  for (int n = 0; n < 256; ++n) {
    run_w(b.s, 0.5, n);
    CHECK(fig.sm3->sum.to_double() == 7.0 * n / 16.0);
  }
}

TEST_CASE("Every one-clock model takes one clock, and cosn 1 + max(2, bit length of n)") {
  for (const char* id : {"fig3_6", "fig3_7", "lyon4", "lyon8", "schlick"}) {
    auto b = build(id);
    CHECK(b.s.run({{"cos_gamma", {0.9}}, {"n", {200}}, {"ks", {1, 1, 1}}}) == 1);
  }
  auto c = build("cosn");
  for (unsigned n = 0; n < 256; ++n) {
    const unsigned expect = 1 + std::max(2u, static_cast<unsigned>(std::bit_width(n)));
    INFO("n=" << n);
    CHECK(c.s.run({{"cos_gamma", {0.9}}, {"n", {double(n)}}, {"ks", {1, 1, 1}}}) == expect);
    CHECK(CosnUnit::clocks(n) == expect);
  }
}

// A worked check: `hwsim run fig3_6 --in cos_gamma=0.99 --in n=50
// --in ks=1,1,1 --json` agrees with ((50/2)(0.99 − 1) + 1)² = 0.5625. The
// bound: 0.99 is not a word: the input word c_q is within ½ LSB of it, and
// dW/dc = 2·25·t ≤ 50·0.7502 = 37.5, so the formula moves by ≤ 18.75 LSB;
// the datapath adds ≤ 2.5 LSB (the bound above): 21.25 LSB of u1.16 in all.
TEST_CASE("hwsim run fig3_6 --in cos_gamma=0.99 --in n=50 --in ks=1,1,1 --json agrees with ((50/2)(0.99−1)+1)²") {
  const auto [rc, out] = hwsim_cli("run fig3_6 --in cos_gamma=0.99 --in n=50 --in ks=1,1,1 --json", "run_json");
  REQUIRE(rc == 0);
  const auto j = nlohmann::json::parse(out);
  const double expect = std::pow(25.0 * (0.99 - 1) + 1, 2);
  const double lsb = std::ldexp(1.0, -16);
  CHECK(j.at("schematic") == "fig3_6");
  CHECK(j.at("clocks") == 1);
  CHECK(std::fabs(j.at("outputs").at("w").get<double>() - expect) <= 21.25 * lsb);
  for (int i = 0; i < 3; ++i) CHECK(std::fabs(j.at("outputs").at("spec")[i].get<double>() - expect) <= 21.75 * lsb);
  // The reference column is the exact Phong lobe 0.99^50 (the default reference).
  CHECK(j.at("reference").at("w").get<double>() == doctest::Approx(std::pow(0.99, 50)).epsilon(1e-12));
}

// ---- cos^n ----

namespace {
// One cos^n run worked out in integers: the state after each clock.
struct CosnState {
  long long x, n, p;
  unsigned upc;
  bool done;
};
std::vector<CosnState> cosn_table(long long c_raw, long long n, int frac) {
  const long long one = 1ll << frac;
  std::vector<CosnState> t;
  long long x = c_raw, nn = n, p = one;
  t.push_back({x, nn, p, 1, false}); // clock 1: load
  unsigned pc = 1;
  for (;;) {
    const bool last = pc == 2;
    const bool more = nn > 3;
    const long long p2 = round_half_even(p * ((nn & 1) ? x : one), one);
    const long long x2 = round_half_even(x * x, one);
    p = p2, x = x2, nn >>= 1;
    if (last) {
      t.push_back({x, nn, p, 0, true});
      break;
    }
    pc = more ? 1 : 2;
    t.push_back({x, nn, p, pc, false});
  }
  return t;
}
} // namespace

TEST_CASE("cosn steps RGX, RGN, RGP and the uPC clock by clock as the integer table says") {
  const int frac = 16;
  auto b = build("cosn");
  auto& s = b.s;
  auto& dev = dynamic_cast<CosnBench&>(b.s).dev;
  std::vector<std::pair<double, long long>> cases{{0.9, 10},  {0.99, 200}, {0.5, 1},  {0.7, 0},  {0.999, 255},
                                                  {1.0, 128}, {0.3, 3},    {-0.6, 5}, {0.95, 64}};
  for (auto [c, n] : cases) {
    const long long c_raw = quantise(c, frac);
    const auto table = cosn_table(c_raw, n, frac);
    REQUIRE(table.size() == CosnUnit::clocks(static_cast<unsigned>(n)));
    s.begin({{"cos_gamma", {c}}, {"n", {double(n)}}, {"ks", {1, 1, 1}}});
    for (std::size_t k = 0; k < table.size(); ++k) {
      s.step_clock();
      INFO("c=" << c << " n=" << n << " after clock " << k + 1);
      CHECK(raw(dev.unit.rgx.q) == table[k].x);
      CHECK(raw(dev.unit.rgn.q) == table[k].n);
      CHECK(raw(dev.unit.rgp.q) == table[k].p);
      CHECK(dev.unit.seq.upc.read() == table[k].upc);
      CHECK(s.finished() == table[k].done);
    }
  }
}

// |W − c^n| for the input word c: each product rounds by ≤ ½ LSB; an error
// e in X = c^(2^i) grows to ≤ 2e + ½ when squared (|X| ≤ 1), so
// e_i ≤ (2^i − 1)/2; multiplying P by X̂ adds e_P + e_X + ½. Summed over the
// bits of n: |W − c^n| ≤ Σ_{bit i set} (2^i − 1)/2 + L/2 ≤ (n + L)/2 LSB,
// L = bit length of n.
TEST_CASE("cosn's W is c^n at the input word within (n + bit length)/2 LSB") {
  const int frac = 16;
  const double lsb = std::ldexp(1.0, -frac);
  auto b = build("cosn");
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long long> cw(0, 1ll << frac);
  std::uniform_int_distribution<int> nd(0, 255);
  for (int i = 0; i < 300; ++i) {
    const double c = i == 0 ? 1.0 : std::ldexp(double(cw(rng)), -frac);
    const int n = i == 1 ? 255 : nd(rng);
    const double w = run_w(b.s, c, n);
    const double bound = (n + std::bit_width(static_cast<unsigned>(n))) / 2.0;
    INFO("c=" << c << " n=" << n);
    CHECK(std::fabs(w - std::pow(c, n)) <= bound * lsb);
  }
}

// ---- Schlick ----

TEST_CASE("Schlick's seeds are the reciprocals of the interval midpoints and d = n(1 − c) + c is exact") {
  auto b = build("schlick");
  auto& s = dynamic_cast<SchlickBench&>(b.s).dev;
  const int k = s.recip_bits();
  CHECK(k == 8);
  const Format sf = s.prom.data.format();
  for (unsigned j = 0; j < (1u << k); ++j) {
    const double mid = 1 + (j + 0.5) / (1u << k);
    CHECK(static_cast<long long>(s.prom.words()[j]) == quantise(1 / mid, sf.frac));
  }
  for (auto [c, n] : std::vector<std::pair<double, int>>{{0.5, 10}, {1.0, 255}, {0.0, 255}, {0.25, 1}, {0.9, 200}}) {
    run_w(b.s, c, n);
    const long long c_raw = quantise(c, 16);
    CHECK(raw(s.sm2.sum) == n * ((1ll << 16) - c_raw) + c_raw);
    const double d = s.sm2.sum.to_double();
    CHECK(s.msd.sel.read() == static_cast<std::uint64_t>(std::floor(std::log2(d))));
  }
}

// The bound (schlick.cpp's budget): MUL2 rounds (½); the reciprocal's
// relative error — the Newton residual (1.125·2^−9)² ≤ 0.32 LSB at k = 8,
// MUL6/MUL7 rounding at F + 2 bits ≤ 0.25 + 0.25 — times W ≤ 1; m truncated
// to F bits only when d ≥ 2, where W ≤ ½: < ½ LSB. In all ≤ 1.5 LSB. Without
// the Newton step (k = 16, the seed rounded to F + 1 bits): ≤ 2^−17 + 2^−17
// relative, ≤ 1 LSB, + ½ + ½·… ≤ 1.5 LSB as well.
TEST_CASE("Schlick's W is c/(n − nc + c) at the input word within 1.5 LSB, with and without the Newton step") {
  const int frac = 16;
  const double lsb = std::ldexp(1.0, -frac);
  for (const std::string newton : {"1", "0"}) {
    auto b = build("schlick", {{"newton", newton}});
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<long long> cw(0, 1ll << frac);
    std::uniform_int_distribution<int> nd(1, 255);
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      const double c = i == 0 ? 1.0 : i == 1 ? 0.0 : std::ldexp(double(cw(rng)), -frac);
      const int n = i < 2 ? 255 : nd(rng);
      const double w = run_w(b.s, c, n);
      const double model = c / (n - n * c + c);
      INFO("newton=" << newton << " c=" << c << " n=" << n);
      CHECK(std::fabs(w - model) <= 1.5 * lsb);
      worst = std::max(worst, std::fabs(w - model) / lsb);
    }
    MESSAGE("schlick newton=" << newton << ": worst |W_hw − formula| = " << worst << " LSB");
  }
}

// ---- the lobe measurements ----

// Closed forms for the family (u = 1 − c): ∫₀^{1/a} (1 − a u)^k du = 1/(a(k+1)),
// so the energy ratio is (n+1)/(a(k+1)); the half maximum: (1 − a u)^k = ½ at
// u = (1 − 2^(−1/k))/a. On a 2000-point γ grid the trapezoid is good to
// ~10⁻³ and the interpolated half maximum to ~0.02°; the hardware's rounding
// moves neither further than that.
TEST_CASE("The sweep's lobe measurements of the family match the closed forms for energy and half maximum") {
  for (const auto& f : families) {
    auto b = build(f.id);
    for (unsigned n : {10u, 50u, 200u}) {
      const double a = double(n) * f.num / std::ldexp(1.0, f.shift);
      const auto lobe = specular::sweep_lobe(b.s, n, 2000);
      INFO(std::string(f.id) << " n=" << n);
      CHECK(lobe.energy_ratio == doctest::Approx((n + 1.0) / (a * (f.k + 1))).epsilon(2e-3));
      const double half = std::acos(1 - (1 - std::exp2(-1.0 / f.k)) / a);
      CHECK(std::fabs(lobe.half_max - half) < 0.02 * std::numbers::pi / 180);
      CHECK(lobe.support_end <= std::acos(b.s.clamp_cos(n)) + 1e-12);
      CHECK(lobe.max_clocks == 1);
    }
  }
  // The exact lobe through cosn: energy ratio 1, half maximum acos(2^(−1/n)).
  auto c = build("cosn");
  const auto lobe = specular::sweep_lobe(c.s, 50, 2000);
  CHECK(lobe.energy_ratio == doctest::Approx(1.0).epsilon(2e-3));
  CHECK(std::fabs(lobe.half_max - specular::exact_half_max(50)) < 0.02 * std::numbers::pi / 180);
  CHECK(lobe.peak_err < 1e-3);
}

TEST_CASE("hwsim sweep prints the lobe, error-shape and width tables, and hwsim models every model with its cost") {
  {
    auto b = build("fig3_6");
    const auto tables = b.s.sweep_analysis(200);
    REQUIRE(tables.size() == 4);
    CHECK(tables[0].rows.size() == 4);       // n = 10, 50, 100, 200
    CHECK(tables[0].rows[0][3] == "36.87°"); // clamp at n = 10: acos(0.8)
    CHECK(tables[1].rows.size() == 2);       // the rounding over every n: even, odd
    CHECK(tables[3].rows.size() == 8);       // frac_bits 8 … 24
  }
  const auto [rc, out] = hwsim_cli("models --json --samples 100", "models_json");
  REQUIRE(rc == 0);
  const auto j = nlohmann::json::parse(out);
  std::vector<std::string> ids;
  for (const auto& m : j.at("models")) ids.push_back(m.at("id"));
  for (const char* id : {"fig3_6", "fig3_7", "cosn", "lyon4", "lyon8", "schlick"})
    CHECK(std::find(ids.begin(), ids.end(), id) != ids.end());
  for (const auto& m : j.at("models")) {
    if (m.at("id") == "fig3_6" && m.at("params").empty()) {
      CHECK(m.at("multipliers") == 5);
      CHECK(m.at("adders") == 2);
      CHECK(m.at("prom_bits").get<int>() >= 256 * 18);
    }
    if (m.at("id") == "cosn") {
      CHECK(m.at("clocks_per_pixel").at("10") == 5);  // 1010b: 4 passes
      CHECK(m.at("clocks_per_pixel").at("100") == 8); // 1100100b: 7 passes
    }
  }
}

TEST_CASE("A specular model refuses a fractional exponent and unknown parameters") {
  auto b = build("fig3_6");
  CHECK_THROWS_AS(b.s.load({{"cos_gamma", {0.5}}, {"n", {2.5}}, {"ks", {1, 1, 1}}}), InputError);
  Params p;
  p.values["clamp"] = "maybe";
  CHECK_THROWS_AS(instantiate("fig3_6", p), InputError);
  p.values = {{"newton", "1"}};
  CHECK_THROWS_AS(instantiate("cosn", p), InputError);
}
