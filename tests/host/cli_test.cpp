// The hwsim command as a user meets it: the built binary run through the
// shell, its JSON, its interactive `step` session, its errors (exit status 2,
// one `hwsim:` line on stderr, no file left behind), a user microprogram, the
// Graphviz netlist and the examples in every --help.
#include "tests/support/exact.hpp"
#include "tests/support/hwsim_json.hpp"
#include "tests/support/hwsim_process.hpp"
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

using namespace hwsim::testing; // the built hwsim as a process, its files, the reference arithmetic
using Result = Exit;

fs::path out_dir(const std::string& test) { return test_dir("cli_test", test); }

// Runs `hwsim ARGS` through the shell (ARGS as written, already quoted),
// optionally with `input` on its standard input.
Result hwsim_cli(const fs::path& dir, const std::string& args, const std::string& input = "") {
  return hwsim_shell(dir, args, input);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) v.push_back(l);
  return v;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// An error exit: status 2, nothing on stdout, `n` lines on stderr, the
// first starting "hwsim:"; returns those lines.
std::vector<std::string> check_error_lines(const Result& r, std::size_t n) {
  CAPTURE(r.err);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  const auto l = lines_of(r.err);
  REQUIRE(l.size() == n);
  CHECK(l[0].rfind("hwsim: ", 0) == 0);
  return l;
}

// A usage error: exactly one such line, ended.
void check_usage_error(const Result& r) {
  check_error_lines(r, 1);
  CAPTURE(r.err);
  CHECK(r.err.back() == '\n');
}

void check_no_vcd(const fs::path& vcd) {
  CAPTURE(vcd.string());
  CHECK_FALSE(fs::exists(vcd));
  CHECK_FALSE(fs::exists(vcd.string() + ".tmp"));
  CHECK_FALSE(fs::exists(fs::path(vcd).replace_extension(".gtkw")));
}

// ---- the Fig. 3.3 datapath in integers (see tests/blocks/schematics_test.cpp) ----

long long product(long long a, long long b) { return round_half_even(a * b, 1ll << 16); }

// Table 3.1, row 1 (0 ≤ x < 0.5) and row 2 (0.5 ≤ x < 0.75): C, B, A in print order.
struct Coeffs {
  double c, b, a;
};
constexpr Coeffs kRow1{1.57, -0.972, -0.144};
constexpr Coeffs kRow2{1.439, -0.447, -0.677};

// What the built-in microprogram computes: Ĉ + r2 + r3 for x ≥ 0, Ĉ' − r2 + r3 for x < 0,
// r1 = round(Â x̂), r2 = round(r1 x̂), r3 = round(B̂ x̂), Ĉ' = round(π − C).
double fig3_3_model(const Coeffs& k, double x, bool negative_branch) {
  const long long X = quantise(x, 16), A = quantise(k.a, 16), B = quantise(k.b, 16);
  const long long C = x < 0 ? quantise(std::numbers::pi - k.c, 16) : quantise(k.c, 16);
  const long long r2 = product(product(A, X), X), r3 = product(B, X);
  const long long y = (x < 0 && negative_branch) ? C - r2 + r3 : C + r2 + r3;
  return std::ldexp(static_cast<double>(y), -16);
}

// The bound of tests/blocks/schematics_test.cpp for row 1 at x ≥ 0: the polynomial's
// own max error E (dense loop) + u(3 + 2|x̂| + x̂²) + u·max|B + 2Ax|, u = 2^−17.
double row1_bound(double x) {
  const double u = std::ldexp(1.0, -17);
  double e = 0;
  const int n = 100001;
  for (int i = 0; i < n; ++i) {
    const double t = (0.5 + 2 * u) * i / (n - 1);
    e = std::max(e, std::fabs((kRow1.a * t + kRow1.b) * t + kRow1.c - std::acos(t)));
  }
  const double slope = std::max(std::fabs(kRow1.b), std::fabs(kRow1.b + 2 * kRow1.a * (0.5 + 2 * u)));
  return e + u * (3 + 2 * std::fabs(x) + x * x) + u * slope + 1e-12;
}

std::string builtin_microcode() {
  const std::string text = slurp(fs::path(HWSIM_SOURCE_DIR) / "microcode" / "fig3_3.uc");
  REQUIRE(!text.empty());
  return text;
}

nlohmann::json run_json(const fs::path& dir, const std::string& args) {
  return hwsim_json(dir, "run fig3_3 " + args + " --json");
}

} // namespace

TEST_CASE("hwsim run --json prints the schematic, clocks, inputs, outputs, reference and consistent errors") {
  const nlohmann::json j = run_json(out_dir("run_json"), "--in x=0.3");
  for (const char* key : {"schematic", "clocks", "inputs", "outputs", "reference", "error"}) {
    CAPTURE(key);
    CHECK(j.contains(key));
  }
  CHECK(j["schematic"] == "fig3_3");
  CHECK(j["clocks"] == 4);
  CHECK(j["inputs"]["x"].get<double>() == 0.3);
  const double y = j["outputs"]["y"].get<double>();
  const double ref = j["reference"]["y"].get<double>();
  CHECK(std::fabs(ref - std::acos(0.3)) <= 1e-12);
  const double abs_err = j["error"]["y"]["abs"].get<double>();
  CHECK(abs_err == doctest::Approx(std::fabs(y - ref)).epsilon(1e-12));
  CHECK(j["error"]["y"]["rel"].get<double>() == doctest::Approx(abs_err / std::fabs(ref)).epsilon(1e-12));
  CHECK(j["error"]["y"]["lsb"].get<double>() == doctest::Approx(abs_err * 65536).epsilon(1e-12)); // LSB of s9.16
  CHECK(std::fabs(y - std::acos(0.3)) <= row1_bound(0.3));
  CHECK(y == fig3_3_model(kRow1, 0.3, true)); // the exact word
}

