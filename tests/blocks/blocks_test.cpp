// Every primitive of blocks/: a truth table against arithmetic written here
// (exhaustive where the widths allow), and for the sequential ones a timing
// test that the output changes at the clock edge and not before.
#include "blocks/numerics/splitmix.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "hwsim/core/clock.hpp"
#include "tests/support/counting_top.hpp"
#include "tests/support/exact.hpp"
#include "tests/support/testbench.hpp"

#include <doctest/doctest.h>

#include <string>
#include <tuple>
#include <utility>
#include <vector>

using namespace hwsim;
using namespace hwsim::blocks;

namespace {

using testing::drive;
using testing::Input;
using testing::raw;

// ---- reference arithmetic, independent of hwsim/fixed/format.cpp ----

// Two's-complement value of the low `w` bits of x.
long long sext(unsigned long long x, int w) {
  x &= (1ull << w) - 1;
  return (x >> (w - 1)) & 1 ? static_cast<long long>(x) - (1ll << w) : static_cast<long long>(x);
}
// Keeps the low `w` bits of v and reads them back signed or unsigned.
long long wrap(long long v, int w, bool is_signed) {
  const long long m = 1ll << w;
  long long u = ((v % m) + m) % m;
  return is_signed && u >= m / 2 ? u - m : u;
}
long long clamp(long long v, long long lo, long long hi) { return v < lo ? lo : v > hi ? hi : v; }
using testing::floor_div;
using testing::round_half_even;
long long round_half_up(long long n, long long d) { return floor_div(2 * n + d, 2 * d); } // ⌊n/d + 1/2⌋

// Expects `value()` to keep `before` up to the picosecond before the next
// rising edge and to read `after` once the edge has settled.
template <class F> void check_edge(Simulator& sim, Clock& gen, F value, long long before, long long after) {
  const std::uint64_t edge = gen.next_rise();
  sim.run_until(edge - 1);
  CHECK(value() == before);
  gen.step();
  REQUIRE(sim.now() == edge);
  CHECK(value() == after);
}

} // namespace

// ---- Register -----------------------------------------------------------

namespace {
struct RegisterBench : testing::ClockedTop {
  Input d{*this, "d", Format::u(8, 0)};
  Input en{*this, "en", Format::bit()};
  Input clr{*this, "clr", Format::bit()};
  Register rg{*this, "RG", Format::u(8, 0)};
  explicit RegisterBench(Simulator& s) : ClockedTop(s) {
    rg.clk(clk);
    rg.d(d);
    rg.en(en);
    rg.clr(clr);
  }
};
} // namespace

TEST_CASE("a register loads when enabled, holds when not, and clear wins over enable") {
  Simulator sim;
  RegisterBench t(sim);
  sim.elaborate();
  struct Row {
    int clr, en;
    unsigned d, q_after; // q before each row is 0x3C
  };
  const Row table[] = {
      {0, 0, 0xA5, 0x3C}, // hold
      {0, 1, 0xA5, 0xA5}, // load
      {1, 0, 0xA5, 0x00}, // clear
      {1, 1, 0xA5, 0x00}, // clear wins
  };
  for (const Row& r : table) {
    CAPTURE(r.clr);
    CAPTURE(r.en);
    drive(sim, t.clr, 0);
    drive(sim, t.en, 1);
    drive(sim, t.d, 0x3C);
    t.gen.step();
    REQUIRE(t.rg.q.read() == 0x3C);
    drive(sim, t.clr, r.clr);
    drive(sim, t.en, r.en);
    drive(sim, t.d, r.d);
    t.gen.step();
    CHECK(t.rg.q.read() == r.q_after);
  }
}

TEST_CASE("a register's output changes at the rising edge, not before") {
  Simulator sim;
  RegisterBench t(sim);
  sim.elaborate();
  drive(sim, t.en, 1);
  drive(sim, t.d, 200);
  check_edge(
      sim, t.gen, [&] { return raw(t.rg.q); }, 0, 200);
  drive(sim, t.d, 17);
  check_edge(
      sim, t.gen, [&] { return raw(t.rg.q); }, 200, 17);
  drive(sim, t.clr, 1);
  check_edge(
      sim, t.gen, [&] { return raw(t.rg.q); }, 17, 0);
}

// ---- Adder --------------------------------------------------------------

namespace {
struct AdderBench : Module {
  Input a, b;
  Input cin{*this, "cin", Format::bit()};
  Input sub{*this, "sub", Format::bit()};
  Adder sm;
  AdderBench(Simulator& s, Format fa, Format fb, Format fs, Overflow o)
      : Module(s, "top"), a(*this, "a", fa), b(*this, "b", fb), sm(*this, "Sm", fa, fb, fs, o) {
    sm.a(a);
    sm.b(b);
    sm.cin(cin);
    sm.sub(sub);
  }
  // Drives the four inputs (raw words) and lets the adder settle.
  void apply(Simulator& sim, long long va, long long vb, long long vsub, long long vcin) {
    drive(sim, a, va);
    drive(sim, b, vb);
    drive(sim, sub, vsub);
    drive(sim, cin, vcin);
  }
};
} // namespace

TEST_CASE("a 4-bit adder adds, subtracts with sub = cin = 1, and wraps, exhaustively") {
  Simulator sim;
  AdderBench t(sim, Format::s(4, 0), Format::s(4, 0), Format::s(4, 0), Overflow::wrap);
  sim.elaborate();
  for (unsigned a = 0; a < 16; ++a)
    for (unsigned b = 0; b < 16; ++b)
      for (int sub = 0; sub <= 1; ++sub)
        for (int cin = 0; cin <= 1; ++cin) {
          t.apply(sim, a, b, sub, cin);
          // a + (sub ? ¬b : b) + cin, and ¬b = −b − 1 in two's complement.
          const long long exact = sext(a, 4) + (sub ? -sext(b, 4) - 1 : sext(b, 4)) + cin;
          // Carry out of bit 3 of the unsigned 4-bit sum (¬b = 15 − b).
          const unsigned usum = a + (sub ? 15 - b : b) + cin;
          const long long sum = wrap(exact, 4, true);
          if (raw(t.sm.sum) != sum || t.sm.co.read() != (usum >= 16) || t.sm.sign.read() != (sum < 0)) {
            CAPTURE(a);
            CAPTURE(b);
            CAPTURE(sub);
            CAPTURE(cin);
            CHECK(raw(t.sm.sum) == sum);
            CHECK(t.sm.co.read() == (usum >= 16));
            CHECK(t.sm.sign.read() == (sum < 0));
          }
        }
  // Spot checks by hand: 5 − 3 = 2 with carry (no borrow); 3 − 5 = −2, borrow.
  drive(sim, t.sub, 1);
  drive(sim, t.cin, 1);
  drive(sim, t.a, 5);
  drive(sim, t.b, 3);
  CHECK(raw(t.sm.sum) == 2);
  CHECK(t.sm.co.read() == 1);
  drive(sim, t.a, 3);
  drive(sim, t.b, 5);
  CHECK(raw(t.sm.sum) == -2);
  CHECK(t.sm.co.read() == 0);
  CHECK(t.sm.sign.read() == 1);
  // 7 + 1 wraps to −8.
  drive(sim, t.sub, 0);
  drive(sim, t.cin, 0);
  drive(sim, t.a, 7);
  drive(sim, t.b, 1);
  CHECK(raw(t.sm.sum) == -8);
}

