// Numbers a reviewer can trust: an error that cannot be computed is null with
// a reason, a relative error only where the reference reaches one output LSB,
// JSON shaped like the data, warnings in the JSON, every sampled column over
// its whole domain. Expected values come from the formats and the formulas,
// written out here.
#include "host/bench/missing_peers.hpp"
#include "host/cli/reference_error.hpp"
#include "host/report/claims_detail.hpp"
#include "tests/support/hwsim_json.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using hwsim::testing::slurp;
using Result = hwsim::testing::Exit;

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("numbers_test", test); }

Result run_hwsim(const std::string& test, const std::string& args) {
  return hwsim::testing::hwsim_shell(out_dir(test), args);
}

json json_of(const std::string& test, const std::string& args) {
  return hwsim::testing::hwsim_json(out_dir(test), args);
}

constexpr double kLsb16 = 0x1p-16;

} // namespace

// ------------------------------------------------------------ the error rules

TEST_CASE("an element without a finite reference has no error, and says why") {
  hwsim::host::ReferenceError e(kLsb16);
  e.add(-13.2, std::numeric_limits<double>::quiet_NaN());
  CHECK(e.elements() == 1);
  CHECK(e.no_reference() == 1);
  CHECK_FALSE(e.max_abs().has_value());
  CHECK_FALSE(e.max_rel().has_value());
  CHECK_FALSE(e.max_lsb().has_value());
  CHECK_FALSE(e.abs_reason().empty());
  const json j = e.json();
  CHECK(j["abs"].is_null());
  CHECK(j["rel"].is_null());
  CHECK(j["lsb"].is_null());
  CHECK(j["no_reference"] == 1);
  CHECK(j.contains("abs_reason"));
  CHECK(j.contains("rel_reason"));
}

TEST_CASE("a relative error is taken only where the reference reaches one output LSB") {
  hwsim::host::ReferenceError e(kLsb16);
  e.add(0.25, 6.123e-17); // W of Fig. 3.6 at γ = 90°, n = 1: the reference is cos γ
  CHECK(*e.max_abs() == 0.25 - 6.123e-17);
  CHECK(*e.max_lsb() == doctest::Approx(0.25 * 65536));
  CHECK_FALSE(e.max_rel().has_value());
  CHECK(e.rel_skipped() == 1);
  e.add(0.5 + kLsb16, 0.5); // one LSB above a reference of 0.5
  CHECK(*e.max_rel() == doctest::Approx(2 * kLsb16).epsilon(1e-12));
  e.add(kLsb16, kLsb16); // exactly one LSB: taken, and exact
  CHECK(e.rel_skipped() == 1);
  CHECK(e.elements() == 3);
  CHECK(*e.mean_abs() == doctest::Approx((0.25 + kLsb16) / 3));
}

TEST_CASE("hwsim run fig3_3 --in x=1.5 --json: no reference, so no error, a reason and the warning") {
  const json j = json_of("run_nan", "run fig3_3 --in x=1.5 --json");
  CHECK(j["reference"]["y"].is_null());
  CHECK(j["outputs"]["y"].is_number());
  const json& e = j["error"]["y"];
  CHECK(e["abs"].is_null());
  CHECK(e["rel"].is_null());
  CHECK(e["lsb"].is_null());
  CHECK(e["no_reference"] == 1);
  CHECK(e["abs_reason"].get<std::string>().find("reference") != std::string::npos);
  REQUIRE(j["warnings"].is_array());
  REQUIRE(j["warnings"].size() == 1);
  CHECK(j["warnings"][0].get<std::string>().find("x = 1.5") != std::string::npos);
}

TEST_CASE("hwsim run fig3_3 --in x=1.5 prints no number where the error is not defined") {
  const Result r = run_hwsim("run_nan_text", "run fig3_3 --in x=1.5");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("nan") == std::string::npos);
  CHECK(r.out.find("no finite reference") != std::string::npos);
  CHECK(r.err.find("warning: x = 1.5") != std::string::npos);
}