TEST_CASE("hwsim run --blocks compares each block with exact arithmetic on its input words") {
  const fs::path dir = out_dir("run_blocks");
  const auto blocks = [&](const std::string& args) {
    const Result r = hwsim_cli(dir, "run fig2_4 --blocks --json " + args);
    REQUIRE(r.status == 0);
    std::map<std::string, nlohmann::json> by_name;
    const auto j = nlohmann::json::parse(r.out);
    for (const auto& b : j["blocks"]) by_name[b["instance"].get<std::string>()] = b;
    return by_name;
  };
  // Fig. 2.4: MUL1–MUL3 (s2.16 × s2.16 → s2.16, rounding half to even,
  // saturating) and Sm, a three-operand adder. An input word is the value
  // rounded to 16 fraction bits; a product has 32, rounded to 16.
  const auto word = [](double v) { return static_cast<std::int64_t>(std::nearbyint(v * 65536)); };
  const auto product_err = [](std::int64_t a, std::int64_t b) { // LSBs of p, p rounded half to even
    const std::int64_t exact = a * b, q = exact >> 16, rem = exact & 0xffff;
    const std::int64_t p = rem > 0x8000 || (rem == 0x8000 && (q & 1)) ? q + 1 : q;
    return std::fabs(static_cast<double>(p * 65536 - exact) / 65536);
  };
  auto b = blocks("--in a=0.6,0.8,0 --in b=0,0.6,0.8");
  CHECK(b["MUL1"]["max_err_lsb"].get<double>() == 0); // 0.6 · 0
  CHECK(b["MUL2"]["max_err_lsb"].get<double>() == doctest::Approx(product_err(word(0.8), word(0.6))).epsilon(1e-12));
  CHECK(b["MUL3"]["max_err_lsb"].get<double>() == 0); // 0 · 0.8
  CHECK(b["Sm"]["max_err_lsb"].get<double>() == 0);   // a sum in range is exact
  for (const char* m : {"MUL1", "MUL2", "MUL3", "Sm"}) {
    CAPTURE(m);
    CHECK(b[m]["changes"] == 1); // combinational: the settled state
    CHECK(b[m]["overflows"] == 0);
  }
  // Out of range: 1.9² saturates each product at the largest word 2^17 − 1,
  // and their sum saturates again.
  b = blocks("--in a=1.9,1.9,1.9 --in b=1.9,1.9,1.9");
  const double w = static_cast<double>(word(1.9)), top = 131071;
  for (const char* m : {"MUL1", "MUL2", "MUL3"}) {
    CAPTURE(m);
    CHECK(b[m]["max_err_lsb"].get<double>() == doctest::Approx(w * w / 65536 - top).epsilon(1e-12));
    CHECK(b[m]["overflows"] == 1);
  }
  CHECK(b["Sm"]["max_err_lsb"].get<double>() == 3 * top - top);
  CHECK(b["Sm"]["overflows"] == 1);
  // Fig. 3.2, clocked: MUL rounds to nearest (≤ ½ LSB); AW, the PROM's
  // address wired from PSm, drops 14 low wires (truncation, < 1 LSB) and the
  // high ones on purpose (a negative phase's address wraps, not counted).
  const Result r = hwsim_cli(dir, "run fig3_2 --blocks --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  std::size_t seen = 0;
  for (const auto& blk : j["blocks"]) {
    CAPTURE(blk.dump());
    CHECK(blk["overflows"] == 0);
    if (blk["instance"] == "MUL") CHECK(blk["max_err_lsb"].get<double>() <= 0.5);
    if (blk["instance"] == "AW") CHECK(blk["max_err_lsb"].get<double>() < 1);
    seen += blk["instance"] == "MUL" || blk["instance"] == "AW";
    CHECK(blk["changes"].get<int>() >= 1);
  }
  CHECK(seen == 2);
}

TEST_CASE("hwsim run labels a vector's rows by pixel and component") {
  const fs::path dir = out_dir("run_labels");
  const auto first_column = [&](const std::string& args) {
    const Result r = hwsim_cli(dir, args);
    REQUIRE(r.status == 0);
    std::vector<std::string> labels;
    const auto l = lines_of(r.out);
    for (std::size_t i = 3; i < l.size() && l[i].rfind('(', 0) != 0; ++i)
      labels.push_back(l[i].substr(0, l[i].find(' ')));
    return labels;
  };
  CHECK(first_column("run fig2_6") == std::vector<std::string>{"n.x", "n.y", "n.z"});
  CHECK(first_column("run fig2_7 --in m=2") ==
        std::vector<std::string>{"n[0].x", "n[0].y", "n[0].z", "n[1].x", "n[1].y", "n[1].z"});
  CHECK(first_column("run fig3_6") == std::vector<std::string>{"w", "spec.r", "spec.g", "spec.b"});
  CHECK(first_column("run fig3_2 --in m=2 --in dphi=0.5 --in phi=0.5") ==
        std::vector<std::string>{"cos_gamma[0]", "cos_gamma[1]"});
}

TEST_CASE("hwsim summary names each variant with its parameter, and takes only chapters it has") {
  const fs::path dir = out_dir("summary");
  Result r = hwsim_cli(dir, "summary --chapter 2 --samples 20 --json");
  REQUIRE(r.status == 0);
  std::vector<std::string> fig2_7;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& row : j["rows"])
    if (row["id"] == "fig2_7") fig2_7.push_back(row["variant"].get<std::string>());
  CHECK(fig2_7 == std::vector<std::string>{"d=0.02", "d=0.005", "d=0.001"}); // fig2_7's threshold d
  // Text: every row's variant starts where the heading's does, "§2.2 (no figure)" included.
  r = hwsim_cli(dir, "summary --chapter 2 --samples 20");
  REQUIRE(r.status == 0);
  const auto l = lines_of(r.out);
  const auto col = [](const std::string& line, const std::string& cell) {
    const auto at = line.find(cell);
    return at == std::string::npos ? at
                                   : static_cast<std::size_t>(std::count_if(line.begin(), line.begin() + at,
                                                                            [](char c) { return (c & 0xc0) != 0x80; }));
  };
  const std::size_t variant = col(l.at(0), "variant");
  for (const auto& line : l)
    if (line.rfind("h ", 0) == 0) CHECK(col(line, "coeffs=") == variant);
  r = hwsim_cli(dir, "summary --chapter 1");
  check_usage_error(r);
  CHECK(contains(r.err, "--chapter"));
}

