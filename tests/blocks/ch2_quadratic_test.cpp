// Chapter 2's quadratic interpolation in hardware (docs/THESIS.md §3.2, §3.3):
// Fig. 2.8's G, P, Q bit for bit; the h polynomials; Figs. 2.9a, 2.9b and
// 2.10/2.11 against the exact quadratic within bounds derived here from
// their formats; per-clock tables of Figs. 2.9b and 2.10 from an integer
// model written here; forward differences against direct evaluation; and
// the command line (run --json, step, --vcd through the strict reader).
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch2/fig2_10.hpp"
#include "blocks/benches/ch2/fig2_8.hpp"
#include "blocks/benches/ch2/fig2_9a.hpp"
#include "blocks/benches/ch2/fig2_9b.hpp"
#include "blocks/benches/ch2/h.hpp"
#include "blocks/figures/cost.hpp"
#include "blocks/numerics/approx.hpp"
#include "tests/support/hwsim_json.hpp"
#include "tests/support/hwsim_process.hpp"
#include "tests/support/vcd_reader.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <type_traits>
#include <utility>
#include <vector>

using namespace hwsim;
using namespace hwsim::schematics;
using namespace hwsim::figures;
namespace fs = std::filesystem;

namespace {

using Vec = std::array<double, 3>;

// ---- integer arithmetic, independent of hwsim/fixed/format.cpp ----

i128 pow2(int k) { return static_cast<i128>(1) << k; }
i128 floor_div(i128 n, i128 d) {
  i128 q = n / d;
  if (n % d != 0 && n < 0) --q;
  return q;
}
// n/d to nearest, ties to even (d > 0).
i128 rhe(i128 n, i128 d) {
  const i128 q = floor_div(n, d), r2 = 2 * (n - q * d);
  if (r2 > d) return q + 1;
  if (r2 == d) return q % 2 != 0 ? q + 1 : q;
  return q;
}
// A product of raw words back `shift` fraction bits, rounded half-even.
i128 product(i128 a, i128 b, int shift) { return shift >= 0 ? rhe(a * b, pow2(shift)) : a * b * pow2(-shift); }
// Clamp to a signed word with `int_bits` integer bits (sign included) and `frac` fraction bits.
i128 sat(i128 v, int int_bits, int frac) {
  const int w = int_bits + frac;
  return std::clamp(v, -pow2(w - 1), pow2(w - 1) - 1);
}
// v·2^frac to nearest, ties to even (the default rounding mode; the scaling is exact).
i128 quantise(double v, int frac) { return static_cast<i128>(std::nearbyint(std::ldexp(v, frac))); }
double value(i128 raw, int frac) { return std::ldexp(static_cast<double>(raw), -frac); }
long long ll(i128 v) { return static_cast<long long>(v); }
// The low `width` bits, msb first, as the VCD writes a word.
std::string binary(i128 raw, int width) {
  std::string s;
  const auto bits = static_cast<u128>(raw);
  for (int i = width - 1; i >= 0; --i) s += ((bits >> i) & 1) ? '1' : '0';
  return s;
}

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

// ---- inputs: unit vectors on the s2.F grid ----

Vec on_grid(const Vec& v, int frac) {
  return {value(quantise(v[0], frac), frac), value(quantise(v[1], frac), frac), value(quantise(v[2], frac), frac)};
}
Vec random_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n(0, 1);
  Vec v;
  do v = {n(g), n(g), n(g)};
  while (norm(v) < 1e-3);
  const double l = norm(v);
  return {v[0] / l, v[1] / l, v[2] / l};
}
// A unit vector at `deg` from unit `a`.
Vec at_angle(const Vec& a, double deg, std::mt19937_64& g) {
  Vec u;
  do {
    const Vec v = random_unit(g);
    const double d = dot(v, a);
    u = {v[0] - d * a[0], v[1] - d * a[1], v[2] - d * a[2]};
  } while (norm(u) < 1e-3);
  const double l = norm(u), c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180);
  return {c * a[0] + s * u[0] / l, c * a[1] + s * u[1] / l, c * a[2] + s * u[2] / l};
}

struct Span {
  Vec na, nb;
  unsigned m;
};
Values values_of(const Span& s) {
  return {{"na", {s.na[0], s.na[1], s.na[2]}}, {"nb", {s.nb[0], s.nb[1], s.nb[2]}}, {"m", {double(s.m)}}};
}

// The documented worst cases (90° and 0° between the ends, m = 2, 3, 256) and
// random spans, all on the input grid.
std::vector<Span> test_spans(int frac, std::size_t random_count, unsigned seed) {
  std::mt19937_64 g(seed);
  std::vector<Span> v;
  for (double ang : {90.0, 0.0, 45.0})
    for (unsigned m : {2u, 3u, 256u}) {
      const Vec a = random_unit(g);
      v.push_back({on_grid(a, frac), on_grid(at_angle(a, ang, g), frac), m});
    }
  // The axis-aligned right angle, exactly on the grid.
  v.push_back({{1, 0, 0}, {0, 1, 0}, 256});
  v.push_back({{0, 0, 1}, {0, -1, 0}, 2});
  std::uniform_real_distribution<double> ang(0, 90);
  std::uniform_int_distribution<unsigned> mm(2, 256);
  for (std::size_t k = 0; k < random_count; ++k) {
    const Vec a = random_unit(g);
    v.push_back({on_grid(a, frac), on_grid(at_angle(a, ang(g), g), frac), mm(g)});
  }
  return v;
}

// ---- the span set-up in integers: HN (Fig. 2.4's dot product, the Horner
// chain of h, h·(N_l + N_p)), Fig. 2.8, the Δt table. Formats: inputs s2.F,
// r and N_c s2.X, h s3.X, G P Q s5.X, Δt u1.T; X = F + 6, T = F + 9. ----

struct SetUp {
  int F, X, T;
  unsigned m;
  std::array<i128, 3> nl, np;      // F fraction bits
  i128 r, h;                       // X
  std::array<i128, 3> nc, g, p, q; // X (q = N_l on the X bus)
  i128 dt;                         // T
  // Q + ½·2^−F on a bus of `frac` fraction bits.
  i128 q_rounded(int j, int frac) const { return q[j] * pow2(frac - X) + pow2(frac - F - 1); }
};