TEST_CASE("a saturating 4-bit adder clamps to the format's range, signed and unsigned, exhaustively") {
  for (bool is_signed : {true, false}) {
    CAPTURE(is_signed);
    Simulator sim;
    const Format f{4, 0, is_signed};
    AdderBench t(sim, f, f, f, Overflow::saturate);
    sim.elaborate();
    const long long lo = is_signed ? -8 : 0, hi = is_signed ? 7 : 15;
    int bad = 0;
    for (unsigned a = 0; a < 16; ++a)
      for (unsigned b = 0; b < 16; ++b)
        for (int sub = 0; sub <= 1; ++sub)
          for (int cin = 0; cin <= 1; ++cin) {
            t.apply(sim, a, b, sub, cin);
            const long long va = is_signed ? sext(a, 4) : a, vb = is_signed ? sext(b, 4) : b;
            const long long sum = clamp(va + (sub ? -vb - 1 : vb) + cin, lo, hi);
            const unsigned usum = a + (sub ? 15 - b : b) + cin;
            const bool sign = (static_cast<unsigned long long>(sum) >> 3) & 1;
            if (raw(t.sm.sum) != sum || t.sm.co.read() != (usum >= 16) || t.sm.sign.read() != sign) ++bad;
          }
    CHECK(bad == 0);
    // By hand: signed 6 + 5 → 7, −7 − 4 → −8; unsigned 9 + 9 → 15, 3 − 5 → 0.
    drive(sim, t.sub, 0);
    drive(sim, t.cin, 0);
    drive(sim, t.a, is_signed ? 6 : 9);
    drive(sim, t.b, is_signed ? 5 : 9);
    CHECK(raw(t.sm.sum) == hi);
    drive(sim, t.sub, 1);
    drive(sim, t.cin, 1);
    drive(sim, t.a, is_signed ? -7 : 3);
    drive(sim, t.b, is_signed ? 4 : 5);
    CHECK(raw(t.sm.sum) == lo);
  }
}

TEST_CASE("an adder sign-extends a signed narrow input and zero-extends an unsigned one, exhaustively") {
  // One s2.1 operand (−2 … 1.5) and one u2.1 (0 … 3.5) into an s4.1 sum,
  // each way round; nothing overflows.
  for (bool a_signed : {true, false}) {
    CAPTURE(a_signed);
    Simulator sim;
    const Format fs{3, 1, true}, fu{3, 1, false};
    AdderBench t(sim, a_signed ? fs : fu, a_signed ? fu : fs, Format::s(5, 1), Overflow::wrap);
    sim.elaborate();
    int bad = 0;
    for (unsigned a = 0; a < 8; ++a)
      for (unsigned b = 0; b < 8; ++b)
        for (int sub = 0; sub <= 1; ++sub) {
          drive(sim, t.a, a);
          drive(sim, t.b, b);
          drive(sim, t.sub, sub);
          drive(sim, t.cin, sub);
          const long long va = a_signed ? sext(a, 3) : a, vb = a_signed ? b : sext(b, 3);
          const long long expect = sub ? va - vb : va + vb;
          // Carry out of the 5-bit sum of the extended words (¬b = 31 − b).
          const long long ea = wrap(va, 5, false), eb = wrap(vb, 5, false);
          const long long usum = ea + (sub ? 31 - eb : eb) + sub;
          if (raw(t.sm.sum) != expect || t.sm.co.read() != (usum >= 32)) ++bad;
        }
    CHECK(bad == 0);
    // By hand, bits 100 and 111: −2 + 3.5 = 1.5 and −2 − 3.5 = −5.5 with a
    // signed; 2 + (−0.5) = 1.5 and 2 − (−0.5) = 2.5 with b signed.
    drive(sim, t.sub, 0);
    drive(sim, t.cin, 0);
    drive(sim, t.a, 0b100);
    drive(sim, t.b, 0b111);
    CHECK(t.sm.sum.to_double() == 1.5);
    drive(sim, t.sub, 1);
    drive(sim, t.cin, 1);
    CHECK(t.sm.sum.to_double() == (a_signed ? -5.5 : 2.5));
  }
}

TEST_CASE("an adder rejects inputs with another binary point or wider than the sum, and Overflow::error") {
  Simulator sim;
  struct Top : Module {
    explicit Top(Simulator& s) : Module(s, "top") {}
  } t(sim);
  CHECK_THROWS_AS(Adder(t, "A1", Format::s(8, 3), Format::s(8, 4), Format::s(8, 4)), std::invalid_argument);
  CHECK_THROWS_AS(Adder(t, "A2", Format::s(9, 4), Format::s(8, 4), Format::s(8, 4)), std::invalid_argument);
  CHECK_THROWS_AS(Adder(t, "A3", Format::s(8, 4), Overflow::error), std::invalid_argument);
}

// ---- AccumulatingAdder --------------------------------------------------

namespace {
struct AccBench : testing::ClockedTop {
  Input d, ld;
  Input load{*this, "load", Format::bit()};
  Input clr{*this, "clr", Format::bit()};
  Input en{*this, "en", Format::bit()};
  Input sub{*this, "sub", Format::bit()};
  AccumulatingAdder psm;
  AccBench(Simulator& s, Format f, Format fd, Format fl, Overflow o = Overflow::wrap)
      : ClockedTop(s), d(*this, "d", fd), ld(*this, "ld", fl), psm(*this, "PSm", f, fd, fl, o) {
    psm.clk(clk);
    psm.d(d);
    psm.ld(ld);
    psm.load(load);
    psm.clr(clr);
    psm.en(en);
    psm.sub(sub);
  }
  // One clock with these controls.
  void clock(Simulator& sim, int c, int l, int e, int s) {
    drive(sim, clr, c);
    drive(sim, load, l);
    drive(sim, en, e);
    drive(sim, sub, s);
    gen.step();
  }
  // Loads `from` at a clock, then leaves it subtracting `step` at every clock.
  void count_down(Simulator& sim, long long from, long long step) {
    drive(sim, ld, from);
    drive(sim, d, step);
    clock(sim, 0, 1, 0, 0);
    drive(sim, load, 0);
    drive(sim, en, 1);
    drive(sim, sub, 1);
  }
};
} // namespace

