// The angular schemes of chapter 3 — Fig. 3.2 (cos γ along a span from a PROM
// of cosines), Fig. 3.5 (the spherical-angular recurrence, on N·L and N·H)
// and the conventional path they compete with (baseline_specular) — against
// float references within bounds derived here from the word formats, against
// integer models of their datapaths and microprograms clock by clock, and
// through waveforms read back by the strict VCD reader.
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/baseline_specular.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_5.hpp"
#include "host/cli/trace.hpp"
#include "tests/support/hwsim_process.hpp"
#include "tests/support/vcd_reader.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::schematics;
using namespace hwsim::figures;
namespace fs = std::filesystem;

namespace {

constexpr double pi = std::numbers::pi;
using V3 = std::array<double, 3>;

// ---- integer arithmetic, independent of hwsim/fixed/format.cpp ----

long long quantise(double v, int f) { return static_cast<long long>(std::nearbyint(std::ldexp(v, f))); }
i128 floor_div(i128 a, i128 b) {
  i128 q = a / b;
  if (a % b != 0 && a < 0) --q;
  return q;
}
// a/b to nearest, ties to even (b > 0).
long long rhe(i128 a, i128 b) {
  const i128 q = floor_div(a, b), r2 = 2 * (a - q * b);
  if (r2 > b || (r2 == b && q % 2 != 0)) return static_cast<long long>(q + 1);
  return static_cast<long long>(q);
}
long long raw(const Signal& s) { return static_cast<long long>(s.raw()); }
std::string binary(long long v, int width) {
  std::string s;
  for (int i = width - 1; i >= 0; --i) s += ((static_cast<unsigned long long>(v) >> i) & 1) ? '1' : '0';
  return s;
}
fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("ch3_angular_test", test); }
// Runs `in` on `b` traced into `vcd`, from the state after the load to one
// clock past done; returns the clocks run() took.
std::uint64_t traced_run(schematics::Bench& b, const Values& in, const std::string& vcd) {
  host::VcdRequest req;
  req.path = vcd;
  b.load(in);
  b.sim().settle();
  host::Trace trace(b, req);
  const std::uint64_t clocks = b.run(in);
  b.clock().step();
  trace.close();
  return clocks;
}
// The clock (period 10 ns) rises at 5000 + (c − 1)·10000 ps for clock c;
// time 0 holds the state with start raised. The state during clock c (what
// its edge samples) is therefore the dump's value at during(c).
std::uint64_t during(int c) { return c <= 1 ? 0 : 5000 + static_cast<std::uint64_t>(c - 2) * 10000; }

V3 unit(const V3& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}
double dot3(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 random_unit(std::mt19937_64& g) {
  std::uniform_real_distribution<double> z(-1, 1), ph(0, 2 * pi);
  const double zz = z(g), p = ph(g), r = std::sqrt(1 - zz * zz);
  return {r * std::cos(p), r * std::sin(p), zz};
}
// A unit vector at angle `ang` from unit a.
V3 at_angle(const V3& a, double ang, std::mt19937_64& g) {
  V3 r = random_unit(g);
  const double d = dot3(a, r);
  V3 t = unit({r[0] - d * a[0], r[1] - d * a[1], r[2] - d * a[2]});
  return {std::cos(ang) * a[0] + std::sin(ang) * t[0], std::cos(ang) * a[1] + std::sin(ang) * t[1],
          std::cos(ang) * a[2] + std::sin(ang) * t[2]};
}
// The slerp normal, in the test's own arithmetic.
V3 slerp(const V3& a, const V3& b, double t) {
  const double ph = std::acos(std::clamp(dot3(a, b), -1.0, 1.0));
  if (ph < 1e-12) return a;
  const double ka = std::sin((1 - t) * ph) / std::sin(ph), kb = std::sin(t * ph) / std::sin(ph);
  return {ka * a[0] + kb * b[0], ka * a[1] + kb * b[1], ka * a[2] + kb * b[2]};
}

Instance build(const std::string& id, std::map<std::string, std::string> p = {}) {
  return instantiate(id, Params{std::move(p), "", ""});
}

// ====================================================================== Fig. 3.2

// Default formats (fig3_2.cpp): F = 16; angles s3.(F+10); cos β, cos γ s2.F;
// PROM A = 14 address bits over [0, 4) rad (step s = 2^(2−A)), data s2.(D−2),
// D = 18.
struct F32 {
  int F = 16, A = 14, D = 18;
  int fa() const { return F + 10; } // angle fraction bits
  // The PROM word of address a, from the documented rule: the midrange of cos
  // over the cell [a·s, (a+1)·s) ∩ [0, π], rounded to s2.(D−2).
  long long word(long long a) const {
    const double s = std::ldexp(1.0, 2 - A);
    const long long last = static_cast<long long>(std::floor(pi / s));
    a = std::min(a, last); // past π: the last word
    const double lo = std::min(a * s, pi), hi = std::min((a + 1) * s, pi);
    return quantise((std::cos(lo) + std::cos(hi)) / 2, D - 2);
  }
  long long addr(long long angle_raw) const { return angle_raw >> (fa() - (A - 2)); }
  // MUL: cos β word × PROM word, rounded half-even to s2.F, saturated.
  long long mul(long long cb, long long angle_raw) const {
    const long long p = rhe(static_cast<i128>(cb) * word(addr(angle_raw)), i128{1} << (D - 2));
    return std::clamp(p, -(1ll << (F + 1)), (1ll << (F + 1)) - 1);
  }
};

// The bound on |cos γ_hw(i) − cos β·cos(ψ − iΔφ)| (inputs in double), each
// term one rounding or approximation of the datapath:
//   PROM cell: the word is the midrange of cos over a cell of width s, and
//     |cos'| ≤ 1, so it is within s/2 = 2^(1−A) of cos at any angle in the cell;
//   PROM word rounding to s2.(D−2): 2^−(D−1);
//   cos β rounded to s2.F (½ LSB, times |cos| ≤ 1) and MUL's rounding (½ LSB): 2^−F;
//   the angle: Δφ and ψ are rounded to ½ angle LSB (a = 2^−(F+11)); pixel i
//     of the left part has ψ̂ − iΔφ̂, off by ≤ (i + 1)·a; pixel i of the right
//     part has φ̂ − ψ̂ − 1 LSB − (m−1−i)Δφ̂ = iΔφ̂ − ψ̂ − 2a with φ̂ = (m−1)Δφ̂
//     exactly, off by ≤ (i + 1)·a + 2a ≤ (m + 2)·a; |cos'| ≤ 1 passes it on
//     (times |cos β̂| ≤ 1).
double f32_bound(const F32& f, int m) {
  return std::ldexp(1.0, 1 - f.A) + std::ldexp(1.0, -(f.D - 1)) + std::ldexp(1.0, -f.F) +
         (m + 2) * std::ldexp(1.0, -(f.F + 11));
}

Values f32_in(double dphi, double cb, double psi, int m) {
  return {{"dphi", {dphi}}, {"cos_beta", {cb}}, {"psi", {psi}}, {"phi", {(m - 1) * dphi}}, {"m", {double(m)}}};
}

// One clock of Fig. 3.2's microprogram in integers (microcode/fig3_2.uc
// and the WG gate: a write, and CT's count, only while PSm ≥ 0): the state
// after each rising edge.
struct F32Row {
  unsigned upc;
  long long psm, ct;
  bool done;
  std::vector<std::pair<long long, long long>> writes; // (address, cos γ word) so far
};
std::vector<F32Row> f32_model(const F32& f, long long d, long long cb, long long psi, int m) {
  enum { I0 = 0, LEFT = 1, SEAM = 2, RIGHT = 3, DONE_R = 4, ONLY_R = 5, DONE_OR = 6, ONLY_L = 7, DONE_OL = 8 };
  const long long ph = (m - 1) * d;
  std::vector<F32Row> rows;
  long long psm = 0, ct = 0;
  std::vector<std::pair<long long, long long>> w;
  int pc = I0;
  for (int guard = 0; guard < 4 * m + 20; ++guard) {
    int next = pc;
    bool done = false;
    auto write = [&](bool up) {
      if (psm >= 0) {
        w.push_back({ct, f.mul(cb, psm)});
        ct = up ? (ct + 1) & 1023 : (ct + 1023) & 1023;
      }
    };
    const long long p = psm, ct0 = ct;
    // The sweeping instructions: a write (CT up or down), PSm steps by −d;
    // `stay` again while `more`, else on to `then`.
    auto sweep = [&](bool up, bool more, int stay, int then) {
      write(up), psm = p - d;
      next = more ? stay : then;
    };
    switch (pc) {
    case I0:
      psm = psi, ct = 0;
      next = (ph - psi - 1 < 0) ? ONLY_L : LEFT;
      break;
    case LEFT: sweep(true, p >= 0, LEFT, SEAM); break;
    case SEAM:
      psm = ph - psi - 1, ct = m - 1;
      next = ct0 == 0 ? ONLY_R : RIGHT;
      break;
    case RIGHT: sweep(false, p >= 0, RIGHT, DONE_R); break;
    case ONLY_R: sweep(false, ct0 != 0, ONLY_R, DONE_OR); break;
    case ONLY_L: sweep(true, ct0 != m - 1, ONLY_L, DONE_OL); break;
    default: done = true; next = 0;
    }
    rows.push_back({static_cast<unsigned>(next), psm, ct, done, w});
    if (done) return rows;
    pc = next;
  }
  FAIL("the integer model of Fig. 3.2 did not finish");
  return rows;
}

// Words of the inputs as load() forms them.
struct F32Words {
  long long d, cb, psi;
};
F32Words f32_words(const F32& f, double dphi, double cb, double psi) {
  return {quantise(dphi, f.fa()), quantise(cb, f.F), quantise(psi, f.fa())};
}

} // namespace

