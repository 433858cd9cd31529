// The Verilog library of blocks/primitives/verilog against hwsim's primitives,
// bit for bit: each primitive kind at parameterisations that cover its
// corners (signedness, every rounding and overflow mode, widths either side of
// the 62/64-bit fast paths, latencies, channel counts), a few thousand random
// and corner-case clocks each, every output word compared before and after
// every rising edge under Icarus (tests/support/verilog_lockstep.hpp). Then a
// wrong parameter that must be caught, Verilator's lint, and Yosys.
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/half_lsb_wire.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/line_buffer.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "microcode/sequencer.hpp"
#include "tests/support/verilog_lockstep.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::blocks;
using namespace hwsim::testing;

namespace {

constexpr long kVectors = 3000;
constexpr std::uint64_t kSeed = 20250601;

// Runs every case of `ls` and expects each to agree at every word.
void expect_agreement(LockStep& ls, const std::vector<std::string>& sources, long vectors = kVectors) {
  const LockStepReport r = ls.run(vectors, kSeed, sources);
  REQUIRE_MESSAGE(r.error.empty(), r.error);
  CHECK_MESSAGE(r.lint_error.empty(), r.lint_error);
  CHECK_MESSAGE(r.lint.empty(), r.lint); // every parameterisation lints clean
  CHECK(r.cases.size() == ls.size());
  for (auto& [label, c] : r.cases) {
    CAPTURE(label);
    CHECK_MESSAGE(c.pass, c.first);
    CHECK(c.vectors == vectors);
    CHECK(c.words > 0);
  }
}

// The W/F/S parameters of a port's format ("A" gives WA, FA, SA; "" the
// block's own W, F, S).
void format_params(LockStepCase& c, const std::string& port, Format f, bool frac = true) {
  c.param("W" + port, f.width);
  if (frac) c.param("F" + port, f.frac);
  c.param("S" + port, f.is_signed ? 1 : 0);
}

int quant_param(Quant q) { return static_cast<int>(q); } // 0 truncate, 1 half up, 2 half even
int ovf_param(Overflow o) { return o == Overflow::saturate ? 1 : 0; }
const char* quant_name(Quant q) { return q == Quant::truncate ? "trn" : q == Quant::round_half_up ? "rhu" : "rhe"; }
const char* ovf_name(Overflow o) { return o == Overflow::saturate ? "sat" : "wrap"; }

// Any word of the format, uniformly.
Draw uniform() {
  return Draw::custom([](Rng& r, const Format& f) { return r() & f.mask(); });
}

// Two inputs drawn together: the second is often the first or one off it
// (equal operands, a read of the address just written).
struct Pair {
  std::shared_ptr<std::uint64_t> last = std::make_shared<std::uint64_t>(0);
  Draw first(Draw d) const {
    return Draw::custom([last = last, d](Rng& r, const Format& f) {
      return *last = (d.fn ? d.fn(r, f) : corner_word(r, f)) & f.mask();
    });
  }
  Draw near(Draw d) const {
    return Draw::custom([last = last, d](Rng& r, const Format& f) {
      switch (r() % 4) {
      case 0: return *last;
      case 1: return *last + 1;
      default: return d.fn ? d.fn(r, f) : corner_word(r, f);
      }
    });
  }
};

} // namespace

TEST_CASE("the Verilog register equals hwsim's at every clock: load, hold and clear over 1 to 64 bits") {
  LockStep ls("register");
  for (Format f : {Format::bit(), Format::s(8, 4), Format::u(64, 0)}) {
    auto& c = ls.add(f.str(), "register");
    auto& d = c.input("d", f);
    auto& en = c.input("en", Format::bit(), Draw::bit(0.6));
    auto& clr = c.input("clr", Format::bit(), Draw::bit(0.1));
    auto& rg = c.add<Register>("RG", f);
    rg.clk(c.clk), rg.d(d), rg.en(en), rg.clr(clr);
    c.clocked();
    c.param("W", f.width);
    c.output("q", rg.q);
  }
  expect_agreement(ls, {"register.v"});
}

TEST_CASE("the Verilog key block and constant equal hwsim's") {
  LockStep ls("key_block_constant");
  for (Format f : {Format::bit(), Format::s(13, 2), Format::u(64, 0)}) {
    auto& c = ls.add("BK " + f.str(), "key_block");
    auto& d = c.input("d", f);
    auto& open = c.input("open", Format::bit(), Draw::bit(0.5));
    auto& bk = c.add<KeyBlock>("BK", f);
    bk.d(d), bk.open(open);
    c.param("W", f.width);
    c.output("y_out", bk.y);
  }
  const std::pair<Format, std::uint64_t> constants[] = {
      {Format::bit(), 1}, {Format::s(12, 4), 0xA5C}, {Format::u(64, 0), 0xFEDCBA9876543210ull}};
  for (auto [f, bits] : constants) {
    auto& c = ls.add("const " + f.str(), "constant");
    auto& k = c.add<Constant>("K", f, bits);
    c.param("W", f.width);
    c.param("VALUE", fmt::format("{}'h{:x}", f.width, bits));
    c.output("y_out", k.y);
  }
  expect_agreement(ls, {"key_block.v", "constant.v"});
}

