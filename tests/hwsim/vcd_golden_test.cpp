// The VCD writer against text written by hand from IEEE 1364 §18 and the
// writer's documented header: a golden file, signal globs, real vars, the
// time window, and the temporary file an interrupted run must not leave.
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"
#include "hwsim/core/clock.hpp"
#include "hwsim/trace/vcd.hpp"

#include "tests/support/counting_top.hpp"
#include "tests/support/hwsim_process.hpp"

#if __has_include("tests/support/vcd_reader.hpp")
#include "tests/support/vcd_reader.hpp"
#define HWSIM_HAVE_VCD_READER 1
#endif

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

using namespace hwsim;
using namespace hwsim::blocks;
namespace fs = std::filesystem;

namespace {

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("vcd_golden_test", test); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  REQUIRE_MESSAGE(in.good(), "cannot read " << p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the strict reader over a written VCD when it is available.
void check_strict(const std::string& text) {
#ifdef HWSIM_HAVE_VCD_READER
  CHECK_NOTHROW(testing::parse_vcd(text));
#else
  (void)text;
#endif
}

// The golden circuit: a 2-bit counter counting up, everything tied.
struct CounterTop : testing::CountingTop {
  explicit CounterTop(Simulator& s) : CountingTop(s, 2) {}
};

// Elaborates CounterTop, traces it into `file` with `opt`, runs 4 clocks
// (the last edge at 35000 ps) and returns the file's text.
std::string counter_run(const fs::path& file, VcdOptions opt = {}) {
  Simulator sim;
  CounterTop t(sim);
  sim.elaborate();
  VcdWriter vcd(sim, file.string(), std::move(opt));
  t.gen.step(4);
  REQUIRE(sim.now() == 35000);
  vcd.close();
  return slurp(file);
}

const char* const counter_header = R"VCD($version hwsim $end
$timescale 1ps $end
$scope module top $end
$var wire 1 ! clk $end
$scope module ONE $end
$var wire 1 " y $end
$upscope $end
$scope module ZERO $end
$var wire 1 # y $end
$upscope $end
$scope module LD $end
$var wire 2 $ y [1:0] $end
$upscope $end
$scope module CT $end
$var wire 2 % q [1:0] $end
$var wire 1 & tc $end
$upscope $end
$upscope $end
$enddefinitions $end
)VCD";

} // namespace

TEST_CASE("a 2-bit counter run for 4 clocks writes the hand-written golden VCD") {
  const std::string golden = slurp(fs::path(HWSIM_SOURCE_DIR) / "tests" / "golden" / "counter2.vcd");
  REQUIRE(golden.rfind(counter_header, 0) == 0); // the golden file and this test agree on the header
  const std::string text = counter_run(out_dir("golden") / "counter2.vcd");
  CHECK(text == golden);
  check_strict(text);
#ifdef HWSIM_HAVE_VCD_READER
  const auto f = testing::parse_vcd(text);
  CHECK(testing::value_at(f, "top.CT.q", 24999) == "10");
  CHECK(testing::value_at(f, "top.CT.q", 25000) == "11");
  CHECK(testing::value_at(f, "top.CT.tc", 25000) == "1");
  CHECK(f.end_time == 35000);
#endif
}

TEST_CASE("a glob selects only the matching signals, inside the scopes above them") {
  const fs::path file = out_dir("glob") / "ct.vcd";
  const std::string text = counter_run(file, VcdOptions{.globs = {"top.CT.*"}});
  // Identifiers restart at '!' for the first selected signal; steps where no
  // selected signal changes (the falling edges) write nothing.
  const std::string expected = R"VCD($version hwsim $end
$timescale 1ps $end
$scope module top $end
$scope module CT $end
$var wire 2 ! q [1:0] $end
$var wire 1 " tc $end
$upscope $end
$upscope $end
$enddefinitions $end
#0
$dumpvars
b00 !
0"
$end
#5000
b01 !
#15000
b10 !
#25000
b11 !
1"
#35000
b00 !
0"
)VCD";
  CHECK(text == expected);
  check_strict(text);
}