TEST_CASE("Fig. 3.2 gives cos β·cos(ψ − tΔφ) within PROM cell + word + rounding + angle drift, at three PROM sizes") {
  std::mt19937_64 g(32);
  std::uniform_real_distribution<double> ang(0, pi / 2);
  struct Size {
    int A, D;
  };
  for (Size sz : {Size{14, 18}, Size{8, 18}, Size{12, 10}}) {
    F32 f;
    f.A = sz.A, f.D = sz.D;
    CAPTURE(f.A);
    CAPTURE(f.D);
    auto inst = build("fig3_2", {{"prom_addr_bits", std::to_string(f.A)}, {"prom_data_bits", std::to_string(f.D)}});
    auto& s = *inst.top;
    double worst = 0;
    for (int m : {2, 3, 17, 100, 1024}) {
      for (int k = 0; k < (m == 1024 ? 3 : 12); ++k) {
        const V3 a = random_unit(g), b = at_angle(a, ang(g), g), h = random_unit(g);
        const Values in = Fig3_2Bench::inputs_for(a, b, h, m);
        s.run(in);
        const auto hw = s.outputs().at("cos_gamma");
        REQUIRE(hw.size() == static_cast<std::size_t>(m));
        const double d = in.at("dphi")[0], cb = in.at("cos_beta")[0], ps = in.at("psi")[0];
        for (int i = 0; i < m; ++i) {
          CAPTURE(m);
          CAPTURE(i);
          const double ref = cb * std::cos(ps - i * d);
          REQUIRE(std::fabs(hw[i] - ref) <= f32_bound(f, m) + 1e-12);
          // The set-up is exact for the slerp normal: the same bound against N(t)·H.
          REQUIRE(std::fabs(hw[i] - dot3(slerp(a, b, double(i) / (m - 1)), h)) <= f32_bound(f, m) + 1e-9);
          worst = std::max(worst, std::fabs(hw[i] - ref));
        }
      }
    }
    MESSAGE("PROM " << f.A << " address, " << f.D << " data bits: max error " << worst << ", bound "
                    << f32_bound(f, 1024));
    // The widths took effect: narrow PROMs exceed the default's bound.
    if (f.A != 14 || f.D != 18) CHECK(worst > f32_bound(F32{}, 1024));
  }
}