TEST_CASE("the Verilog counter equals hwsim's: clear over load over count, up and down, the terminal count") {
  LockStep ls("counter");
  for (int w : {1, 4, 10, 64}) {
    auto& c = ls.add(fmt::format("CT{}", w), "counter");
    auto& ld = c.input("ld", Format::u(w, 0));
    auto& load = c.input("load", Format::bit(), Draw::bit(0.08));
    auto& clr = c.input("clr", Format::bit(), Draw::bit(0.04));
    auto& en = c.input("en", Format::bit(), Draw::bit(0.8));
    auto& up = c.input("up", Format::bit(), Draw::bit(0.5));
    auto& ct = c.add<Counter>("CT", w);
    ct.clk(c.clk), ct.ld(ld), ct.load(load), ct.clr(clr), ct.en(en), ct.up(up);
    c.clocked();
    c.param("W", w);
    c.output("q", ct.q);
    c.output("tc", ct.tc);
  }
  expect_agreement(ls, {"counter.v"});
}

TEST_CASE("the Verilog comparator equals hwsim's on signed and unsigned words either side of 64 bits") {
  LockStep ls("comparator");
  for (Format f :
       {Format::s(8, 0), Format::u(8, 3), Format::s(63, 0), Format::u(63, 0), Format::s(64, 10), Format::u(64, 0)}) {
    auto& c = ls.add(f.str(), "comparator");
    Pair pair;
    auto& a = c.input("a", f, pair.first(Draw::word()));
    auto& b = c.input("b", f, pair.near(Draw::word()));
    auto& cmp = c.add<Comparator>("Cmp", f);
    cmp.a(a), cmp.b(b);
    format_params(c, "", f, false);
    c.output("lt", cmp.lt);
    c.output("eq", cmp.eq);
    c.output("gt", cmp.gt);
  }
  expect_agreement(ls, {"comparator.v"});
}

TEST_CASE("the Verilog multiplexer equals hwsim's for 2, 3, 5 and 8 channels, a select past the last reading zero") {
  LockStep ls("multiplexer");
  const std::pair<Format, unsigned> cases[] = {
      {Format::u(8, 0), 2}, {Format::s(5, 1), 3}, {Format::bit(), 5}, {Format::u(64, 0), 8}};
  for (auto [f, n] : cases) {
    auto& c = ls.add(fmt::format("{} x{}", f.str(), n), "multiplexer");
    std::vector<Signal*> in;
    for (unsigned i = 0; i < n; ++i) in.push_back(&c.input("in", f));
    auto& sel = c.input("sel", Format::u(Multiplexer::select_width(n), 0), uniform());
    auto& mx = c.add<Multiplexer>("MS", f, n);
    for (unsigned i = 0; i < n; ++i) mx.in(i)(*in[i]);
    mx.sel(sel);
    c.param("W", f.width);
    c.param("N", n);
    c.output("y_out", mx.y);
  }
  expect_agreement(ls, {"multiplexer.v"});
}

TEST_CASE("the Verilog adder equals hwsim's: add and subtract, carry and sign, wrap and saturate, to 64 bits") {
  struct Spec {
    Format a, b, sum;
    Overflow ovf;
  };
  const Spec specs[] = {
      {Format::s(8, 4), Format::s(8, 4), Format::s(8, 4), Overflow::wrap},
      {Format::s(8, 0), Format::s(8, 0), Format::s(8, 0), Overflow::saturate},
      {Format::u(8, 2), Format::u(8, 2), Format::u(8, 2), Overflow::saturate},
      {Format::u(6, 0), Format::s(5, 0), Format::s(8, 0), Overflow::saturate},
      {Format::s(5, 3), Format::u(7, 3), Format::u(8, 3), Overflow::wrap},
      {Format::s(62, 30), Format::s(40, 30), Format::s(62, 30), Overflow::saturate}, // the 64-bit path's widest
      {Format::s(63, 0), Format::u(62, 0), Format::s(63, 0), Overflow::saturate},    // the 128-bit path's
      {Format::u(64, 0), Format::s(64, 0), Format::u(64, 0), Overflow::saturate},
      {Format::s(64, 8), Format::s(64, 8), Format::s(64, 8), Overflow::wrap},
  };
  LockStep ls("adder");
  for (const Spec& s : specs) {
    auto& c = ls.add(fmt::format("{}+{}->{} {}", s.a.str(), s.b.str(), s.sum.str(), ovf_name(s.ovf)), "adder");
    auto& a = c.input("a", s.a);
    auto& b = c.input("b", s.b);
    auto& cin = c.input("cin", Format::bit(), Draw::bit(0.5));
    auto& sub = c.input("sub", Format::bit(), Draw::bit(0.5));
    auto& sm = c.add<Adder>("Sm", s.a, s.b, s.sum, s.ovf);
    sm.a(a), sm.b(b), sm.cin(cin), sm.sub(sub);
    format_params(c, "A", s.a, false);
    format_params(c, "B", s.b, false);
    format_params(c, "", s.sum, false);
    c.param("OVF", ovf_param(s.ovf));
    c.output("sum", sm.sum);
    c.output("co", sm.co);
    c.output("sign", sm.sign);
  }
  expect_agreement(ls, {"adder.v", "requantize.v"});
}