SetUp set_up(const Span& s, const std::vector<double>& a, int F = 16) {
  SetUp u;
  u.F = F, u.X = F + 6, u.T = F + 9, u.m = s.m;
  const int X = u.X;
  for (int j = 0; j < 3; ++j) u.nl[j] = quantise(s.na[j], F), u.np[j] = quantise(s.nb[j], F);
  i128 r = 0;
  for (int j = 0; j < 3; ++j) r += sat(product(u.nl[j], u.np[j], 2 * F - X), 2, X);
  u.r = sat(r, 2, X);
  // Horner: v = a_d; v = v·r + a_k, each product rounded half-even and every word saturating s3.X.
  const std::size_t d = a.size() - 1;
  i128 v = quantise(a[d], X);
  for (std::size_t k = d; k-- > 0;) v = sat(sat(product(v, u.r, X), 3, X) + quantise(a[k], X), 3, X);
  u.h = v;
  for (int j = 0; j < 3; ++j) {
    u.nc[j] = sat(product(u.h, u.nl[j] + u.np[j], F), 2, X);
    const i128 l = u.nl[j] * pow2(X - F), p = u.np[j] * pow2(X - F);
    u.g[j] = 2 * (l + p) - 4 * u.nc[j];
    u.p[j] = 4 * u.nc[j] - (p + 3 * l);
    u.q[j] = l;
  }
  u.dt = rhe(pow2(u.T), s.m - 1);
  return u;
}

// The exact quadratic Q' + P·(iΔ) + G·(iΔ)² at t = iΔ (Δ the Δt word), in
// units of 2^−(X + 2T): every scheme computes this, up to its own rounding.
i128 exact_at(const SetUp& u, int j, unsigned i) {
  const i128 ti = static_cast<i128>(i) * u.dt; // t at T fraction bits
  return u.q_rounded(j, u.X) * pow2(2 * u.T) + u.p[j] * ti * pow2(u.T) + u.g[j] * ti * ti;
}

const std::vector<double>& coefficients(const std::string& set) { return h_coefficient_set(set).a; }

// ---- running schematics ----

// The bench, or the schematic behind it for those not yet split in two.
template <class S> S& as(Bench& b) {
  if constexpr (std::is_base_of_v<Bench, S>) return static_cast<S&>(b);
  else return legacy_schematic<S>(b);
}

template <class S> struct Hw {
  Instance inst;
  S& fig;
  /// `coeffs` empty: a schematic without an h polynomial (Fig. 2.8).
  explicit Hw(const std::string& id, const std::string& coeffs = "thesis-3", int frac = 16)
      : inst(instantiate(id, params(coeffs, frac))), fig(as<S>(*inst.top)) {}
  static Params params(const std::string& coeffs, int frac) {
    Params p{{{"frac_bits", std::to_string(frac)}}, "", ""};
    if (!coeffs.empty()) p.values["coeffs"] = coeffs;
    return p;
  }
};

// ---- the float reference bound ----
//
// The hardware's output n_i against the exact quadratic N(t) through N_l,
// the exact unit centre S/|S| (S = N_l + N_p) and N_p at t = i/(m − 1), for
// ends on the input grid (so N_l, N_p themselves carry no rounding):
//   |n_i − N(t)| ≤ ½·2^−F                  the output's rounding to nearest
//                + E_s(i)                   the scheme's rounding before it
//                + |N_hw(t_i') − N_hw(t)|   t_i' = iΔ: Δ is rounded
//                + L1(t)·|N_c,hw − S/|S||   G, P, Q are exact in N_c (Fig. 2.8
//                                           adds exactly), and N(t) = L0 N_l +
//                                           L1 N_c + L2 N_p, L1 = 4t(1 − t)
// with |N_c,hw − S/|S|| ≤ |S_j|·|p(r) − 1/|S||          the h polynomial p
//                        + |S_j|·δh + ½·2^−X            the set-up's rounding
// δh (HN.H against p at the exact r): d products and d + 1 coefficient words
// rounded half-even, each ≤ ½·2^−X and multiplied by powers of r ≤ 1, and
// the dot product's three roundings (1.5·2^−X) through |p'|:
//   δh ≤ ((2d + 1)/2 + 1.5·max|p'|)·2^−X.
// |N_hw(t') − N_hw(t)| ≤ (2|G|·max(t, t') + |P|)·|t' − t| + |G|·(t' − t)².
// E_s: Fig. 2.9a (1 + ½|G|)·2^−X; Fig. 2.9b ½(1 + t)·2^−X; Fig. 2.10
// 2^−(Y+1)(1 + Δ)i², Y = F + 18 (the derivations are in the headers and the
// tests below check each of them exactly).
enum class Scheme { direct, horner, forward };

double scheme_rounding(Scheme s, const SetUp& u, int j, unsigned i) {
  const double ux = std::ldexp(1.0, -u.X), t = value(static_cast<i128>(i) * u.dt, u.T);
  switch (s) {
  case Scheme::direct: return (1 + 0.5 * std::fabs(value(u.g[j], u.X))) * ux;
  case Scheme::horner: return 0.5 * (1 + t) * ux;
  case Scheme::forward:
    return std::ldexp(1.0, -(u.F + figures::quad::kFdGuardBits + 1)) * (1 + value(u.dt, u.T)) * double(i) * double(i);
  }
  return 0;
}

double max_slope(const std::vector<double>& a) {
  double s = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double r = k / 1000.0;
    double d = 0, rk = 1;
    for (std::size_t n = 1; n < a.size(); ++n, rk *= r) d += static_cast<double>(n) * a[n] * rk;
    s = std::max(s, std::fabs(d));
  }
  return s * 1.01; // the grid's spacing: p'' is small, 1 % covers between the points
}

double poly(const std::vector<double>& a, double r) {
  double v = 0;
  for (std::size_t k = a.size(); k-- > 0;) v = v * r + a[k];
  return v;
}

struct RefCheck {
  double max_lsb = 0, max_angle = 0, max_len = 0, max_ratio = 0; // ratio: error / bound
};

// Checks one span's outputs against the float reference within the bound above.
void check_against_reference(Scheme s, const Span& sp, const std::vector<double>& hw, const Values& ref,
                             const std::vector<double>& a, RefCheck& rc, int frac = 16) {
  const SetUp u = set_up(sp, a, frac);
  const double lsb = std::ldexp(1.0, -u.F), ux = std::ldexp(1.0, -u.X);
  const Vec S{sp.na[0] + sp.nb[0], sp.na[1] + sp.nb[1], sp.na[2] + sp.nb[2]};
  const double r = dot(sp.na, sp.nb), dh_poly = std::fabs(poly(a, r) - 1 / norm(S));
  const double dh_round = ((2.0 * double(a.size() - 1) + 1) / 2 + 1.5 * max_slope(a)) * ux;
  const auto& f = ref.at("n");
  REQUIRE(hw.size() == 3 * sp.m);
  REQUIRE(f.size() == 3 * sp.m);
  for (unsigned i = 0; i < sp.m; ++i) {
    const double t = double(i) / double(sp.m - 1), t2 = value(static_cast<i128>(i) * u.dt, u.T);
    const double dt = std::fabs(t2 - t), L1 = 4 * t * (1 - t);
    for (int j = 0; j < 3; ++j) {
      const double G = std::fabs(value(u.g[j], u.X)), P = std::fabs(value(u.p[j], u.X));
      const double bound = 0.5 * lsb + scheme_rounding(s, u, j, i) + (2 * G * std::max(t, t2) + P) * dt + G * dt * dt +
                           L1 * (std::fabs(S[j]) * (dh_poly + dh_round) + 0.5 * ux) + 1e-12;
      const double e = std::fabs(hw[3 * i + j] - f[3 * i + j]);
      CAPTURE(i);
      CAPTURE(j);
      CAPTURE(sp.m);
      CHECK(e <= bound);
      rc.max_lsb = std::max(rc.max_lsb, e / lsb);
      rc.max_ratio = std::max(rc.max_ratio, e / bound);
    }
    const Vec h{hw[3 * i], hw[3 * i + 1], hw[3 * i + 2]}, g{f[3 * i], f[3 * i + 1], f[3 * i + 2]};
    const double c = std::clamp(dot(h, g) / (norm(h) * norm(g)), -1.0, 1.0);
    rc.max_angle = std::max(rc.max_angle, std::acos(c) * 180 / M_PI);
    rc.max_len = std::max(rc.max_len, std::fabs(norm(h) - 1));
  }
}

