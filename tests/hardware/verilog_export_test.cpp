// The Verilog export (hwsim/verilog/writer.hpp) and what stands on it:
// every catalogue schematic exports and lints clean under Verilator and
// Icarus; Fig. 3.3's netlist reads like the figure; bad input leaves
// nothing behind; small schematics co-simulate under Verilator bit for bit
// with hwsim for thousands of clocks, and an adder exported one bit narrow
// is caught by name; `hwsim synth` of Fig. 2.4 end to end. Verilator,
// Icarus and Yosys must be installed (scripts/setup.sh test installs them).
#include "host/hardware/cosim.hpp"
#include "host/hardware/export.hpp"
#include "host/hardware/tool_run.hpp"
#include "tests/support/export_support.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

namespace fs = std::filesystem;
using namespace hwsim;
using hwsim::testing::run_hwsim;
using hwsim::testing::slurp;
using hwsim::testing::tool;

namespace {

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("verilog_export_test", test); }

void write_files(const verilog::Design& d, const fs::path& dir) {
  fs::create_directories(dir);
  for (const auto& f : d.files) std::ofstream(dir / f.name) << f.text;
}

} // namespace

TEST_CASE("every catalogue schematic exports Verilog that Verilator -Wall and Icarus -g2005 pass without a warning") {
  REQUIRE_MESSAGE(hardware::on_path("verilator"), "verilator is not installed (scripts/setup.sh test installs it)");
  REQUIRE_MESSAGE(hardware::on_path("iverilog"), "iverilog is not installed (scripts/setup.sh test installs it)");
  const fs::path root = out_dir("lint");
  std::size_t n = 0;
  for (const auto& entry : schematics::catalogue()) {
    CAPTURE(entry.info.id);
    auto e = hardware::export_schematic(entry.info.id, {});
    const fs::path dir = root / entry.info.id;
    write_files(e.design, dir);
    CHECK(e.design.top == entry.info.id);
    std::vector<std::string> v = {"verilator", "--lint-only", "-Wall", "--top-module", e.design.top};
    std::vector<std::string> i = {"iverilog", "-g2005", "-Wall", "-o", "/dev/null", "-s", e.design.top};
    for (const auto& m : e.design.modules) {
      v.push_back(m);
      i.push_back(m);
    }
    const auto [vs, vlog] = tool(v, dir);
    CHECK_MESSAGE(vs == 0, vlog);
    CHECK_MESSAGE(vlog.find("%Warning") == std::string::npos, vlog);
    const auto [is, ilog] = tool(i, dir);
    CHECK_MESSAGE(is == 0, ilog);
    CHECK_MESSAGE(ilog.empty(), ilog);
    // Every signal hwsim has is either in the export or inside one block.
    CHECK(e.design.probes.size() + e.design.unprobed.size() == e.bench.sim->signals().size());
    ++n;
  }
  CHECK(n == schematics::catalogue().size());
  CHECK(n >= 21);
}

TEST_CASE("Fig. 3.3's export reads like the figure: its instance names, one library module per kind, its PROM images") {
  auto e = hardware::export_schematic("fig3_3", {});
  const auto& d = e.design;
  std::string top;
  std::set<std::string> names;
  for (const auto& f : d.files) {
    names.insert(f.name);
    if (f.name == "fig3_3.v") top = f.text;
  }
  REQUIRE(!top.empty());
  // The blocks Fig. 3.3 draws (blocks/figures/ch3/fig3_3.hpp), each an
  // instance of its kind's module under the figure's label.
  const std::pair<const char*, const char*> blocks[] = {{"interval_comparator", "Cmp"},
                                                        {"prom", "KA"},
                                                        {"prom", "KB"},
                                                        {"prom", "KC"},
                                                        {"counter", "CT2"},
                                                        {"multiplexer", "MS"},
                                                        {"multiplier", "MUL"},
                                                        {"register", "RG"},
                                                        {"accumulating_adder", "PSm"},
                                                        {"sequencer", "SEQ"}};
  for (const auto& [kind, label] : blocks) {
    CAPTURE(label);
    CHECK(std::regex_search(top, std::regex(std::string("\\n  ") + kind + " #\\([^;]*\\) " + label + " \\(")));
    CHECK(names.count(std::string(kind) + ".v") == 1);
  }
  // Four intervals' coefficients (Table 3.1) in 16-word PROMs addressed by
  // the 4-bit {neg, interval} code: 16 lines of ⌈25/4⌉ = 7 hex digits.
  for (const char* p : {"fig3_3_KA.hex", "fig3_3_KB.hex", "fig3_3_KC.hex"}) {
    CAPTURE(p);
    const auto it = std::find_if(d.files.begin(), d.files.end(), [&](const auto& f) { return f.name == p; });
    REQUIRE(it != d.files.end());
    CHECK(std::regex_match(it->text, std::regex("([0-9a-f]{7}\\n){16}")));
  }
  // The top's inputs: the clock, start and the 18-bit argument x.
  REQUIRE(d.inputs.size() == 3);
  CHECK(d.inputs[0].name == "clk");
  CHECK(d.inputs[0].clock);
  CHECK(d.inputs[1].name == "start");
  CHECK(d.inputs[2].name == "x");
  CHECK(d.inputs[2].width == 18);
  // The accumulator's word is where hwsim's VCD has it.
  bool found = false;
  for (const auto& p : d.probes)
    if (p.signal->path() == "fig3_3.PSm.q") found = p.scope == "fig3_3.PSm" && p.var == "q" && p.lsb == 0;
  CHECK(found);
}