TEST_CASE("Fig. 3.2 switches from the left to the right part on the sign of PSm after the last pixel with iΔφ ≤ ψ") {
  const F32 f;
  auto inst = build("fig3_2");
  auto& s = static_cast<Fig3_2Bench&>(*inst.top);
  const int m = 20;
  const double d = 0.05;
  struct Case {
    const char* what;
    double psi;
    int k; // left pixels, from iΔφ ≤ ψ in real numbers (−1: take it from the words)
    unsigned clocks;
  };
  // ψ = 0.37: iΔφ ≤ ψ for i ≤ 7 (0.35), so 8 left pixels; the other cases
  // are the ends: ψ < 0 (no left pixel, m + 4 clocks), ψ = 0 (pixel 0 only),
  // ψ ≥ φ = 0.95 (no right part, m + 2 clocks), ψ just below φ (all but the last).
  const Case cases[] = {
      {"foot inside", 0.37, 8, m + 5},
      {"foot just past pixel 1", 0.0501, 2, m + 5},
      {"foot on pixel 0", 0.0, 1, m + 5},
      {"foot before N_a", -0.2, 0, m + 4},
      {"foot past N_b", 1.3, m, m + 2},
      {"foot just before N_b", 0.949, 19, m + 5},
      {"foot exactly on pixel 5's word", -1, 6, m + 5},
      {"one angle LSB short of pixel 5", -2, 5, m + 5},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    F32Words w = f32_words(f, d, 0.8, c.psi < -0.5 ? 0.0 : c.psi);
    if (c.psi == -1) w.psi = 5 * w.d;     // ψ's word = 5·Δφ's word: pixel 5 on the foot
    if (c.psi == -2) w.psi = 5 * w.d - 1; // one LSB short
    const double psi = std::ldexp(double(w.psi), -f.fa());
    // The independent count: left pixels are those with iΔφ ≤ ψ, in words.
    const long long k_words = w.psi < 0 ? 0 : std::min<long long>(m, w.psi / w.d + 1);
    CHECK(k_words == c.k);
    s.begin(f32_in(std::ldexp(double(w.d), -f.fa()), 0.8, psi, m));
    unsigned clocks = 0;
    bool seen_end = false, seen_right = false;
    do { // (done is still up from the last span until the first clock)
      s.step_clock();
      ++clocks;
      const auto upc = s.dev.seq.upc.read(); // the instruction of the clock now under way
      if (upc == 1 && s.dev.psm.sign.read() == 1 && !seen_end) {
        // The left part's last clock: PSm has gone negative, the write is
        // gated off, and exactly the left pixels are written. The carry out
        // agrees here (the crossing subtraction borrowed, or the load of a
        // negative ψ left it 0) ...
        seen_end = true;
        CHECK(s.dev.fbx.words().size() == static_cast<std::size_t>(c.k));
        CHECK(s.dev.psm.co.read() == 0);
      }
      if ((upc == 3 || upc == 5) && !seen_right) {
        // ... but not on the right part's first clock: PSm was just loaded
        // with φ − ψ − 1 LSB ≥ 0, the carry is 0 as after any load, and only
        // the sign says "go on".
        seen_right = true;
        CHECK(s.dev.psm.sign.read() == 0);
        CHECK(s.dev.psm.co.read() == 0);
      }
    } while (!s.finished() && clocks < 200);
    CHECK(clocks == c.clocks);
    CHECK(seen_end == (c.k != m));
    CHECK(seen_right == (c.k != m));
    // Addresses: 0 … k−1 from N_a, then m−1 down to k from N_b.
    std::vector<std::uint64_t> expect;
    for (int i = 0; i < c.k; ++i) expect.push_back(i);
    for (int i = m - 1; i >= c.k; --i) expect.push_back(i);
    CHECK(s.dev.fbx.words() == expect);
  }
}

TEST_CASE("Fig. 3.2 steps PSm, CT, the uPC and the frame-buffer writes clock by clock as the integer model says") {
  const F32 f;
  auto inst = build("fig3_2");
  auto& s = static_cast<Fig3_2Bench&>(*inst.top);
  struct Case {
    double dphi, cb, psi;
    int m;
  };
  // Foot inside (pixels 0–2 left, 5–3 right), before N_a, past N_b, and a negative cos β.
  for (Case c : {Case{0.1, 0.9, 0.23, 6}, Case{0.1, 0.6, -0.15, 5}, Case{0.2, 0.7, 0.9, 4}, Case{0.3, -0.5, 0.61, 7}}) {
    CAPTURE(c.psi);
    const F32Words w = f32_words(f, c.dphi, c.cb, c.psi);
    const auto table = f32_model(f, w.d, w.cb, w.psi, c.m);
    s.begin(f32_in(c.dphi, c.cb, c.psi, c.m));
    for (std::size_t k = 0; k < table.size(); ++k) {
      s.step_clock();
      CAPTURE(k + 1);
      CHECK(s.dev.seq.upc.read() == table[k].upc);
      CHECK(raw(s.dev.psm.q) == table[k].psm);
      CHECK(static_cast<long long>(s.dev.ct.q.read()) == table[k].ct);
      CHECK(s.finished() == table[k].done);
      REQUIRE(s.dev.fbx.words().size() == table[k].writes.size());
      for (std::size_t j = 0; j < table[k].writes.size(); ++j) {
        CHECK(static_cast<long long>(s.dev.fbx.words()[j]) == table[k].writes[j].first);
        CHECK(static_cast<long long>(s.dev.fbd.d.format().raw(s.dev.fbd.words()[j])) == table[k].writes[j].second);
      }
    }
    CHECK(s.finished());
    CHECK(s.dev.fbx.words().size() == static_cast<std::size_t>(c.m));
  }
}

TEST_CASE("Fig. 3.2 finishes a span with Δφ = 0 after one with Δφ > 0 (the sweep's hang)") {
  // load() once read φ's word from the dphi bus before the new Δφ was
  // committed: a degenerate span after an ordinary one got the old Δφ's φ,
  // ran the left loop with PSm = ψ ≥ 0 and Δφ = 0, and never stopped.
  auto inst = build("fig3_2");
  auto& s = *inst.top;
  CHECK(s.run(f32_in(0.1, 0.9, 0.23, 6), 100) == 6 + 5);
  const Values flat{{"dphi", {0.0}}, {"cos_beta", {0.7}}, {"psi", {0.0}}, {"phi", {0.0}}, {"m", {6}}};
  CHECK(s.run(flat, 100) == 6 + 2);
  const auto out = s.outputs().at("cos_gamma");
  REQUIRE(out.size() == 6);
  for (double v : out) CHECK(std::fabs(v - 0.7) <= f32_bound(F32{}, 6));
  // And an ordinary span after the degenerate one.
  CHECK(s.run(f32_in(0.05, 0.9, 0.3, 20), 100) == 20 + 5);
}