// ---- the per-clock models of Figs. 2.9b and 2.10 ----

// Fig. 2.9b's controls in one clock and the uPC after it. The schedule is
// the design's (fig2_9b.hpp): set-up; phases 0, 1 of the first pair; then
// per pair phases 2, 3 and the next pair's 0, 1, the sinks taking the pair
// before in those; the last pair's phase 3 and the drain. Program addresses:
// 0 set-up, 1–2 the first pair's phases 0–1, 3–6 the loop's phases 2, 3, 0,
// 1, 7 the last phase 3, 8–9 the even drain, 10 the odd one.
struct HornerClock {
  bool tclr = false, ten = false, tsub = false, mx1 = false, mx2 = false, rgen = false, ctload = false, cten = false,
       out = false;
  unsigned upc_after = 0;
};

std::vector<HornerClock> horner_schedule(unsigned m) {
  std::vector<HornerClock> v;
  auto add = [&](HornerClock c) { v.push_back(c); };
  HornerClock c;
  // clang-format off
  c = {}; c.tclr = c.ctload = true; c.upc_after = 1; add(c);
  c = {}; c.ten = true; c.upc_after = 2; add(c);                         // MUL ← G·t_0
  c = {}; c.ten = c.tsub = c.rgen = true; c.upc_after = 3; add(c);       // MUL ← G·t_1; Rg ← G·t_0 + P
  const unsigned pairs = (m + 1) / 2;
  for (unsigned p = 0; p < pairs; ++p) {
    const bool last = p + 1 == pairs;
    c = {}; c.mx1 = c.rgen = c.ten = true; c.upc_after = last ? 7 : 4; add(c);      // phase 2
    if (!last) {
      c = {}; c.mx1 = c.mx2 = c.rgen = c.ten = c.cten = true; c.upc_after = 5; add(c); // phase 3
      c = {}; c.mx2 = c.rgen = c.ten = c.out = true; c.upc_after = 6; add(c);          // phase 0, emit
      c = {}; c.rgen = c.ten = c.tsub = c.out = true; c.upc_after = 3; add(c);         // phase 1, emit
    } else {
      c = {}; c.mx1 = c.mx2 = c.rgen = true; c.upc_after = m % 2 ? 10 : 8; add(c);     // phase 3
      if (m % 2 == 0) {
        c = {}; c.mx2 = c.rgen = c.out = true; c.upc_after = 9; add(c);
        c = {}; c.out = true; c.upc_after = 0; add(c);
      } else {
        c = {}; c.out = true; c.upc_after = 0; add(c);
      }
    }
  }
  return v;
  // clang-format on
}

struct HornerState {
  i128 t = 0, ct = 0;
  std::array<i128, 3> mul{}, rg{};
  std::vector<std::array<i128, 3>> out; // s2.F words
};

// One clock of the Fig. 2.9b datapath (all registers sample the values from before the edge).
void horner_clock(const SetUp& u, const HornerClock& c, HornerState& s) {
  HornerState n = s;
  n.t = c.tclr ? 0 : c.ten ? (c.tsub ? s.t - u.dt : s.t + u.dt) : s.t;
  std::array<i128, 3> emitted{};
  for (int j = 0; j < 3; ++j) {
    n.mul[j] = sat(product(c.mx1 ? s.rg[j] : u.g[j], s.t, u.T), 5, u.X);
    if (c.rgen) n.rg[j] = sat(s.mul[j] + (c.mx2 ? u.q_rounded(j, u.X) : u.p[j]), 5, u.X);
    emitted[j] = floor_div(s.rg[j], pow2(u.X - u.F)); // TRN: the guard wires dropped
  }
  if (c.out) n.out.push_back(emitted);
  n.ct = c.ctload ? (u.m - 1) / 2 : c.cten ? s.ct - 1 : s.ct;
  s = n;
}

// Fig. 2.10 with Fig. 2.11: controls of one clock and the uPC after it.
// Set-up (SU: BK closed, open, closed), then one pixel a clock.
struct FdClock {
  bool mx = false, bk = false, rgen = false, rg1load = false, rg2load = false, rg1en = false, rg2en = false,
       ctload = false, cten = false, out = false;
  unsigned upc_after = 0;
};

std::vector<FdClock> fd_schedule(unsigned m) {
  std::vector<FdClock> v;
  FdClock c;
  c = {};
  c.rgen = true;
  c.upc_after = 1;
  v.push_back(c); // RG ← G·Δt
  c = {};
  c.mx = c.bk = c.rg1load = c.rg2load = c.ctload = true;
  c.upc_after = 2;
  v.push_back(c); // W_0, Q'
  c = {};
  c.mx = c.rgen = true;
  c.upc_after = 3;
  v.push_back(c); // RG ← G·Δt²
  for (unsigned i = 0; i + 1 < m; ++i) {
    c = {};
    c.out = c.rg1en = c.rg2en = c.cten = true;
    c.upc_after = i + 2 < m ? 3 : 4;
    v.push_back(c);
  }
  c = {};
  c.out = true;
  c.upc_after = 0;
  v.push_back(c);
  return v;
}

struct FdState {
  i128 ct = 0;
  std::array<i128, 3> rg{}, rg1{}, rg2{};
  std::vector<std::array<i128, 3>> out;
};

void fd_clock(const SetUp& u, const FdClock& c, FdState& s) {
  const int Y = u.F + figures::quad::kFdGuardBits;
  FdState n = s;
  std::array<i128, 3> emitted{};
  for (int j = 0; j < 3; ++j) {
    const i128 smv = sat((c.mx ? s.rg[j] : u.g[j] * pow2(Y - u.X)) + (c.bk ? u.p[j] * pow2(Y - u.X) : 0), 6, Y);
    const i128 mul = sat(product(smv, u.dt, u.T), 6, Y);
    const i128 d = 2 * s.rg[j]; // SHL: 2·RG, wires only
    if (c.rgen) n.rg[j] = mul;
    if (c.rg1load) n.rg1[j] = mul;
    else if (c.rg1en) n.rg1[j] = sat(s.rg1[j] + d, 6, Y);
    if (c.rg2load) n.rg2[j] = u.q_rounded(j, Y);
    else if (c.rg2en) n.rg2[j] = sat(s.rg2[j] + s.rg1[j], 6, Y);
    emitted[j] = floor_div(s.rg2[j], pow2(Y - u.F));
  }
  if (c.out) n.out.push_back(emitted);
  // CT is a 9-bit down counter: the last loop clock takes it from 0 to 511 (unused after).
  n.ct = c.ctload ? u.m - 2 : c.cten ? (s.ct + 511) % 512 : s.ct;
  s = n;
}