TEST_CASE("a run inside the domain has no warnings key and a numeric error") {
  const json j = json_of("run_ok", "run fig3_3 --in x=0.3 --json");
  CHECK_FALSE(j.contains("warnings"));
  CHECK(j["error"]["y"]["abs"].is_number());
  CHECK(j["error"]["y"]["rel"].is_number());
  CHECK(j["error"]["y"]["rel_skipped"] == 0);
}

TEST_CASE("hwsim run fig3_6 at γ = 90°, n = 1: W = 0.25 against cos γ ≈ 6e-17, no relative error") {
  // ((1/2)(c − 1) + 1)² = 0.25 at c = 0 (the cos γ word holds 0), n = 1.
  const json j = json_of("run_rel", "run fig3_6 --in cos_gamma=6.123233995736766e-17 --in n=1 --in ks=1,1,1 --json");
  CHECK(j["outputs"]["w"].get<double>() == 0.25);
  const json& e = j["error"]["w"];
  CHECK(e["abs"].get<double>() == doctest::Approx(0.25));
  CHECK(e["rel"].is_null());
  CHECK(e["rel_skipped"] == 1);
  CHECK(e.contains("rel_reason"));
}

TEST_CASE("hwsim sweep fig3_6: the relative error leaves out references below one LSB and counts them") {
  const json j = json_of("sweep_rel", "sweep fig3_6 --samples 200 --json");
  bool counted = false;
  for (const json& row : j["rows"]) {
    CAPTURE(row.dump());
    REQUIRE(row["max_rel"].is_number());
    // W_hw ≤ 1 and every reference taken is ≥ 2⁻¹⁶: the ratio is at most 2¹⁶.
    CHECK(row["max_rel"].get<double>() <= 65536.0);
    CHECK(row["rel_skipped"].get<std::size_t>() <= row["elements"].get<std::size_t>());
    counted |= row["rel_skipped"].get<std::size_t>() > 0;
  }
  CHECK(counted); // γ = 90° is on the grid, where cos^n γ is 6e-17
  REQUIRE(j["warnings"].is_array());
  CHECK(j["warnings"][0].get<std::string>().find("below one output LSB") != std::string::npos);
}

// ------------------------------------------------------------------ JSON shapes

TEST_CASE("hwsim run --json: a span of vectors is an array of [x, y, z], one per pixel") {
  const json j = json_of("shape_span_vectors", "run fig2_7 --in m=16 --json");
  for (const char* part : {"outputs", "reference"}) {
    CAPTURE(part);
    const json& n = j[part]["n"];
    REQUIRE(n.is_array());
    CHECK(n.size() == 16);
    for (const json& v : n) {
      REQUIRE(v.is_array());
      CHECK(v.size() == 3);
      for (const json& x : v) CHECK(x.is_number());
    }
  }
  // The inputs: two vectors and a scalar.
  CHECK(j["inputs"]["na"].size() == 3);
  CHECK(j["inputs"]["na"][0].is_number());
  CHECK(j["inputs"]["m"].is_number());
  CHECK(j["inputs"]["m"].get<double>() == 16);
}

TEST_CASE("hwsim run --json: a colour is [r, g, b], a span an array of numbers, a scalar a number") {
  const json c = json_of("shape_colour", "run fig3_6 --in cos_gamma=1 --in n=10 --in ks=0.5,0.25,1 --json");
  REQUIRE(c["outputs"]["spec"].is_array());
  REQUIRE(c["outputs"]["spec"].size() == 3);
  // W = 1 at cos γ = 1, so R, G, B are the ks words.
  CHECK(c["outputs"]["spec"][0].get<double>() == 0.5);
  CHECK(c["outputs"]["spec"][1].get<double>() == 0.25);
  CHECK(c["outputs"]["w"].is_number());
  CHECK(c["inputs"]["ks"] == json::array({0.5, 0.25, 1.0}));
  const json s = json_of("shape_span", "run fig3_2 --in m=3 --in dphi=0.25 --in phi=0.5 --json");
  REQUIRE(s["outputs"]["cos_gamma"].is_array());
  CHECK(s["outputs"]["cos_gamma"].size() == 3);
  CHECK(s["outputs"]["cos_gamma"][0].is_number());
}

