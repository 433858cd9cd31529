// The Fmax bound over a design's parts (host/hardware/synth_parts.hpp) with
// a stub in place of Yosys and nextpnr: which modules are parts, the split
// of one that fits neither device, the fallback to the other iCE40, the
// least Fmax and the part naming it, a part shared by two instances placed
// once, and the cache keyed by the part's text.
#include "host/hardware/synth_parts.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hwsim::hardware;

namespace {

// A module as the export writes one: ports, then its instances.
std::string module(const std::string& name, const std::vector<std::pair<std::string, std::string>>& subs,
                   const std::string& extra = "") {
  std::string s = "module " + name + " (\n    input [3:0] x,\n    output [3:0] y\n);\n";
  s += "  register #(.WIDTH(4)) r0 (\n    .d(x),\n    .q(y));\n"; // a primitive: never a part
  for (const auto& [m, i] : subs) s += "  " + m + " " + i + " (\n    .x(x),\n    .y());\n";
  return s + extra + "endmodule\n";
}

// The design: top t holds A, B twice, BIG (itself C and D) and LEAF.
std::vector<SourceFile> design(const std::string& d_extra = "") {
  return {{"register.v", "module register #(parameter WIDTH = 1) (input [WIDTH-1:0] d, output [WIDTH-1:0] q);\n"
                         "endmodule\n"},
          {"a.v", module("a", {})},
          {"b.v", module("b", {})},
          {"c.v", module("c", {})},
          {"d.v", module("d", {}, d_extra)},
          {"big.v", module("big", {{"c", "C"}, {"d", "D"}})},
          {"leaf.v", module("leaf", {})},
          {"t.v", module("t", {{"a", "A"}, {"b", "B1"}, {"big", "BIG"}, {"b", "B2"}, {"leaf", "LEAF"}})}};
}

// What the stub's devices hold: module → target → Fmax (absent: no fit).
const std::map<std::string, std::map<std::string, double>> fits{
    {"a", {{"ice40-up5k", 120.0}, {"ice40-hx8k", 130.0}}},
    {"b", {{"ice40-up5k", 80.0}, {"ice40-hx8k", 85.0}}},
    {"c", {{"ice40-hx8k", 150.0}}},
    {"d", {{"ice40-up5k", 60.0}, {"ice40-hx8k", 55.0}}},
};

struct Stub {
  std::vector<std::string> calls; // "module@target"
  SynthReport operator()(const std::string& top, const std::string& target) {
    calls.push_back(top + "@" + target);
    SynthReport r;
    r.top = top;
    r.design.luts = top == "leaf" ? 9000 : 100; // LEAF: more than the HX8K's 7680 even with DSPs
    r.design.dsps = target == "ice40-up5k" ? 2 : 0;
    const auto m = fits.find(top);
    if (m != fits.end() && m->second.count(target)) {
      r.placed = true;
      r.fmax_mhz = m->second.at(target);
      r.logic_cells_used = 150;
    } else {
      r.misfits.push_back({"logic cells", 9000, 5280});
      r.fmax_note = "not placed";
    }
    return r;
  }
};

PartsRequest request(const std::vector<SourceFile>& files, const std::string& target, const fs::path& cache = {}) {
  PartsRequest r;
  r.files = files;
  r.library = {"register.v"};
  r.top = "t";
  r.top_path = "t";
  r.target = target;
  r.cache = cache;
  r.cache_key = "test";
  return r;
}

const PartResult& part(const FmaxBound& b, const std::string& module) {
  for (const auto& p : b.parts)
    if (p.module == module) return p;
  FAIL("no part " << module);
  return b.parts.front();
}

} // namespace

TEST_CASE("a device instance is `  MODULE NAME (` of a design module; a primitive's #( is not one") {
  const auto subs = sub_instances(module("t", {{"a", "A"}, {"b", "B1"}, {"zz", "Z"}}), {"a", "b", "t"});
  REQUIRE(subs.size() == 2);
  CHECK(subs[0].module == "a");
  CHECK(subs[0].name == "A");
  CHECK(subs[1].module == "b");
  CHECK(subs[1].name == "B1");
}