i128 raw(const Signal& s) { return s.raw(); }

// ---- the command line ----

using hwsim::testing::quoted;
using Result = hwsim::testing::Exit;
fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("ch2_quadratic_test", test); }
Result hwsim_cli(const fs::path& dir, const std::string& args, const std::string& input = "") {
  return hwsim::testing::hwsim_shell(dir, args, input);
}
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The clock rises at 5000 + (k − 1)·10000 ps; the values after clock k are dumped at that time.
std::uint64_t after_clock(std::size_t k) { return 5000 + (k - 1) * 10000; }

const Span kExample{{0.8, 0, 0.6}, {0, 0.6, 0.8}, 4};

} // namespace

// ---------------------------------------------------------------- Fig. 2.8

TEST_CASE("Fig. 2.8 forms G, P and Q bit for bit from its inputs, with adders and wired shifts only") {
  Hw<Fig2_8Bench> hw("fig2_8", "");
  auto& fig = hw.fig;
  std::mt19937_64 g(28);
  std::uniform_real_distribution<double> any(-1, 1);
  const double top = 2 - std::ldexp(1.0, -16);
  std::vector<std::array<Vec, 3>> cases = {
      {Vec{1, 0, 0}, Vec{0, 1, 0}, Vec{std::sqrt(0.5), std::sqrt(0.5), 0}},
      // The words' extremes: every sum still fits s5.16, nothing wraps.
      {Vec{-2, -2, top}, Vec{-2, top, -2}, Vec{top, -2, -2}},
      {Vec{top, top, -2}, Vec{top, -2, top}, Vec{-2, top, top}},
  };
  for (int k = 0; k < 300; ++k)
    cases.push_back({Vec{any(g), any(g), any(g)}, Vec{any(g), any(g), any(g)}, Vec{any(g), any(g), any(g)}});
  REQUIRE(fig.dev.gpq.x.g().format() == Format::s(21, 16));
  for (const auto& c : cases) {
    // clang-format off
    fig.run({{"na", {c[0][0], c[0][1], c[0][2]}}, {"nb", {c[1][0], c[1][1], c[1][2]}},
             {"nc", {c[2][0], c[2][1], c[2][2]}}});
    // clang-format on
    for (int j = 0; j < 3; ++j) {
      const i128 l = quantise(c[0][j], 16), p = quantise(c[1][j], 16), n = quantise(c[2][j], 16);
      CAPTURE(j);
      CHECK(ll(raw(fig.dev.gpq.lane(j).g())) == ll(2 * l + 2 * p - 4 * n));
      CHECK(ll(raw(fig.dev.gpq.lane(j).p())) == ll(4 * n - p - 3 * l));
      CHECK(ll(raw(fig.dev.gpq.lane(j).q())) == ll(l));
    }
  }
  // Adders and wires, no multiplier, no register: combinational.
  const Cost cost = cost_of(fig);
  CHECK(cost.multipliers == 0);
  CHECK(cost.registers == 0);
  CHECK(cost.adders == 15);
}

// ---------------------------------------------------------------- h

TEST_CASE("h by the thesis's third-order polynomial and by a fitted second-order one: selectable, each within "
          "its measured error plus the rounding") {
  // The printed third-order set, and a fitted second-order one (the thesis's are illegible).
  const auto& t3 = h_coefficient_set("thesis-3");
  REQUIRE(t3.a == std::vector<double>{0.707, -0.341, 0.193, -0.059});
  const auto& f2 = h_coefficient_set("minimax-abs-2");
  REQUIRE(f2.a.size() == 3);
  for (const auto* set : {&t3, &f2}) {
    CAPTURE(set->name);
    Hw<HBench> hw("h", set->name);
    REQUIRE(hw.fig.dev.h.degree() == static_cast<int>(set->a.size()) - 1);
    // |h_hw − h(r)| ≤ |p(r) − h(r)| + δ, r on the s2.16 grid (exact), δ the
    // chain's rounding: d products and d + 1 coefficient words, each ≤ ½·2^−22
    // and multiplied by powers of r ≤ 1: δ ≤ (2d + 1)/2·2^−22. The measured
    // error of the set (100 001 points) stands for max|p − h|; between its
    // points the error moves by less than 10^−9 near its extremes.
    const int d = hw.fig.dev.h.degree();
    const double delta = (2.0 * d + 1) / 2 * std::ldexp(1.0, -22);
    double worst = 0;
    for (int k = 0; k <= 4096; ++k) {
      const double r = value(quantise(k / 4096.0, 16), 16);
      hw.fig.run({{"r", {r}}});
      const double hv = hw.fig.outputs().at("h").at(0);
      const double e = std::fabs(hv - 1 / std::sqrt(2 * (1 + r)));
      CHECK(e <= set->err.max_abs + delta + 1e-9);
      worst = std::max(worst, e);
      // And bit for bit the integer chain the span tests use.
      const std::size_t dd = set->a.size() - 1;
      i128 v = quantise(set->a[dd], 22);
      for (std::size_t j = dd; j-- > 0;)
        v = sat(sat(product(v, quantise(r, 22), 22), 3, 22) + quantise(set->a[j], 22), 3, 22);
      CHECK(ll(raw(hw.fig.dev.h.h())) == ll(v));
    }
    MESSAGE(set->name << ": max |h_hw − h| = " << worst << " (polynomial alone " << set->err.max_abs << ")");
    // The measured error is what the hardware shows: no more than δ below it.
    CHECK(worst >= set->err.max_abs - delta - 1e-7);
  }
  // The thesis claims 3.8e-4 for its printed third-order set; rounded to three
  // decimals it misses the claim (the claim is the unrounded fit's).
  CHECK(t3.err.max_abs > 3.8e-4);
  // A fitted second-order set meets the thesis's second-order claim (0.002).
  CHECK(f2.err.max_abs <= 0.002);

  // The span schematics take the same parameter: their HN has the chosen degree.
  for (const std::string id : {"fig2_9a", "fig2_9b", "fig2_10"}) {
    CAPTURE(id);
    for (const auto* set : {&t3, &f2}) {
      Instance inst = instantiate(id, Params{{{"coeffs", set->name}}, "", ""});
      auto& q = static_cast<QuadraticSpanBench&>(*inst.top);
      CHECK(q.span().hn.h.degree() == static_cast<int>(set->a.size()) - 1);
      CHECK(q.parameters().at("coeffs") == set->name);
    }
  }
}

// ---------------------------------------------------------------- set-up