TEST_CASE("an accumulator: clear wins over load, load over enable, and no control holds") {
  Simulator sim;
  AccBench t(sim, Format::s(8, 4), Format::s(6, 4), Format::s(8, 4));
  sim.elaborate();
  drive(sim, t.ld, 40); // 2.5
  drive(sim, t.d, 3);   // 0.1875
  struct Row {
    int clr, load, en;
    long long q; // q before each row is 40
  };
  const Row table[] = {
      {0, 0, 0, 40}, // hold
      {0, 0, 1, 43}, // add
      {0, 1, 0, 40}, // load
      {0, 1, 1, 40}, // load wins over en
      {1, 0, 0, 0},  // clear
      {1, 1, 1, 0},  // clear wins over everything
  };
  for (const Row& r : table) {
    CAPTURE(r.clr);
    CAPTURE(r.load);
    CAPTURE(r.en);
    t.clock(sim, 0, 1, 0, 0);
    REQUIRE(raw(t.psm.q) == 40);
    t.clock(sim, r.clr, r.load, r.en, 0);
    CHECK(raw(t.psm.q) == r.q);
    CHECK(t.psm.sign.read() == (r.q < 0));
  }
  // After a load the carry out is 0, whatever came before.
  drive(sim, t.ld, -1);
  t.clock(sim, 0, 1, 0, 0);
  drive(sim, t.d, 1);
  t.clock(sim, 0, 0, 1, 0); // −1/16 + 1/16: 0xFF + 0x01 carries out
  REQUIRE(t.psm.co.read() == 1);
  t.clock(sim, 0, 1, 0, 0);
  CHECK(t.psm.co.read() == 0);
}

TEST_CASE("an accumulator adds or subtracts a sign-extended addend with the hardware's carry, exhaustively") {
  Simulator sim;
  AccBench t(sim, Format::s(8, 4), Format::s(6, 4), Format::s(8, 4));
  sim.elaborate();
  int bad = 0;
  for (unsigned q0 = 0; q0 < 256; ++q0)
    for (unsigned d = 0; d < 64; ++d)
      for (int s = 0; s <= 1; ++s) {
        drive(sim, t.ld, q0);
        t.clock(sim, 0, 1, 0, 0);
        drive(sim, t.d, d);
        t.clock(sim, 0, 0, 1, s);
        const long long vq = sext(q0, 8), vd = sext(d, 6);
        const long long q = wrap(s ? vq - vd : vq + vd, 8, true);
        const unsigned e = static_cast<unsigned>(wrap(vd, 8, false)); // d extended to 8 bits
        // Adding: carry when the unsigned sum passes 255. Subtracting (¬d plus
        // P = 1): carry exactly when there is no borrow, q0 ≥ e unsigned.
        const bool co = s ? q0 >= e : q0 + e >= 256;
        if (raw(t.psm.q) != q || t.psm.co.read() != co || t.psm.sign.read() != (q < 0)) ++bad;
      }
  CHECK(bad == 0);
}

TEST_CASE("counting ψ down by Δφ in subtract mode stops when the sign flips") {
  Simulator sim;
  AccBench t(sim, Format::s(8, 4), Format::s(8, 4), Format::s(8, 4));
  sim.elaborate();
  // ψ = 2.75 (raw 44), Δφ = 0.5 (raw 8): 44 − 8k < 0 first for k = 44/8 + 1 = 6.
  t.count_down(sim, 44, 8);
  const std::uint64_t k = t.gen.run_until([&] { return t.psm.sign.bit(); }, 100);
  CHECK(k == 44 / 8 + 1);
  CHECK(raw(t.psm.q) == 44 - 8 * 6); // −0.25
  CHECK(t.psm.q.to_double() == -0.25);
}

TEST_CASE("an unsigned accumulator's carry out drops on the subtraction that borrows") {
  Simulator sim;
  AccBench t(sim, Format::u(8, 0), Format::u(8, 0), Format::u(8, 0));
  sim.elaborate();
  // 20 − 7 = 13, 13 − 7 = 6 keep the carry; 6 − 7 borrows and wraps to 255.
  t.count_down(sim, 20, 7);
  t.gen.step();
  CHECK(raw(t.psm.q) == 13);
  CHECK(t.psm.co.read() == 1);
  const std::uint64_t k = 1 + t.gen.run_until([&] { return !t.psm.co.bit(); }, 100);
  CHECK(k == 20 / 7 + 1);
  CHECK(raw(t.psm.q) == 255);
  // Adding past 255 sets it: 255 + 7 = 262 → 6, carry 1.
  drive(sim, t.sub, 0);
  t.gen.step();
  CHECK(raw(t.psm.q) == 6);
  CHECK(t.psm.co.read() == 1);
}

TEST_CASE("a saturating accumulator clamps at both ends of its range") {
  Simulator sim;
  AccBench t(sim, Format::s(8, 0), Format::s(8, 0), Format::s(8, 0), Overflow::saturate);
  sim.elaborate();
  drive(sim, t.d, 100);
  t.clock(sim, 0, 0, 1, 0);
  CHECK(raw(t.psm.q) == 100);
  t.clock(sim, 0, 0, 1, 0);
  CHECK(raw(t.psm.q) == 127); // 200 clamped
  t.clock(sim, 0, 0, 1, 1);
  CHECK(raw(t.psm.q) == 27);
  t.clock(sim, 0, 0, 1, 1);
  CHECK(raw(t.psm.q) == -73);
  t.clock(sim, 0, 0, 1, 1);
  CHECK(raw(t.psm.q) == -128); // −173 clamped
  CHECK(t.psm.sign.read() == 1);
}

TEST_CASE("an accumulator's output changes at the rising edge, not before") {
  Simulator sim;
  AccBench t(sim, Format::s(8, 4), Format::s(6, 4), Format::s(8, 4));
  sim.elaborate();
  drive(sim, t.d, 5);
  drive(sim, t.en, 1);
  check_edge(
      sim, t.gen, [&] { return raw(t.psm.q); }, 0, 5);
  check_edge(
      sim, t.gen, [&] { return raw(t.psm.q); }, 5, 10);
  drive(sim, t.sub, 1);
  drive(sim, t.d, 15);
  check_edge(
      sim, t.gen, [&] { return raw(t.psm.q); }, 10, -5);
  check_edge(
      sim, t.gen, [&] { return raw(t.psm.q); }, -5, -20);
}