TEST_CASE("hwsim sweep --json gives the worst sample's vectors as [x, y, z]") {
  const json j = json_of("shape_sweep", "sweep fig2_6 --samples 20 --json");
  for (const json& row : j["rows"]) {
    const json& w = row["worst_inputs"];
    REQUIRE(w.contains("na"));
    CHECK(w["na"].is_array());
    CHECK(w["na"].size() == 3);
    CHECK(w["na"][0].is_number());
  }
}

TEST_CASE("hwsim describe --json gives a scalar input's example as a number, a vector's as [x, y, z]") {
  const json j = json_of("shape_describe", "describe fig2_7 --json");
  bool seen_scalar = false, seen_vector = false;
  for (const json& p : j["ports"]) {
    if (p["direction"] != "in") continue;
    if (p["shape"] == "scalar") {
      CHECK(p["example"].is_number());
      seen_scalar = true;
    } else if (p["shape"] == "vector") {
      CHECK(p["example"].size() == 3);
      seen_vector = true;
    }
  }
  CHECK(seen_scalar);
  CHECK(seen_vector);
}

// ------------------------------------------------------- sampling the whole domain

namespace {
// The cells of `column` in a sweep analysis table whose title contains `title`.
const json& analysis(const json& sweep, const std::string& title) {
  for (const json& t : sweep["analyses"])
    if (t["title"].get<std::string>().find(title) != std::string::npos) return t;
  FAIL("no analysis titled … " << title);
  static const json none;
  return none;
}
double lsb_cell(const json& cell) { return std::stod(cell.get<std::string>()); }
} // namespace

TEST_CASE("hwsim sweep fig3_6: the rounding over every n has odd n above even n's bound, within their own") {
  // t = (n/2)(c − 1) + 1: MUL1's product is exact for even n (n/2 a whole
  // number) and rounds by ≤ ½ LSB for odd n; MUL2's square rounds by ≤ ½ LSB
  // and doubles t's error (|2t| ≤ 2). Even n: ≤ 0.5 LSB; odd n: ≤ 1.5 LSB.
  const json j = json_of("every_n", "sweep fig3_6 --samples 400 --param clamp=prom --json");
  const json& t = analysis(j, "over every n = 1…255");
  REQUIRE(t["rows"].size() == 2);
  const json& even = t["rows"][0];
  const json& odd = t["rows"][1];
  CHECK(even["exponents"] == "even n");
  CHECK(odd["exponents"] == "odd n");
  CHECK(lsb_cell(even["rounding"]) <= 0.5);
  CHECK(lsb_cell(odd["rounding"]) <= 1.5);
  CHECK(lsb_cell(odd["rounding"]) > 0.5); // odd n were sampled: even n cannot give this
  CHECK(std::stoi(odd["at n"].get<std::string>()) % 2 == 1);
  // The word-width table's rounding column is over every n too.
  const json& widths = analysis(j, "against the fraction bits");
  for (const json& row : widths["rows"]) CHECK(lsb_cell(row["rounding"]) > 0.5);
}

namespace {
// The whole numbers a sweep drew for input `name`, from its CSV.
std::set<int> drawn(const std::string& test, const std::string& id, const std::string& name, int samples) {
  const fs::path csv = fs::path(HWSIM_TEST_OUT) / "numbers_test" / (test + ".csv");
  const Result r =
      run_hwsim(test, "sweep " + id + " --samples " + std::to_string(samples) + " --csv '" + csv.string() + "'");
  REQUIRE(r.status == 0);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  // The header's input columns follow the seven fixed ones.
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) head.push_back(cell);
  }
  const auto col = std::find(head.begin(), head.end(), name) - head.begin();
  REQUIRE(col < static_cast<long>(head.size()));
  std::set<int> out;
  while (std::getline(in, line)) {
    // Quoted vectors hold commas: split outside quotes.
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.push_back(cell), cell.clear();
      else cell += c;
    }
    cells.push_back(cell);
    out.insert(static_cast<int>(std::stod(cells.at(static_cast<std::size_t>(col)))));
  }
  return out;
}
} // namespace

