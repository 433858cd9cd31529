// The step session's condition language: values as a user writes them
// (decimals rounded to the signal's format, raw bits, labels), the
// operators, and errors that say where. Expected raw words are worked out
// from Fig. 3.3's formats (PSm, MS: s9.16) and its microprogram.
#include "host/cli/cli_support.hpp"
#include "host/cli/step/condition.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::host::step;

namespace {

// Fig. 3.3 after `clocks` clocks of x = `x`, with the words before the last
// clock, and a resolver over its signals as a session names them.
struct Fig3_3 {
  schematics::Instance inst = schematics::instantiate("fig3_3");
  std::vector<Signal*> sigs;
  std::vector<std::uint64_t> before;

  Fig3_3(double x, int clocks) {
    inst.top->begin({{"x", {x}}});
    const auto& all = inst.sim->signals();
    sigs.assign(all.begin(), all.end());
    before.resize(sigs.size());
    for (int k = 0; k < clocks; ++k) {
      for (std::size_t i = 0; i < sigs.size(); ++i) before[i] = sigs[i]->read();
      inst.top->step_clock();
    }
  }

  Resolve resolver() {
    return [this](const std::string& name) {
      const Signal* s = inst.top->device().find_signal(name);
      if (!s) throw std::invalid_argument("unknown signal '" + name + "'");
      std::size_t i = 0;
      while (sigs[i] != s) ++i;
      NamedSignal n{i, s->format(), name, nullptr, ""};
      auto* seq = inst.top->sequencer();
      if (s == &seq->upc) {
        n.labels = &seq->program().labels;
        n.labels_file = "microcode/fig3_3.uc";
      }
      return n;
    };
  }