// ---- Multiplier ---------------------------------------------------------

namespace {
// Four multipliers s4.1 × s4.1 → s6.0 on the same operands: three
// quantisations saturating, and truncation wrapping.
struct MulBench : Module {
  Constant zero{*this, "ZERO", Format::bit(), 0};
  Input a{*this, "a", Format::s(5, 1)};
  Input b{*this, "b", Format::s(5, 1)};
  Multiplier trn{*this, "MULT", Format::s(5, 1), Format::s(5, 1), Format::s(6, 0), Quant::truncate};
  Multiplier rhu{*this, "MULU", Format::s(5, 1), Format::s(5, 1), Format::s(6, 0), Quant::round_half_up};
  Multiplier rhe{*this, "MULE", Format::s(5, 1), Format::s(5, 1), Format::s(6, 0), Quant::round_half_even};
  Multiplier wrp{*this, "MULW", Format::s(5, 1), Format::s(5, 1), Format::s(6, 0), Quant::truncate, Overflow::wrap};
  explicit MulBench(Simulator& s) : Module(s, "top") {
    for (Multiplier* m : {&trn, &rhu, &rhe, &wrp}) {
      m->clk(zero.y);
      m->a(a);
      m->b(b);
    }
  }
};
} // namespace

TEST_CASE("a multiplier requantises the exact product by truncation or rounding at ties, exhaustively") {
  Simulator sim;
  MulBench t(sim);
  sim.elaborate();
  int bad = 0;
  for (unsigned a = 0; a < 32; ++a)
    for (unsigned b = 0; b < 32; ++b) {
      drive(sim, t.a, a);
      drive(sim, t.b, b);
      // The product has 2 fraction bits: value = P/4.
      const long long P = sext(a, 5) * sext(b, 5);
      if (raw(t.trn.p) != clamp(floor_div(P, 4), -32, 31)) ++bad;
      if (raw(t.rhu.p) != clamp(round_half_up(P, 4), -32, 31)) ++bad;
      if (raw(t.rhe.p) != clamp(round_half_even(P, 4), -32, 31)) ++bad;
      if (raw(t.wrp.p) != wrap(floor_div(P, 4), 6, true)) ++bad;
    }
  CHECK(bad == 0);

  // By hand, each product as a × 1 or a × 0.5 (raw a/2 and b/2):
  struct Row {
    int a2, b2;              // operands ×2
    long long trn, rhu, rhe; // results
  };
  const Row table[] = {
      {5, 2, 2, 3, 2},          //  2.5  → 2 | 3 |  2 (tie to even)
      {7, 2, 3, 4, 4},          //  3.5  → 3 | 4 |  4
      {-5, 2, -3, -2, -2},      // −2.5  → −3 | −2 | −2
      {-3, 2, -2, -1, -2},      // −1.5  → −2 | −1 | −2
      {3, 1, 0, 1, 1},          //  0.75 → 0 | 1 | 1
      {-1, 1, -1, 0, 0},        // −0.25 → −1 | 0 | 0
      {-16, -16, 31, 31, 31},   // (−8)·(−8) = 64 saturates
      {-16, 15, -32, -32, -32}, // (−8)·7.5 = −60 saturates
  };
  for (const Row& r : table) {
    CAPTURE(r.a2);
    CAPTURE(r.b2);
    drive(sim, t.a, r.a2);
    drive(sim, t.b, r.b2);
    CHECK(raw(t.trn.p) == r.trn);
    CHECK(raw(t.rhu.p) == r.rhu);
    CHECK(raw(t.rhe.p) == r.rhe);
  }
  // Wrapping instead: 64 → 0; 5 · 7.5 = 37.5 → 37 → 37 − 64 = −27;
  // −8 · 5 = −40 → −40 + 64 = 24.
  drive(sim, t.a, -16);
  drive(sim, t.b, -16);
  CHECK(raw(t.wrp.p) == 0);
  drive(sim, t.a, 10);
  drive(sim, t.b, 15);
  CHECK(raw(t.wrp.p) == -27);
  CHECK(raw(t.trn.p) == 31);
  drive(sim, t.a, -16);
  drive(sim, t.b, 10);
  CHECK(raw(t.wrp.p) == 24);
  CHECK(raw(t.trn.p) == -32);
}

namespace {
struct PipeBench : testing::ClockedTop {
  Input a{*this, "a", Format::u(8, 0)};
  Input b{*this, "b", Format::u(8, 0)};
  Multiplier mul1{
      *this, "MUL1", Format::u(8, 0), Format::u(8, 0), Format::u(16, 0), Quant::truncate, Overflow::saturate, 1};
  Multiplier mul2{
      *this, "MUL2", Format::u(8, 0), Format::u(8, 0), Format::u(16, 0), Quant::truncate, Overflow::saturate, 2};
  explicit PipeBench(Simulator& s) : ClockedTop(s) {
    for (Multiplier* m : {&mul1, &mul2}) {
      m->clk(clk);
      m->a(a);
      m->b(b);
    }
  }
};
} // namespace

TEST_CASE("a pipelined multiplier gives the product 1 or 2 clocks later, changing only at edges") {
  Simulator sim;
  PipeBench t(sim);
  sim.elaborate();
  CHECK(t.mul1.latency() == 1);
  CHECK(t.mul2.latency() == 2);
  const long long a[] = {3, 10, 255, 7};
  const long long b[] = {5, 20, 255, 0};
  long long p1_before = 0, p2_before = 0;
  for (int k = 0; k < 4; ++k) {
    CAPTURE(k);
    drive(sim, t.a, a[k]);
    drive(sim, t.b, b[k]);
    // Operands sampled at edge k appear after edge k (latency 1) or k+1 (latency 2).
    const long long p1 = a[k] * b[k];
    const long long p2 = k >= 1 ? a[k - 1] * b[k - 1] : 0;
    const std::uint64_t edge = t.gen.next_rise();
    sim.run_until(edge - 1);
    CHECK(raw(t.mul1.p) == p1_before);
    CHECK(raw(t.mul2.p) == p2_before);
    t.gen.step();
    CHECK(raw(t.mul1.p) == p1);
    CHECK(raw(t.mul2.p) == p2);
    p1_before = p1;
    p2_before = p2;
  }
}

TEST_CASE("a multiplier rejects Overflow::error and operands wider than 120 bits together") {
  Simulator sim;
  struct Top : Module {
    explicit Top(Simulator& s) : Module(s, "top") {}
  } t(sim);
  CHECK_THROWS_AS(
      Multiplier(t, "M1", Format::s(8, 4), Format::s(8, 4), Format::s(8, 4), Quant::truncate, Overflow::error),
      std::invalid_argument);
  CHECK_THROWS_AS(Multiplier(t, "M2", Format::s(61, 0), Format::s(60, 0), Format::s(64, 0)), std::invalid_argument);
}