namespace {

// Every signal a sink records (what the host reads: a frame buffer's words
// and write strobe), gathered by a walk of the netlist; not the top's own
// inputs (the clock it samples on).
void sink_inputs(const Module& m, const verilog::Design& d, std::vector<const Signal*>& out) {
  if (m.cell() != nullptr && std::string(m.cell()->kind) == "Sink")
    for (const In* in : m.inputs())
      if (std::none_of(d.inputs.begin(), d.inputs.end(), [&](const auto& i) { return i.signal == &in->signal(); }))
        out.push_back(&in->signal());
  for (const Module* ch : m.children()) sink_inputs(*ch, d, out);
}

// The top module's port declarations, one a line ("output [7:0] CTX_q").
std::set<std::string> top_ports(const verilog::Design& d) {
  std::set<std::string> ports;
  for (const auto& f : d.files)
    if (f.name == d.top + ".v") {
      const std::regex decl("\\n    ((input|output) (\\[[0-9]+:0\\] )?[A-Za-z0-9_]+)[,\\n]");
      for (std::sregex_iterator it(f.text.begin(), f.text.end(), decl), end; it != end; ++it) ports.insert((*it)[1]);
    }
  return ports;
}

} // namespace

TEST_CASE("what a sink records is an output pin of the top, wherever the sink sits, so synthesis keeps its logic") {
  std::size_t sinks = 0;
  for (const auto& entry : schematics::catalogue()) {
    CAPTURE(entry.info.id);
    auto e = hardware::export_schematic(entry.info.id, {});
    const std::set<std::string> ports = top_ports(e.design);
    REQUIRE(!ports.empty());
    std::vector<const Signal*> recorded;
    sink_inputs(e.bench.top->device(), e.design, recorded);
    for (const Signal* s : recorded) {
      // The pin's name is the signal's path below the top, '.' as '_'.
      std::string name = s->path().substr(entry.info.id.size() + 1);
      std::replace(name.begin(), name.end(), '.', '_');
      const int w = s->format().width;
      const std::string decl = "output " + (w == 1 ? std::string() : "[" + std::to_string(w - 1) + ":0] ") + name;
      CHECK_MESSAGE(ports.count(decl) == 1, decl);
      ++sinks;
    }
  }
  CHECK(sinks > 0);
  // Fig. 4.10's frame buffer sits in BVIK: the three 8-bit pixel words of
  // Q8 (round(255·I), blocks/figures/ch4/fig4_10.cpp) and the strobe GE2.
  auto e = hardware::export_schematic("fig4_10", {});
  const std::set<std::string> ports = top_ports(e.design);
  for (const char* p :
       {"output [7:0] BVIK_Q8_x_p", "output [7:0] BVIK_Q8_y_p", "output [7:0] BVIK_Q8_z_p", "output BVIK_GE2_y"}) {
    CAPTURE(p);
    CHECK(ports.count(p) == 1);
  }
}

TEST_CASE(
    "hwsim verilog refuses an unknown schematic, a bad parameter and an unwritable folder in one line, writing nothing") {
  const fs::path dir = out_dir("bad_input");
  hwsim::testing::spit(dir / "file", "not a folder\n");
  struct Case {
    std::vector<std::string> args;
    const char* says;
  };
  const Case cases[] = {
      {{"verilog", "fig9_9", "--out", "a"}, "fig9_9"},
      {{"verilog", "fig3_3", "--param", "coeffs=nonesuch", "--out", "b"}, "coeffs"},
      {{"verilog", "fig3_3", "--out", "file/sub"}, "file"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args[1]);
    const auto r = run_hwsim(dir, c.args);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(c.says) != std::string::npos);
  }
  CHECK(hwsim::testing::files_below(dir) == std::vector<std::string>{"file"});
}

TEST_CASE("hwsim verilog writes every file into --out at once") {
  const fs::path dir = out_dir("written");
  const auto r = run_hwsim(dir, {"verilog", "fig3_6", "--out", "rtl/fig3_6"});
  REQUIRE(r.status == 0);
  auto e = hardware::export_schematic("fig3_6", {});
  std::vector<std::string> want;
  for (const auto& f : e.design.files) want.push_back("rtl/fig3_6/" + f.name);
  std::sort(want.begin(), want.end());
  CHECK(hwsim::testing::files_below(dir) == want);
  for (const auto& f : e.design.files) CHECK(slurp(dir / "rtl/fig3_6" / f.name) == f.text);
}

TEST_CASE("small schematics run bit for bit alike under Verilator and hwsim for thousands of clocks") {
  REQUIRE_MESSAGE(hardware::on_path("verilator"), "verilator is not installed (scripts/setup.sh test installs it)");
  for (const char* id : {"fig3_3", "fig2_5", "fig3_6"}) {
    CAPTURE(id);
    testing::check_cosim_agrees(hardware::Simulator::verilator, id, 3000, out_dir(std::string("cosim_") + id));
  }
}

TEST_CASE("an adder exported one bit narrow makes cosim fail at the adder's sum, with both words") {
  testing::check_narrow_adder_caught(hardware::Simulator::verilator, 2000, out_dir("cosim_fault"));
}

TEST_CASE("hwsim synth of Fig. 2.4 gives its gates, no flip-flop of its own and one result a clock") {
  REQUIRE_MESSAGE(hardware::on_path("yosys"), "yosys is not installed (scripts/setup.sh test installs it)");
  const fs::path dir = out_dir("synth");
  const auto r = run_hwsim(dir, {"synth", "fig2_4", "--json"});
  REQUIRE_MESSAGE(r.status == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["schematic"] == "fig2_4");
  CHECK(j["top"] == "fig2_4");
  // Fig. 2.4 is three multipliers and two adders, no register: all gates.
  CHECK(j["design"]["flip_flops"] == 0);
  CHECK(j["design"]["gates"].get<long>() > 1000);
  CHECK(j["clocks_per_result"] == 1);
}
