// The bench layer: the one parameter reader, and what every bench promises
// about its inputs (warnings where a device saturates inside its ports'
// domain).
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/params.hpp"
#include "microcode/assembler.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>

using namespace hwsim;
using namespace hwsim::schematics;

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}
} // namespace

TEST_CASE("the parameter reader gives typed values, its defaults, and one wording for every mistake") {
  Params p;
  p.values = {{"frac_bits", "12"}, {"d", "0.25"}, {"domain", "wide"}};
  ParamReader r(p, "fig2_7");
  CHECK(r.whole("frac_bits", 16, 4, 30) == 12);
  CHECK(r.real("d", 0.02, 1e-4, 0.5) == 0.25);
  CHECK(r.choice("domain", {"thesis", "wide"}) == "wide");
  CHECK(r.whole("nr", 2, 0, 4) == 2); // not given: the default
  CHECK_NOTHROW(r.finish());

  const auto bad = [](std::map<std::string, std::string> v, const std::function<void(ParamReader&)>& ask) {
    Params q;
    q.values = std::move(v);
    return message_of([&] {
      ParamReader r(q, "fig2_7");
      ask(r);
      r.finish();
    });
  };
  // clang-format off
  CHECK(bad({{"frac_bits", "12x"}}, [](ParamReader& r) { r.whole("frac_bits", 16, 4, 30); }) ==
        "frac_bits must be a whole number from 4 to 30, not '12x'");
  // clang-format on
  // clang-format off
  CHECK(bad({{"frac_bits", "31"}}, [](ParamReader& r) { r.whole("frac_bits", 16, 4, 30); }) ==
        "frac_bits must be a whole number from 4 to 30, not '31'");
  // clang-format on
  // clang-format off
  CHECK(bad({{"d", "nan"}}, [](ParamReader& r) { r.real("d", 0.02, 1e-4, 0.5); }) ==
        "d must be a number from 0.0001 to 0.5, not 'nan'");
  // clang-format on
  // clang-format off
  CHECK(bad({{"domain", "all"}}, [](ParamReader& r) { r.choice("domain", {"thesis", "wide"}); }) ==
        "domain must be one of thesis, wide, not 'all'");
  // clang-format on
  // clang-format off
  CHECK(bad({{"depth", "3"}}, [](ParamReader& r) { r.whole("frac_bits", 16, 4, 30); }) ==
        "fig2_7 has no parameter 'depth' (parameters: frac_bits)");
  // clang-format on
}

TEST_CASE("a block's parameters are read under their prefix, over the values the bench fixes") {
  Params p;
  p.values = {{"bvnt.nr", "3"}, {"bvnt.bogus", "1"}, {"margin", "0"}};
  ParamReader r(p, "fig4_10");
  ParamReader b = r.block("bvnt.", {{"frac_bits", "16"}});
  CHECK(r.real("margin", 0.02, 0, 1) == 0);
  CHECK_NOTHROW(r.finish()); // bvnt.* belong to the block
  CHECK(b.whole("frac_bits", 8, 4, 30) == 16);
  CHECK(b.whole("nr", 2, 0, 4) == 3);
  CHECK(message_of([&] { b.finish(); }) ==
        "fig4_10 has no parameter 'bvnt.bogus' (parameters: bvnt.frac_bits, bvnt.nr)");
}

TEST_CASE("Fig. 2.4 warns when its sum saturates, as (1,1,1)·(1,1,1) = 3 does, and not for unit vectors") {
  auto inst = instantiate("fig2_4");
  Bench& s = *inst.top;
  const Values ones{{"a", {1, 1, 1}}, {"b", {1, 1, 1}}};
  const auto w = s.domain_warnings(ones);
  REQUIRE(w.size() == 1);
  CHECK(w[0].find("saturates") != std::string::npos);
  s.run(ones);
  // Sm holds s2.16: its largest word is 2 − 2^−16, where the exact 3 is clipped.
  CHECK(s.outputs().at("dot").at(0) == 2 - std::ldexp(1.0, -16));
  CHECK(s.domain_warnings({{"a", {0.6, 0.8, 0}}, {"b", {0, 0.6, 0.8}}}).empty());
  // Opposite all-ones vectors reach −3, below the smallest word −2.
  CHECK(s.domain_warnings({{"a", {1, 1, 1}}, {"b", {-1, -1, -1}}}).size() == 1);
}