TEST_CASE("hwsim sweep baseline_specular draws exponents beyond its ladder, odd and even") {
  const std::set<int> ns = drawn("baseline_specular_n", "baseline_specular", "n", 200);
  const std::set<int> ladder{1, 5, 10, 20, 50, 100, 200, 255};
  int off_ladder = 0, odd = 0, even = 0;
  for (int n : ns) {
    off_ladder += !ladder.count(n);
    (n % 2 ? odd : even) += 1;
  }
  CHECK(off_ladder > 20);
  CHECK(odd > 10);
  CHECK(even > 10);
}

TEST_CASE("hwsim sweep fig4_10 draws exponents over its domain, not n = 50 alone") {
  const std::set<int> ns = drawn("fig4_10_n", "fig4_10", "n", 60);
  CHECK(ns.size() > 10);
  CHECK(std::any_of(ns.begin(), ns.end(), [](int n) { return n % 2 == 1; }));
}

// ------------------------------------------------------------ timed verdicts

TEST_CASE("a ratio's interval spans each kernel's fastest eighth of runs, at least two of them") {
  using hwsim::claims::fastest_share;
  // ⌈n/8⌉, at least 2 (all of one).
  CHECK(fastest_share(1) == 1);
  CHECK(fastest_share(2) == 2);
  CHECK(fastest_share(11) == 2);
  CHECK(fastest_share(16) == 2);
  CHECK(fastest_share(17) == 3);
  CHECK(fastest_share(41) == 6);
}

namespace {
using hwsim::claims::Timing;
// Eleven paired runs: the baseline's times `base`·f_k against the method's
// 1 ns, so round k's ratio is base·f_k.
std::vector<double> scaled(double base, const std::vector<double>& f) {
  std::vector<double> v;
  for (double x : f) v.push_back(base * x);
  return v;
}
const std::vector<double> kSpread{0.90, 0.94, 0.96, 0.98, 0.99, 1.00, 1.01, 1.02, 1.04, 1.06, 1.10};
const std::vector<double> kOnes(11, 1.0);

hwsim::claims::SpeedResults pow2_timings(double sqrt_ratio, double rsqrt_ratio) {
  hwsim::claims::SpeedResults r;
  r.timings = {Timing{"pow2", "lerp_sqrt", sqrt_ratio, 10, scaled(sqrt_ratio, kSpread)},
               Timing{"pow2", "lerp_rsqrt", rsqrt_ratio, 10, scaled(rsqrt_ratio, kSpread)},
               Timing{"pow2", "bisect", 1.0, 10, kOnes}};
  return r;
}
std::string c3_verdict(double sqrt_ratio, double rsqrt_ratio) {
  const auto sp = pow2_timings(sqrt_ratio, rsqrt_ratio);
  return hwsim::claims::verdict_name(hwsim::claims::detail::c3(hwsim::claims::speed_ratios(sp), sp).verdict);
}
} // namespace

TEST_CASE("a ratio is the kernels' fastest runs' and its interval comes from each one's fastest eighth") {
  // The method at 1 ns every run: the baseline's fastest is 3.0·0.90, its
  // second fastest (⌈11/8⌉ = 2 runs make the eighth) 3.0·0.94.
  const auto sp = pow2_timings(3.0, 2.0);
  const auto rs = hwsim::claims::speed_ratios(sp);
  REQUIRE(rs.size() == 2);
  CHECK(rs[0].baseline == "lerp_sqrt");
  CHECK(rs[0].runs == 11);
  CHECK(rs[0].ratio == doctest::Approx(2.7));
  CHECK(rs[0].min == doctest::Approx(2.7));
  CHECK(rs[0].max == doctest::Approx(3.3));
  CHECK(rs[0].lo == doctest::Approx(3.0 * 0.90));
  CHECK(rs[0].hi == doctest::Approx(3.0 * 0.94));
  // Both kernels spread: fastest ÷ fastest, the interval from fastest ÷ the
  // method's 2nd to the baseline's 2nd ÷ fastest, the spread from fastest ÷
  // slowest to slowest ÷ fastest.
  hwsim::claims::SpeedResults both;
  both.timings = {Timing{"pow2", "lerp_sqrt", 3.0, 10, scaled(3.0, kSpread)},
                  Timing{"pow2", "bisect", 1.0, 10, scaled(1.0, kSpread)}};
  const auto r2 = hwsim::claims::speed_ratios(both);
  REQUIRE(r2.size() == 1);
  CHECK(r2[0].ratio == doctest::Approx(3.0));
  CHECK(r2[0].lo == doctest::Approx(2.7 / 0.94));
  CHECK(r2[0].hi == doctest::Approx(2.82 / 0.90));
  CHECK(r2[0].min == doctest::Approx(2.7 / 1.10));
  CHECK(r2[0].max == doctest::Approx(3.3 / 0.90));
}