// ---- Multiplexer --------------------------------------------------------

namespace {
struct MuxBench : Module {
  Input in0{*this, "in0", Format::s(6, 2)};
  Input in1{*this, "in1", Format::s(6, 2)};
  Input in2{*this, "in2", Format::s(6, 2)};
  Input sel{*this, "sel", Format::u(2, 0)};
  Multiplexer mx{*this, "Mx", Format::s(6, 2), 3};
  explicit MuxBench(Simulator& s) : Module(s, "top") {
    mx.in(0)(in0);
    mx.in(1)(in1);
    mx.in(2)(in2);
    mx.sel(sel);
  }
};
} // namespace

TEST_CASE("a multiplexer passes every channel and outputs 0 for a select with no channel") {
  Simulator sim;
  MuxBench t(sim);
  sim.elaborate();
  CHECK(t.mx.channels() == 3);
  CHECK(t.mx.sel.format() == Format::u(2, 0));
  drive(sim, t.in0, -7);
  drive(sim, t.in1, 13);
  drive(sim, t.in2, 31);
  const long long expect[] = {-7, 13, 31, 0};
  for (int s = 0; s < 4; ++s) {
    CAPTURE(s);
    drive(sim, t.sel, s);
    CHECK(raw(t.mx.y) == expect[s]);
  }
  // The output follows the selected channel only.
  drive(sim, t.sel, 1);
  drive(sim, t.in1, -32);
  CHECK(raw(t.mx.y) == -32);
  drive(sim, t.in0, 5);
  CHECK(raw(t.mx.y) == -32);
}

TEST_CASE("a multiplexer's select is as wide as its channel count needs") {
  CHECK(Multiplexer::select_width(2) == 1);
  CHECK(Multiplexer::select_width(3) == 2);
  CHECK(Multiplexer::select_width(4) == 2);
  CHECK(Multiplexer::select_width(5) == 3);
  CHECK(Multiplexer::select_width(8) == 3);
  CHECK(Multiplexer::select_width(9) == 4);
  CHECK_THROWS_AS(Multiplexer::select_width(1), std::invalid_argument);
}

// ---- Comparator ---------------------------------------------------------

TEST_CASE("a 4-bit comparator orders words signed and unsigned, exhaustively") {
  for (bool is_signed : {true, false}) {
    CAPTURE(is_signed);
    Simulator sim;
    struct Top : Module {
      Input a, b;
      Comparator cmp;
      Top(Simulator& s, Format f) : Module(s, "top"), a(*this, "a", f), b(*this, "b", f), cmp(*this, "Cmp", f) {
        cmp.a(a);
        cmp.b(b);
      }
    } t(sim, Format{4, 0, is_signed});
    sim.elaborate();
    int bad = 0;
    for (unsigned a = 0; a < 16; ++a)
      for (unsigned b = 0; b < 16; ++b) {
        drive(sim, t.a, a);
        drive(sim, t.b, b);
        const long long x = is_signed ? sext(a, 4) : a, y = is_signed ? sext(b, 4) : b;
        if (t.cmp.lt.read() != (x < y) || t.cmp.eq.read() != (x == y) || t.cmp.gt.read() != (x > y)) ++bad;
      }
    CHECK(bad == 0);
    // By hand: 0b1000 against 0b0111 is −8 < 7 signed but 8 > 7 unsigned.
    drive(sim, t.a, 0b1000);
    drive(sim, t.b, 0b0111);
    CHECK(t.cmp.lt.read() == is_signed);
    CHECK(t.cmp.gt.read() == !is_signed);
    CHECK(t.cmp.eq.read() == 0);
  }
}

// ---- Counter ------------------------------------------------------------

namespace {
struct CounterBench : testing::ClockedTop {
  Input ld{*this, "ld", Format::u(3, 0)};
  Input load{*this, "load", Format::bit()};
  Input clr{*this, "clr", Format::bit()};
  Input en{*this, "en", Format::bit()};
  Input up{*this, "up", Format::bit(), 1};
  Counter ct{*this, "CT", 3};
  explicit CounterBench(Simulator& s) : ClockedTop(s) {
    ct.clk(clk);
    ct.ld(ld);
    ct.load(load);
    ct.clr(clr);
    ct.en(en);
    ct.up(up);
  }
  void clock(Simulator& sim, int c, int l, int e) {
    drive(sim, clr, c);
    drive(sim, load, l);
    drive(sim, en, e);
    gen.step();
  }
};
} // namespace

TEST_CASE("a counter: clear wins over load, load over enable, and no enable holds") {
  Simulator sim;
  CounterBench t(sim);
  sim.elaborate();
  drive(sim, t.ld, 5);
  struct Row {
    int clr, load, en;
    unsigned q; // q before each row is 5, counting up
  };
  const Row table[] = {{0, 0, 0, 5}, {0, 0, 1, 6}, {0, 1, 0, 5}, {0, 1, 1, 5}, {1, 0, 0, 0}, {1, 1, 1, 0}};
  for (const Row& r : table) {
    CAPTURE(r.clr);
    CAPTURE(r.load);
    CAPTURE(r.en);
    t.clock(sim, 0, 1, 0);
    REQUIRE(t.ct.q.read() == 5);
    t.clock(sim, r.clr, r.load, r.en);
    CHECK(t.ct.q.read() == r.q);
  }
}

TEST_CASE("a 3-bit counter wraps up 7 → 0 and down 0 → 7, with tc at all ones up and at zero down") {
  Simulator sim;
  CounterBench t(sim);
  sim.elaborate();
  CHECK(t.ct.tc.read() == 0); // q = 0 counting up
  drive(sim, t.en, 1);
  for (unsigned k = 1; k <= 9; ++k) {
    t.gen.step();
    CHECK(t.ct.q.read() == k % 8);
    CHECK(t.ct.tc.read() == (k % 8 == 7));
  }
  // q = 1. tc follows `up` without a clock: at 1 it is 0 either way; at 0
  // it is 1 only counting down.
  drive(sim, t.up, 0);
  CHECK(t.ct.tc.read() == 0);
  t.gen.step();
  CHECK(t.ct.q.read() == 0);
  CHECK(t.ct.tc.read() == 1);
  drive(sim, t.up, 1);
  CHECK(t.ct.tc.read() == 0);
  drive(sim, t.up, 0);
  t.gen.step();
  CHECK(t.ct.q.read() == 7);
  CHECK(t.ct.tc.read() == 0);
}

