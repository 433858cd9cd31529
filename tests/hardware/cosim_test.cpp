// What stands on the export beside Verilator's cosim: the same lock-step
// comparison under Icarus (agreeing, and naming a broken adder); cosim ended
// by a signal, in its build or its run, leaving no folder behind; `hwsim
// bench`'s fig4_10 row of Verilator on the export, equal to hwsim's hash and
// failing the bench when the export is broken; and the hand-written Verilog
// peers of tests/peers/ as a second opinion: their own testbenches, driving
// the export instead, hash what hwsim hashes. Verilator and Icarus must be
// installed (scripts/setup.sh test installs them).
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "host/bench/bench_rows.hpp"
#include "host/hardware/cosim.hpp"
#include "host/hardware/export.hpp"
#include "host/hardware/tool_run.hpp"
#include "tests/support/export_support.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

namespace fs = std::filesystem;
using namespace hwsim;
using hwsim::testing::run_hwsim;
using hwsim::testing::ScopedEnv;
using hwsim::testing::slurp;
using hwsim::testing::tool;

namespace {

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("cosim_test", test); }

std::vector<fs::path> cosim_folders(const fs::path& tmp) {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(tmp))
    if (e.path().filename().string().rfind("hwsim-cosim-", 0) == 0) v.push_back(e.path());
  return v;
}

} // namespace

TEST_CASE("small schematics run bit for bit alike under Icarus and hwsim, every signal after every clock") {
  REQUIRE_MESSAGE(hardware::on_path("iverilog"), "iverilog is not installed (scripts/setup.sh test installs it)");
  for (const char* id : {"fig3_3", "fig2_5", "fig3_2"}) {
    CAPTURE(id);
    const auto res =
        testing::check_cosim_agrees(hardware::Simulator::icarus, id, 1500, out_dir(std::string("icarus_") + id));
    CHECK(res.simulator.find("Icarus Verilog") != std::string::npos);
  }
}

TEST_CASE("an adder exported one bit narrow makes the Icarus cosim fail at the adder's sum, with both words") {
  testing::check_narrow_adder_caught(hardware::Simulator::icarus, 500, out_dir("icarus_fault"));
}

TEST_CASE("cosim ended by a signal while Verilator builds or while the model runs leaves no folder of its own") {
  REQUIRE_MESSAGE(hardware::on_path("verilator"), "verilator is not installed (scripts/setup.sh test installs it)");
  const fs::path dir = out_dir("interrupted");
  const fs::path tmp = dir / "tmp";
  fs::create_directories(tmp);
  ScopedEnv tmpdir("TMPDIR", tmp.string());
  // In the build: once Verilator has made its obj_dir. In the run: once the
  // harness has started (its log), with clocks enough to outlast the test.
  for (const char* phase : {"obj_dir", "harness.log"})
    for (int sig : {SIGINT, SIGTERM}) {
      CAPTURE(phase);
      CAPTURE(sig);
      const pid_t pid = hwsim::testing::start_hwsim(dir, {"cosim", "fig3_3", "--clocks", "1000000000"});
      bool seen = false;
      const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(5);
      while (!seen && std::chrono::steady_clock::now() < until) {
        for (const auto& f : cosim_folders(tmp)) seen = seen || fs::exists(f / phase);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      CHECK(seen);
      ::kill(pid, sig);
      const auto x = hwsim::testing::wait_hwsim(pid, dir);
      CHECK(x.signal == sig);
      CHECK(cosim_folders(tmp).empty());
    }
}

TEST_CASE("hwsim bench runs fig4_10's export under Verilator to hwsim's hash, and a broken export fails the bench") {
  REQUIRE_MESSAGE(hardware::on_path("verilator"), "verilator is not installed (scripts/setup.sh test installs it)");
  const fs::path dir = out_dir("bench_export");
  // Kept between runs of the suite: Verilator's -O3 build takes a while.
  ScopedEnv cache("HWSIM_CACHE_DIR", (fs::path(HWSIM_TEST_OUT) / "cosim_test_cache").string());
  const std::vector<std::string> args{"bench", "--schematic", "fig4_10", "--engines",  "verilator", "--clocks",
                                      "3000",  "--repeats",   "1",       "--untraced", "--json"};
  {
    const auto r = run_hwsim(dir, args);
    REQUIRE_MESSAGE(r.status == 0, r.err);
    const auto j = nlohmann::json::parse(r.out);
    const auto& rows = j.at("rows");
    REQUIRE(rows.size() == 2); // hwsim's reference, and Verilator's
    CHECK(rows[1].at("engine") == "verilator");
    CHECK(rows[1].at("verilog") == "export");
    CHECK(rows[1].at("bit_identical") == true);
    CHECK(rows[1].at("hash") == rows[0].at("hash"));
    CHECK(rows[1].at("clocks") == rows[0].at("clocks"));
    CHECK(rows[1].at("clocks").get<std::uint64_t>() >= 3000);
  }
  {
    ScopedEnv fault("HWSIM_VERILOG_FAULT", "Multiplier"); // (fig4_10's first adder never reaches its top bit here)
    const auto r = run_hwsim(dir, args);
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err.find("hwsim: error: bench fig4_10: Verilator on the export and hwsim disagree") != std::string::npos);
  }
}