TEST_CASE("a glob that matches no signal is an error and creates no file") {
  const fs::path dir = out_dir("no_match");
  Simulator sim;
  CounterTop t(sim);
  sim.elaborate();
  CHECK_THROWS_AS(VcdWriter(sim, (dir / "none.vcd").string(), VcdOptions{.globs = {"top.NOPE.*"}}), std::runtime_error);
  CHECK(fs::is_empty(dir));
}

TEST_CASE("reals=true adds a real var after each word with fraction bits, holding its decimal value") {
  struct Top : Module {
    Signal clk{*this, "clk", Format::bit()};
    Clock gen{*this, clk};
    Constant d{*this, "D", Format::s(8, 4), 0xF4}; // −0.75
    Constant one{*this, "ONE", Format::bit(), 1};
    Constant zero{*this, "ZERO", Format::bit(), 0};
    AccumulatingAdder psm{*this, "PSm", Format::s(8, 4)};
    explicit Top(Simulator& s) : Module(s, "top") {
      psm.clk(clk);
      psm.d(d.y);
      psm.ld(d.y);
      psm.load(zero.y);
      psm.clr(zero.y);
      psm.en(one.y);
      psm.sub(zero.y);
    }
  };
  const fs::path file = out_dir("reals") / "psm.vcd";
  Simulator sim;
  Top t(sim);
  sim.elaborate();
  VcdWriter vcd(sim, file.string(), VcdOptions{.globs = {}, .reals = true});
  t.gen.step(3);
  vcd.close();
  const std::string text = slurp(file);
  // q: 0 → −0.75 (0xF4, carry 0) → −1.5 (0xF4 + 0xF4 = 0x1E8: 0xE8, carry 1)
  // → −2.25 (0xE8 + 0xF4 = 0x1DC: 0xDC, carry 1). 1-bit nets get no real.
  const std::string expected = R"VCD($version hwsim $end
$timescale 1ps $end
$scope module top $end
$var wire 1 ! clk $end
$scope module D $end
$var wire 8 " y [7:0] $end
$var real 64 # y_real $end
$upscope $end
$scope module ONE $end
$var wire 1 $ y $end
$upscope $end
$scope module ZERO $end
$var wire 1 % y $end
$upscope $end
$scope module PSm $end
$var wire 8 & q [7:0] $end
$var real 64 ' q_real $end
$var wire 1 ( sign $end
$var wire 1 ) co $end
$upscope $end
$upscope $end
$enddefinitions $end
#0
$dumpvars
0!
b11110100 "
r-0.75 #
1$
0%
b00000000 &
r0 '
0(
0)
$end
#5000
1!
b11110100 &
r-0.75 '
1(
#10000
0!
#15000
1!
b11101000 &
r-1.5 '
1)
#20000
0!
#25000
1!
b11011100 &
r-2.25 '
)VCD";
  CHECK(text == expected);
  check_strict(text);
#ifdef HWSIM_HAVE_VCD_READER
  const auto f = testing::parse_vcd(text);
  const auto* q_real = testing::find_var(f, "top.PSm.q_real");
  REQUIRE(q_real != nullptr);
  CHECK(q_real->type == "real");
  CHECK(testing::find_var(f, "top.clk_real") == nullptr);
#endif
}

TEST_CASE("a window ending at 17000 ps drops later changes and closes with a timestamp at its end") {
  const fs::path file = out_dir("window_end") / "ct.vcd";
  const std::string text = counter_run(file, VcdOptions{.globs = {}, .begin_ps = 0, .end_ps = 17000});
  const std::string body = R"VCD(#0
$dumpvars
0!
1"
0#
b00 $
b00 %
0&
$end
#5000
1!
b01 %
#10000
0!
#15000
1!
b10 %
#17000
)VCD";
  CHECK(text == std::string(counter_header) + body);
  check_strict(text);
}