TEST_CASE("a counter loaded with L and counting down raises Kin exactly L + 1 edges after the load") {
  for (unsigned L : {1u, 5u, 7u}) {
    CAPTURE(L);
    Simulator sim;
    CounterBench t(sim);
    sim.elaborate();
    drive(sim, t.up, 0);
    drive(sim, t.ld, L);
    t.clock(sim, 0, 1, 0); // edge 1: q = L, Kin = 0
    CHECK(t.ct.q.read() == L);
    CHECK(t.ct.tc.read() == 0);
    drive(sim, t.load, 0);
    drive(sim, t.en, 1);
    // q = L − (k − 1) after edge k: zero first at edge L + 1.
    const std::uint64_t more = t.gen.run_until([&] { return t.ct.tc.bit(); }, 100);
    CHECK(1 + more == L + 1);
    CHECK(t.gen.cycles() == L + 1);
    CHECK(t.ct.q.read() == 0);
  }
}

TEST_CASE("a counter's output changes at the rising edge, not before") {
  Simulator sim;
  CounterBench t(sim);
  sim.elaborate();
  drive(sim, t.en, 1);
  check_edge(
      sim, t.gen, [&] { return raw(t.ct.q); }, 0, 1);
  check_edge(
      sim, t.gen, [&] { return raw(t.ct.q); }, 1, 2);
  drive(sim, t.ld, 6);
  drive(sim, t.load, 1);
  check_edge(
      sim, t.gen, [&] { return raw(t.ct.q); }, 2, 6);
}

// ---- Prom ---------------------------------------------------------------

TEST_CASE("tabulating x² into a PROM quantises each word by the chosen rule") {
  // Address u0.3: x = i/8. Data u0.3: x² · 8 = i²/8 → 0, .125, .5, 1.125, 2,
  // 3.125, 4.5, 6.125 before rounding.
  const Format fa = Format::u(3, 3), fd = Format::u(3, 3);
  const auto sq = [](double x) { return x * x; };
  CHECK(Prom::tabulate(fa, fd, sq, Quant::truncate) == std::vector<std::uint64_t>{0, 0, 0, 1, 2, 3, 4, 6});
  CHECK(Prom::tabulate(fa, fd, sq, Quant::round_half_up) == std::vector<std::uint64_t>{0, 0, 1, 1, 2, 3, 5, 6});
  CHECK(Prom::tabulate(fa, fd, sq, Quant::round_half_even) == std::vector<std::uint64_t>{0, 0, 0, 1, 2, 3, 4, 6});
  // 2x · 8 = 2i saturates at 7; −x saturates at 0; a short table.
  CHECK(Prom::tabulate(fa, fd, [](double x) { return 2 * x; }) == std::vector<std::uint64_t>{0, 2, 4, 6, 7, 7, 7, 7});
  CHECK(Prom::tabulate(fa, fd, [](double x) { return -x; }) == std::vector<std::uint64_t>(8, 0));
  CHECK(Prom::tabulate(fa, fd, sq, Quant::truncate, 5).size() == 5);
}

namespace {
struct PromBench : Module {
  Input addr{*this, "addr", Format::u(3, 0)};
  Prom zero_past;
  Prom last_past;
  PromBench(Simulator& s, const std::vector<std::uint64_t>& words)
      : Module(s, "top"), zero_past(*this, "PROM0", Format::u(3, 0), Format::u(3, 3), words, PastEnd::zero),
        last_past(*this, "PROM1", Format::u(3, 0), Format::u(3, 3), words, PastEnd::last_word) {
    zero_past.addr(addr);
    last_past.addr(addr);
  }
};
} // namespace

TEST_CASE("a PROM reads its words, and past its end reads zero or the last word") {
  Simulator sim;
  const std::vector<std::uint64_t> words = {3, 1, 4, 1, 0xFD}; // 0xFD masks to 5 in 3 bits
  PromBench t(sim, words);
  sim.elaborate();
  CHECK(t.zero_past.words() == std::vector<std::uint64_t>{3, 1, 4, 1, 5});
  CHECK(t.zero_past.bits() == 5 * 3);
  const unsigned in_table[] = {3, 1, 4, 1, 5};
  for (unsigned a = 0; a < 8; ++a) {
    CAPTURE(a);
    drive(sim, t.addr, a);
    CHECK(t.zero_past.data.read() == (a < 5 ? in_table[a] : 0u));
    CHECK(t.last_past.data.read() == (a < 5 ? in_table[a] : 5u));
  }
}

TEST_CASE("a PROM rejects a signed address, no words, and more words than the address reaches") {
  Simulator sim;
  struct Top : Module {
    explicit Top(Simulator& s) : Module(s, "top") {}
  } t(sim);
  CHECK_THROWS_AS(Prom(t, "P1", Format::s(3, 0), Format::u(4, 0), {1, 2}), std::invalid_argument);
  CHECK_THROWS_AS(Prom(t, "P2", Format::u(3, 0), Format::u(4, 0), {}), std::invalid_argument);
  CHECK_THROWS_AS(Prom(t, "P3", Format::u(3, 0), Format::u(4, 0), std::vector<std::uint64_t>(9, 0)),
                  std::invalid_argument);
  CHECK_NOTHROW(Prom(t, "P4", Format::u(3, 0), Format::u(4, 0), std::vector<std::uint64_t>(8, 0)));
}

// ---- KeyBlock -----------------------------------------------------------

TEST_CASE("a key block passes its word when open and outputs zero when closed, exhaustively") {
  Simulator sim;
  struct Top : Module {
    Input d{*this, "d", Format::s(4, 2)};
    Input open{*this, "open", Format::bit()};
    KeyBlock bk{*this, "BK", Format::s(4, 2)};
    explicit Top(Simulator& s) : Module(s, "top") {
      bk.d(d);
      bk.open(open);
    }
  } t(sim);
  sim.elaborate();
  int bad = 0;
  for (unsigned d = 0; d < 16; ++d)
    for (int open = 0; open <= 1; ++open) {
      drive(sim, t.d, d);
      drive(sim, t.open, open);
      if (t.bk.y.read() != (open ? d : 0u)) ++bad;
    }
  CHECK(bad == 0);
  drive(sim, t.d, -3); // −0.75
  drive(sim, t.open, 1);
  CHECK(t.bk.y.to_double() == -0.75);
}

// ---- WiredShift ---------------------------------------------------------