TEST_CASE("the Verilog accumulating adder equals hwsim's: clear, load, accumulate or hold, carry kept, to 64 bits") {
  struct Spec {
    Format q, d, ld;
    Overflow ovf;
  };
  const Spec specs[] = {
      {Format::s(8, 2), Format::s(8, 2), Format::s(8, 2), Overflow::wrap},
      {Format::s(8, 0), Format::s(5, 0), Format::u(7, 0), Overflow::saturate},
      {Format::u(10, 4), Format::u(10, 4), Format::u(4, 4), Overflow::saturate},
      {Format::s(62, 20), Format::s(62, 20), Format::s(30, 20), Overflow::saturate}, // the 64-bit path's widest
      {Format::s(63, 0), Format::u(60, 0), Format::s(63, 0), Overflow::saturate},    // the 128-bit path's
      {Format::u(64, 0), Format::s(64, 0), Format::u(64, 0), Overflow::wrap},
      {Format::s(64, 0), Format::s(64, 0), Format::s(64, 0), Overflow::saturate},
  };
  LockStep ls("accumulating_adder");
  for (const Spec& s : specs) {
    auto& c =
        ls.add(fmt::format("{}+={} ld {} {}", s.q.str(), s.d.str(), s.ld.str(), ovf_name(s.ovf)), "accumulating_adder");
    auto& d = c.input("d", s.d);
    auto& ld = c.input("ld", s.ld);
    auto& load = c.input("load", Format::bit(), Draw::bit(0.1));
    auto& clr = c.input("clr", Format::bit(), Draw::bit(0.04));
    auto& en = c.input("en", Format::bit(), Draw::bit(0.7));
    auto& sub = c.input("sub", Format::bit(), Draw::bit(0.5));
    auto& psm = c.add<AccumulatingAdder>("PSm", s.q, s.d, s.ld, s.ovf);
    psm.clk(c.clk), psm.d(d), psm.ld(ld), psm.load(load), psm.clr(clr), psm.en(en), psm.sub(sub);
    c.clocked();
    format_params(c, "", s.q, false);
    format_params(c, "D", s.d, false);
    format_params(c, "L", s.ld, false);
    c.param("OVF", ovf_param(s.ovf));
    c.output("q", psm.q);
    c.output("sign", psm.sign);
    c.output("co", psm.co);
  }
  expect_agreement(ls, {"accumulating_adder.v", "requantize.v"});
}

TEST_CASE("the Verilog multi-operand adder equals hwsim's for 2 to 8 operands, wrap and saturate, to 64 bits") {
  struct Spec {
    Format in;
    unsigned n;
    Format sum;
    Overflow ovf;
  };
  const Spec specs[] = {
      {Format::s(8, 4), 3, Format::s(10, 4), Overflow::wrap},
      {Format::s(8, 4), 3, Format::s(9, 4), Overflow::saturate},
      {Format::u(16, 0), 2, Format::u(16, 0), Overflow::saturate},
      {Format::s(59, 0), 4, Format::s(62, 0), Overflow::saturate}, // every partial sum in 62 bits: the 64-bit path
      {Format::s(60, 0), 8, Format::s(62, 0), Overflow::saturate}, // one bit more: the 128-bit path
      {Format::u(64, 0), 3, Format::u(64, 0), Overflow::wrap},
      {Format::s(64, 0), 5, Format::s(64, 0), Overflow::saturate},
  };
  LockStep ls("multi_operand_adder");
  for (const Spec& s : specs) {
    auto& c = ls.add(fmt::format("{}x{}->{} {}", s.in.str(), s.n, s.sum.str(), ovf_name(s.ovf)), "multi_operand_adder");
    std::vector<Signal*> in;
    for (unsigned i = 0; i < s.n; ++i) in.push_back(&c.input("in", s.in));
    auto& sm = c.add<MultiOperandAdder>("Sm", s.in, s.n, s.sum, s.ovf);
    for (unsigned i = 0; i < s.n; ++i) sm.in(i)(*in[i]);
    format_params(c, "I", s.in, false);
    c.param("N", s.n);
    format_params(c, "", s.sum, false);
    c.param("OVF", ovf_param(s.ovf));
    c.output("sum", sm.sum);
  }
  expect_agreement(ls, {"multi_operand_adder.v", "requantize.v"});
}