TEST_CASE("Fig. 3.2 rejects inputs off the set-up contract with a message naming the input") {
  auto inst = build("fig3_2");
  auto& s = *inst.top;
  auto bad = [&](Values in, const char* word) {
    INFO(word);
    try {
      s.load(in);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(word) != std::string::npos);
    }
  };
  Values in = f32_in(0.1, 0.9, 0.3, 6);
  in["phi"] = {0.45};
  bad(in, "phi");
  bad(f32_in(-0.1, 0.9, 0.3, 6), "dphi");
  bad(f32_in(0.1, 0.9, 3.3, 6), "psi");
  bad(f32_in(0.5, 0.9, -1.2, 6), "psi"); // ψ < φ − π = 2.5 − π
  bad(f32_in(0.001, 0.9, 0.3, 1025), "m");
}

TEST_CASE("a VCD of a Fig. 3.2 span shows PSm, CT, the uPC and the write strobe as the integer model says") {
  const fs::path dir = out_dir("fig3_2_vcd");
  const std::string vcd = (dir / "fig3_2.vcd").string();
  const F32 f;
  auto inst = build("fig3_2");
  auto& s = static_cast<Fig3_2Bench&>(*inst.top);
  const Values in = f32_in(0.1, 0.9, 0.23, 6);
  const F32Words w = f32_words(f, 0.1, 0.9, 0.23);
  const auto table = f32_model(f, w.d, w.cb, w.psi, 6);
  CHECK(traced_run(s, in, vcd) == table.size());
  const testing::VcdFile v = testing::read_vcd_file(vcd); // strict: throws on any violation
  for (const char* p : {"fig3_2.PSm.q", "fig3_2.CT.q", "fig3_2.SEQ.uPC", "fig3_2.WG.y", "fig3_2.PROM.data"}) {
    CAPTURE(p);
    CHECK(testing::find_var(v, p) != nullptr);
  }
  const int wa = s.dev.psm.q.format().width, wu = s.dev.seq.upc.format().width;
  for (std::size_t k = 0; k < table.size(); ++k) {
    const int c = static_cast<int>(k) + 1; // after clock c: the state during clock c + 1
    CAPTURE(c);
    CHECK(testing::value_at(v, "fig3_2.PSm.q", during(c + 1)) == binary(table[k].psm, wa));
    CHECK(testing::value_at(v, "fig3_2.CT.q", during(c + 1)) == binary(table[k].ct, 10));
    CHECK(testing::value_at(v, "fig3_2.SEQ.uPC", during(c + 1)) == binary(table[k].upc, wu));
    // The strobe during clock c was up iff clock c wrote a pixel.
    const bool wrote = table[k].writes.size() > (k ? table[k - 1].writes.size() : 0);
    CHECK(testing::value_at(v, "fig3_2.WG.y", during(c)) == (wrote ? "1" : "0"));
  }
}

// ====================================================================== Fig. 3.5

namespace {

// The exact recurrence's closed form, x(t) = i0·cos(tθ) + (i1 − cos θ·i0)·sin(tθ)/sin θ.
double recurrence(double i0, double i1, double theta, int t) {
  const double s = std::sin(theta);
  return i0 * std::cos(t * theta) + (i1 - std::cos(theta) * i0) * (s > 0 ? std::sin(t * theta) / s : t);
}

// The bound on pixel t's error (fig3_5.cpp derives it): with u = 2^−(F+1)
// (every input word and MUL round to nearest), δ = |ĉ − c| the step cosine's
// error, A ≥ max |x|: disturbances r(k) = MUL's rounding + 2(ĉ − c)x(k),
// |r| ≤ u + 2δA, reach pixel t through U_{t−1−k}(ĉ), |U_n| ≤ n + 1, summing to
// (u + 2δA)·t(t−1)/2; the inputs' roundings through U_{t−1} and U_{t−2}: u(2t−1).
double f35_bound(int F, double delta, double A, int t) {
  const double u = std::ldexp(1.0, -(F + 1));
  if (t == 0) return u;
  return (u + 2 * delta * A) * t * (t - 1.0) / 2 + u * (2.0 * t - 1);
}

// Fig. 3.5 clock by clock in integers (microcode/fig3_5.uc): RG1, RG3, CT and
// the words written after each edge. Words: I s3.F, cos θ u1.F; MUL takes
// 2·RG3 (a wired shift: the same raw word with F − 1 fraction bits) times RG2
// and rounds half-even to F bits; Sm = MUL − RG1.
struct F35Row {
  long long rg1, rg3, ct;
  unsigned upc;
  bool done;
  std::vector<long long> fb;
};
std::vector<F35Row> f35_model(int F, long long i0, long long i1, long long c, int m) {
  std::vector<F35Row> rows;
  long long rg1 = i0, rg3 = i1, ct = m - 2;
  std::vector<long long> fb;
  rows.push_back({rg1, rg3, ct, 1, false, fb}); // clock 1: the load
  for (;;) {
    const long long sm = rhe(static_cast<i128>(rg3) * c, i128{1} << (F - 1)) - rg1;
    const bool last = ct == 0; // Kin
    fb.push_back(rg1);
    rg1 = rg3, rg3 = sm, ct = (ct + 1023) & 1023;
    rows.push_back({rg1, rg3, ct, last ? 2u : 1u, false, fb});
    if (last) break;
  }
  fb.push_back(rg1); // the done clock writes I(m−1)
  rows.push_back({rg1, rg3, ct, 0, true, fb});
  return rows;
}

Values f35_exact(double i0, double i1, double c, int m) {
  return {{"i0", {i0}}, {"i1", {i1}}, {"cos_step", {c}}, {"m", {double(m)}}};
}

} // namespace

TEST_CASE("Kin ends Fig. 3.5 after exactly m outputs, m + 1 clocks, and nothing is written after it") {
  auto inst = build("fig3_5");
  auto& s = static_cast<Fig3_5Bench&>(*inst.top);
  for (int m : {2, 3, 5, 64, 1024}) {
    CAPTURE(m);
    const double th = 0.5 / (m - 1);
    s.begin(f35_exact(0.6, 0.6 * std::cos(th) + 0.8 * std::sin(th), std::cos(th), m));
    s.step_clock();
    CHECK(s.dev.ct.q.read() == static_cast<std::uint64_t>(m - 2)); // CT ← m − 2 on the first clock
    int clocks = 1, kin_at = 0;
    while (!s.finished() && clocks < m + 10) {
      if (s.dev.ct.tc.read() == 1 && kin_at == 0) kin_at = clocks + 1; // Kin up during this clock
      s.step_clock();
      ++clocks;
    }
    CHECK(clocks == m + 1);
    // CT counts m − 2 … 0 over clocks 2 … m: Kin is up in clock m, the loop's last.
    CHECK(kin_at == m);
    CHECK(s.dev.fb.words().size() == static_cast<std::size_t>(m));
    for (int k = 0; k < 3; ++k) s.step_clock();
    CHECK(s.dev.fb.words().size() == static_cast<std::size_t>(m));
  }
}