TEST_CASE("C3's verdict: holds or fails only when the whole interval is on one side of 0.9 × 2.4") {
  // The bar is 0.9 × 2.4 = 2.16; against a method at 1 ns every run the
  // interval is 0.90–0.94 × the baseline's typical time.
  CHECK(c3_verdict(3.0, 2.6) == "holds");         // 2.34–2.44 against the rsqrt: above
  CHECK(c3_verdict(3.0, 2.35) == "inconclusive"); // 2.115–2.209: straddles
  CHECK(c3_verdict(3.0, 2.0) == "conditional");   // 1.80–1.88: below, the sqrt above
  CHECK(c3_verdict(2.35, 2.0) == "inconclusive"); // sqrt straddles: conditional or fails
  CHECK(c3_verdict(1.5, 1.4) == "fails");
  // At the bar's edges: 2.16 / 0.90 = 2.4 and 2.16 / 0.94 = 2.298.
  CHECK(c3_verdict(3.0, 2.41) == "holds");
  CHECK(c3_verdict(3.0, 2.39) == "inconclusive");
  CHECK(c3_verdict(3.0, 2.30) == "inconclusive");
  CHECK(c3_verdict(3.0, 2.29) == "conditional");
}

TEST_CASE("a timed claim with a kernel missing from the timings is inconclusive, not failed") {
  hwsim::claims::SpeedResults sp;
  sp.timings = {Timing{"pow2", "lerp_sqrt", 3.0, 10, scaled(3.0, kSpread)}, Timing{"pow2", "bisect", 1.0, 10, kOnes}};
  const auto c = hwsim::claims::detail::c3(hwsim::claims::speed_ratios(sp), sp);
  // Against std::sqrt it holds; the rsqrt is not timed: holds or conditional.
  CHECK(c.verdict == hwsim::claims::Verdict::inconclusive);
  CHECK(c.finding.find("not timed") != std::string::npos);
}

TEST_CASE("the timed claims state the tolerance the code applies") {
  const auto sp = pow2_timings(3.0, 2.6);
  const auto c = hwsim::claims::detail::c3(hwsim::claims::speed_ratios(sp), sp);
  CHECK(hwsim::claims::kSpeedTolerance == 0.9);
  CHECK(c.method.find("at or above 90 % of the claimed factor") != std::string::npos);
  CHECK(c.method.find("within 10 %") == std::string::npos);
  CHECK(c.measured["bar"].get<double>() == doctest::Approx(2.16));
  const json& s = c.measured["ratio_spread"];
  CHECK(s["runs"] == 11);
  CHECK(s["interval"][0].get<double>() == doctest::Approx(3.0 * 0.90));
  CHECK(s["min"].get<double>() == doctest::Approx(2.7));
}

// ------------------------------------------------------------ host work in the costs

TEST_CASE("fig4_10's set-up normalises the end normals in software: a doubled N_a gives the same pixels") {
  const std::string rest = " --in nb=-0.25,0.15,0.956 --in m=8 --json";
  const json unit = json_of("host_unit", "run fig4_10 --in na=0.3,0.2,0.933" + rest);
  const json twice = json_of("host_twice", "run fig4_10 --in na=0.6,0.4,1.866" + rest);
  CHECK(unit["outputs"]["rgb"] == twice["outputs"]["rgb"]);
}