namespace {
struct MulSpec {
  Format a, b, p;
  Quant quant;
  Overflow ovf;
  unsigned latency;
};
// One multiplier case; `verilog_quant` and `verilog_sa` let the negative
// control tell the module something else than hwsim was given.
std::string add_multiplier(LockStep& ls, const MulSpec& s, const std::string& note = "", int verilog_quant = -1,
                           int verilog_sa = -1) {
  const std::string label = fmt::format("{}*{}->{} {} {} L{}{}", s.a.str(), s.b.str(), s.p.str(), quant_name(s.quant),
                                        ovf_name(s.ovf), s.latency, note);
  auto& c = ls.add(label, "multiplier");
  auto& a = c.input("a", s.a);
  auto& b = c.input("b", s.b);
  auto& mul = c.add<Multiplier>("MUL", s.a, s.b, s.p, s.quant, s.ovf, s.latency);
  mul.clk(c.clk), mul.a(a), mul.b(b);
  c.clocked();
  format_params(c, "A", s.a);
  if (verilog_sa >= 0) c.param("SA", verilog_sa);
  format_params(c, "B", s.b);
  format_params(c, "P", s.p);
  c.param("QUANT", verilog_quant >= 0 ? verilog_quant : quant_param(s.quant));
  c.param("OVF", ovf_param(s.ovf));
  c.param("LATENCY", s.latency);
  c.output("p", mul.p);
  return label;
}
} // namespace

TEST_CASE("the Verilog multiplier equals hwsim's: every rounding and overflow mode, both shift directions, "
          "products to 120 bits, latency 0, 1 and 3") {
  const Quant trn = Quant::truncate, rhu = Quant::round_half_up, rhe = Quant::round_half_even;
  const Overflow sat = Overflow::saturate, wrap = Overflow::wrap;
  using F = Format;
  const MulSpec specs[] = {
      {F::s(8, 4), F::s(8, 4), F::s(8, 4), rhe, sat, 0},
      {F::s(8, 4), F::s(8, 4), F::s(8, 4), trn, wrap, 1},
      {F::s(8, 4), F::s(8, 4), F::s(8, 4), rhu, sat, 3},
      {F::s(8, 4), F::s(8, 4), F::u(8, 6), rhe, sat, 0}, // a signed product into an unsigned p
      {F::u(8, 0), F::u(8, 0), F::u(16, 0), trn, sat, 0},
      {F::s(8, 3), F::s(8, 2), F::s(10, 4), rhe, sat, 0}, // one bit dropped
      {F::u(7, 1), F::s(8, 0), F::s(9, 0), rhu, wrap, 0},
      {F::u(4, 0), F::u(4, 1), F::u(12, 3), trn, sat, 0}, // p wider than the product
      {F::s(4, 0), F::u(4, 0), F::s(12, 0), rhu, sat, 0},
      {F::u(10, 10), F::s(10, 5), F::s(12, 6), rhu, wrap, 1},
      {F::s(6, 2), F::s(6, 1), F::s(16, 8), rhe, sat, 0},      // p's point lower: zeros appended
      {F::s(30, 20), F::s(30, 20), F::s(40, 30), rhe, sat, 0}, // a 60-bit product: the 64-bit path
      {F::s(31, 20), F::s(31, 20), F::s(40, 30), rhe, sat, 0}, // 62 bits: the 128-bit path
      {F::s(32, 0), F::s(32, 0), F::s(63, -2), rhu, wrap, 0},  // negative fraction bits
      {F::s(40, 40), F::s(40, 40), F::s(16, 10), rhe, sat, 0}, // 70 bits dropped
      {F::s(60, 50), F::s(60, 50), F::s(64, 64), rhe, sat, 3}, // a 120-bit product into 64 bits
      {F::u(60, 0), F::u(60, 60), F::u(64, 10), trn, wrap, 0},
      {F::s(20, 4), F::u(40, 0), F::s(62, 2), rhu, sat, 1},
  };
  LockStep ls("multiplier");
  for (const MulSpec& s : specs) add_multiplier(ls, s);
  expect_agreement(ls, {"multiplier.v", "requantize.v"});
}