TEST_CASE("a window opening between time steps starts with the values held at its beginning") {
  // [12000, 27000]: at 12000 the counter holds 1 and clk is low (since the
  // fall at 10000); the steps at 15000, 20000 and 25000 are changes; 30000
  // and 35000 are outside; close() stamps the window's end.
  const fs::path file = out_dir("window_both") / "ct.vcd";
  const std::string text = counter_run(file, VcdOptions{.globs = {}, .begin_ps = 12000, .end_ps = 27000});
  const std::string body = R"VCD(#12000
$dumpvars
0!
1"
0#
b00 $
b01 %
0&
$end
#15000
1!
b10 %
#20000
0!
#25000
1!
b11 %
1&
#27000
)VCD";
  CHECK(text == std::string(counter_header) + body);
  // Not run through the strict reader: it requires $dumpvars at #0, which a
  // window opening later cannot meet.
}

TEST_CASE("a window opening exactly on a time step dumps that step's values as the initial ones") {
  const fs::path file = out_dir("window_on_step") / "ct.vcd";
  const std::string text = counter_run(file, VcdOptions{.globs = {}, .begin_ps = 15000, .end_ps = 20000});
  const std::string body = R"VCD(#15000
$dumpvars
1!
1"
0#
b00 $
b10 %
0&
$end
#20000
0!
)VCD";
  CHECK(text == std::string(counter_header) + body);
}

TEST_CASE("a writer destroyed without close() leaves neither its file nor the temporary one") {
  const fs::path dir = out_dir("interrupted");
  const fs::path file = dir / "cut.vcd";
  const fs::path tmp = dir / "cut.vcd.tmp";
  {
    Simulator sim;
    CounterTop t(sim);
    sim.elaborate();
    VcdWriter vcd(sim, file.string());
    t.gen.step(3);
    // While it runs, only the temporary file exists.
    CHECK(fs::exists(tmp));
    CHECK_FALSE(fs::exists(file));
  }
  CHECK_FALSE(fs::exists(file));
  CHECK_FALSE(fs::exists(tmp));
  CHECK(fs::is_empty(dir));
}

TEST_CASE("close() renames the temporary file to the requested path") {
  const fs::path dir = out_dir("closed");
  const fs::path file = dir / "ok.vcd";
  const std::string text = counter_run(file);
  CHECK(fs::exists(file));
  CHECK_FALSE(fs::exists(dir / "ok.vcd.tmp"));
  CHECK(text.size() > 0);
}

TEST_CASE("identifier codes count in base 94 over '!'…'~', lowest digit first") {
  CHECK(vcd_identifier(0) == "!");
  CHECK(vcd_identifier(1) == "\"");
  CHECK(vcd_identifier(93) == "~");
  CHECK(vcd_identifier(94) == "!\"");  // 94 = 0 + 1·94
  CHECK(vcd_identifier(95) == "\"\""); // 95 = 1 + 1·94
  CHECK(vcd_identifier(94 * 94) == "!!\"");
}

TEST_CASE("globs match whole paths with * and ?, and an empty list matches everything") {
  CHECK(glob_match_any({}, "top.CT.q"));
  CHECK(glob_match_any({"top.CT.*"}, "top.CT.q"));
  CHECK_FALSE(glob_match_any({"top.CT.*"}, "top.clk"));
  CHECK(glob_match_any({"*.q"}, "fig3_3.PSm.q"));
  CHECK_FALSE(glob_match_any({"*.q"}, "fig3_3.PSm.qq"));
  CHECK(glob_match_any({"top.C?.q"}, "top.CT.q"));
  CHECK_FALSE(glob_match_any({"top.C?.q"}, "top.CTX.q"));
  CHECK(glob_match_any({"nope", "top.*"}, "top.clk"));
  // Below the top, as the figure labels its blocks.
  CHECK(glob_match_any({"CT.*"}, "top.CT.q"));
  CHECK(glob_match_any({"RG?.q"}, "fig3_2.RG1.q"));
  CHECK_FALSE(glob_match_any({"q"}, "top.CT.q"));
  CHECK_FALSE(glob_match_any({"PSm.*"}, "fig3_3.SEQ.PSm_en"));
}