// The peers' testbenches instantiate `fig3_2` / `fig3_6` with their own
// ports; an adapter of that name wraps the export (its top renamed) and
// takes each port from the export's word of the signal hwsim hashes.
TEST_CASE("the hand-written peers' testbenches, driving the export instead, hash what hwsim and the peers hash") {
  REQUIRE_MESSAGE(hardware::on_path("iverilog"), "iverilog is not installed (scripts/setup.sh test installs it)");
  const fs::path peers_src = fs::path(HWSIM_SOURCE_DIR) / "tests" / "peers";
  const fs::path peers_built = fs::path(HWSIM_BINARY).parent_path() / "tests" / "peers";
  constexpr std::uint64_t clocks = 20000;
  for (const std::string id : {"fig3_2", "fig3_6"}) {
    CAPTURE(id);
    auto e = hardware::export_schematic(id, {});
    const verilog::Design& d = e.design;
    std::vector<std::pair<std::string, const Signal*>> outs; // the testbench's port, hwsim's signal
    if (id == "fig3_2") {
      auto& b = static_cast<schematics::Fig3_2Bench&>(*e.bench.top);
      // clang-format off
      outs = {{"fb_we", &b.dev.fbx.valid.signal()}, {"fb_addr", &b.dev.fbx.d.signal()},
              {"fb_data", &b.dev.fbd.d.signal()},   {"busy", &b.dev.seq.busy},
              {"done", &b.dev.seq.done}};
      // clang-format on
    } else {
      auto& b = static_cast<schematics::Fig3_6Bench&>(*e.bench.top);
      // clang-format off
      outs = {{"w", &b.dev.w_word()},      {"spec_r", &b.dev.mul3.p}, {"spec_g", &b.dev.mul4.p},
              {"spec_b", &b.dev.mul5.p},   {"busy", &b.dev.seq.busy}, {"done", &b.dev.seq.done}};
      // clang-format on
    }
    std::string ports, conns, assigns;
    for (const auto& in : d.inputs) {
      ports += fmt::format("    input [{}:0] {},\n", in.width - 1, in.name);
      conns += fmt::format(".{0}({0}), ", in.name);
    }
    for (const auto& [port, s] : outs) {
      const auto p = std::find_if(d.probes.begin(), d.probes.end(), [&](const auto& q) { return q.signal == s; });
      REQUIRE_MESSAGE(p != d.probes.end(), port);
      ports += fmt::format("    output [{}:0] {},\n", p->width - 1, port);
      // (Shifted, not part-selected: a 1-bit field may be a scalar.)
      assigns += fmt::format("  assign {} = e{}.{} >> {};\n", port, p->scope.substr(d.top.size()), p->var, p->lsb);
    }
    ports.resize(ports.size() - 2);
    conns.resize(conns.size() - 2);
    const fs::path dir = out_dir("peers_" + id);
    for (const auto& f : d.files) {
      std::string text = f.text;
      if (f.name == d.top + ".v")
        text = std::regex_replace(text, std::regex("module " + id + " \\("), "module " + id + "_export (");
      std::ofstream(dir / f.name) << text;
    }
    std::ofstream(dir / "adapter.v") << fmt::format("module {0} (\n{1}\n);\n  {0}_export e ({2});\n{3}endmodule\n", id,
                                                    ports, conns, assigns);
    std::vector<std::string> argv{"iverilog", "-g2005", "-I" + peers_src.string(), "-o", "tb.vvp"};
    for (const auto& m : d.modules) argv.push_back(m);
    argv.push_back("adapter.v");
    argv.push_back((peers_src / (id + "_tb.v")).string());
    const auto [built, log] = tool(argv, dir);
    REQUIRE_MESSAGE(built == 0, log);
    const auto [ran, line] = tool({"vvp", "-n", "tb.vvp", fmt::format("+clocks={}", clocks)}, dir);
    REQUIRE_MESSAGE(ran == 0, line);
    std::smatch m;
    REQUIRE(std::regex_search(line, m, std::regex("clocks=(\\d+) pixels=(\\d+) hash=([0-9a-f]+)")));

    // hwsim's own run of the bench's stimulus for as many clocks.
    const auto& cases = host::bench::cases();
    const auto c = std::find_if(cases.begin(), cases.end(), [&](const auto& x) { return x.id == id; });
    REQUIRE(c != cases.end());
    const host::bench::Run ref = c->hwsim(clocks, "", nullptr, Scheduling::levelised);
    CHECK(std::stoull(m[1]) == ref.clocks);
    CHECK(std::stoull(m[2]) == ref.pixels);
    CHECK(m[3].str() == fmt::format("{:016x}", ref.hash));

    // The hand-written design under the same testbench, where the peers are built.
    const fs::path vvp = peers_built / (id + "_icarus.vvp");
    if (!fs::exists(vvp)) {
      MESSAGE("the peers are not built (cmake --build build --target peers): the hand-written " << id << " not run");
      continue;
    }
    const auto [pran, pline] = tool({"vvp", "-n", vvp.string(), fmt::format("+clocks={}", clocks),
                                     "+prom=" + (peers_built / (id + "_prom.hex")).string(),
                                     "+crom=" + (peers_built / (id + "_crom.hex")).string()},
                                    dir);
    REQUIRE_MESSAGE(pran == 0, pline);
    std::smatch pm;
    REQUIRE(std::regex_search(pline, pm, std::regex("clocks=\\d+ pixels=\\d+ hash=[0-9a-f]+")));
    CHECK(pm.str() == m.str());
  }
}