TEST_CASE("the Verilog wired shift equals hwsim's: lossless, and truncating and wrapping into another format") {
  struct Spec {
    Format x;
    int k;
    Format y;
  };
  const Spec specs[] = {
      {Format::s(8, 0), 3, Format::s(8, -3)},                                                 // the lossless form
      {Format::s(8, 4), -2, Format::s(8, 4)},                                                 // x / 4: two bits dropped
      {Format::u(12, 6), 2, Format::s(6, 2)},                                                 // wraps
      {Format::s(64, 0), 5, Format::s(64, 0)},                                                // the 128-bit path
      {Format::s(40, 10), -30, Format::s(20, 20)}, {Format::u(64, 32), 1, Format::u(64, 40)}, // zeros appended
  };
  LockStep ls("wired_shift");
  for (const Spec& s : specs) {
    auto& c = ls.add(fmt::format("{} k{} -> {}", s.x.str(), s.k, s.y.str()), "wired_shift");
    auto& x = c.input("x_in", s.x);
    auto& ws = c.add<WiredShift>("WS", s.x, s.k, s.y);
    ws.x(x);
    format_params(c, "X", s.x);
    c.param("K", s.k);
    format_params(c, "Y", s.y);
    c.output("y_out", ws.y);
  }
  expect_agreement(ls, {"wired_shift.v", "requantize.v"});
}

TEST_CASE("the Verilog half-LSB wire equals hwsim's") {
  struct Spec {
    Format x;
    int round_frac;
    Format y;
  };
  const Spec specs[] = {
      {Format::s(10, 8), 8, Format::s(14, 11)},
      {Format::u(9, 9), 10, Format::u(12, 12)},
      {Format::u(1, 0), 0, Format::u(2, 1)},
      {Format::s(60, 30), 30, Format::s(64, 33)},
  };
  LockStep ls("half_lsb_wire");
  for (const Spec& s : specs) {
    auto& c = ls.add(fmt::format("{} r{} -> {}", s.x.str(), s.round_frac, s.y.str()), "half_lsb_wire");
    auto& x = c.input("x_in", s.x);
    auto& h = c.add<HalfLsbWire>("QX", x, s.round_frac, s.y);
    format_params(c, "X", s.x);
    c.param("R", s.round_frac);
    c.param("WY", s.y.width);
    c.param("FY", s.y.frac);
    c.output("y_out", h.y);
  }
  expect_agreement(ls, {"half_lsb_wire.v"});
}

TEST_CASE("the Verilog interval comparator equals hwsim's at and beside every boundary, signed and unsigned") {
  struct Spec {
    Format x;
    std::vector<i128> bounds;
  };
  const i128 top = (i128)1 << 63;
  const std::vector<Spec> specs = {
      {Format::s(12, 8), {100}},
      {Format::s(12, 8), {0, 400, 1000, 2047, 2048, 5000}}, // 0 always counts, 2048 only at −2048, 5000 never
      {Format::u(8, 0), {1, 2, 3, 100, 200, 254, 255}},
      {Format::u(8, 0), {3, 200, 300, 700}}, // 700 past 2^(W+1): written clamped
      {Format::u(64, 0), {5, top - 1, top, top + 7, ((i128)1 << 64) - 1}},
      {Format::s(64, 0), {1, top - 1, top}}, // |−2^63| = 2^63
  };
  LockStep ls("interval_comparator");
  for (const Spec& s : specs) {
    auto& c = ls.add(fmt::format("{} {} bounds", s.x.str(), s.bounds.size()), "interval_comparator");
    auto bounds = s.bounds;
    auto& x = c.input("x_in", s.x, Draw::custom([bounds](Rng& r, const Format& f) {
                        if (r() % 2) return corner_word(r, f);
                        const i128 b = bounds[r() % bounds.size()] + static_cast<int>(r() % 3) - 1;
                        return static_cast<std::uint64_t>(r() % 2 && f.is_signed ? -b : b) & f.mask();
                      }));
    auto& cmp = c.add<IntervalComparator>("Cmp", s.x, s.bounds);
    cmp.x(x);
    format_params(c, "", s.x, false);
    c.param("N", static_cast<long long>(s.bounds.size()));
    std::vector<i128> clamped;
    const i128 limit = (i128)1 << s.x.width; // |x| < 2^W: a boundary above counts as 2^W, never reached
    for (i128 b : s.bounds) clamped.push_back(b < 0 ? 0 : b > limit ? limit : b);
    c.param("BOUNDS", verilog_hex(clamped, s.x.width + 1));
    c.output("code", cmp.code);
    c.output("neg", cmp.neg);
  }
  expect_agreement(ls, {"interval_comparator.v"});
}