namespace {
// Host-driven words of every width from 1 to 64 bits, named w1 … w64.
struct AllWidths : Module {
  std::vector<std::unique_ptr<Signal>> w;
  explicit AllWidths(Simulator& s) : Module(s, "top") {
    for (int k = 1; k <= 64; ++k) {
      w.push_back(std::make_unique<Signal>(*this, "w" + std::to_string(k), Format::u(k, 0)));
      w.back()->set_external();
    }
  }
};
} // namespace

TEST_CASE("records of every width from 1 to 64 bits and timestamps of every length are written digit for digit") {
  // The expected text is spelled here from IEEE 1364 §18.2: `#t` in decimal,
  // a scalar as `<0|1><id>`, a vector as `b<bits, most significant first>
  // <id>`, only the words that changed, in declaration order.
  const fs::path dir = out_dir("all_widths");
  Simulator sim;
  AllWidths t(sim);
  sim.elaborate();
  VcdWriter vcd(sim, (dir / "w.vcd").string());
  std::vector<std::uint64_t> old(64, 0);
  const auto bits = [](std::uint64_t v, int w) {
    std::string s;
    for (int i = w - 1; i >= 0; --i) s += (v >> i) & 1 ? '1' : '0';
    return s;
  };
  const auto record = [&](int k, std::uint64_t v) {
    const int w = k + 1;
    return w == 1 ? bits(v, 1) + vcd_identifier(k) + "\n" : "b" + bits(v, w) + " " + vcd_identifier(k) + "\n";
  };
  std::string want = "#0\n$dumpvars\n";
  for (int k = 0; k < 64; ++k) want += record(k, 0);
  want += "$end\n";
  // Times around every power of ten up to 10^19 (one to twenty digits).
  std::vector<std::uint64_t> times;
  for (std::uint64_t p = 10, n = 1; n < 20; ++n, p *= 10) {
    if (n < 19) times.insert(times.end(), {p - 1, p, p + 1});
    else times.insert(times.end(), {p / 10 * 9, p - 1, p, p + 1});
  }
  std::uint64_t seed = 0x9e3779b97f4a7c15ull;
  for (std::size_t step = 0; step < times.size(); ++step) {
    sim.run_until(times[step]);
    REQUIRE(sim.now() == times[step]);
    std::string body;
    for (int k = 0; k < 64; ++k) {
      const int w = k + 1;
      const std::uint64_t mask = w == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << w) - 1;
      seed = seed * 6364136223846793005ull + 1442695040888963407ull;
      // All ones, the top bit alone, alternating bits, the bottom bit, a
      // random word; and every seventh step nothing new.
      const std::uint64_t patterns[] = {~std::uint64_t{0},
                                        std::uint64_t{1} << (w - 1),
                                        0xaaaaaaaaaaaaaaaaull,
                                        0x5555555555555555ull,
                                        1,
                                        seed ^ (seed >> 29),
                                        0};
      const std::uint64_t v = step % 7 == 6 ? old[static_cast<std::size_t>(k)] : patterns[step % 7] & mask;
      t.w[static_cast<std::size_t>(k)]->write(v);
      if (v != old[static_cast<std::size_t>(k)]) body += record(k, v);
      old[static_cast<std::size_t>(k)] = v;
    }
    sim.settle();
    sim.sample_tracers();
    if (!body.empty()) want += "#" + std::to_string(times[step]) + "\n" + body;
  }
  vcd.close();
  const std::string text = slurp(dir / "w.vcd");
  const std::string defs = "$enddefinitions $end\n";
  const std::size_t at = text.find(defs);
  REQUIRE(at != std::string::npos);
  CHECK(text.substr(at + defs.size()) == want);
  CHECK(text.find("$var wire 64 " + vcd_identifier(63) + " w64 [63:0] $end") != std::string::npos);
  check_strict(text);
}

// ---- records against a comparison of every signal ----------------------
//
// The writer visits only the signals the simulator lists as committed since
// the last sample. A tracer written here compares every signal of the
// netlist at every sample instead; each writer's records must be exactly
// its changes: host-driven inputs, glitches that change and change back
// within one time step, a writer attached between settle() and the sample,
// one with a glob and a window, one destroyed while another goes on, and
// one attached after every tracer was gone.