TEST_CASE("every cost table counts fig4_10's end-normal normalisation as host work per span") {
  // Per normal: v·v (3 mul, 2 add), √, 1/|v| (a division), v·(1/|v|) (3 mul); two normals a span.
  const auto check = [](const json& h) {
    CHECK(h["multiplications"] == 12);
    CHECK(h["additions"] == 4);
    CHECK(h["divisions"] == 2);
    CHECK(h["square_roots"] == 2);
    CHECK(h["in_gate_count"] == false);
    CHECK(h["per"] == "span and light");
  };
  const json costs = json_of("host_claims", "claims --hardware --json");
  REQUIRE(costs["methods"].size() > 0);
  for (const json& m : costs["methods"]) check(m["host_work"]);
  check(json_of("host_describe", "describe fig4_10 --json")["cost"]["host_work"]);
  const Result text = run_hwsim("host_text", "claims --hardware");
  CHECK(text.out.find("12 mul, 4 add, 2 div, 2 sqrt") != std::string::npos);
  CHECK_FALSE(json_of("host_none", "describe fig3_6 --json")["cost"].contains("host_work"));
}

TEST_CASE("normalised linear interpolation is at most 4.07° from the slerp at 90°, as baseline_norm says") {
  // At 90°: the lerp direction is atan(t/(1 − t)) from N_a, the slerp t·90°;
  // the difference peaks where 1/((1 − t)² + t²) = π/2.
  const double pi = 3.14159265358979323846;
  const double t = (1 - std::sqrt(4 / pi - 1)) / 2;
  const double peak = (t * pi / 2 - std::atan(t / (1 - t))) * 180 / pi; // the lerp lags the slerp here
  CHECK(peak == doctest::Approx(4.0746).epsilon(1e-4));
  double dense = 0;
  for (int i = 0; i <= 100000; ++i) {
    const double u = i / 100000.0;
    dense = std::max(dense, std::fabs(std::atan2(u, 1 - u) - u * pi / 2) * 180 / pi);
  }
  CHECK(dense == doctest::Approx(peak).epsilon(1e-6));
  const std::string src = slurp(fs::path(HWSIM_SOURCE_DIR) / "blocks/benches/ch2/baseline_norm.cpp");
  CHECK(src.find("at most 4.07°") != std::string::npos);
  CHECK(src.find("0.6° at 90°") == std::string::npos);
}

// ------------------------------------------------------------ bench: what is missing

TEST_CASE("hwsim bench names the missing step for a peer: build, configure again, or install") {
  using hwsim::host::missing_peer_step;
  hwsim::host::PeerSetting s;
  s.configured = {"handwritten", "icarus", "verilator", "systemc"};
  s.source_dir = "/src";
  s.build_dir = "/src/build";
  s.peers_dir = "/src/build/tests/peers";
  // Installed and configured, the target not built: exactly the build step.
  const std::string built = missing_peer_step("verilator", s, true);
  CHECK(built.find("cmake --build /src/build --target peers") != std::string::npos);
  CHECK(built.find("install") == std::string::npos);
  // Installed after configuring: configure again, then build.
  s.configured = {"handwritten"};
  const std::string again = missing_peer_step("systemc", s, true);
  CHECK(again.find("cmake -S /src -B /src/build && cmake --build /src/build --target peers") != std::string::npos);
  // Not installed: the package.
  const std::string install = missing_peer_step("icarus", s, false);
  CHECK(install.find("apt-get install iverilog") != std::string::npos);
  // A --peers folder of the user's: where it looked.
  s.own_dir = false;
  s.peers_dir = "/elsewhere";
  CHECK(missing_peer_step("verilator", s, true).find("--peers /elsewhere") != std::string::npos);
}

TEST_CASE("hwsim bench --json lists the step for each peer it could not run") {
  const fs::path empty = fs::path(HWSIM_TEST_OUT) / "numbers_test" / "no_peers";
  fs::remove_all(empty);
  fs::create_directories(empty);
  const json j =
      json_of("bench_missing", "bench --quick --json --schematic fig3_6 --untraced --clocks 2000 --repeats 1 "
                               "--engines hwsim verilator --peers '" +
                                   empty.string() + "'");
  REQUIRE(j.contains("missing_steps"));
  CHECK(j["missing_steps"]["verilator"].get<std::string>().find(empty.string()) != std::string::npos);
}