TEST_CASE("the Verilog PROM equals hwsim's from a $readmemh image, past the end zero or the last word") {
  struct Spec {
    int addr_bits;
    Format data;
    std::size_t words;
    PastEnd past;
  };
  const Spec specs[] = {
      {4, Format::u(8, 0), 16, PastEnd::zero},         {4, Format::s(8, 7), 11, PastEnd::zero},
      {4, Format::u(8, 0), 11, PastEnd::last_word},    {1, Format::bit(), 1, PastEnd::zero},
      {10, Format::u(64, 0), 700, PastEnd::last_word},
  };
  LockStep ls("prom");
  Rng fill(7);
  for (const Spec& s : specs) {
    const std::string label =
        fmt::format("{}x{} {} {}", s.words, s.data.str(), s.addr_bits, s.past == PastEnd::zero ? "zero" : "last");
    auto& c = ls.add(label, "prom");
    std::vector<std::uint64_t> words;
    std::string image;
    for (std::size_t i = 0; i < s.words; ++i) {
      words.push_back(corner_word(fill, s.data));
      image += fmt::format("{:x}\n", words.back());
    }
    const std::string file = fmt::format("prom{}.hex", ls.size());
    c.file(file, image);
    const Format fa = Format::u(s.addr_bits, 0);
    auto& addr = c.input("addr", fa, uniform());
    auto& prom = c.add<Prom>("PROM", fa, s.data, words, s.past);
    prom.addr(addr);
    c.param("WA", s.addr_bits);
    c.param("WD", s.data.width);
    c.param("N", static_cast<long long>(s.words));
    c.param("PAST_END", s.past == PastEnd::zero ? 0 : 1);
    c.param("FILE", "\"" + file + "\"");
    c.output("data", prom.data);
  }
  expect_agreement(ls, {"prom.v"});
}

TEST_CASE("the Verilog line buffer equals hwsim's, a read of the word just written seeing it after the edge") {
  LockStep ls("line_buffer");
  for (auto [f, ab] : {std::pair{Format::u(8, 0), 4}, std::pair{Format::s(64, 0), 1}, std::pair{Format::bit(), 6}}) {
    auto& c = ls.add(fmt::format("{} x{}", f.str(), 1 << ab), "line_buffer");
    Pair pair;
    auto& waddr = c.input("waddr", Format::u(ab, 0), pair.first(uniform()));
    auto& wdata = c.input("wdata", f);
    auto& we = c.input("we", Format::bit(), Draw::bit(0.5));
    auto& raddr = c.input("raddr", Format::u(ab, 0), pair.near(uniform()));
    auto& lb = c.add<LineBuffer>("CGB", f, ab);
    lb.clk(c.clk), lb.waddr(waddr), lb.wdata(wdata), lb.we(we), lb.raddr(raddr);
    c.clocked();
    c.param("W", f.width);
    c.param("AB", ab);
    c.output("rdata", lb.rdata);
  }
  expect_agreement(ls, {"line_buffer.v"});
}

TEST_CASE("the Verilog sequencer equals hwsim's: start, branches on each status, done, running off the end") {
  using namespace hwsim::microcode;
  struct Spec {
    std::string name, text;
    std::vector<ControlField> fields;
    std::vector<StatusInput> status;
  };
  const std::vector<ControlField> three = {{"A.en", 1, ""}, {"B.sel", 3, ""}, {"C", 1, ""}};
  const std::vector<Spec> specs = {
      {"branches",
       "top: A.en B.sel=5 if x goto skip\n"
       "     C goto loop\n"
       "loop: B.sel=2 if !y goto loop\n"
       "skip: A.en C if y goto top\n"
       "     B.sel=7 if !x goto loop\n"
       "     done\n",
       three,
       {{"x", ""}, {"y", ""}}},
      {"one instruction", "A.en C done\n", three, {}},
      {"off the end", "A.en\nB.sel=3\nC done\n", three, {}}, // done taken out below
      {"five status",
       "a: W=0x3f if s0 goto b\n"
       "   W=1 if !s1 goto a\n"
       "b: Z if s2 goto d\n"
       "c: W=2 if !s3 goto c\n"
       "d: W=0x20 Z if s4 goto a\n"
       "   if !s0 goto e\n"
       "   goto b\n"
       "e: Z W=9\n"
       "   done\n",
       {{"W", 6, ""}, {"Z", 1, ""}},
       {{"s0", ""}, {"s1", ""}, {"s2", ""}, {"s3", ""}, {"s4", ""}}},
  };
  LockStep ls("sequencer");
  for (const Spec& s : specs) {
    Program prog = assemble(s.text, s.name + ".uc", s.fields, s.status);
    // The assembler insists on a way out; without it uPC runs past the
    // CROM's last word, which reads zero (next), and wraps.
    if (s.name == "off the end") prog.code.back().done = false;
    auto& c = ls.add(s.name, "sequencer");
    auto& start = c.input("start", Format::bit(), Draw::bit(0.15));
    std::vector<Signal*> status;
    for (std::size_t i = 0; i < s.status.size(); ++i)
      status.push_back(&c.input("status", Format::bit(), Draw::bit(0.5)));
    if (s.status.empty()) c.input("status", Format::bit(), Draw::bit(0)); // the tied port
    std::string image;
    for (std::size_t pc = 0; pc < prog.code.size(); ++pc) image += fmt::format("{:x}\n", prog.encode(pc));
    const std::string file = fmt::format("crom{}.hex", ls.size());
    c.file(file, image);
    int fw = 0;
    for (auto& f : s.fields) fw += f.width;
    c.param("N", static_cast<long long>(prog.code.size()));
    c.param("FW", fw);
    c.param("NS", static_cast<long long>(s.status.size()));
    c.param("CROM_FILE", "\"" + file + "\"");
    auto& seq = c.add<Sequencer>("SEQ", std::move(prog));
    seq.clk(c.clk), seq.start(start);
    for (std::size_t i = 0; i < s.status.size(); ++i) seq.status(s.status[i].name)(*status[i]);
    c.clocked();
    c.output("addr", seq.addr);
    c.output("uPC", seq.upc);
    c.output("busy", seq.busy);
    c.output("done", seq.done);
    for (auto& f : s.fields) c.output("ctrl", seq.control(f.name));
  }
  expect_agreement(ls, {"sequencer.v", "prom.v"});
}