TEST_CASE("Fig. 3.5 steps RG1, RG3, CT, the uPC and the frame buffer clock by clock as the integer model says") {
  const int F = 16;
  auto inst = build("fig3_5", {{"frac_bits", std::to_string(F)}});
  auto& s = static_cast<Fig3_5Bench&>(*inst.top);
  for (int m : {2, 3, 7}) {
    CAPTURE(m);
    const double th = 0.9 / (m - 1), i0 = 0.31, i1 = 0.31 * std::cos(th) + 0.7 * std::sin(th);
    const auto table = f35_model(F, quantise(i0, F), quantise(i1, F), quantise(std::cos(th), F), m);
    REQUIRE(table.size() == static_cast<std::size_t>(m + 1));
    s.begin(f35_exact(i0, i1, std::cos(th), m));
    for (std::size_t k = 0; k < table.size(); ++k) {
      s.step_clock();
      CAPTURE(k + 1);
      CHECK(raw(s.dev.rg1.q) == table[k].rg1);
      CHECK(raw(s.dev.rg3.q) == table[k].rg3);
      CHECK(static_cast<long long>(s.dev.ct.q.read()) == table[k].ct);
      CHECK(s.dev.seq.upc.read() == table[k].upc);
      CHECK(s.finished() == table[k].done);
      REQUIRE(s.dev.fb.words().size() == table[k].fb.size());
      for (std::size_t j = 0; j < table[k].fb.size(); ++j)
        CHECK(static_cast<long long>(s.dev.fb.d.format().raw(s.dev.fb.words()[j])) == table[k].fb[j]);
    }
  }
}

TEST_CASE("Fig. 3.5 with an exact step cosine stays within u·(t(t−1)/2 + A·t(t−1) + 2t − 1), at 29 and 16 bits") {
  std::mt19937_64 g(35);
  std::uniform_real_distribution<double> ang(0, pi / 2);
  for (int F : {29, 16}) {
    CAPTURE(F);
    auto inst = build("fig3_5", {{"frac_bits", std::to_string(F)}});
    auto& s = *inst.top;
    for (int m : {2, 3, 16, 100, 1024}) {
      double worst = 0, worst_bound = 0;
      for (int k = 0; k < (m == 1024 ? 4 : 15); ++k) {
        const V3 a = random_unit(g), b = at_angle(a, ang(g), g), l = random_unit(g);
        const double th = std::acos(std::clamp(dot3(a, b), -1.0, 1.0)) / (m - 1);
        const double i0 = dot3(a, l), i1 = dot3(slerp(a, b, 1.0 / (m - 1)), l);
        s.run(f35_exact(i0, i1, std::cos(th), m));
        const auto hw = s.outputs().at("i");
        REQUIRE(hw.size() == static_cast<std::size_t>(m));
        double A = 0;
        for (int t = 0; t < m; ++t) A = std::max(A, std::fabs(recurrence(i0, i1, th, t)));
        for (int t = 0; t < m; ++t) {
          CAPTURE(m);
          CAPTURE(t);
          const double e = std::fabs(hw[t] - recurrence(i0, i1, th, t));
          const double bound = f35_bound(F, std::ldexp(1.0, -(F + 1)), A, t) + 1e-12;
          REQUIRE(e <= bound);
          // The recurrence is the slerp's: N(t)·L, pixel by pixel (slack for the doubles).
          REQUIRE(std::fabs(hw[t] - dot3(slerp(a, b, double(t) / (m - 1)), l)) <= bound + 1e-9);
          worst = std::max(worst, e);
          worst_bound = std::max(worst_bound, bound);
        }
      }
      MESSAGE("F = " << F << ", m = " << m << ": max error " << worst << " (bound " << worst_bound << ")");
      if (F == 29) CHECK(worst <= 1.0 / 512); // the default's claim over the whole domain
    }
  }
}

TEST_CASE("Fig. 3.5 under the thesis's cos(φ/m) drifts at the span's end by what (cos φ − 1)/(m−1)² + 1 predicts") {
  // cos=thesis loads ĉ = (cos φ − 1)/(m − 1)² + 1 (m − 1 for m: the span includes
  // both ends). The hardware then follows the exact recurrence with step ĉ,
  // within the rounding bound with δ = 0 against ĉ's word; against the true
  // step cos(φ/(m−1)) the same bound with δ = |ĉ − c| covers it.
  const int F = 29;
  auto thesis = build("fig3_5", {{"cos", "thesis"}});
  auto exact = build("fig3_5");
  for (double deg : {15.0, 45.0, 90.0})
    for (int m : {4, 64, 1024}) {
      CAPTURE(deg);
      CAPTURE(m);
      const double phi = deg * pi / 180, th = phi / (m - 1);
      // L = N_a and L along the span's tangent: I(t) = cos(tθ) and sin(tθ).
      double end_t = 0, end_e = 0;
      for (int phase = 0; phase < 2; ++phase) {
        const double i0 = phase ? 0.0 : 1.0, i1 = phase ? std::sin(th) : std::cos(th);
        const long long c_word = quantise((std::cos(phi) - 1) / ((m - 1.0) * (m - 1.0)) + 1, F);
        const double c_hat = std::ldexp(double(c_word), -F);
        thesis.top->run({{"i0", {i0}}, {"i1", {i1}}, {"phi", {phi}}, {"m", {double(m)}}});
        exact.top->run(f35_exact(i0, i1, std::cos(th), m));
        const auto ht = thesis.top->outputs().at("i"), he = exact.top->outputs().at("i");
        const double th_hat = std::acos(c_hat);
        const double delta = std::fabs(c_hat - std::cos(th));
        for (int t = 0; t < m; ++t) {
          CAPTURE(t);
          REQUIRE(std::fabs(ht[t] - recurrence(i0, i1, th_hat, t)) <= f35_bound(F, 0, 1, t) + 1e-12);
          REQUIRE(std::fabs(ht[t] - recurrence(i0, i1, th, t)) <= f35_bound(F, delta, 1, t) + 1e-12);
        }
        end_t = std::max(end_t, std::fabs(ht.back() - recurrence(i0, i1, th, m - 1)));
        end_e = std::max(end_e, std::fabs(he.back() - recurrence(i0, i1, th, m - 1)));
      }
      // The formula's step (in double, before its word's rounding) is short by
      // ≈ θφ²/24, the end angle by ≈ φ³/24 whatever m is (for m ≥ 64; at m = 4
      // the φ⁴ term of cos θ still counts).
      const double drift = (m - 1) * (th - std::acos((std::cos(phi) - 1) / ((m - 1.0) * (m - 1.0)) + 1));
      if (m >= 64) CHECK(std::fabs(drift - std::pow(phi, 3) / 24) <= 0.05 * std::pow(phi, 3) / 24);
      if (deg == 90.0) {
        // The drift is the approximation's: far beyond the exact step's error at the same F.
        CHECK(end_t > 0.08);
        CHECK(end_e < 1.0 / 512);
      }
    }
  // More bits do not remove it: at F = 40 the thesis's end error is as large
  // (the two differ by the F = 29 word of ĉ, 2^−30 ≈ 10⁻⁹ a step, ~10⁻³ at the end).
  auto wide = build("fig3_5", {{"cos", "thesis"}, {"frac_bits", "40"}});
  const double th = pi / 2 / 1023;
  const Values in{{"i0", {1.0}}, {"i1", {std::cos(th)}}, {"phi", {pi / 2}}, {"m", {1024}}};
  thesis.top->run(in);
  wide.top->run(in);
  const double e29 = std::fabs(thesis.top->outputs().at("i").back() - recurrence(1, std::cos(th), th, 1023));
  const double e40 = std::fabs(wide.top->outputs().at("i").back() - recurrence(1, std::cos(th), th, 1023));
  MESSAGE("thesis cos, φ = 90°, m = 1024: end error " << e29 << " at F = 29, " << e40 << " at F = 40");
  CHECK(e40 > 0.1);
  CHECK(std::fabs(e40 - e29) < 2e-3);
}