TEST_CASE("a lossless wired shift keeps the bits and multiplies the value by 2^k, exhaustively") {
  Simulator sim;
  struct Top : Module {
    Input x{*this, "x", Format::s(8, 4)};
    WiredShift up{*this, "WS1", Format::s(8, 4), 2};    // ×4
    WiredShift down{*this, "WS2", Format::s(8, 4), -3}; // ÷8
    explicit Top(Simulator& s) : Module(s, "top") {
      up.x(x);
      down.x(x);
    }
  } t(sim);
  sim.elaborate();
  CHECK(t.up.y.format() == Format{8, 2, true});
  CHECK(t.down.y.format() == Format{8, 7, true});
  int bad = 0;
  for (unsigned x = 0; x < 256; ++x) {
    drive(sim, t.x, x);
    const double v = static_cast<double>(sext(x, 8)) / 16;
    if (t.up.y.read() != x || t.down.y.read() != x) ++bad;
    if (t.up.y.to_double() != v * 4 || t.down.y.to_double() != v / 8) ++bad;
  }
  CHECK(bad == 0);
}

TEST_CASE("a narrowing wired shift truncates toward −∞ and wraps, exhaustively") {
  Simulator sim;
  struct Top : Module {
    Input x{*this, "x", Format::s(8, 4)};
    Input u{*this, "u", Format::u(8, 0)};
    WiredShift ws{*this, "WS", Format::s(8, 4), 1, Format::s(6, 2)};  // 2x into s4.2
    WiredShift wu{*this, "WU", Format::u(8, 0), -2, Format::u(4, 0)}; // x/4 into u4.0
    explicit Top(Simulator& s) : Module(s, "top") {
      ws.x(x);
      wu.x(u);
    }
  } t(sim);
  sim.elaborate();
  int bad = 0;
  for (unsigned x = 0; x < 256; ++x) {
    drive(sim, t.x, x);
    drive(sim, t.u, x);
    // 2x = raw/8; in quarters: ⌊raw/2⌋, wrapped to 6 bits.
    if (raw(t.ws.y) != wrap(floor_div(sext(x, 8), 2), 6, true)) ++bad;
    if (raw(t.wu.y) != (x / 4) % 16) ++bad;
  }
  CHECK(bad == 0);
  // By hand: −1/16 → −1/8 → −0.25; 3.5 → 7; 5 → 10 wraps to 10 − 16 = −6.
  drive(sim, t.x, -1);
  CHECK(t.ws.y.to_double() == -0.25);
  drive(sim, t.x, 56);
  CHECK(t.ws.y.to_double() == 7.0);
  drive(sim, t.x, 80);
  CHECK(t.ws.y.to_double() == -6.0);
  drive(sim, t.u, 255);
  CHECK(t.wu.y.read() == 15);
}

// ---- Constant -----------------------------------------------------------

TEST_CASE("a constant holds its word, masked to its format, from elaboration on") {
  Simulator sim;
  struct Top : Module {
    Constant c{*this, "C", Format::s(8, 4), 24};   // 1.5
    Constant m{*this, "M", Format::u(4, 0), 0x1F}; // masks to 15
    explicit Top(Simulator& s) : Module(s, "top") {}
  } t(sim);
  CHECK(t.c.y.read() == 24); // already before elaboration: no change to trace
  sim.elaborate();
  CHECK(t.c.y.to_double() == 1.5);
  CHECK(t.m.y.read() == 15);
}

TEST_CASE("Constant::bits_for rounds half to even and rejects values that do not fit") {
  CHECK(Constant::bits_for(Format::s(8, 4), 1.5) == 24);
  CHECK(Constant::bits_for(Format::s(8, 4), -0.75) == 0xF4);
  CHECK(Constant::bits_for(Format::u(4, 0), 2.5) == 2);
  CHECK(Constant::bits_for(Format::u(4, 0), 3.5) == 4);
  CHECK(Constant::bits_for(Format::s(4, 0), -1.0) == 0xF);
  CHECK_THROWS_AS(Constant::bits_for(Format::u(4, 0), 16.0), std::out_of_range);
  CHECK_THROWS_AS(Constant::bits_for(Format::s(4, 0), -9.0), std::out_of_range);
}

// ---- Wide words: both arithmetic paths ----------------------------------
//
// The blocks compute in 64 bits where their words leave room (sums up to 62
// bits, products of up to 61 bits together) and in 128 bits beyond. Words at
// the boundary — 60 to 64 bits — exercise both, against exact 128-bit
// arithmetic written here.

namespace {
__extension__ typedef __int128 wide;
wide wpow2(int k) { return static_cast<wide>(1) << k; }
// Value of the low w bits of `bits`, signed or unsigned.
wide wvalue(std::uint64_t bits, int w, bool is_signed) {
  const wide u = w == 64 ? static_cast<wide>(bits) : static_cast<wide>(bits & ((1ull << w) - 1));
  return is_signed && u >= wpow2(w - 1) ? u - wpow2(w) : u;
}
std::uint64_t wbits(wide v, int w) { return static_cast<std::uint64_t>(v) & (w == 64 ? ~0ull : (1ull << w) - 1); }
wide wclamp(wide v, const Format& f) {
  const wide lo = f.is_signed ? -wpow2(f.width - 1) : 0, hi = f.is_signed ? wpow2(f.width - 1) - 1 : wpow2(f.width) - 1;
  return v < lo ? lo : v > hi ? hi : v;
}
wide wfloor_div(wide n, wide d) {
  wide q = n / d;
  if (n % d != 0 && n < 0) --q;
  return q;
}
// Random bits biased toward the words' extremes (all ones, the sign bit alone, 0).
std::uint64_t edgy(numerics::SplitMix64& s) {
  const std::uint64_t r = s.next();
  switch (r % 8) {
  case 0: return ~0ull;
  case 1: return 0;
  case 2: return 1ull << 63 >> (r >> 58);
  case 3: return (1ull << 63 >> (r >> 58)) - 1;
  default: return s.next();
  }
}
} // namespace