TEST_CASE("the span set-up (HN, GPQ, DT) of the quadratic schemes matches the integer model bit for bit") {
  Hw<Fig2_9bBench> b("fig2_9b");
  Hw<Fig2_10Bench> f("fig2_10", "minimax-abs-2");
  for (const Span& s : test_spans(16, 40, 7)) {
    for (QuadraticSpanBench* q : {static_cast<QuadraticSpanBench*>(&b.fig), static_cast<QuadraticSpanBench*>(&f.fig)}) {
      const SetUp u = set_up(s, q->set().a);
      q->load(values_of(s));
      q->sim().settle();
      CHECK(ll(raw(q->span().hn.r())) == ll(u.r));
      CHECK(ll(raw(q->span().hn.h.h())) == ll(u.h));
      CHECK(ll(raw(q->span().dt.data)) == ll(u.dt));
      for (int j = 0; j < 3; ++j) {
        CHECK(ll(raw(q->span().hn.nc(j))) == ll(u.nc[j]));
        CHECK(ll(raw(q->span().gpq.lane(j).g())) == ll(u.g[j]));
        CHECK(ll(raw(q->span().gpq.lane(j).p())) == ll(u.p[j]));
      }
    }
  }
}

// ---------------------------------------------------------------- against the reference

TEST_CASE("Figs. 2.9a, 2.9b and 2.10 stay within the derived bound of the exact quadratic, at the worst cases "
          "and random spans, for both h polynomials") {
  const auto spans = test_spans(16, 60, 11);
  for (const std::string set : {"thesis-3", "minimax-abs-2"}) {
    CAPTURE(set);
    Hw<Fig2_9aBench> a("fig2_9a", set);
    Hw<Fig2_9bBench> b("fig2_9b", set);
    Hw<Fig2_10Bench> f("fig2_10", set);
    RefCheck ra, rb, rf;
    for (const Span& s : spans) {
      const Values in = values_of(s);
      a.fig.run(in);
      check_against_reference(Scheme::direct, s, a.fig.outputs().at("n"), a.fig.reference(in), a.fig.set().a, ra);
      b.fig.run(in);
      check_against_reference(Scheme::horner, s, b.fig.outputs().at("n"), b.fig.reference(in), b.fig.set().a, rb);
      f.fig.run(in);
      check_against_reference(Scheme::forward, s, f.fig.outputs().at("n"), f.fig.reference(in), f.fig.set().a, rf);
      // The ends: n[0] is N_l exactly (Q' rounds Q to itself); n[m − 1] is
      // N_p (G + P + Q = N_p exactly) up to t's rounding, at most
      // (2|G|·max(1, t') + |P|)·|t' − 1| for t' = (m − 1)Δ, and the output's
      // ½ LSB + the scheme's rounding (≤ 1/8 LSB).
      const SetUp u = set_up(s, a.fig.set().a);
      const double t1 = value(static_cast<i128>(s.m - 1) * u.dt, u.T);
      for (const auto& n : {a.fig.outputs().at("n"), b.fig.outputs().at("n"), f.fig.outputs().at("n")})
        for (int j = 0; j < 3; ++j) {
          CHECK(n[j] == s.na[j]);
          const double slope = 2 * std::fabs(value(u.g[j], u.X)) * std::max(1.0, t1) + std::fabs(value(u.p[j], u.X));
          CHECK(std::fabs(n[3 * (s.m - 1) + j] - s.nb[j]) <= std::ldexp(0.5 + 0.125, -16) + slope * std::fabs(t1 - 1));
        }
    }
    MESSAGE(set << ": max error against the exact quadratic — Fig. 2.9a " << ra.max_lsb << " LSB, " << ra.max_angle
                << "°, ||n|−1| " << ra.max_len << "; Fig. 2.9b " << rb.max_lsb << " LSB, " << rb.max_angle
                << "°; Fig. 2.10 " << rf.max_lsb << " LSB, " << rf.max_angle << "°, ||n|−1| " << rf.max_len
                << "; worst error/bound " << std::max({ra.max_ratio, rb.max_ratio, rf.max_ratio}));
    // The bound is not slack: the h polynomial's error shows at the centre.
    CHECK(std::max({ra.max_ratio, rb.max_ratio, rf.max_ratio}) > 0.5);
  }
}

TEST_CASE("with 10 fraction bits the schemes keep to the same bound at F = 10, and the output word shrinks") {
  // The bound's rounding terms scale with 2^−F, the h term does not: F = 10
  // makes t's rounding, the output's half LSB and the set-up's δh count.
  std::mt19937_64 g(3);
  for (const std::string id : {"fig2_9a", "fig2_9b", "fig2_10"}) {
    CAPTURE(id);
    Instance inst = instantiate(id, Params{{{"frac_bits", "10"}}, "", ""});
    auto& q = static_cast<QuadraticSpanBench&>(*inst.top);
    CHECK(q.ports().back().format == Format::s(12, 10));
    const Scheme sc = std::string(id) == "fig2_9a"   ? Scheme::direct
                      : std::string(id) == "fig2_9b" ? Scheme::horner
                                                     : Scheme::forward;
    RefCheck rc;
    for (int k = 0; k < 20; ++k) {
      const Vec na = on_grid(random_unit(g), 10);
      const Span s{na, on_grid(at_angle(na, k * 4.5, g), 10), k % 2 ? 256u : 2u + k};
      q.run(values_of(s));
      check_against_reference(sc, s, q.outputs().at("n"), q.reference(values_of(s)), q.set().a, rc, 10);
    }
    MESSAGE(id << " at F = 10: max error " << rc.max_lsb << " LSB of 2^−10");
  }
}

// ---------------------------------------------------------------- clocks and cost

TEST_CASE("clocks per span as designed: m + 1 direct, 2m + 3 or 2m + 4 Horner, m + 3 forward differences") {
  Hw<Fig2_9aBench> a("fig2_9a");
  Hw<Fig2_9bBench> b("fig2_9b");
  Hw<Fig2_10Bench> f("fig2_10");
  for (unsigned m : {2u, 3u, 4u, 5u, 16u, 17u, 255u, 256u}) {
    CAPTURE(m);
    const Values in = values_of({{0.8, 0, 0.6}, {0, 0.6, 0.8}, m});
    CHECK(a.fig.run(in) == m + 1);
    CHECK(a.fig.outputs().at("n").size() == 3 * m);
    CHECK(b.fig.run(in) == 2 * m + (m % 2 ? 4 : 3));
    CHECK(Fig2_9b::clocks_for(m) == 2 * m + (m % 2 ? 4 : 3));
    CHECK(b.fig.outputs().at("n").size() == 3 * m);
    CHECK(f.fig.run(in) == m + 3);
    CHECK(Fig2_10::clocks_for(m) == m + 3);
    CHECK(f.fig.outputs().at("n").size() == 3 * m);
  }
}