TEST_CASE("hwsim step runs clock by clock from standard input and ends on the run's result") {
  const fs::path dir = out_dir("step");
  const Result r = hwsim_cli(dir, "step fig3_3 --in x=0.3", "step\nregs\nrun\nprint PSm.q\nquit\n");
  CAPTURE(r.out);
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto l = lines_of(r.out);
  // The step's clock 1, then the run's stop at clock 4 (a run prints no
  // line per clock: clocks 2 and 3 do not show); none after (it is done).
  std::vector<std::size_t> at;
  for (int k = 1; k <= 5; ++k) {
    const auto it = std::find_if(l.begin(), l.end(), [&](const std::string& s) {
      return s.rfind("clock " + std::to_string(k) + " ", 0) == 0 || s == "clock " + std::to_string(k);
    });
    if (k == 1 || k == 4) {
      REQUIRE(it != l.end());
      at.push_back(static_cast<std::size_t>(it - l.begin()));
    } else {
      CHECK(it == l.end());
    }
  }
  CHECK(std::is_sorted(at.begin(), at.end()));
  // The stop lines: clock, micro-PC, time (rising edges at 5 ns + 10 ns·k),
  // the .uc line the next clock executes (line 6: "RG.en CT2.inc"), disassembled
  // in the field order; done at clock 4.
  CHECK(l[at[0]] == "clock 1  uPC=1  5 ns  microcode/fig3_3.uc:6  CT2.inc RG.en");
  CHECK(l[at[1]] == "clock 4  uPC=0 (done)  35 ns");
  CHECK(l[at[1] - 1] == "done after clock 4");
  // `regs` after clock 1: CT2 = 1, RG = 0, PSm = C = round(1.57·2^16) = 0x191ec, uPC = 1.
  const auto has = [&](const std::string& prefix) {
    return std::any_of(l.begin(), l.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
  };
  CHECK(has("CT2.q = 1 "));
  CHECK(has("RG.q = 0 "));
  CHECK(has("PSm.q = 1.57000732 (0x00191ec s9.16)"));
  CHECK(has("SEQ.uPC = 1 "));
  // The final `print PSm.q`: the last line starting "PSm.q = " holds the run's word.
  std::string last;
  for (const auto& s : l)
    if (s.rfind("PSm.q = ", 0) == 0) last = s;
  const double y = run_json(dir, "--in x=0.3")["outputs"]["y"].get<double>();
  const auto word = static_cast<unsigned long long>(std::llround(std::ldexp(y, 16))) & ((1ull << 25) - 1);
  char hex[32];
  std::snprintf(hex, sizeof hex, "(0x%07llx s9.16)", word);
  CHECK(contains(last, hex));
  CHECK(std::stod(last.substr(8)) == doctest::Approx(y).epsilon(1e-8)); // printed to 9 digits
}

TEST_CASE("a step session's print and watch take a block's name or a glob") {
  const fs::path dir = out_dir("step_globs");
  // Fig. 3.2's labels: RG1, RG2 (registers, output q); PSm the accumulator
  // (sum q, its sign and carry out co).
  const Result r = hwsim_cli(dir, "step fig3_2", "print RG*\nprint PSm\nprint RG9*\ndisplay RG?.q\nstep\nquit\n");
  // The bad glob fails the script (status 1), on standard error.
  REQUIRE(r.status == 1);
  CHECK(r.err == "<stdin>:3: error: no signal matches 'RG9*'\n");
  const auto l = lines_of(r.out);
  std::vector<std::string> names;
  for (std::size_t i = 1; i < l.size() && l[i].rfind("1: ", 0) != 0; ++i)
    names.push_back(l[i].substr(0, l[i].find(" = ")));
  CHECK(names == std::vector<std::string>{"RG1.q", "RG2.q", "PSm.q", "PSm.sign", "PSm.co"});
  // Displayed when asked for and after the clock: both registers, as
  // loaded from dphi and cos_beta.
  CHECK(std::count_if(l.begin(), l.end(), [](const std::string& s) { return s.rfind("1: RG", 0) == 0; }) == 4);
}

TEST_CASE("a step session's vcd takes globs, as --vcd-signals does") {
  const fs::path dir = out_dir("step_vcd_globs");
  const fs::path vcd = dir / "s.vcd";
  const Result r = hwsim_cli(dir, "step fig3_2", "vcd " + vcd.string() + " RG*\nstep 2\nquit\n");
  REQUIRE(r.status == 0);
  // The scopes holding a var: RG1 and RG2 alone, one q each.
  std::vector<std::string> scopes;
  std::string scope;
  for (const auto& l : lines_of(slurp(vcd))) {
    if (l.rfind("$scope module ", 0) == 0) scope = l.substr(14, l.find(' ', 14) - 14);
    if (l.rfind("$var ", 0) == 0) { // $var wire 29 ! q [28:0] $end
      std::istringstream words(l);
      std::string w[5];
      for (auto& x : w) words >> x;
      scopes.push_back(scope + "." + w[4]);
    }
  }
  CHECK(scopes == std::vector<std::string>{"RG1.q", "RG2.q"});
}

TEST_CASE("an unknown signal in a step session is an error message and the session goes on") {
  const fs::path dir = out_dir("step_unknown");
  const Result r = hwsim_cli(dir, "step fig3_3 --in x=0.3", "print nosuch\nstep\nprint CT2.q\nquit\n");
  CAPTURE(r.out);
  // A script whose command failed ends with status 1, the error on
  // standard error naming its line.
  CHECK(r.status == 1);
  CHECK(r.err.rfind("<stdin>:1: error: unknown signal 'nosuch'", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  // After the error: a clock and a print still happen.
  const auto l = lines_of(r.out);
  CHECK(std::find(l.begin(), l.end(), "CT2.q = 1 (0x1)") != l.end());
}

// The `result` table's row for output `name`: hardware and reference columns.
std::pair<double, double> result_row(const std::vector<std::string>& lines, std::size_t from, const std::string& name) {
  for (std::size_t i = from; i < lines.size(); ++i)
    if (lines[i].rfind(name + " ", 0) == 0) {
      std::istringstream row(lines[i].substr(name.size()));
      double hw = NAN, ref = NAN;
      row >> hw >> ref;
      return {hw, ref};
    }
  FAIL("no row for " << name << " after line " << from);
  return {NAN, NAN};
}

std::size_t line_index(const std::vector<std::string>& lines, const std::string& text, std::size_t from = 0) {
  for (std::size_t i = from; i < lines.size(); ++i)
    if (lines[i] == text) return i;
  FAIL("no line '" << text << "' after line " << from);
  return lines.size();
}

// A step session's output lines and its errors; the session must end with
// status 0 if it has none, 1 if it has.
std::pair<std::vector<std::string>, std::vector<std::string>>
session_lines(const fs::path& dir, const std::string& args, const std::string& input) {
  const Result r = hwsim_cli(dir, "step " + args, input);
  CAPTURE(r.out);
  CAPTURE(r.err);
  REQUIRE(r.status == (r.err.empty() ? 0 : 1));
  return {lines_of(r.out), lines_of(r.err)};
}

TEST_CASE("a step session loads new inputs once a computation is done and prints each result beside the reference") {
  const fs::path dir = out_dir("step_load");
  const auto [l, err] = session_lines(dir, "fig3_3 --in x=0.3",
                                      "load x=-0.7\nrun\nresult\nload x=-0.7\nstep\nload x=0.1\nrun\nresult\nquit\n");
  // Refused before the first computation has run (4 clocks: `hwsim list`),
  // and in the middle of the second (the script's lines 1 and 6).
  CHECK(err == std::vector<std::string>{
                   "<stdin>:1: error: the computation started at clock 0 is still running: run it to its end first",
                   "<stdin>:6: error: the computation started at clock 4 is still running: run it to its end first"});
  const std::size_t done1 = line_index(l, "done after clock 4");
  const auto [hw1, ref1] = result_row(l, done1, "y");
  // Printed to 9 decimals: the word of the datapath in integers, acos itself.
  CHECK(std::fabs(hw1 - fig3_3_model(kRow1, 0.3, true)) <= 5e-10);
  CHECK(std::fabs(ref1 - std::acos(0.3)) <= 5e-10);
  // Loaded at clock 4; the next computation runs clocks 5–8; its result is
  // x = −0.7's (row 2, the negative branch).
  const std::size_t loaded = line_index(l, "inputs loaded, start raised at clock 4", done1);
  const std::size_t done2 = line_index(l, "done after clock 8", loaded);
  const auto [hw2, ref2] = result_row(l, done2, "y");
  CHECK(std::fabs(hw2 - fig3_3_model(kRow2, -0.7, true)) <= 5e-10);
  CHECK(std::fabs(ref2 - std::acos(-0.7)) <= 5e-10);
  // The same as a fresh `hwsim run`: nothing of the first computation carried over.
  CHECK(std::fabs(hw2 - run_json(dir, "--in x=-0.7")["outputs"]["y"].get<double>()) <= 5e-10);
}

TEST_CASE("a load with a bad value leaves the last inputs in force") {
  // Fig. 2.4 is combinational: its output follows its inputs once they
  // settle, so a half-written load would show at the next clock.
  const fs::path dir = out_dir("step_bad_load");
  const auto [l, err] =
      session_lines(dir, "fig2_4", "load a=1,0,0 b=0.6,0.8,0\nload a=0,1,0 b=0,0,9\nload zz=1\nstep\nresult\nquit\n");
  line_index(l, "inputs loaded, start raised at clock 0");
  CHECK(err == std::vector<std::string>{
                   "<stdin>:2: error: input b: value 9 does not fit s2.16 (range -2 … 1.9999847412109375)",
                   "<stdin>:3: error: fig2_4 has no input 'zz' (inputs: a, b)"});
  // The clock's stop line: a combinational schematic has no micro-PC; the
  // first rising edge is at 5 ns.
  const std::size_t clock1 = line_index(l, "clock 1  5 ns");
  // a·b = 1·0.6 = 0.6, with 0.6 quantised to s2.16 (round(0.6·2^16) = 39322);
  // the bad load's a = (0, 1, 0) would have given 0.8.
  const auto [hw, ref] = result_row(l, clock1, "dot");
  CHECK(std::fabs(hw - 39322.0 / 65536) <= 5e-10);
  CHECK(std::fabs(ref - 0.6) <= 5e-10);
}

TEST_CASE("usage and input errors exit with status 2, one hwsim: line on stderr, and leave no VCD behind") {
  const fs::path dir = out_dir("errors");
  const fs::path vcd = dir / "out.vcd";
  const std::string with_vcd = " --vcd " + quoted(vcd.string());
  SUBCASE("one mistake each: the line names it") {
    const struct {
      std::string what, args;
      std::vector<std::string> parts; // what the line holds
    } cases[] = {
        // That command's help, not the top's.
        {"a flag hwsim does not have", "run fig3_3 --bogus", {"--bogus", "(see hwsim run --help)"}},
        // It lists the commands there are.
        {"a command hwsim does not have", "frob fig3_3", {"unknown command 'frob'", "render"}},
        // It lists the schematics there are.
        {"an unknown schematic", "run nosuch", {"nosuch", "fig3_3"}},
        {"an input the schematic does not have", "run fig3_3 --in zz=1", {"zz"}},
        // s2.16 is the format of x.
        {"a value outside its format", "run fig3_3 --in x=5", {"x", "5", "s2.16"}},
        {"a --scheduling hwsim does not have", "run fig3_3 --scheduling fast", {"--scheduling", "fast"}},
        {"a missing --microcode file",
         "run fig3_3 --microcode " + quoted((dir / "no_such.uc").string()),
         {"no_such.uc"}},
        {"a malformed --vcd-time", "run fig3_3 --vcd-time 100", {"--vcd-time '100': expected FROM:TO"}},
    };
    for (const auto& c : cases) {
      CAPTURE(c.what);
      const Result r = hwsim_cli(dir, c.args + with_vcd);
      check_usage_error(r);
      for (const std::string& part : c.parts) {
        CAPTURE(part);
        CHECK(contains(r.err, part));
      }
      check_no_vcd(vcd);
    }
  }
  SUBCASE("a value that is no finite double") {
    for (const char* v : {"nan", "inf", "1e400", "0.5x"}) {
      CAPTURE(v);
      const Result r = hwsim_cli(dir, std::string("run fig3_3 --in x=") + v + with_vcd);
      check_usage_error(r);
      CHECK(contains(r.err, std::string("--in x: '") + v + "' is "));
    }
  }
  SUBCASE("a --vcd-time that ends before it begins, or with a unit it does not know") {
    Result r = hwsim_cli(dir, "run fig3_3 --vcd-time 9000:100" + with_vcd);
    check_usage_error(r);
    r = hwsim_cli(dir, "run fig3_3 --vcd-time 1ms:2ms" + with_vcd);
    check_usage_error(r);
  }
  SUBCASE("a malformed microprogram: one file:line: line per mistake") {
    const fs::path uc = dir / "bad.uc";
    spit(uc, "PSm.load CT2.inc\n" // 1 fine
             "FOO.en\n"           // 2 unknown control
             "# a comment\n"      // 3
             "PSm.en=3 done\n");  // 4 too wide for a 1-bit control
    const Result r = hwsim_cli(dir, "run fig3_3 --microcode " + quoted(uc.string()) + with_vcd);
    const auto l = check_error_lines(r, 2);
    CAPTURE(r.err);
    CHECK(contains(l[0], uc.string() + ":2: "));
    CHECK(contains(l[0], "FOO.en"));
    CHECK(contains(l[1], uc.string() + ":4: "));
    CHECK(contains(l[1], "PSm.en"));
  }
  check_no_vcd(vcd);
}

TEST_CASE("hwsim sweep --csv into a folder that cannot hold a file: one line, status 2, no file") {
  const fs::path dir = out_dir("sweep_csv");
  // /proc/hwsim-cli-test does not exist and cannot be made (/proc holds no
  // folders but the kernel's).
  const Result r = hwsim_cli(dir, "sweep fig3_3 --samples 20 --csv /proc/hwsim-cli-test/s.csv");
  check_usage_error(r);
  CHECK(contains(r.err, "--csv /proc/hwsim-cli-test/s.csv: cannot make the folder /proc/hwsim-cli-test"));
  CHECK_FALSE(fs::exists("/proc/hwsim-cli-test"));
  // A file that cannot be created names the file asked for, not its temporary.
  const Result v = hwsim_cli(dir, "run fig3_3 --vcd /proc/hwsim-cli-test.vcd");
  check_usage_error(v);
  CHECK(contains(v.err, "--vcd /proc/hwsim-cli-test.vcd: cannot write /proc/hwsim-cli-test.vcd: "));
  CHECK_FALSE(contains(v.err, ".tmp"));
}

namespace {
/// One CSV line's cells ("a,\"x,y\",b" → a | x,y | b); quotes only around
/// cells holding commas, as sweep --csv writes them.
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted_cell = false;
  for (char c : line) {
    if (c == '"') quoted_cell = !quoted_cell;
    else if (c == ',' && !quoted_cell) cells.emplace_back();
    else cells.back() += c;
  }
  return cells;
}

/// `hwsim sweep ARGS --csv` in `dir`: the heading's cells, and each row's.
struct SweepCsv {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
  std::ptrdiff_t col(const char* name) const { return std::find(head.begin(), head.end(), name) - head.begin(); }
};
SweepCsv sweep_csv(const fs::path& dir, const std::string& args) {
  const fs::path csv = dir / "s.csv";
  const Result r = hwsim_cli(dir, "sweep " + args + " --csv " + quoted(csv.string()));
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto lines = lines_of(slurp(csv));
  REQUIRE(lines.size() > 1);
  SweepCsv t;
  t.head = csv_cells(lines[0]);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    t.rows.push_back(csv_cells(lines[k]));
    REQUIRE(t.rows.back().size() == t.head.size());
  }
  return t;
}
} // namespace

TEST_CASE("hwsim sweep --csv lists each sample's inputs, and hwsim run on them gives the sample's outputs") {
  const fs::path dir = out_dir("sweep_csv_inputs");
  const SweepCsv t = sweep_csv(dir, "fig3_2 --samples 6 --param m=5:7");
  const auto& head = t.head;
  CHECK(head == std::vector<std::string>{"variant", "sample", "output", "index", "hardware", "reference", "abs_err",
                                         "dphi", "cos_beta", "psi", "phi", "m"});
  // Sample 3's rows, its pixels in order; every sample inside the range.
  std::vector<std::string> in3;
  std::vector<double> hw3;
  for (const auto& c : t.rows) {
    const double m = std::stod(c[11]);
    CHECK(m >= 5);
    CHECK(m <= 7);
    if (c[1] != "3") continue;
    CHECK(std::stoul(c[3]) == hw3.size());
    hw3.push_back(std::stod(c[4]));
    in3.assign(c.begin() + 7, c.end());
  }
  REQUIRE(!hw3.empty());
  std::string args = "run fig3_2 --json";
  for (std::size_t i = 0; i < in3.size(); ++i) args += " --in " + head[7 + i] + "=" + in3[i];
  const Result r = hwsim_cli(dir, args);
  REQUIRE(r.status == 0);
  const auto out = nlohmann::json::parse(r.out)["outputs"]["cos_gamma"].get<std::vector<double>>();
  CHECK(out == hw3); // 17 digits: the same inputs, the same words
}

TEST_CASE("hwsim sweep --json gives the worst sample's inputs, and hwsim run on them gives the worst error") {
  const fs::path dir = out_dir("sweep_worst");
  Result r = hwsim_cli(dir, "sweep fig3_3 --samples 50 --param coeffs=fitted --json");
  REQUIRE(r.status == 0);
  const auto sweep = nlohmann::json::parse(r.out);
  const auto& row = sweep["rows"].at(0);
  r = hwsim_cli(dir, "run fig3_3 --param coeffs=fitted --json --in x=" + row["worst_inputs"]["x"].dump());
  REQUIRE(r.status == 0);
  CHECK(nlohmann::json::parse(r.out)["error"]["y"]["abs"].get<double>() == row["max_abs"].get<double>());
}

TEST_CASE("hwsim sweep --blocks names the sample of each block's worst error, and run --blocks repeats it") {
  const fs::path dir = out_dir("sweep_blocks");
  const fs::path csv = dir / "s.csv";
  Result r =
      hwsim_cli(dir, "sweep fig3_3 --samples 40 --param coeffs=fitted --blocks --json --csv " + quoted(csv.string()));
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& mul = j["blocks"].at(0)["blocks"].at(0);
  REQUIRE(mul["instance"] == "MUL");
  CHECK(mul["max_err_lsb"].get<double>() <= 0.5); // it rounds to nearest
  CHECK(mul["max_err_lsb"].get<double>() > 0);
  // The worst sample's x, from the CSV, through run --blocks: the same worst error.
  std::string x;
  for (const auto& line : lines_of(slurp(csv))) {
    const auto c = csv_cells(line);
    if (c[1] == std::to_string(mul["worst_sample"].get<int>())) x = c.back();
  }
  REQUIRE(!x.empty());
  r = hwsim_cli(dir, "run fig3_3 --param coeffs=fitted --blocks --json --in x=" + x);
  REQUIRE(r.status == 0);
  const auto run = nlohmann::json::parse(r.out);
  CHECK(run["blocks"].at(0)["max_err_lsb"].get<double>() == mul["max_err_lsb"].get<double>());
}

TEST_CASE("hwsim sweep narrows what it draws, and refuses a range it cannot take or outside a domain") {
  const fs::path dir = out_dir("sweep_ranges");
  // fig3_5 draws the span's angle φ (not an input: cos_step = cos(φ/(m−1))
  // under cos=exact); every sample's angle must come back inside the range.
  const SweepCsv t = sweep_csv(dir, "fig3_5 --samples 20 --param phi=0.2:0.3 --param cos=exact");
  for (const auto& c : t.rows) {
    const double phi = std::acos(std::stod(c[t.col("cos_step")])) * (std::stod(c[t.col("m")]) - 1);
    CHECK(phi >= 0.2 - 1e-6);
    CHECK(phi <= 0.3 + 1e-6);
  }
  CHECK(t.rows.size() >= 20);
  Result r;
  struct Bad {
    std::string args, says;
  };
  for (const Bad& b : std::vector<Bad>{
           // set up from the span: a range on it cannot be honoured
           {"fig3_2 --param dphi=0:0.1", "fig3_2's sweep takes no range on dphi; it takes one on phi, m"},
           {"fig2_6 --param na=0:1", "takes no range on na; it takes one on nothing"},
           {"fig3_2 --param phi=0:9", "--param phi=0:9: outside phi's domain [0, π]"},
           {"fig2_7 --param m=2:1000", "outside m's domain 2–256"},
       }) {
    CAPTURE(b.args);
    r = hwsim_cli(dir, "sweep " + b.args + " --samples 4");
    check_usage_error(r);
    CHECK(contains(r.err, b.says));
  }
  // The domain is the one the schematic's parameters make: n_bits=10 holds n up to 1023.
  CHECK(hwsim_cli(dir, "sweep fig3_6 --samples 4 --param n=1:300").status == 2);
  CHECK(hwsim_cli(dir, "sweep fig3_6 --samples 4 --param n=1:300 --param n_bits=10").status == 0);
}

TEST_CASE("hwsim sweep compares a normal's angle and length, and a colour's neither") {
  const fs::path dir = out_dir("sweep_vectors");
  const auto rows_of = [&](const std::string& id) {
    const Result r = hwsim_cli(dir, "sweep " + id + " --samples 20 --json");
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    return nlohmann::json::parse(r.out)["rows"];
  };
  // Fig. 2.6's N is a direction: angle and length error; the polynomial's
  // error shows in the length, so it is not zero.
  for (const auto& row : rows_of("fig2_6")) {
    REQUIRE(row.contains("max_angle_deg"));
    CHECK(row["max_length_err"].get<double>() > 0);
  }
  // Fig. 3.6's spec is R, G, B: no angle, no length; W a scalar, neither.
  std::size_t spec = 0;
  for (const auto& row : rows_of("fig3_6")) {
    CAPTURE(row.dump());
    CHECK_FALSE(row.contains("max_angle_deg"));
    CHECK_FALSE(row.contains("max_length_err"));
    spec += row["output"] == "spec";
  }
  CHECK(spec == 2); // one per clamp variant
  const Result text = hwsim_cli(dir, "sweep fig3_6 --samples 20");
  for (const auto& line : lines_of(text.out))
    if (line.rfind("clamp=prom       spec", 0) == 0) CHECK_FALSE(contains(line, "°"));
}

TEST_CASE("a VCD or CSV into folders not there yet makes them, and removes them again if it fails") {
  const fs::path dir = out_dir("folders");
  const fs::path vcd = dir / "a" / "b" / "x.vcd";
  Result r = hwsim_cli(dir, "run fig3_3 --in x=0.3 --vcd " + quoted(vcd.string()));
  CHECK(r.status == 0);
  CHECK(fs::is_regular_file(vcd));
  CHECK(fs::is_regular_file(dir / "a" / "b" / "x.gtkw"));
  const fs::path csv = dir / "c" / "s.csv";
  r = hwsim_cli(dir, "sweep fig3_3 --samples 20 --csv " + quoted(csv.string()));
  CHECK(r.status == 0);
  CHECK(contains(slurp(csv), "variant,sample,output,index,hardware,reference,abs_err,x\n"));
  const fs::path sv = dir / "d" / "s.vcd";
  r = hwsim_cli(dir, "step fig3_3 --in x=0.3", "vcd " + sv.string() + "\nstep\nquit\n");
  CHECK(r.status == 0);
  CHECK(contains(r.out, "tracing to " + sv.string()));
  CHECK(fs::is_regular_file(sv));
  // A glob that matches nothing: status 2, and the folders it made are gone;
  // a folder that was there before (a) stays.
  r = hwsim_cli(dir, "run fig3_3 --in x=0.3 --vcd " + quoted((dir / "e" / "f" / "x.vcd").string()) +
                         " --vcd-signals 'nomatch*'");
  check_usage_error(r);
  CHECK(contains(r.err, "no signal matches 'nomatch*'"));
  CHECK_FALSE(fs::exists(dir / "e"));
  r = hwsim_cli(dir, "run fig3_3 --in x=0.3 --vcd " + quoted((dir / "a" / "g" / "x.vcd").string()) +
                         " --vcd-signals 'nomatch*'");
  check_usage_error(r);
  CHECK_FALSE(fs::exists(dir / "a" / "g"));
  CHECK(fs::is_directory(dir / "a" / "b"));
  // A folder where the file is to go: refused before anything runs.
  r = hwsim_cli(dir, "run fig3_3 --in x=0.3 --vcd " + quoted((dir / "a").string()));
  check_usage_error(r);
  CHECK(contains(r.err, "--vcd " + (dir / "a").string() + ": is a directory"));
  r = hwsim_cli(dir, "sweep fig3_3 --samples 20 --csv " + quoted((dir / "a").string()));
  check_usage_error(r);
  CHECK(contains(r.err, "--csv " + (dir / "a").string() + ": is a directory"));
  CHECK_FALSE(fs::exists((dir / "a").string() + ".tmp"));
  // In a step session the error names the command, and the session goes on
  // (a script with a failed command ends with status 1).
  r = hwsim_cli(dir, "step fig3_3 --in x=0.3", "vcd /proc/hwsim-cli-test.vcd\nstep\nquit\n");
  CHECK(r.status == 1);
  CHECK(contains(r.err, "<stdin>:1: error: vcd /proc/hwsim-cli-test.vcd: cannot write /proc/hwsim-cli-test.vcd: "));
  CHECK(contains(r.out, "clock 1"));
}

TEST_CASE("a user microprogram changes the behaviour as predicted: no negative branch, or one clock more") {
  const fs::path dir = out_dir("microcode");
  const std::string builtin = builtin_microcode();
  SUBCASE("without the negative branch, x < 0 adds A·x² to π − C instead of subtracting it") {
    std::string edited = builtin;
    const auto branch = edited.find(" if Xneg goto neg");
    REQUIRE(branch != std::string::npos);
    edited.erase(branch, std::string(" if Xneg goto neg").size());
    const auto neg = edited.find("neg:");
    REQUIRE(neg != std::string::npos);
    edited.resize(neg); // the `neg` instructions go too
    const fs::path uc = dir / "no_neg.uc";
    spit(uc, edited);
    const auto j = run_json(dir, "--in x=-0.7 --microcode " + quoted(uc.string()));
    CHECK(j["clocks"] == 4);
    // (π − C) + A x² + B x with row 2's coefficients: ≈ 1.7026 − 0.3317 + 0.3129, not arccos(−0.7) ≈ 2.346.
    CHECK(j["outputs"]["y"].get<double>() == fig3_3_model(kRow2, -0.7, false));
    CHECK(std::fabs(j["outputs"]["y"].get<double>() - std::acos(-0.7)) > 0.5);
    // x ≥ 0 never took the branch: unchanged.
    CHECK(run_json(dir, "--in x=0.3 --microcode " + quoted(uc.string()))["outputs"]["y"].get<double>() ==
          fig3_3_model(kRow1, 0.3, true));
    // The built-in program does take it.
    CHECK(run_json(dir, "--in x=-0.7")["outputs"]["y"].get<double>() == fig3_3_model(kRow2, -0.7, true));
  }
  SUBCASE("a leading no-op instruction makes it 5 clocks with the same results") {
    std::string edited = builtin;
    const auto first = edited.find("        PSm.load");
    REQUIRE(first != std::string::npos);
    edited.replace(first, 8, "begin:  ");
    edited.insert(first, "        goto begin                   ; a no-op: one clock, no controls\n");
    const fs::path uc = dir / "nop.uc";
    spit(uc, edited);
    for (double x : {0.3, -0.7}) {
      CAPTURE(x);
      const std::string in = x > 0 ? "--in x=0.3" : "--in x=-0.7";
      const auto j = run_json(dir, in + " --microcode " + quoted(uc.string()));
      CHECK(j["clocks"] == 5);
      CHECK(j["outputs"]["y"].get<double>() == fig3_3_model(x > 0 ? kRow1 : kRow2, x, true));
    }
  }
}

TEST_CASE("hwsim describe says how the schedule runs the netlist and its clock") {
  const fs::path dir = out_dir("describe_schedule");
  const Result r = hwsim_cli(dir, "describe fig3_6");
  REQUIRE(r.status == 0);
  // Fig. 3.6 on its rising edge: RG1–RG5 and the sequencer's micro-PC, and
  // nothing combinational reads its clock.
  CHECK(r.out.find("\nSchedule (levelised)\n") != std::string::npos);
  CHECK(r.out.find("  fig3_6.clk: read only by 6 rising-edge processes; each edge commits it directly\n") !=
        std::string::npos);
  // Their outputs: RG1–RG5's q and the sequencer's uPC, busy and done; no
  // register reads another's output, so none needs to wait for the update.
  CHECK(r.out.find("  fig3_6.clk: the 8 outputs of its rising-edge processes commit as written (no process later in "
                   "the edge reads them)\n") != std::string::npos);
  const auto j = nlohmann::json::parse(hwsim_cli(dir, "describe fig3_6 --json").out);
  REQUIRE(j["schedule"]["clocks"].size() == 1);
  CHECK(j["schedule"]["clocks"][0]["signal"] == "clk");
  CHECK(j["schedule"]["clocks"][0]["edge_committed"] == 8);
  CHECK(j["schedule"]["clocks"][0]["two_phase"] == 0);
}

TEST_CASE("hwsim describe --compiled says what the compiled schedule runs, and --cpp prints its C++") {
  const fs::path dir = out_dir("describe_compiled");
  const Result r = hwsim_cli(dir, "describe fig3_6 --compiled");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  // A rising edge: the 6 clocked processes (RG1–RG5, the sequencer's tick),
  // then the 14 combinational ones their outputs reach — all 17 of the
  // static order but the 3 wired constants, which read nothing. The host's
  // inputs go to RG1–RG5 and to the sequencer's start, which its decode
  // reads: 1. Those inputs are the schematic's six (start, cos γ, n, ks R,
  // G, B), all committed at once.
  CHECK(contains(r.out, "\nCompiled (--scheduling compiled)\n  a rising edge runs 20 processes (6 clocked, 14 "
                        "combinational); the host's 6 inputs commit together and run 1\n  library "));
  CHECK(contains(r.out, "  17 combinational processes in a static order"));
  const auto j = nlohmann::json::parse(hwsim_cli(dir, "describe fig3_6 --compiled --json").out);
  CHECK(j["schedule"]["compiled"]["edge_processes"] == 20);
  CHECK(j["schedule"]["compiled"]["input_processes"] == 1);
  CHECK(j["schedule"]["compiled"]["hosted_inputs"] == 6);
  CHECK(fs::exists(j["schedule"]["compiled"]["library"].get<std::string>()));
  // Found in the cache the first command filled.
  CHECK(j["schedule"]["compiled"]["built"] == false);
  const Result cpp = hwsim_cli(dir, "describe fig3_6 --cpp");
  REQUIRE(cpp.status == 0);
  CHECK(contains(cpp.out,
                 "HWSIM_INLINE void edge(u64* __restrict w, void* const* ctx) {\n  { // fig3_6.RG3 (process tick)"));
  CHECK(contains(cpp.out, "extern \"C\" void hwsim_inputs("));
  CHECK(contains(cpp.out, "extern \"C\" void hwsim_cycle("));
  // The six inputs (start, cos γ, n, ks R, G, B) commit together, each from
  // the word its last write left.
  for (const char* in : {"start", "cos_gamma", "n", "ks_r", "ks_g", "ks_b"})
    CHECK(contains(cpp.out, std::string("= nx; // fig3_6.") + in + "\n"));
  CHECK(contains(cpp.out, "// fig3_6.MUL5 (process eval)"));
  // Without --compiled, no such section.
  CHECK(!contains(hwsim_cli(dir, "describe fig3_6").out, "Compiled"));
}

TEST_CASE("hwsim run --scheduling compiled prints the default's result; a compiler that cannot run is one line") {
  const fs::path dir = out_dir("run_compiled");
  const Result lev = hwsim_cli(dir, "run fig3_2 --in m=40 --in dphi=0.025 --in phi=0.975");
  const Result com = hwsim_cli(dir, "run fig3_2 --in m=40 --in dphi=0.025 --in phi=0.975 --scheduling compiled");
  CAPTURE(com.err);
  REQUIRE(lev.status == 0);
  REQUIRE(com.status == 0);
  CHECK(lines_of(lev.out).size() > 3);
  CHECK(lev.out == com.out);
  // A fresh cache and a compiler that is not there: exit status 1 (the
  // machine, not the input), one line naming the compiler.
  const fs::path cache = dir / "cache";
  fs::remove_all(cache);
  setenv("HWSIM_CXX", "/nonexistent/c++", 1);
  setenv("HWSIM_CACHE_DIR", cache.string().c_str(), 1);
  const Result bad = hwsim_cli(dir, "run fig3_6 --scheduling compiled");
  unsetenv("HWSIM_CXX");
  setenv("HWSIM_CACHE_DIR", (std::string(HWSIM_TEST_OUT) + "/compiled-cache").c_str(), 1);
  CHECK(bad.status == 1);
  CHECK(bad.err == "hwsim: error: compiled schedule: the C++ compiler /nonexistent/c++ failed: could not be run\n");
  CHECK(bad.out.empty());
}

TEST_CASE("hwsim describe --json gives the ports' formats and the signals the VCD holds, by the same names") {
  const fs::path dir = out_dir("describe_json");
  Result r = hwsim_cli(dir, "describe fig3_3 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["id"] == "fig3_3");
  // x is s2.16 (Fig. 3.3's argument register), y s9.16.
  REQUIRE(j["ports"].size() == 2);
  CHECK(j["ports"][0]["name"] == "x");
  CHECK(j["ports"][0]["direction"] == "in");
  CHECK(j["ports"][0]["format"] == nlohmann::json{{"text", "s2.16"}, {"width", 18}, {"frac", 16}, {"signed", true}});
  CHECK(j["ports"][1]["format"]["text"] == "s9.16");
  CHECK(j["clocks_per_result"] == 4);
  CHECK(j["microprogram"]["code"].at(0)["address"] == 0);
  // Every signal is a VCD var of the same width at the same path below the top, and the other way round.
  r = hwsim_cli(dir, "run fig3_3 --vcd " + quoted((dir / "f.vcd").string()));
  REQUIRE(r.status == 0);
  std::map<std::string, int> vars;
  std::vector<std::string> scopes;
  for (const auto& l : lines_of(slurp(dir / "f.vcd"))) {
    std::istringstream words(l);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.size() >= 3 && w[0] == "$scope") scopes.push_back(w[2]);
    if (!w.empty() && w[0] == "$upscope") scopes.pop_back();
    if (w.size() >= 5 && w[0] == "$var") {
      std::string path;
      for (std::size_t k = 1; k < scopes.size(); ++k) path += scopes[k] + ".";
      vars[path + w[4]] = std::stoi(w[2]);
    }
  }
  std::map<std::string, int> listed;
  for (const auto& sig : j["signals"]) listed[sig["name"].get<std::string>()] = sig["format"]["width"].get<int>();
  CHECK(listed.size() == j["signals"].size());
  CHECK(listed == vars);
  CHECK(listed.count("PSm.q") == 1);
}

TEST_CASE("hwsim describe --dot prints a Graphviz digraph of the netlist with dashed control edges") {
  const fs::path dir = out_dir("dot");
  const Result r = hwsim_cli(dir, "describe fig3_3 --dot");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("digraph", 0) == 0);
  for (const char* block : {"CT2", "MS", "RG", "PSm", "MUL", "Cmp"}) {
    CAPTURE(block);
    CHECK(contains(r.out, std::string("[label=\"") + block + "\\n"));
  }
  const auto l = lines_of(r.out);
  CHECK(std::any_of(l.begin(), l.end(),
                    [](const std::string& s) { return contains(s, "->") && contains(s, "style=dashed"); }));
  // Data edges are solid: some edge has no dashed style.
  CHECK(std::any_of(l.begin(), l.end(),
                    [](const std::string& s) { return contains(s, "->") && !contains(s, "dashed"); }));
  if (std::system("command -v dot >/dev/null 2>&1") != 0) {
    MESSAGE("graphviz `dot` is not installed; SVG check skipped");
    return;
  }
  const fs::path gv = dir / "fig3_3.gv", svg = dir / "fig3_3.svg";
  spit(gv, r.out);
  const std::string cmd = "dot -Tsvg " + quoted(gv.string()) + " -o " + quoted(svg.string()) + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 0);
  CHECK(contains(slurp(svg), "<svg"));
}