// ---- microprograms that write past the span (issue: result tables read the
// reference past its end) ----

namespace {

std::string builtin_text(const char* id) { return std::string(microcode::builtin(id)); }

// `text` with `from` replaced by `to` once (the mutation), checked to apply.
std::string mutate(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string run_error(const std::string& id, const std::string& program, const std::string& file, Values in = {}) {
  Params p;
  p.microcode_text = program;
  p.microcode_file = file;
  auto inst = instantiate(id, p);
  Bench& s = *inst.top;
  for (const auto& port : s.ports())
    if (port.input && !in.count(port.name)) in[port.name] = port.example;
  return message_of([&] { s.run(in); });
}

} // namespace

TEST_CASE("an extra FB.we on Fig. 3.5's first instruction is an input error naming the program and the clock") {
  // The load clock writes too: with m = 16 the loop (clocks 2–16) and the
  // last instruction (clock 17) then make 17 writes, the last the extra one.
  const std::string text = mutate(builtin_text("fig3_5"), "        MS.sel RG1.en", "        FB.we MS.sel RG1.en");
  CHECK(run_error("fig3_5", text, "we.uc") ==
        "we.uc: FB holds 17 intensities for a span of 16 pixels (the extra write at clock 17 after start)");
}

TEST_CASE("an extra OUT.valid in Fig. 2.10's set-up is an input error naming the program and the clock of the write") {
  // The first set-up clock also writes a pixel: with m = 16 the span's last
  // write (clock m + 3 = 19) is the 17th, one more than the span has.
  const std::string text = mutate(builtin_text("fig2_10"), "        SU.RG.en ", "        SU.RG.en OUT.valid ");
  CHECK(run_error("fig2_10", text, "extra.uc") ==
        "extra.uc: NX–NZ holds 17 normals for a span of 16 pixels (the extra write at clock 19 after start)");
}

TEST_CASE("Fig. 2.9b without its done falls into the next instruction's write: an input error, not a 17th pixel") {
  // For even m the program ends `OUT.valid done` after 2m + 3 = 35 clocks;
  // without done the next line (odd: OUT.valid done) writes once more in clock 36.
  const std::string text =
      mutate(builtin_text("fig2_9b"), "        OUT.valid done                                           ; emit N_b",
             "        OUT.valid                                                ; emit N_b");
  CHECK(run_error("fig2_9b", text, "nodone.uc") ==
        "nodone.uc: NX–NZ holds 17 normals for a span of 16 pixels (the extra write at clock 36 after start)");
}

TEST_CASE(
    "a span's outputs are refused once its microprogram has written past it, as a debugger's result would read them") {
  Params p;
  p.microcode_text = mutate(builtin_text("fig2_10"), "        SU.RG.en ", "        SU.RG.en OUT.valid ");
  p.microcode_file = "extra.uc";
  auto inst = instantiate("fig2_10", p);
  Bench& s = *inst.top;
  Values in;
  for (const auto& port : s.ports())
    if (port.input) in[port.name] = port.example;
  s.begin(in);
  std::string first;
  for (int k = 0; k < 40 && !s.finished() && first.empty(); ++k) try {
      s.step_clock();
    } catch (const InputError& e) {
      first = e.what();
    }
  CHECK(first == "extra.uc: NX–NZ holds 17 normals for a span of 16 pixels (the extra write at clock 19 after start)");
  CHECK(message_of([&] { (void)s.outputs(); }).rfind("extra.uc: NX–NZ holds 17 normals", 0) == 0);
}

TEST_CASE("a user's microprogram that never reaches done is an input error naming its file") {
  // The baseline's pixel loop without its exit and its writes: it steps v
  // for ever, and the done after it is never reached.
  Params p;
  p.microcode_text =
      mutate(builtin_text("baseline_norm"), "OUT.valid VA.en CT.en if !CT.tc goto pix", "VA.en goto pix");
  p.microcode_file = "loop.uc";
  auto inst = instantiate("baseline_norm", p);
  Values in;
  for (const auto& port : inst.top->ports())
    if (port.input) in[port.name] = port.example;
  CHECK(message_of([&] { inst.top->run(in, 1000); }) ==
        "baseline_norm: no 'done' within 1000 clocks (microprogram loop.uc)");
}