TEST_CASE("Fig. 3.5 serves N·H: the same block, loaded with N_a·H and N(θ)·H, gives Fig. 3.2's cos γ") {
  std::mt19937_64 g(53);
  std::uniform_real_distribution<double> ang(0, pi / 2);
  auto rec = build("fig3_5");
  auto cosg = build("fig3_2");
  const int F = 29;
  for (int m : {2, 16, 256, 1024}) {
    for (int k = 0; k < (m == 1024 ? 3 : 8); ++k) {
      const V3 a = random_unit(g), b = at_angle(a, ang(g), g), h = random_unit(g);
      rec.top->run(Fig3_5Bench::inputs_for(a, b, h, m, false));
      cosg.top->run(Fig3_2Bench::inputs_for(a, b, h, m));
      const auto i = rec.top->outputs().at("i"), cg = cosg.top->outputs().at("cos_gamma");
      for (int t = 0; t < m; ++t) {
        CAPTURE(m);
        CAPTURE(t);
        const double nh = dot3(slerp(a, b, double(t) / (m - 1)), h);
        const double b35 = f35_bound(F, std::ldexp(1.0, -(F + 1)), 1, t) + 1e-9;
        REQUIRE(std::fabs(i[t] - nh) <= b35);
        REQUIRE(std::fabs(i[t] - cg[t]) <= b35 + f32_bound(F32{}, m) + 1e-9);
      }
    }
  }
}

TEST_CASE("Fig. 3.5 checks its inputs against the span they make, not the previous span's") {
  // load() once read the buses back before the new words were committed.
  auto inst = build("fig3_5");
  auto& s = *inst.top;
  CHECK(s.run(f35_exact(0.0, 1.0, 0.0, 8)) == 9); // θ = 90°: 0, 1, 0, −1, …
  // θ = 0 with I(1) ≠ I(0): a straight line 0, 0.5, 1, … — not a span; it leaves ±2.
  CHECK_THROWS_AS(s.load(f35_exact(0.0, 0.5, 1.0, 16)), InputError);
  CHECK(s.run(f35_exact(0.5, 0.5, 1.0, 16)) == 17);
}

TEST_CASE("a VCD of a Fig. 3.5 span shows RG1, RG3, CT and Kin as the integer model says") {
  const fs::path dir = out_dir("fig3_5_vcd");
  const std::string vcd = (dir / "fig3_5.vcd").string();
  const int F = 16, m = 6;
  auto inst = build("fig3_5", {{"frac_bits", std::to_string(F)}});
  auto& s = static_cast<Fig3_5Bench&>(*inst.top);
  const double th = 0.2, i0 = 0.6, i1 = 0.6 * std::cos(th) + 0.8 * std::sin(th);
  const Values in = f35_exact(i0, i1, std::cos(th), m);
  const auto table = f35_model(F, quantise(i0, F), quantise(i1, F), quantise(std::cos(th), F), m);
  CHECK(traced_run(s, in, vcd) == table.size());
  const testing::VcdFile v = testing::read_vcd_file(vcd);
  const int w = s.dev.rg1.q.format().width;
  for (std::size_t k = 0; k < table.size(); ++k) {
    const int c = static_cast<int>(k) + 1;
    CAPTURE(c);
    CHECK(testing::value_at(v, "fig3_5.RG1.q", during(c + 1)) == binary(table[k].rg1, w));
    CHECK(testing::value_at(v, "fig3_5.RG3.q", during(c + 1)) == binary(table[k].rg3, w));
    CHECK(testing::value_at(v, "fig3_5.CT.q", during(c + 1)) == binary(table[k].ct, 10));
    CHECK(testing::value_at(v, "fig3_5.CT.tc", during(c + 1)) == (table[k].ct == 0 ? "1" : "0"));
  }
}

// ====================================================================== baseline_specular