TEST_CASE("Fig. 2.9b has one multiplier and one adder a component, Fig. 2.10 none in its per-pixel path") {
  Hw<Fig2_9aBench> a("fig2_9a");
  Hw<Fig2_9bBench> b("fig2_9b");
  Hw<Fig2_10Bench> f("fig2_10");
  auto count = [](const Cost& c, const std::string& prefix, const std::string& kind) {
    return std::count_if(c.parts.begin(), c.parts.end(),
                         [&](const Component& p) { return p.path.rfind(prefix, 0) == 0 && p.kind == kind; });
  };
  const Cost cb = cost_of(b.fig), cf = cost_of(f.fig), ca = cost_of(a.fig);
  for (const std::string lane : {"X", "Y", "Z"}) {
    CAPTURE(lane);
    const std::string pb = std::string("fig2_9b.") + lane + ".", pf = std::string("fig2_10.") + lane + ".";
    CHECK(count(cb, pb, "multiplier") == 1);
    CHECK(count(cb, pb, "adder") == 1);
    CHECK(count(cb, pb, "mux") == 2);
    CHECK(count(cb, pb, "register") == 1);
    // Fig. 2.10: SU's multiplier and adder; the generator is two accumulators.
    CHECK(count(cf, pf + "SU.", "multiplier") == 1);
    CHECK(count(cf, pf + "SU.", "adder") == 1);
    CHECK(count(cf, pf + "SU.", "key") == 1);
    CHECK(count(cf, pf + "SU.", "register") == 1);
    CHECK(count(cf, pf, "multiplier") == 1);
    CHECK(count(cf, pf, "accumulator") == 2);
  }
  // The shared set-up (HN, GPQ, DT, CT) is the same in all three.
  CHECK(count(ca, "fig2_9a.HN.", "multiplier") == count(cb, "fig2_9b.HN.", "multiplier"));
  CHECK(count(cf, "fig2_10.HN.", "multiplier") == count(cb, "fig2_9b.HN.", "multiplier"));
  // Per-pixel multipliers: 2.9a seven (t² and two a component), 2.9b three.
  CHECK(ca.multipliers - count(ca, "fig2_9a.HN.", "multiplier") == 7);
  CHECK(cb.multipliers - count(cb, "fig2_9b.HN.", "multiplier") == 3);
  // The instance names of the figures.
  for (const std::string p :
       {"fig2_10.X.SU.RG", "fig2_10.X.SU.Sm", "fig2_10.X.SU.MUL", "fig2_10.X.SU.BK", "fig2_10.X.Rg1", "fig2_10.Z.Rg2",
        "fig2_9b.X.Mx1", "fig2_9b.X.MUL", "fig2_9b.X.Mx2", "fig2_9b.X.Sm", "fig2_9b.Z.Rg", "fig2_9b.TG.Rg"}) {
    CAPTURE(p);
    bool found = false;
    for (const auto* c : {&cb, &cf})
      for (const auto& part : c->parts) found |= part.path == p;
    CHECK(found);
  }
  MESSAGE("cost: 2.9a " << ca.multipliers << " MUL " << ca.adders << " add " << ca.register_bits
                        << " register bits; 2.9b " << cb.multipliers << " MUL " << cb.adders << " add "
                        << cb.register_bits << " register bits; 2.10 " << cf.multipliers << " MUL " << cf.adders
                        << " add " << cf.register_bits << " register bits");
}

// ---------------------------------------------------------------- per-clock tables

namespace {
// The m pixels a run left in `fig`, against the integer model's words `out`
// (s.16), word for word.
template <class B, class Words> void check_pixels(B& fig, const Words& out, unsigned m) {
  REQUIRE(out.size() == m);
  const auto n = fig.outputs().at("n");
  for (unsigned i = 0; i < m; ++i)
    for (int j = 0; j < 3; ++j) CHECK(n[3 * i + j] == value(out[i][j], 16));
}

// Runs `fig` through the example span with `m` pixels clock by clock beside
// the integer model, whose `schedule(m)` has as many steps as the figure
// takes clocks: before each edge the sequencer's `controls` (a control's
// name and the step's bit for it) are the step's; after the edge the model takes the step
// (`model(u, step, st)`), uPC must be the step's, and `registers(st)`
// checks the rest. Every step runs, no more, and the pixels are the model's
// word for word. Returns the span's set-up.
template <class Schedule> using StepOf = typename std::invoke_result_t<Schedule, unsigned>::value_type;
template <class B, class Schedule, class State, class Model, class Registers>
SetUp clock_by_clock(B& fig, unsigned m, Schedule schedule, State st,
                     std::initializer_list<std::pair<const char*, bool StepOf<Schedule>::*>> controls, Model model,
                     Registers registers) {
  Span s = kExample;
  s.m = m;
  const SetUp u = set_up(s, fig.set().a);
  const auto sched = schedule(m);
  REQUIRE(sched.size() == std::remove_cvref_t<decltype(fig.dev)>::clocks_for(m));
  fig.begin(values_of(s));
  std::size_t k = 0;
  do {
    REQUIRE(k < sched.size());
    for (const auto& [name, bit] : controls) CHECK(fig.dev.seq.control(name).bit() == sched[k].*bit);
    fig.step_clock();
    model(u, sched[k], st);
    ++k;
    CAPTURE(k);
    CHECK(fig.dev.seq.upc.read() == sched[k - 1].upc_after);
    registers(st);
  } while (!fig.finished());
  CHECK(k == sched.size());
  check_pixels(fig, st.out, m);
  return u;
}
} // namespace

TEST_CASE("Fig. 2.9b clock by clock: uPC, t, the products, Rg and CT follow the integer model (m = 4 and 5)") {
  for (unsigned m : {4u, 5u}) {
    CAPTURE(m);
    Hw<Fig2_9bBench> hw("fig2_9b");
    auto& fig = hw.fig;
    const SetUp u = clock_by_clock(
        fig, m, horner_schedule, HornerState{},
        {{"OUT.valid", &HornerClock::out}, {"Mx1.sel", &HornerClock::mx1}, {"Mx2.sel", &HornerClock::mx2}},
        horner_clock, [&](const HornerState& model) {
          CHECK(ll(raw(fig.dev.tg.t())) == ll(model.t));
          CHECK(ll(raw(fig.dev.ct.q)) == ll(model.ct));
          const Fig2_9bLane* lanes[3] = {&fig.dev.x, &fig.dev.y, &fig.dev.z};
          for (int j = 0; j < 3; ++j) {
            CAPTURE(j);
            CHECK(ll(raw(lanes[j]->mul.p)) == ll(model.mul[j]));
            CHECK(ll(raw(lanes[j]->rg.q)) == ll(model.rg[j]));
          }
        });
    // t ends where the last pair's second pixel is: (m − 1)·Δt, or m·Δt
    // (the phantom) for odd m — each step exact, none lost.
    CHECK(ll(raw(fig.dev.tg.t())) == ll(static_cast<i128>(m % 2 ? m : m - 1) * u.dt));
  }
}