#ifdef HWSIM_HAVE_VCD_READER
namespace {

struct ScanNet : Module {
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk};
  Signal a{*this, "a", Format::s(8, 4)};
  Signal b{*this, "b", Format::s(8, 4)};
  Signal en{*this, "en", Format::bit()};
  Constant zero{*this, "ZERO", Format::bit(), 0};
  Constant one{*this, "ONE", Format::bit(), 1};
  Constant ld{*this, "LD", Format::s(12, 4), 0};
  Adder sm{*this, "Sm", Format::s(8, 4), Format::s(8, 4), Format::s(9, 4)};
  Multiplier mul{
      *this, "MUL", Format::s(8, 4), Format::s(8, 4), Format::s(10, 4), Quant::round_half_even, Overflow::saturate};
  Register rg{*this, "RG", Format::s(10, 4)};
  AccumulatingAdder psm{*this, "PSm", Format::s(12, 4), Format::s(9, 4), Format::s(12, 4)};
  explicit ScanNet(Simulator& s) : Module(s, "top") {
    a.set_external();
    b.set_external();
    en.set_external();
    sm.a(a), sm.b(b), sm.cin(zero.y), sm.sub(zero.y);
    mul.a(a), mul.b(b), mul.clk(clk);
    rg.clk(clk), rg.d(mul.p), rg.en(en), rg.clr(zero.y);
    psm.clk(clk), psm.d(sm.sum), psm.ld(ld.y), psm.load(zero.y), psm.clr(zero.y), psm.en(one.y), psm.sub(zero.y);
  }
};

// (time, path, value as the VCD writes it)
using Record = std::tuple<std::uint64_t, std::string, std::string>;

std::string vcd_bits(const Signal& s) {
  const int w = s.format().width;
  std::string v;
  for (int i = w - 1; i >= 0; --i) v += (s.read() >> i) & 1 ? '1' : '0';
  return v;
}

// Compares every signal matching `globs` with its value at the previous
// sample, inside [begin, end]; starts from the values when it is made.
struct FullScan final : Tracer {
  Simulator& sim;
  std::vector<std::string> globs;
  std::uint64_t begin, end;
  std::vector<std::uint64_t> old;
  std::vector<Record> records;
  FullScan(Simulator& s, std::vector<std::string> g = {}, std::uint64_t b = 0, std::uint64_t e = UINT64_MAX)
      : sim(s), globs(std::move(g)), begin(b), end(e) {
    for (const Signal* x : sim.signals()) old.push_back(x->read());
    sim.add_tracer(*this);
  }
  ~FullScan() override { sim.remove_tracer(*this); }
  void sample(std::uint64_t t) override {
    for (std::size_t i = 0; i < sim.signals().size(); ++i) {
      const Signal& x = *sim.signals()[i];
      if (x.read() == old[i]) continue;
      old[i] = x.read();
      if (t >= begin && t <= end && glob_match_any(globs, x.path())) records.emplace_back(t, x.path(), vcd_bits(x));
    }
  }
};

// The value changes after $dumpvars … $end, by identifier → path. (Not the
// strict reader: it wants $dumpvars at #0, and writers attached later or
// with a window dump theirs at another time.)
std::vector<Record> records_of(const std::string& text) {
  std::istringstream in(text);
  std::map<std::string, std::string> path_of;
  std::vector<std::string> scope;
  std::vector<Record> out;
  std::string line;
  std::uint64_t t = 0;
  bool body = false, dumping = false;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string k;
    w >> k;
    if (!body) {
      if (k == "$scope") {
        std::string kind, name;
        w >> kind >> name;
        scope.push_back(name);
      } else if (k == "$upscope") {
        scope.pop_back();
      } else if (k == "$var") {
        std::string type, width, id, name;
        w >> type >> width >> id >> name;
        std::string path;
        for (const auto& x : scope) path += x + ".";
        path_of[id] = path + name;
      } else if (k == "$enddefinitions") {
        body = true;
      }
      continue;
    }
    if (k.empty()) continue;
    if (k == "$dumpvars") dumping = true;
    else if (k == "$end") dumping = false;
    else if (k[0] == '#') t = std::stoull(k.substr(1));
    else if (!dumping && k[0] == 'b') {
      std::string id;
      w >> id;
      out.emplace_back(t, path_of.at(id), k.substr(1));
    } else if (!dumping) {
      out.emplace_back(t, path_of.at(k.substr(1)), k.substr(0, 1));
    }
  }
  return out;
}