TEST_CASE("every subcommand's --help shows an example") {
  const fs::path dir = out_dir("help");
  for (const char* sub : {"list", "describe", "run", "step"}) {
    CAPTURE(sub);
    const Result r = hwsim_cli(dir, std::string(sub) + " --help");
    CHECK(r.status == 0);
    const auto l = lines_of(r.out);
    CHECK(std::any_of(l.begin(), l.end(), [](const std::string& s) { return s.rfind("Example", 0) == 0; }));
  }
}

TEST_CASE("hwsim run --scheduling delta prints the same result and writes the same VCD as the default") {
  const fs::path dir = out_dir("scheduling");
  const fs::path a = dir / "levelised.vcd", b = dir / "delta.vcd";
  const Result lev = hwsim_cli(dir, "run fig3_2 --vcd " + quoted(a.string()));
  const Result del = hwsim_cli(dir, "run fig3_2 --scheduling delta --vcd " + quoted(b.string()));
  CAPTURE(lev.err);
  CAPTURE(del.err);
  REQUIRE(lev.status == 0);
  REQUIRE(del.status == 0);
  // The result lines are the same but for the VCD's name.
  const auto l = lines_of(lev.out), d = lines_of(del.out);
  REQUIRE(l.size() == d.size());
  REQUIRE(l.size() > 3);
  for (std::size_t i = 0; i + 1 < l.size(); ++i) CHECK(l[i] == d[i]);
  const std::string va = slurp(a);
  CHECK(va.size() > 1000);
  CHECK(va == slurp(b));
}
