// The bench layer: the one parameter reader, and what every bench promises
// about its inputs (warnings where a device saturates inside its ports'
// domain).
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/params.hpp"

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
  CHECK(bad({{"frac_bits", "12x"}}, [](ParamReader& r) { r.whole("frac_bits", 16, 4, 30); }) ==
        "frac_bits must be a whole number from 4 to 30, not '12x'");
  CHECK(bad({{"frac_bits", "31"}}, [](ParamReader& r) { r.whole("frac_bits", 16, 4, 30); }) ==
        "frac_bits must be a whole number from 4 to 30, not '31'");
  CHECK(bad({{"d", "nan"}}, [](ParamReader& r) { r.real("d", 0.02, 1e-4, 0.5); }) ==
        "d must be a number from 0.0001 to 0.5, not 'nan'");
  CHECK(bad({{"domain", "all"}}, [](ParamReader& r) { r.choice("domain", {"thesis", "wide"}); }) ==
        "domain must be one of thesis, wide, not 'all'");
  CHECK(bad({{"depth", "3"}}, [](ParamReader& r) { r.whole("frac_bits", 16, 4, 30); }) ==
        "fig2_7 has no parameter 'depth' (parameters: frac_bits)");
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
  CHECK(message_of([&] { b.finish(); }) == "fig4_10 has no parameter 'bvnt.bogus' (parameters: bvnt.frac_bits, bvnt.nr)");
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