TEST_CASE("a Verilog module told a wrong rounding mode or signedness is caught, naming the vector and port") {
  LockStep ls("negative_control");
  const MulSpec rhe{Format::s(8, 4), Format::s(8, 4), Format::s(8, 4), Quant::round_half_even, Overflow::saturate, 0};
  const std::string truncating = add_multiplier(ls, rhe, ", told truncate", quant_param(Quant::truncate));
  const std::string half_up = add_multiplier(ls, rhe, ", told round half up", quant_param(Quant::round_half_up));
  const std::string unsigned_a = add_multiplier(ls, rhe, ", told a is unsigned", -1, 0);
  const std::string honest = add_multiplier(ls, rhe);
  const LockStepReport r = ls.run(kVectors, kSeed, {"multiplier.v", "requantize.v"});
  REQUIRE_MESSAGE(r.error.empty(), r.error);
  REQUIRE(r.cases.size() == 4);
  for (const std::string& label : {truncating, half_up, unsigned_a}) {
    CAPTURE(label);
    const CaseResult& c = r.cases.at(label);
    CHECK_FALSE(c.pass);
    CHECK(c.mismatches > 0);
    CHECK(c.first.find("port p: hwsim ") != std::string::npos);
    CHECK(c.first.rfind("vector ", 0) == 0);
  }
  // Truncation differs from rounding on about half the products that do not
  // saturate; a negative a read as unsigned on most of them. Round half up
  // differs from half to even only at ties of an even kept part: the vectors
  // reach them.
  CHECK(r.cases.at(truncating).mismatches > kVectors / 10);
  CHECK(r.cases.at(unsigned_a).mismatches > kVectors / 10);
  CHECK(r.cases.at(honest).pass);
}

namespace {
// Every module of the library at two parameterisations (NAME=VALUE words,
// Verilog constants), chosen to reach different generate branches and widths.
struct LintSpec {
  std::string module;
  std::vector<std::string> files;
  std::string first, second;
};
const std::vector<LintSpec>& lint_specs() {
  static const std::vector<LintSpec> specs = {
      {"requantize", {"requantize.v"}, "IW=17 SHIFT=4 W=8 S=1 QUANT=2 OVF=1", "IW=121 SHIFT=-3 W=64 S=0 QUANT=0 OVF=0"},
      {"register", {"register.v"}, "W=1", "W=64"},
      {"key_block", {"key_block.v"}, "W=1", "W=64"},
      {"constant", {"constant.v"}, "W=1 VALUE=1'b1", "W=64 VALUE=64'hfedcba9876543210"},
      {"counter", {"counter.v"}, "W=1", "W=64"},
      {"comparator", {"comparator.v"}, "W=8 S=1", "W=64 S=0"},
      {"multiplexer", {"multiplexer.v"}, "W=8 N=2", "W=64 N=5"},
      {"adder",
       {"adder.v", "requantize.v"},
       "WA=6 SA=0 WB=5 SB=1 W=8 S=1 OVF=1",
       "WA=64 SA=1 WB=64 SB=1 W=64 S=0 OVF=0"},
      {"accumulating_adder",
       {"accumulating_adder.v", "requantize.v"},
       "W=8 S=1 WD=5 SD=1 WL=7 SL=0 OVF=1",
       "W=64 S=0 WD=64 SD=0 WL=64 SL=0 OVF=0"},
      {"multi_operand_adder",
       {"multi_operand_adder.v", "requantize.v"},
       "WI=8 SI=1 N=3 W=9 S=1 OVF=1",
       "WI=64 SI=0 N=8 W=64 S=0 OVF=0"},
      {"multiplier",
       {"multiplier.v", "requantize.v"},
       "WA=8 FA=4 SA=1 WB=8 FB=4 SB=1 WP=8 FP=4 SP=1 QUANT=2 OVF=1 LATENCY=0",
       "WA=60 FA=50 SA=0 WB=60 FB=0 SB=1 WP=64 FP=64 SP=0 QUANT=1 OVF=0 LATENCY=3"},
      {"wired_shift",
       {"wired_shift.v", "requantize.v"},
       "WX=8 FX=4 SX=1 K=3 WY=8 FY=1 SY=1",
       "WX=64 FX=32 SX=0 K=1 WY=64 FY=40 SY=0"},
      {"half_lsb_wire", {"half_lsb_wire.v"}, "WX=10 FX=8 SX=1 R=8 WY=14 FY=11", "WX=1 FX=0 SX=0 R=0 WY=2 FY=1"},
      {"interval_comparator",
       {"interval_comparator.v"},
       "W=12 S=1 N=1 BOUNDS=13'd100",
       "W=64 S=0 N=3 BOUNDS=195'h1_0000_0000_0000_0000_0000_0000_0000_0000_0000_0000_0000_0005"},
      {"prom", {"prom.v"}, "WA=4 WD=8 N=11 PAST_END=0 FILE=\"p.hex\"", "WA=10 WD=64 N=1024 PAST_END=1 FILE=\"p.hex\""},
      {"line_buffer", {"line_buffer.v"}, "W=8 AB=4", "W=64 AB=1"},
      {"sequencer",
       {"sequencer.v", "prom.v"},
       "N=6 FW=5 NS=2 CROM_FILE=\"c.hex\"",
       "N=1 FW=1 NS=0 CROM_FILE=\"c.hex\""},
  };
  return specs;
}
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
// The files' paths, for the shell or (quoted = false) a Yosys script.
std::string sources(const std::vector<std::string>& files, bool quoted = true) {
  std::string s;
  for (auto& f : files) s += " " + (quoted ? shell_quote((verilog_dir() / f).string()) : (verilog_dir() / f).string());
  return s;
}
// NAME=VALUE words as Verilator's -G overrides or Yosys's chparam -set.
std::string overrides(const std::string& params, bool yosys) {
  std::string out;
  std::istringstream words(params);
  for (std::string w; words >> w;) {
    const auto eq = w.find('=');
    out += yosys ? fmt::format(" -set {} {}", w.substr(0, eq), w.substr(eq + 1)) : " " + shell_quote("-G" + w);
  }
  return out;
}
} // namespace