  bool holds(const std::string& text) { return Condition::parse(text, resolver()).eval(sigs, before); }
  std::string error(const std::string& text) {
    try {
      Condition::parse(text, resolver());
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(parsed)";
  }
};

} // namespace

TEST_CASE("a decimal is rounded to the signal's format half to even, and kept exact beyond its range") {
  i128 raw = 0;
  // u8.1: steps of 0.5. 0.25 → 0.5 raw, half to even → 0; 0.75 → 1.5 → 2.
  CHECK(decimal_raw("0.25", Format::u(8, 1), raw));
  CHECK(raw == 0);
  CHECK(decimal_raw("0.75", Format::u(8, 1), raw));
  CHECK(raw == 2);
  CHECK(decimal_raw("-1.25", Format::s(8, 1), raw));
  CHECK(raw == -2); // −2.5 → −2 (even)
  // 1.57 · 2^16 = 102891.52 → 102892 = 0x191ec (Fig. 3.3's C).
  CHECK(decimal_raw("1.57", Format::s(25, 16), raw));
  CHECK(raw == 0x191ec);
  CHECK(decimal_raw("3e2", Format::u(12, 0), raw));
  CHECK(raw == 300);
  CHECK(decimal_raw(".5", Format::u(4, 2), raw));
  CHECK(raw == 2);
  // 1000 in s9.16 (range ±256) stays 1000·2^16, not wrapped or clamped.
  CHECK(decimal_raw("1000", Format::s(25, 16), raw));
  CHECK(raw == static_cast<i128>(1000) * 65536);
  for (const char* bad : {"", "-", "1e", "0x10", "loop", "1.2.3", "1,5"})
    CHECK_FALSE(decimal_raw(bad, Format::u(8, 0), raw));
}

TEST_CASE("conditions compare decimals, raw bits and microcode labels as a reader of Fig. 3.3's words expects") {
  // After clock 1 of x = 0.3 (README's table): CT2 = 1, PSm = C = 0x191ec,
  // MS.y = A = −0.143997192 = −9437 / 2^16 (0x1ffdb23 in 25 bits).
  Fig3_3 f(0.3, 1);
  CHECK(f.holds("PSm.q == 1.57"));
  CHECK(f.holds("PSm.q==0x191ec"));
  CHECK(f.holds("PSm.q >= 1.57"));
  CHECK_FALSE(f.holds("PSm.q > 1.57"));
  CHECK(f.holds("PSm.q < 1.5701")); // 102898.07… → 102898 > 102892
  CHECK(f.holds("PSm.q != 1"));
  CHECK(f.holds("PSm.q <= 0x191ec"));
  CHECK(f.holds("MS.y == -0.143997192"));
  CHECK(f.holds("MS.y == 0x1ffdb23")); // raw bits, read as s9.16: negative
  CHECK(f.holds("MS.y < 0"));
  CHECK(f.holds("MS.y < 0x0"));
  // Beyond s9.16's range: compared as the numbers they are.
  CHECK(f.holds("PSm.q < 1000"));
  CHECK(f.holds("PSm.q > -1000"));
  CHECK_FALSE(f.holds("PSm.q == 1000"));
  // Combinations, negation, parentheses, a signal alone.
  CHECK(f.holds("CT2.q == 1 && PSm.q > 1"));
  CHECK_FALSE(f.holds("CT2.q == 2 && PSm.q > 1"));
  CHECK(f.holds("CT2.q == 2 || !(PSm.q < 1)"));
  CHECK(f.holds("!(CT2.q == 2 || CT2.q == 3) && (SEQ.busy)"));
  CHECK(f.holds("SEQ.busy"));
  CHECK_FALSE(f.holds("SEQ.done"));
  CHECK(f.holds("CT2.q == 0b01"));
  // `changed`: clock 1 moved CT2 from 0 to 1, RG stayed 0.
  CHECK(f.holds("CT2.q changed"));
  CHECK_FALSE(f.holds("RG.q changed"));
  CHECK(f.holds("RG.q changes || CT2.q changed"));
  CHECK(Condition::parse("CT2.q changed && PSm.q > 1", f.resolver()).has_change());
  CHECK_FALSE(Condition::parse("CT2.q == 1", f.resolver()).has_change());
  // The program's label neg is its fifth instruction (address 4).
  CHECK_FALSE(f.holds("SEQ.uPC == neg"));
  Fig3_3 g(-0.3, 1); // x < 0 branches to neg at clock 1
  CHECK(g.holds("SEQ.uPC == neg"));
  CHECK(g.holds("SEQ.uPC == 4"));
}

TEST_CASE("a condition the parser cannot read says what it expected and at which column") {
  Fig3_3 f(0.3, 1);
  const struct {
    std::string text, error;
  } cases[] = {
      {"PSm.q = 1", "column 7: '=' assigns nothing here: write '==' to compare"},
      {"PSm.q ==", "column 9: expected a value after the comparison with PSm.q"},
      {"nosuch > 1", "column 1: unknown signal 'nosuch'"},
      {"CT2.q == 1 && zz > 2", "column 15: unknown signal 'zz'"},
      {"SEQ.uPC == nolabel", "column 12: no label 'nolabel' in microcode/fig3_3.uc (labels: neg)"},
      {"PSm.q == loop", "column 10: 'loop' is not a number, 0x or 0b bits"},
      // CT2 counts 0–3: two bits.
      {"CT2.q == 0x4", "column 10: 0x4 does not fit CT2.q's 2 bits"},
      {"CT2.q == 0b12", "column 10: '0b12' is not binary bits"},
      {"(PSm.q > 1", "column 11: expected ')'"},
      {"PSm.q > 1 )", "column 11: unexpected ')'"},
      {"PSm.q 1", "column 7: expected a comparison (== != < <= > >=) or 'changed' after 'PSm.q'"},
      {"", "expected a condition, e.g. PSm.q>1 or SEQ.uPC==3 && CT2.q!=0"},
      {"== 1", "column 1: expected a signal name here"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    CHECK(f.error(c.text) == c.error);
  }
}