TEST_CASE("Fig. 2.10 clock by clock: uPC, SU's RG, W (Rg1), N (Rg2) and CT follow the integer model (m = 4)") {
  for (unsigned m : {4u, 2u}) {
    CAPTURE(m);
    Hw<Fig2_10Bench> hw("fig2_10");
    auto& fig = hw.fig;
    const SetUp u =
        clock_by_clock(fig, m, fd_schedule, FdState{}, {{"SU.BK.open", &FdClock::bk}, {"OUT.valid", &FdClock::out}},
                       fd_clock, [&](const FdState& model) {
                         CHECK(ll(raw(fig.dev.ct.q)) == ll(model.ct));
                         for (int j = 0; j < 3; ++j) {
                           CAPTURE(j);
                           CHECK(ll(raw(fig.dev.lane(j).su.rg.q)) == ll(model.rg[j]));
                           CHECK(ll(raw(fig.dev.lane(j).rg1.q)) == ll(model.rg1[j]));
                           CHECK(ll(raw(fig.dev.lane(j).rg2.q)) == ll(model.rg2[j]));
                         }
                       });
    // What SU left: RG = G·Δt², Rg1 = W_0 + (m − 1)·D.
    const int Y = 16 + figures::quad::kFdGuardBits;
    for (int j = 0; j < 3; ++j) {
      const i128 gdt = product(u.g[j] * pow2(Y - u.X), u.dt, u.T);
      const i128 w0 = product(gdt + u.p[j] * pow2(Y - u.X), u.dt, u.T);
      const i128 rg = product(gdt, u.dt, u.T);
      CHECK(ll(raw(fig.dev.lane(j).su.rg.q)) == ll(rg));
      CHECK(ll(raw(fig.dev.lane(j).rg1.q)) == ll(w0 + static_cast<i128>(m - 1) * 2 * rg));
    }
  }
}

// ---------------------------------------------------------------- forward vs direct

TEST_CASE("forward differences equal direct evaluation within the accumulated rounding derived for them") {
  // Both evaluate Q' + P·(iΔ) + G·(iΔ)² with the same G, P, Q, Δ. Before the
  // output rounding, against that exact value (units 2^−(X+2T)):
  //   Fig. 2.9a Sm3: (1 + ½|G|)·2^−X;  Fig. 2.10 Rg2: 2^−(Y+1)(1 + Δ)i²
  // (fig2_9a.cpp, fig2_10.hpp). After it, each is within ½ LSB + that of the
  // quadratic, so the two words differ by at most one LSB.
  Hw<Fig2_9aBench> a("fig2_9a");
  Hw<Fig2_10Bench> f("fig2_10");
  std::mt19937_64 g(2010);
  std::vector<Span> spans;
  for (unsigned m : {2u, 17u, 100u, 256u, 256u, 256u}) {
    const Vec na = on_grid(random_unit(g), 16);
    spans.push_back({na, on_grid(at_angle(na, m == 256 ? 90.0 : 60.0, g), 16), m});
  }
  spans.push_back({{1, 0, 0}, {0, 0, 1}, 256});
  double worst_fd = 0, worst_direct = 0;
  std::size_t words = 0, differ = 0;
  for (const Span& s : spans) {
    CAPTURE(s.m);
    const SetUp u = set_up(s, f.fig.set().a);
    const int Y = u.F + figures::quad::kFdGuardBits, scale = u.X + 2 * u.T;
    // A lane's word before the output rounding, whenever the sinks take a pixel.
    const auto pre_rounding = [&](auto& fig, auto word) {
      std::vector<std::array<i128, 3>> v;
      fig.begin(values_of(s));
      do {
        if (fig.dev.seq.control("OUT.valid").bit()) v.push_back({word(fig.dev.x), word(fig.dev.y), word(fig.dev.z)});
        fig.step_clock();
      } while (!fig.finished());
      return v;
    };
    // Fig. 2.10: Rg2. Fig. 2.9a: Sm3 (combinational).
    const auto fd_pre = pre_rounding(f.fig, [](const auto& lane) { return i128(raw(lane.rg2.q)); });
    const auto direct_pre = pre_rounding(a.fig, [](const auto& lane) { return i128(raw(lane.sm3.sum)); });
    REQUIRE(fd_pre.size() == s.m);
    REQUIRE(direct_pre.size() == s.m);
    const auto nf = f.fig.outputs().at("n"), na = a.fig.outputs().at("n");
    for (unsigned i = 0; i < s.m; ++i)
      for (int j = 0; j < 3; ++j) {
        CAPTURE(i);
        const i128 exact = exact_at(u, j, i);
        const i128 e_fd = fd_pre[i][j] * pow2(scale - Y) - exact;
        const i128 b_fd = (pow2(u.T) + u.dt) * static_cast<i128>(i) * i * pow2(u.X + u.T - Y - 1);
        CHECK((e_fd < 0 ? -e_fd : e_fd) <= b_fd);
        const i128 e_di = direct_pre[i][j] * pow2(scale - u.X) - exact;
        const i128 gabs = u.g[j] < 0 ? -u.g[j] : u.g[j];
        const i128 b_di = pow2(2 * u.T) + gabs * pow2(2 * u.T - u.X - 1); // (1 + ½|G|)·2^−X, |G| = gabs·2^−X
        CHECK((e_di < 0 ? -e_di : e_di) <= b_di);
        worst_fd = std::max(worst_fd, std::fabs(std::ldexp(static_cast<double>(e_fd), -scale + 16)));
        worst_direct = std::max(worst_direct, std::fabs(std::ldexp(static_cast<double>(e_di), -scale + 16)));
        const double d = std::fabs(nf[3 * i + j] - na[3 * i + j]) * 65536;
        CHECK(d <= 1);
        ++words;
        differ += d > 0;
      }
  }
  MESSAGE("before the output rounding: forward differences within " << worst_fd
                                                                    << " LSB of the quadratic, direct "
                                                                       "evaluation within "
                                                                    << worst_direct << " LSB; " << differ << " of "
                                                                    << words << " output words differ by one LSB");
  // At m = 256 the accumulated rounding is a sizeable part of its bound (1/8 LSB).
  CHECK(worst_fd > 0.03);
  CHECK(worst_fd <= 0.125);
}

// ---------------------------------------------------------------- the command line