std::vector<Record> sorted(std::vector<Record> r) {
  std::sort(r.begin(), r.end());
  return r;
}

} // namespace

TEST_CASE("every writer's records are exactly the changes a comparison of every signal finds") {
  const fs::path dir = out_dir("full_scan");
  Simulator sim;
  ScanNet t(sim);
  sim.elaborate();
  std::uint64_t seed = 12345;
  const auto next = [&] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return seed >> 33;
  };
  // One host step: new inputs (or the same ones), sometimes a glitch that
  // goes back before the sample, then one clock.
  const auto host_step = [&](int k) {
    const std::uint64_t a = t.a.read(), b = t.b.read();
    if (k % 4 == 1) { // a glitch: a changes and changes back within this time step
      t.a.write(a ^ 0x5a);
      sim.settle();
      t.a.write(a);
      sim.settle();
    } else if (k % 4 != 3) { // new words; every fourth step keeps them
      t.a.write(next() & 0xff);
      t.b.write(k % 3 == 0 ? b : next() & 0xff);
    }
    t.en.write(next() & 1);
    sim.settle();
    sim.sample_tracers();
    t.gen.step();
  };

  struct Traced {
    std::string name;
    std::unique_ptr<VcdWriter> vcd;
    std::unique_ptr<FullScan> scan;
    std::string text;
    std::vector<Record> want;
    void finish(const fs::path& dir) {
      vcd->close();
      text = slurp(dir / (name + ".vcd"));
      want = scan->records;
      vcd.reset();
      scan.reset();
    }
  };
  const auto traced = [&](const std::string& name, VcdOptions opt = {}) {
    Traced x{name,
             std::make_unique<VcdWriter>(sim, (dir / (name + ".vcd")).string(), opt),
             std::make_unique<FullScan>(sim, opt.globs, opt.begin_ps, opt.end_ps),
             {},
             {}};
    return x;
  };

  Traced all = traced("all");
  for (int k = 0; k < 40; ++k) host_step(k);
  // Attached between a settle and the sample: that settle's changes are in
  // its initial values, not in its records.
  t.a.write(0x11);
  t.b.write(0x22);
  sim.settle();
  Traced mid = traced("mid");
  sim.sample_tracers();
  t.gen.step();
  // A glob and a window that opens and closes between time steps.
  Traced win = traced("win", VcdOptions{.globs = {"top.PSm.*", "top.a", "top.RG.*"},
                                        .begin_ps = sim.now() + 12345,
                                        .end_ps = sim.now() + 20 * 10000 + 777});
  for (int k = 40; k < 80; ++k) host_step(k);
  all.finish(dir); // the first writer goes; the others go on
  for (int k = 80; k < 100; ++k) host_step(k);
  mid.finish(dir);
  win.finish(dir);
  for (int k = 100; k < 110; ++k) host_step(k); // no tracer at all
  Traced late = traced("late");
  for (int k = 110; k < 140; ++k) host_step(k);
  late.finish(dir);

  check_strict(all.text);
  for (const Traced* x : {&all, &mid, &win, &late}) {
    CAPTURE(x->name);
    const std::vector<Record> got = records_of(x->text);
    CHECK(got.size() > 40); // enough activity to mean something
    CHECK(sorted(got) == sorted(x->want));
  }
  // The first writer saw steps 0–79: `a` takes new words on the 40 with
  // k mod 4 = 0 or 2, and 0x11 once; the 20 glitches (k mod 4 = 1) change it
  // and back within their time step, and must leave no record.
  std::size_t a_changes = 0;
  for (const Record& r : records_of(all.text)) a_changes += std::get<1>(r) == "top.a";
  CHECK(a_changes <= 41);
  CHECK(a_changes >= 35);
}
#endif