TEST_CASE("every Verilog module lints clean under verilator -Wall at two parameterisations") {
  REQUIRE_MESSAGE(have_tool("verilator"), "verilator is not installed: install it (scripts/setup.sh test does)");
  const auto dir = std::filesystem::path(HWSIM_TEST_OUT) / "verilog_primitives" / "lint";
  std::filesystem::create_directories(dir);
  std::size_t modules = 0;
  for (const LintSpec& s : lint_specs()) {
    for (const std::string& params : {s.first, s.second}) {
      CAPTURE(s.module);
      CAPTURE(params);
      std::string out;
      const int rc = run_in(dir,
                            fmt::format("verilator --lint-only -Wall --top-module {}{}{}", s.module,
                                        overrides(params, false), sources(s.files)),
                            out);
      CHECK_MESSAGE(rc == 0, out);
      CHECK_MESSAGE(out.empty(), out);
    }
    ++modules;
  }
  // Every .v file of the library is linted.
  std::size_t files = 0;
  for (auto& e : std::filesystem::directory_iterator(verilog_dir())) files += e.path().extension() == ".v";
  CHECK(modules == files);
}

TEST_CASE("every Verilog module synthesises under Yosys without latches, the PROMs and the line buffer as memories") {
  REQUIRE_MESSAGE(have_tool("yosys"), "yosys is not installed: install it (scripts/setup.sh test does)");
  const auto dir = std::filesystem::path(HWSIM_TEST_OUT) / "verilog_primitives" / "yosys";
  std::filesystem::create_directories(dir);
  {
    std::ofstream hex(dir / "p.hex");
    for (int i = 0; i < 11; ++i) hex << fmt::format("{:x}\n", (i * 37) & 0xff);
    std::ofstream crom(dir / "c.hex");
    for (int i = 0; i < 6; ++i) crom << fmt::format("{:x}\n", (i * 0x2b5) & 0x7ff); // 11-bit words (N 6, FW 5, NS 2)
  }
  for (const LintSpec& s : lint_specs()) {
    CAPTURE(s.module);
    // At the first parameterisation.
    const std::string chparam = overrides(s.first, true);
    const bool memory = s.module == "prom" || s.module == "line_buffer" || s.module == "sequencer";
    const std::string script =
        fmt::format("read_verilog -defer{0}; chparam{1} {2}; hierarchy -top {2}; proc; opt; memory -nomap; {3}"
                    "synth -top {2}; check -assert; select -assert-none t:$*latch* t:$_DLATCH*; tee -o {2}.stat stat",
                    sources(s.files, false), chparam, s.module, memory ? "select -assert-count 1 t:$mem_v2; " : "");
    std::string out;
    const int rc = run_in(dir, "yosys -q -p " + shell_quote(script), out);
    CHECK_MESSAGE(rc == 0, out);
  }
}