TEST_CASE("hwsim run fig2_10 --json gives the span's five normals, its clocks and its reference") {
  const nlohmann::json j = hwsim::testing::hwsim_json(
      out_dir("run_json"), "run fig2_10 --in na=0.8,0,0.6 --in nb=0,0.6,0.8 --in m=5 --json");
  CHECK(j["schematic"] == "fig2_10");
  CHECK(j["clocks"] == 8);
  CHECK(j["inputs"]["m"].get<double>() == 5);
  // A span of vectors is an array of [x, y, z].
  const auto flat = [](const nlohmann::json& a) {
    std::vector<double> v;
    for (const auto& e : a) {
      REQUIRE(e.size() == 3);
      for (const auto& x : e) v.push_back(x.get<double>());
    }
    return v;
  };
  REQUIRE(j["outputs"]["n"].size() == 5);
  const auto n = flat(j["outputs"]["n"]);
  const auto ref = flat(j["reference"]["n"]);
  REQUIRE(n.size() == 15);
  REQUIRE(ref.size() == 15);
  // The words of the integer model.
  const Span s{{0.8, 0, 0.6}, {0, 0.6, 0.8}, 5};
  const SetUp u = set_up(s, coefficients("thesis-3"));
  FdState st;
  for (const auto& c : fd_schedule(5)) fd_clock(u, c, st);
  for (unsigned i = 0; i < 5; ++i)
    for (int k = 0; k < 3; ++k) CHECK(n[3 * i + k] == value(st.out[i][k], 16));
  // The reference is the exact quadratic through N_l, (N_l + N_p)/|N_l + N_p|, N_p.
  const double c = 1 / std::sqrt(2 + 2 * dot(s.na, s.nb));
  for (unsigned i = 0; i < 5; ++i) {
    const double t = i / 4.0;
    for (int k = 0; k < 3; ++k) {
      const double nc = c * (s.na[k] + s.nb[k]);
      const double v = (1 - t) * (1 - 2 * t) * s.na[k] + 4 * t * (1 - t) * nc + t * (2 * t - 1) * s.nb[k];
      CHECK(ref[3 * i + k] == doctest::Approx(v).epsilon(1e-12));
    }
  }
  CHECK(j["error"]["n"]["lsb"].get<double>() ==
        doctest::Approx(j["error"]["n"]["abs"].get<double>() * 65536).epsilon(1e-12));
}

TEST_CASE("hwsim step fig2_9b steps the Horner pipeline clock by clock and ends on the span") {
  const fs::path dir = out_dir("step");
  const Result r = hwsim_cli(dir, "step fig2_9b --in na=0.8,0,0.6 --in nb=0,0.6,0.8 --in m=4",
                             "step 3\nprint X.Rg.q TG.Rg.q\nrun\nquit\n");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "clock 1  uPC=1"));
  CHECK(contains(r.out, "clock 3  uPC=3"));
  CHECK(contains(r.out, "done after clock 11"));
  // After three clocks Rg holds G·t_0 + P = P and t is back at t_0 = 0.
  const SetUp u = set_up(kExample, coefficients("thesis-3"));
  char hex[32];
  std::snprintf(hex, sizeof hex, "(0x%07llx s5.22)", static_cast<unsigned long long>(ll(u.p[0]) & ((1ll << 27) - 1)));
  CAPTURE(r.out);
  CHECK(contains(r.out, hex));
  CHECK(contains(r.out, "TG.Rg.q = 0 (0x0000000 u1.25)"));
}

TEST_CASE("hwsim run --vcd of Figs. 2.9b and 2.10 passes the strict reader and shows the model's words per clock") {
  const fs::path dir = out_dir("vcd");
  for (const std::string id : {"fig2_9b", "fig2_10"}) {
    CAPTURE(id);
    const fs::path vcd = dir / (std::string(id) + ".vcd");
    const Result r = hwsim_cli(dir, std::string("run ") + id + " --in na=0.8,0,0.6 --in nb=0,0.6,0.8 --in m=4 --vcd " +
                                        quoted(vcd.string()));
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    REQUIRE(fs::exists(vcd));
    CHECK(fs::exists(fs::path(vcd).replace_extension(".gtkw")));
    const testing::VcdFile f = testing::read_vcd_file(vcd.string()); // throws on any violation
    const SetUp u = set_up(kExample, coefficients("thesis-3"));
    const std::string top = id;
    // The model takes the schedule's steps; `words(step, state, t)` checks
    // the VCD after each edge against it.
    const auto each_clock = [&](const auto& sched, auto st, auto model, auto words) {
      for (std::size_t k = 1; k <= sched.size(); ++k) {
        model(u, sched[k - 1], st);
        CAPTURE(k);
        words(sched[k - 1], st, after_clock(k));
      }
    };
    if (top == "fig2_9b") {
      for (const char* v : {"fig2_9b.SEQ.uPC", "fig2_9b.TG.Rg.q", "fig2_9b.X.Mx1.y", "fig2_9b.X.MUL.p",
                            "fig2_9b.X.Mx2.y", "fig2_9b.X.Sm.sum", "fig2_9b.Z.Rg.q", "fig2_9b.CT.q"})
        CHECK(testing::find_var(f, v) != nullptr);
      each_clock(horner_schedule(4), HornerState{}, horner_clock,
                 [&](const HornerClock& c, const HornerState& st, std::uint64_t t) {
                   CHECK(testing::value_at(f, "fig2_9b.SEQ.uPC", t) == binary(c.upc_after, 4));
                   CHECK(testing::value_at(f, "fig2_9b.TG.Rg.q", t) == binary(st.t, 26));
                   CHECK(testing::value_at(f, "fig2_9b.X.MUL.p", t) == binary(st.mul[0], 27));
                   CHECK(testing::value_at(f, "fig2_9b.Z.Rg.q", t) == binary(st.rg[2], 27));
                 });
    } else {
      for (const char* v : {"fig2_10.SEQ.uPC", "fig2_10.X.SU.RG.q", "fig2_10.X.SU.BK.y", "fig2_10.X.SU.MUL.p",
                            "fig2_10.X.Rg1.q", "fig2_10.X.Rg2.q", "fig2_10.CT.q"})
        CHECK(testing::find_var(f, v) != nullptr);
      each_clock(fd_schedule(4), FdState{}, fd_clock, [&](const FdClock& c, const FdState& st, std::uint64_t t) {
        CHECK(testing::value_at(f, "fig2_10.SEQ.uPC", t) == binary(c.upc_after, 3));
        CHECK(testing::value_at(f, "fig2_10.X.SU.RG.q", t) == binary(st.rg[0], 40));
        CHECK(testing::value_at(f, "fig2_10.X.Rg1.q", t) == binary(st.rg1[0], 40));
        CHECK(testing::value_at(f, "fig2_10.Y.Rg2.q", t) == binary(st.rg2[1], 40));
      });
    }
  }
}

TEST_CASE("hwsim sweep fig2_10 prints the forward differences' drift within its bound") {
  const fs::path dir = out_dir("sweep");
  const Result r = hwsim_cli(dir, "sweep fig2_10 --samples 40");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "Forward differences: Rg2's accumulated rounding"));
  CHECK(contains(r.out, "coeffs=minimax-abs-2"));
  // Each row: m, spans, measured, bound, pixel — measured ≤ bound.
  std::istringstream in(r.out);
  bool in_table = false;
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (contains(line, "Forward differences:")) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    std::istringstream l(line);
    int m = 0, spans = 0;
    double measured = 0, bound = 0;
    if (l >> m >> spans >> measured >> bound) {
      CAPTURE(line);
      CHECK(measured <= bound);
      ++rows;
    }
  }
  CHECK(rows == 7);
}