namespace {

// The bound on |cos γ_hw − N(t)·H| at pixel i of m (F fraction bits, seed_bits
// k = 6, nr = 2), N(t) = normalize(N_a + t(N_b − N_a)); q = 2^−F, G = F + 4.
//  v: N_a, N_b rounded (q/2 a component, and a convex combination keeps it);
//     Δt = 1/(m−1) rounded in u1.(F+10) and Δv = (N_b − N_a)Δt rounded to
//     F + 10 bits: ≤ (|N_b − N_a|_∞ + 1)·2^−(F+11) ≤ 3.1·2^−(F+11) a step,
//     i steps; VT truncates to F + 4 bits: 2^−(F+4). So a component is off by
//     e_v = q/2 + 3.1·i·2^−(F+11) + 2^−(F+4), the vector by √3·e_v.
//  direction: |v/|v| − w/|w|| ≤ 2|v − w|/(|v| + |w|) (Dunkl–Williams, in an
//     inner-product space), |w| = |N_a + t(N_b − N_a)|.
//  1/|v|: the seed's relative error ≤ 2^−k plus its word's rounding 2^−(G+1);
//     a Newton step maps ε to 1.5ε² + 0.5ε³ plus its roundings (MUL1, MUL2,
//     MUL3, ½·2^−G each, y ≤ 2, x' < 1: ≤ 1.5·2^−G); x = |v|² is the sum of three
//     squares rounded to 2^−(G+1) each, relative ≤ 1.5·2^−G/|v|², half of it in 1/√x.
//  N = v·y rounded to F bits: the direction's error, plus ε_y, plus q/2.
//  N·H: three products rounded (q/2 each) of N̂ and Ĥ (q/2 a component):
//     δc ≤ δN·|Ĥ|₁ + |N|₁·q/2 + 1.5q, |·|₁ ≤ √3·|·|.
double nh_bound(int F, int i, double w_len) {
  const double q = std::ldexp(1.0, -F), G2 = std::ldexp(1.0, -(F + 4));
  const double ev = q / 2 + 3.1 * i * std::ldexp(1.0, -(F + 11)) + G2;
  const double e = std::sqrt(3.0) * ev;
  const double dir = 2 * e / (2 * w_len - e);
  double eps = std::ldexp(1.0, -6) + G2 / 2;
  for (int s = 0; s < 2; ++s) eps = 1.5 * eps * eps + 0.5 * eps * eps * eps + 1.5 * G2;
  eps += 0.75 * G2 / ((w_len - e) * (w_len - e));
  const double dn = dir + eps + q / 2;
  return dn * (std::sqrt(3.0) + 1.5 * q) + std::sqrt(3.0) * (1 + dn) * q / 2 + 1.5 * q;
}

// W = c^n: |ĉ^n − c^n| ≤ n·max(ĉ, c)^(n−1)·|ĉ − c| ≤ n·(c + δc)^(n−1)·δc
// (max(0, ·) is 1-Lipschitz, so c ≥ 0 here), plus COSN's own rounding,
// (n + bit length)/2 LSB of s2.(F+g) (tests/blocks/ch3_specular_test.cpp derives it).
double w_bound(int F, int g, unsigned n, double c, double dc) {
  if (n == 0) return 0;
  const double own = (n + std::bit_width(n)) / 2.0 * std::ldexp(1.0, -(F + g));
  return n * std::pow(std::max(0.0, c) + dc, n - 1.0) * dc * 1.01 + own;
}

// COSN in integers: P ← P·(N₀ ? X : 1), X ← X², N ← N >> 1 per pass, each
// product rounded half-even, max(2, bit length) passes, from X = c widened.
long long cosn_word(long long c, unsigned n, int fx) {
  const long long one = 1ll << fx;
  long long x = c, p = one;
  const int passes = std::max(2, static_cast<int>(std::bit_width(n)));
  for (int k = 0; k < passes; ++k) {
    const long long p2 = rhe(static_cast<i128>(p) * ((n >> k) & 1 ? x : one), one);
    x = rhe(static_cast<i128>(x) * x, one);
    p = p2;
  }
  return p;
}

Values spec_in(const V3& a, const V3& b, const V3& h, unsigned n, const V3& ks, int m) {
  // clang-format off
  return {{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"h", {h[0], h[1], h[2]}},
          {"n", {double(n)}},          {"ks", {ks[0], ks[1], ks[2]}}, {"m", {double(m)}}};
  // clang-format on
}

// A halfway vector near the span (the highlight on it), from the test's generator.
V3 near_span(const V3& a, const V3& b, std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(0, 1), e(0, 0.25);
  const V3 s = slerp(a, b, u(g)), r = random_unit(g);
  const double k = e(g);
  return unit({s[0] + k * r[0], s[1] + k * r[1], s[2] + k * r[2]});
}

} // namespace