TEST_CASE("the bound is the least Fmax over the parts, the part named; a split part's pieces and the fallback") {
  Stub stub;
  const FmaxBound b = fmax_bound(request(design(), "ice40-up5k"), std::ref(stub));
  // A, B (twice, placed once), C and D from BIG's split, LEAF unplaced; BIG itself is no part.
  REQUIRE(b.parts.size() == 5);
  CHECK(part(b, "b").path == "t.B1, t.B2");
  CHECK(std::count(stub.calls.begin(), stub.calls.end(), "b@ice40-up5k") == 1);
  CHECK(part(b, "c").path == "t.BIG.C");
  CHECK(part(b, "c").target == "ice40-hx8k");
  CHECK(part(b, "c").fallback);
  CHECK(part(b, "c").fmax_mhz == doctest::Approx(150.0));
  CHECK(part(b, "a").target == "ice40-up5k");
  CHECK_FALSE(part(b, "a").fallback);
  CHECK(part(b, "leaf").target.empty());
  CHECK_FALSE(part(b, "leaf").fmax_mhz.has_value());
  CHECK(part(b, "leaf").note.find("fits neither") != std::string::npos);
  // Its 9000 LUT4s on the UP5K, multipliers in DSPs, rule the HX8K out untried.
  CHECK(std::count(stub.calls.begin(), stub.calls.end(), "leaf@ice40-hx8k") == 0);
  CHECK(part(b, "leaf").note.find("ice40-hx8k not tried") != std::string::npos);
  REQUIRE(b.fmax_mhz.has_value());
  CHECK(*b.fmax_mhz == doctest::Approx(60.0)); // D's, below B's 80
  CHECK(b.bounding_path == "t.BIG.D");
  CHECK(b.bounding_module == "d");
  CHECK(b.bounding_target == "ice40-up5k");
  REQUIRE(b.unplaced.size() == 1);
  CHECK(b.unplaced[0] == "t.LEAF");
  CHECK(b.note().find("upper bound") != std::string::npos);
  CHECK(b.note().find("t.LEAF") != std::string::npos);
  // BIG was tried on both devices before it was split.
  CHECK(std::count(stub.calls.begin(), stub.calls.end(), "big@ice40-hx8k") == 1);

  // On the HX8K first: D's 55 there, and nothing falls back for C.
  Stub hx;
  const FmaxBound h = fmax_bound(request(design(), "ice40-hx8k"), std::ref(hx));
  CHECK(*h.fmax_mhz == doctest::Approx(55.0));
  CHECK(h.bounding_target == "ice40-hx8k");
  CHECK_FALSE(part(h, "c").fallback);

  const nlohmann::json j = to_json(b);
  CHECK(j["bounding_part"] == "t.BIG.D");
  CHECK(j["parts"].size() == 5);
  CHECK(j["upper_bound"] == true);
  const std::string t = to_text(b);
  CHECK(t.find("Fmax bound 60.00 MHz, set by t.BIG.D") != std::string::npos);
}

TEST_CASE("a top without sub-modules is its own one part, placed on the other iCE40 when the chosen cannot hold it") {
  std::vector<SourceFile> files{{"register.v", "module register; endmodule\n"}, {"c.v", module("c", {})}};
  PartsRequest r = request(files, "ice40-up5k");
  r.top = "c";
  r.top_path = "c";
  Stub stub;
  const FmaxBound b = fmax_bound(r, std::ref(stub));
  REQUIRE(b.parts.size() == 1);
  CHECK(b.bounding_path == "c");
  CHECK(b.bounding_target == "ice40-hx8k"); // C fits the HX8K alone
  CHECK(*b.fmax_mhz == doctest::Approx(150.0));
  CHECK(b.parts[0].fallback);
}

TEST_CASE("bound_of: none when no part has an Fmax; the generic target has no bound") {
  PartResult p;
  p.path = "t.X";
  p.module = "x";
  const FmaxBound b = bound_of({p});
  CHECK_FALSE(b.fmax_mhz.has_value());
  CHECK(b.unplaced == std::vector<std::string>{"t.X"});
  Stub stub;
  CHECK_THROWS_AS(fmax_bound(request(design(), "generic"), std::ref(stub)), SynthInputError);
}

TEST_CASE("the parts' results are cached by their text: a second run places nothing, a changed part again") {
  const fs::path cache = fs::path(HWSIM_TEST_OUT) / "synth_parts_test" / "cache";
  fs::remove_all(cache);
  Stub first;
  const FmaxBound a = fmax_bound(request(design(), "ice40-up5k", cache), std::ref(first));
  CHECK_FALSE(first.calls.empty());
  Stub second;
  const FmaxBound b = fmax_bound(request(design(), "ice40-up5k", cache), std::ref(second));
  CHECK(second.calls.empty());
  CHECK(*b.fmax_mhz == doctest::Approx(*a.fmax_mhz));
  CHECK(b.bounding_path == a.bounding_path);
  CHECK(part(b, "c").fallback);
  CHECK(part(b, "c").cached);
  // D changed: D alone again (BIG's text is the same, but its hash takes in D's).
  Stub third;
  fmax_bound(request(design("  // changed\n"), "ice40-up5k", cache), std::ref(third));
  CHECK(std::count(third.calls.begin(), third.calls.end(), "d@ice40-up5k") == 1);
  CHECK(std::count(third.calls.begin(), third.calls.end(), "a@ice40-up5k") == 0);
  CHECK(std::count(third.calls.begin(), third.calls.end(), "big@ice40-up5k") == 1);
}

TEST_CASE("the parts table keeps its columns apart however long a part's name") {
  FmaxBound b;
  PartResult shared;
  shared.path = "fig4_10.BVN.NORML.NR1, fig4_10.BVN.NORMH.NR1"; // 44 characters, with its module 58
  shared.module = "newton_step";
  shared.target = "ice40-hx8k";
  shared.fallback = true;
  shared.fmax_mhz = 10.8;
  shared.luts = 4260;
  shared.logic_cells = 4372;
  PartResult small;
  small.path = "fig4_10.BVSS";
  small.module = "specular";
  small.target = "ice40-up5k";
  small.fmax_mhz = 134.26;
  b.parts = {shared, small};
  b.fmax_mhz = 10.8;
  const std::string t = to_text(b);
  CAPTURE(t);
  // The name column is the longest name and two spaces: the device starts
  // at the same column on every line.
  const std::string longest = shared.path + " (newton_step)";
  CHECK(t.find("    " + longest + "  ice40-hx8k*") != std::string::npos);
  CHECK(t.find("    fig4_10.BVSS (specular)" + std::string(longest.size() + 2 - 23, ' ') + "ice40-up5k") !=
        std::string::npos);
  CHECK(t.find("    part (module)" + std::string(longest.size() + 2 - 13, ' ') + "device") != std::string::npos);
}