TEST_CASE("adders, comparators and multi-operand adders of 60–64 bits wrap, saturate and order exactly") {
  numerics::SplitMix64 rng(0xadd5);
  for (int w : {60, 61, 62, 63, 64})
    for (bool is_signed : {true, false}) {
      CAPTURE(w);
      CAPTURE(is_signed);
      const Format f{w, 3, is_signed};
      const Format fin{w - 2, 3, is_signed}; // three operands: w − 2 + 2 bits
      Simulator sim;
      struct Top : Module {
        Input a, b, c;
        Input cin{*this, "cin", Format::bit()};
        Input sub{*this, "sub", Format::bit()};
        Adder wrap, sat;
        Comparator cmp;
        MultiOperandAdder mw, ms;
        Top(Simulator& s, Format f, Format fin)
            : Module(s, "top"), a(*this, "a", f), b(*this, "b", f), c(*this, "c", fin),
              wrap(*this, "SmW", f, Overflow::wrap), sat(*this, "SmS", f, Overflow::saturate), cmp(*this, "CMP", f),
              mw(*this, "MSW", fin, 3, Format{fin.width, fin.frac, fin.is_signed}, Overflow::wrap),
              ms(*this, "MSS", fin, 3, Format{fin.width, fin.frac, fin.is_signed}, Overflow::saturate) {
          for (Adder* s : {&wrap, &sat}) {
            s->a(a);
            s->b(b);
            s->cin(cin);
            s->sub(sub);
          }
          cmp.a(a);
          cmp.b(b);
          for (MultiOperandAdder* m : {&mw, &ms})
            for (unsigned i = 0; i < 3; ++i) m->in(i)(c);
        }
      } t(sim, f, fin);
      sim.elaborate();
      int bad = 0;
      for (int n = 0; n < 4000; ++n) {
        const std::uint64_t ab = wbits(edgy(rng), w), bb = wbits(edgy(rng), w), cb = wbits(edgy(rng), w - 2);
        const int s = n & 1, ci = (n >> 1) & 1;
        t.a.write(ab);
        t.b.write(bb);
        t.c.write(cb);
        t.sub.write(s);
        t.cin.write(ci);
        sim.settle();
        const wide va = wvalue(ab, w, is_signed), vb = wvalue(bb, w, is_signed), vc = wvalue(cb, w - 2, is_signed);
        // The adder's carry: of the unsigned w-bit words, b inverted when subtracting.
        const wide ua = ab, ub = s ? static_cast<wide>(wbits(~bb, w)) : static_cast<wide>(bb);
        const wide usum = ua + ub + ci;
        const wide exact = va + (s ? -vb - 1 : vb) + ci;
        bad += t.wrap.sum.read() != wbits(usum, w);
        bad += t.wrap.co.read() != static_cast<std::uint64_t>((usum >> w) & 1);
        bad += t.wrap.sign.read() != ((wbits(usum, w) >> (w - 1)) & 1);
        bad += t.sat.sum.read() != wbits(wclamp(exact, f), w);
        bad += t.cmp.lt.read() != (va < vb) || t.cmp.eq.read() != (va == vb) || t.cmp.gt.read() != (va > vb);
        bad += t.mw.sum.read() != wbits(3 * vc, w - 2);
        bad += t.ms.sum.read() != wbits(wclamp(3 * vc, fin), w - 2);
      }
      CHECK(bad == 0);
    }
}

TEST_CASE("multipliers of 58–64 bits together round and saturate the exact product") {
  numerics::SplitMix64 rng(0x3a1);
  // (wa, wb): products of 58 … 64 bits, either side of the 64-bit path's 61.
  for (auto [wa, wb] : {std::pair{29, 29}, {31, 30}, {31, 31}, {32, 31}, {32, 32}})
    for (bool is_signed : {true, false}) {
      CAPTURE(wa);
      CAPTURE(wb);
      CAPTURE(is_signed);
      const Format fa{wa, wa - 2, is_signed}, fb{wb, wb - 3, is_signed}, fp{40, 20, is_signed};
      const int shift = fa.frac + fb.frac - fp.frac;
      Simulator sim;
      struct Top : Module {
        Input a, b;
        Input clk{*this, "clk", Format::bit()}; // tied: the multipliers are combinational
        Multiplier trn, rhu, rhe, wrp;
        Top(Simulator& s, Format fa, Format fb, Format fp)
            : Module(s, "top"), a(*this, "a", fa), b(*this, "b", fb), trn(*this, "MT", fa, fb, fp, Quant::truncate),
              rhu(*this, "MU", fa, fb, fp, Quant::round_half_up), rhe(*this, "ME", fa, fb, fp, Quant::round_half_even),
              wrp(*this, "MW", fa, fb, fp, Quant::round_half_even, Overflow::wrap) {
          for (Multiplier* m : {&trn, &rhu, &rhe, &wrp}) {
            m->a(a);
            m->b(b);
            m->clk(clk);
          }
        }
      } t(sim, fa, fb, fp);
      sim.elaborate();
      int bad = 0;
      for (int n = 0; n < 4000; ++n) {
        const std::uint64_t ab = wbits(edgy(rng), wa), bb = wbits(edgy(rng), wb);
        t.a.write(ab);
        t.b.write(bb);
        sim.settle();
        const wide p = wvalue(ab, wa, is_signed) * wvalue(bb, wb, is_signed), d = wpow2(shift);
        const wide tr = wfloor_div(p, d), up = wfloor_div(2 * p + d, 2 * d);
        const wide r2 = 2 * (p - tr * d);
        const wide ev = r2 > d || (r2 == d && (tr & 1) != 0) ? tr + 1 : tr;
        bad += t.trn.p.read() != wbits(wclamp(tr, fp), 40);
        bad += t.rhu.p.read() != wbits(wclamp(up, fp), 40);
        bad += t.rhe.p.read() != wbits(wclamp(ev, fp), 40);
        bad += t.wrp.p.read() != wbits(ev, 40);
      }
      CHECK(bad == 0);
    }
}

TEST_CASE("accumulators of 60–64 bits add, subtract and saturate exactly") {
  numerics::SplitMix64 rng(0xacc);
  for (int w : {60, 62, 63, 64})
    for (bool is_signed : {true, false}) {
      CAPTURE(w);
      CAPTURE(is_signed);
      const Format f{w, 0, is_signed};
      Simulator sim;
      AccBench wrapped(sim, f, f, f, Overflow::wrap);
      Simulator sim2;
      AccBench saturated(sim2, f, f, f, Overflow::saturate);
      sim.elaborate();
      sim2.elaborate();
      int bad = 0;
      for (int n = 0; n < 2000; ++n) {
        const std::uint64_t qb = wbits(edgy(rng), w), db = wbits(edgy(rng), w);
        const int s = n & 1;
        const wide vq = wvalue(qb, w, is_signed), vd = wvalue(db, w, is_signed);
        const wide ud = s ? static_cast<wide>(wbits(~db, w)) : static_cast<wide>(db);
        const wide usum = static_cast<wide>(qb) + ud + s;
        for (auto [simp, bench, sat] : {std::tuple{&sim, &wrapped, false}, {&sim2, &saturated, true}}) {
          drive(*simp, bench->ld, static_cast<long long>(qb));
          bench->clock(*simp, 0, 1, 0, 0);
          drive(*simp, bench->d, static_cast<long long>(db));
          bench->clock(*simp, 0, 0, 1, s);
          const std::uint64_t want = sat ? wbits(wclamp(s ? vq - vd : vq + vd, f), w) : wbits(usum, w);
          bad += bench->psm.q.read() != want;
          bad += bench->psm.co.read() != static_cast<std::uint64_t>((usum >> w) & 1);
        }
      }
      CHECK(bad == 0);
    }
}