TEST_CASE("baseline_specular gives max(0, N(t)·H)^n and ks·W within the derived bound, at guard bits 0 and 8") {
  std::mt19937_64 g(44);
  std::uniform_real_distribution<double> ang(0, pi / 2), kd(0, 1);
  for (int guard : {0, 8}) {
    CAPTURE(guard);
    auto inst = build("baseline_specular", {{"guard_bits", std::to_string(guard)}});
    auto& s = *inst.top;
    const int F = 16;
    double worst_ratio = 0, worst = 0;
    for (unsigned n : {0u, 1u, 10u, 50u, 200u, 255u})
      for (int m : {2, 17, 256}) {
        const V3 a = random_unit(g), b = at_angle(a, ang(g), g), h = near_span(a, b, g);
        const V3 ks{kd(g), kd(g), kd(g)};
        const Values in = spec_in(a, b, h, n, ks, m);
        CHECK(s.run(in) == BaselineSpecular::clocks(m, n));
        const auto w = s.outputs().at("w"), sp = s.outputs().at("spec");
        REQUIRE(w.size() == static_cast<std::size_t>(m));
        for (int i = 0; i < m; ++i) {
          CAPTURE(n);
          CAPTURE(m);
          CAPTURE(i);
          const double t = double(i) / (m - 1);
          const V3 v{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
          const double len = std::sqrt(dot3(v, v)), c = std::max(0.0, dot3(v, h) / len);
          const double ref = n == 0 ? 1.0 : std::pow(c, n);
          const double bw = w_bound(F, guard, n, c, nh_bound(F, i, len));
          REQUIRE(std::fabs(w[i] - ref) <= bw + 1e-12);
          worst = std::max(worst, std::fabs(w[i] - ref));
          if (bw > 0) worst_ratio = std::max(worst_ratio, std::fabs(w[i] - ref) / bw);
          // ks·W: |k̂ŵ − kw| ≤ |ŵ − w| + w·q/2, plus the product's rounding q/2.
          for (int j = 0; j < 3; ++j)
            REQUIRE(std::fabs(sp[3 * i + j] - ks[j] * ref) <= bw + (ref + 1) * std::ldexp(1.0, -(F + 1)) + 1e-12);
        }
      }
    MESSAGE("guard bits " << guard << ": max |W − c^n| " << worst << ", at most " << worst_ratio
                          << " of the pixel's bound");
  }
}

TEST_CASE("baseline_specular's W for each pixel is COSN's powering of the cos γ word BK gave it, in exact bits") {
  const int F = 16;
  auto inst = build("baseline_specular");
  auto& s = static_cast<BaselineSpecularBench&>(*inst.top);
  std::mt19937_64 g(45);
  for (unsigned n : {3u, 50u, 255u}) {
    const int m = 9;
    const V3 a = random_unit(g), b = at_angle(a, 1.2, g), h = near_span(a, b, g);
    const V3 ks{0.9, 0.55, 0.3};
    s.begin(spec_in(a, b, h, n, ks, m));
    std::vector<long long> c_words; // BK's output on each clock COSN starts
    int clocks = 0;
    do { // (done is still up from the last span until the first clock)
      if (s.dev.wg.y.read() == 1) c_words.push_back(raw(s.dev.bk.y));
      s.step_clock();
      ++clocks;
    } while (!s.finished() && clocks < 10000);
    REQUIRE(c_words.size() == static_cast<std::size_t>(m));
    REQUIRE(s.dev.out.words().size() == static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) {
      CAPTURE(n);
      CAPTURE(i);
      CHECK(c_words[i] >= 0); // BK: max(0, N·H)
      const long long w = cosn_word(c_words[i], n, F);
      CHECK(static_cast<long long>(s.dev.out.d.format().raw(s.dev.out.words()[i])) == w);
      const double ksv[] = {0.9, 0.55, 0.3};
      for (int j = 0; j < 3; ++j)
        CHECK(static_cast<long long>(s.dev.outs[j].words()[i]) ==
              std::clamp(rhe(static_cast<i128>(w) * quantise(ksv[j], F), i128{1} << F), 0ll, (2ll << F) - 1));
    }
  }
}

TEST_CASE("baseline_specular takes m·k + 3 clocks, k = 1 + max(2, bit length of n), for every n") {
  auto inst = build("baseline_specular");
  auto& s = *inst.top;
  const V3 a{0.6, 0.8, 0}, b{0, 0.6, 0.8}, h = unit({0.3, 0.9, 0.4});
  for (unsigned n : {0u, 1u, 2u, 3u, 4u, 7u, 8u, 100u, 128u, 255u})
    for (int m : {2, 3, 40}) {
      CAPTURE(n);
      CAPTURE(m);
      const unsigned k = 1 + std::max(2u, static_cast<unsigned>(std::bit_width(n)));
      CHECK(s.run(spec_in(a, b, h, n, {1, 1, 1}, m)) == static_cast<std::uint64_t>(m) * k + 3);
      CHECK(s.outputs().at("w").size() == static_cast<std::size_t>(m));
    }
  CHECK_THROWS_AS(s.load(spec_in(a, b, h, 10, {1, 1, 1}, 257)), InputError);
  CHECK_THROWS_AS(s.load(spec_in(a, b, h, 256, {1, 1, 1}, 16)), InputError);
}

TEST_CASE("baseline_specular's lobe probe (cos_gamma in place of a span) is cos^n γ through the whole path") {
  // `hwsim models` puts the path on its lobe sweep this way: N_a = N_b = z,
  // H = (sin γ, 0, cos γ), m = 2; both pixels are W(γ), within the span bound at i = 0, 1.
  auto inst = build("baseline_specular");
  auto& s = *inst.top;
  const int F = 16;
  for (unsigned n : {1u, 10u, 100u})
    for (double c : {1.0, 0.999, 0.98, 0.9, 0.5, 0.0}) {
      CAPTURE(n);
      CAPTURE(c);
      const Values in{{"cos_gamma", {c}}, {"n", {double(n)}}, {"ks", {1, 1, 1}}};
      CHECK(s.run(in) == BaselineSpecular::clocks(2, n));
      const auto w = s.outputs().at("w");
      REQUIRE(w.size() == 2);
      for (int i = 0; i < 2; ++i) CHECK(std::fabs(w[i] - std::pow(c, n)) <= w_bound(F, 0, n, c, nh_bound(F, i, 1.0)));
      CHECK(s.reference(in).at("w")[0] == doctest::Approx(std::pow(c, n)).epsilon(1e-12));
    }
}

TEST_CASE("a VCD of baseline_specular shows a write every k clocks, on the clock COSN is idle") {
  const fs::path dir = out_dir("baseline_specular_vcd");
  const std::string vcd = (dir / "baseline_specular.vcd").string();
  auto inst = build("baseline_specular");
  auto& s = static_cast<BaselineSpecularBench&>(*inst.top);
  const int m = 3;
  const unsigned n = 10, k = 5; // bit length 4: 1 + 4 clocks a pixel
  const Values in = spec_in({0.6, 0.8, 0}, {0, 0.6, 0.8}, unit({0.3, 0.9, 0.4}), n, {1, 1, 1}, m);
  CHECK(traced_run(s, in, vcd) == m * k + 3);
  const testing::VcdFile v = testing::read_vcd_file(vcd);
  for (const char* p : {"baseline_specular.WO.y", "baseline_specular.WG.y", "baseline_specular.COSN.SEQ.busy",
                        "baseline_specular.NORM.MUL.x.p", "baseline_specular.COSN.RGP.q"}) {
    CAPTURE(p);
    CHECK(testing::find_var(v, p) != nullptr);
  }
  // COSN starts pixel i in clock 2 + i·k (WG up), and W(i) is written in
  // clock 2 + (i+1)·k (WO up): pixel i+1's start, or the last idle clock.
  for (int c = 1; c <= static_cast<int>(m * k + 3); ++c) {
    CAPTURE(c);
    const bool start = c >= 2 && (c - 2) % k == 0 && (c - 2) / k < m;
    const bool write = c > 2 && (c - 2) % k == 0 && (c - 2) / k <= m;
    CHECK(testing::value_at(v, "baseline_specular.WG.y", during(c)) == (start ? "1" : "0"));
    CHECK(testing::value_at(v, "baseline_specular.WO.y", during(c)) == (write ? "1" : "0"));
    // COSN is busy from the clock after each start to its last pass.
    const bool busy = c > 2 && c <= 2 + m * static_cast<int>(k) && (c - 2) % k != 0;
    CHECK(testing::value_at(v, "baseline_specular.COSN.SEQ.busy", during(c)) == (busy ? "1" : "0"));
  }
}