// ------------------------------------------------------------------ plots

#include "host/report/plot.hpp"

namespace {
std::size_t count_of(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}
hwsim::plot::Series line(const std::string& label, std::vector<double> y) {
  hwsim::plot::Series s;
  s.label = label;
  for (std::size_t i = 0; i < y.size(); ++i) s.x.push_back(8 + 2.0 * static_cast<double>(i));
  s.y = std::move(y);
  return s;
}
} // namespace

TEST_CASE("lines that coincide on the page are drawn once and listed together; a line apart is not") {
  hwsim::plot::Plot p;
  p.log_y = true;
  p.markers = true;
  // b differs from a by 0.01 % (far below a pixel over eight decades), c by a factor of 3.
  p.series = {line("a", {1e-2, 1e-3, 1e-4}), line("b", {1.0001e-2, 1.0001e-3, 1.0001e-4}),
              line("c", {3e-2, 3e-3, 3e-4})};
  const auto drawn_as = hwsim::plot::coinciding(p);
  CHECK(drawn_as == std::vector<std::size_t>{0, 0, 2});
  const std::string svg = hwsim::plot::to_svg(p);
  CHECK(count_of(svg, "<path ") == 2);
  CHECK(svg.find("= b (the same line)") != std::string::npos);
  CHECK(svg.find(">c<") != std::string::npos);
  // A line that meets another at one point only stays a line of its own.
  p.series = {line("a", {1e-2, 1e-3, 1e-4}), line("d", {1e-2, 5e-3, 1e-4})};
  CHECK(hwsim::plot::coinciding(p) == std::vector<std::size_t>{0, 1});
}

TEST_CASE("point labels stay inside the plot area, clear of the tick labels below it") {
  hwsim::plot::Plot p;
  p.ymin = 0;
  hwsim::plot::Series s;
  s.points = true;
  for (int i = 0; i < 6; ++i) {
    s.x.push_back(80 + 5 * i);
    s.y.push_back(i % 2 ? 5.6 : 0.05); // on the x axis and near the top
    s.point_labels.push_back("a label of some length " + std::to_string(i));
  }
  p.series = {s};
  const std::string svg = hwsim::plot::to_svg(p);
  // The plot area's frame: the first <rect … fill="none" stroke="black"/>.
  const std::regex frame_re(
      "<rect x=\"([0-9.]+)\" y=\"([0-9.]+)\" width=\"([0-9.]+)\" height=\"([0-9.]+)\" fill=\"none\" stroke=\"black\"");
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, frame_re));
  const double top = std::stod(m[2]), bottom = top + std::stod(m[4]);
  const std::regex label_re("<text x=\"([0-9.]+)\" y=\"([0-9.]+)\" font-size=\"10\">a label");
  std::size_t labels = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label_re); it != std::sregex_iterator(); ++it) {
    const double y = std::stod((*it)[2]);
    CHECK(y <= bottom - 2); // above the x axis, so clear of its tick labels
    CHECK(y - 11 >= top);   // and below the frame's top
    ++labels;
  }
  CHECK(labels == 6);
}

TEST_CASE("hwsim sweep --json gives each variant's worst inputs by its own ports (fig3_5 cos=thesis has phi)") {
  const json j = json_of("shape_variant", "sweep fig3_5 --samples 16 --json");
  bool thesis = false;
  for (const json& row : j["rows"])
    if (row["variant"] == "cos=thesis") {
      thesis = true;
      CHECK(row["worst_inputs"].contains("phi"));
      CHECK_FALSE(row["worst_inputs"].contains("cos_step"));
    }
  CHECK(thesis);
}

TEST_CASE("hwsim summary --json carries the sweep's warnings: references below one LSB left out of max rel") {
  const json j = json_of("summary_warnings", "summary --chapter 3 --samples 40 --json");
  REQUIRE(j["warnings"].is_array());
  bool fig3_6 = false;
  for (const json& w : j["warnings"]) fig3_6 |= w.get<std::string>().rfind("fig3_6", 0) == 0;
  CHECK(fig3_6);
  for (const json& row : j["rows"]) CHECK(row.contains("rel_skipped"));
}
