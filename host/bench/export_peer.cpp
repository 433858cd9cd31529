// fig4_10's export under Verilator (export_peer.hpp). The export has no
// port for the frame buffer (its sinks are hwsim's records, empty modules in
// Verilog), so a wrapper brings the write port's words out by hierarchical
// reference, and every output of the export besides, so that Verilator
// computes all the export computes, as hwsim does. The harness reads the
// whole stimulus before its clock loop starts, and times that loop alone.
#include "host/bench/export_peer.hpp"

#include "host/bench/workload.hpp"
#include "host/hardware/export.hpp"
#include "host/hardware/tool_run.hpp"
#include "host/io/cleanup.hpp"
#include "hwsim/compiled/compiled.hpp"

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace hwsim::host::bench {

namespace {

namespace fs = std::filesystem;

struct Tap {
  std::string name; ///< the wrapper's output
  const Signal* signal;
  std::string ref; ///< the hierarchical reference, from the wrapper
  int width = 1;
};

Tap tap(const verilog::Design& d, const std::string& name, const Signal& s) {
  for (const auto& p : d.probes) {
    if (p.signal != &s) continue;
    // The scope starts with the top's name. Shifted, not part-selected: a
    // 1-bit field of a control word may be a scalar.
    const std::string ref = fmt::format("dut{}.{} >> {}", p.scope.substr(d.top.size()), p.var, p.lsb);
    return {name, &s, ref, p.width};
  }
  throw std::runtime_error(fmt::format("bench: {} has no word in fig4_10's export", s.path()));
}

std::string range(int w) { return w == 1 ? "" : fmt::format("[{}:0] ", w - 1); }

/// The top's output ports as the writer declares them ("    output [3:0] SEQ_addr,").
std::vector<std::pair<std::string, int>> top_outputs(const verilog::Design& d) {
  std::vector<std::pair<std::string, int>> out;
  for (const auto& f : d.files) {
    if (f.name != d.top + ".v") continue;
    const std::size_t a = f.text.find("module " + d.top + " (");
    const std::size_t b = f.text.find(");", a);
    if (a == std::string::npos || b == std::string::npos) break;
    static const std::regex port(R"(^\s*output\s+(?:\[(\d+):0\]\s*)?(\w+),?\s*$)");
    std::istringstream in(f.text.substr(a, b - a));
    std::smatch m;
    for (std::string line; std::getline(in, line);)
      if (std::regex_match(line, m, port)) out.emplace_back(m[2], m[1].matched ? std::stoi(m[1]) + 1 : 1);
  }
  if (out.empty()) throw std::runtime_error("bench: no output ports found in fig4_10's export");
  return out;
}

std::string wrapper(const verilog::Design& d, const std::vector<Tap>& taps) {
  std::string ports, conns;
  for (const auto& in : d.inputs) {
    ports += fmt::format("    input {}{},\n", range(in.width), in.name);
    conns += fmt::format("      .{0}({0}),\n", in.name);
  }
  for (const auto& [name, w] : top_outputs(d)) {
    ports += fmt::format("    output {}{},\n", range(w), name);
    conns += fmt::format("      .{0}({0}),\n", name);
  }
  std::string assigns;
  for (const Tap& t : taps) {
    ports += fmt::format("    output {}{},\n", range(t.width), t.name);
    assigns += fmt::format("  assign {} = {};\n", t.name, t.ref);
  }
  ports.resize(ports.size() - 2); // the last ",\n"
  conns.resize(conns.size() - 2);
  return fmt::format("// Written by hwsim bench: {0}'s export with its frame-buffer write port and\n"
                     "// its sequencer's done and busy brought out.\n"
                     "module bench_top (\n{1}\n);\n  {0} dut (\n{2});\n{3}endmodule\n",
                     d.top, ports, conns, assigns);
}

std::string harness(const verilog::Design& d, const Signal& start) {
  std::string loads;
  std::size_t n = 0;
  for (const auto& in : d.inputs)
    if (!in.clock && in.signal != &start) loads += fmt::format("    top->{} = w[at + {}];\n", in.name, 1 + n++);
  return fmt::format(R"(// Written by hwsim bench: drives bench_top span after span from a stimulus
// file (its input count, then per span m and the input words), as hwsim's
// fig4_10 driver does, and hashes each span's pixels in address order and
// its clocks. Usage: harness DIR STIMULUS CLOCKS (DIR: where the ROM images are).
#include "Vbench_top.h"
#include "verilated.h"

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <chrono>
#include <memory>
#include <unistd.h>
#include <vector>

namespace {{
double cpu_now() {{
  timespec ts{{}};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}}
[[noreturn]] void fail(const char* what, std::uint64_t at) {{
  std::fprintf(stderr, "export harness: %s (span %" PRIu64 ")\n", what, at);
  std::exit(3);
}}
}} // namespace

int main(int argc, char** argv) {{
  if (argc != 4 || chdir(argv[1]) != 0) fail("usage: harness DIR STIMULUS CLOCKS", 0);
  std::vector<std::uint64_t> w;
  if (std::FILE* f = std::fopen(argv[2], "rb")) {{
    std::uint64_t buf[4096];
    for (std::size_t k; (k = std::fread(buf, 8, 4096, f)) > 0;) w.insert(w.end(), buf, buf + k);
    std::fclose(f);
  }}
  const std::uint64_t clocks_wanted = std::strtoull(argv[3], nullptr, 10);
  constexpr std::size_t n_in = {n};
  if (w.empty() || w[0] != n_in) fail("the stimulus is not for this design", 0);
  auto ctx = std::make_unique<VerilatedContext>();
  auto top = std::make_unique<Vbench_top>(ctx.get());
  std::uint64_t h = 0xcbf29ce484222325ull, clocks = 0, pixels = 0, k = 0, spans = 0, m = 0, written = 0;
  bool bad = false;
  unsigned char px[3 * 256], seen[256];
  const auto mix = [&](std::uint64_t x) {{ h = (h ^ x) * 0x100000001b3ull; }};
  std::size_t at = 1;
  const auto load = [&] {{
    if (at + 1 + n_in > w.size()) fail("the stimulus ran out", spans);
    m = w[at];
    if (m < 1 || m > 256) fail("a span of more than 256 pixels", spans);
{loads}    at += 1 + n_in;
    top->start = 1;
    k = written = 0;
    bad = false;
    for (auto& s : seen) s = 0;
  }};
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_now();
  load();
  top->clk = 0;
  top->eval();
  for (;;) {{
    if (top->tap_we) {{ // the frame buffer samples before the edge
      const std::uint64_t a = top->tap_addr;
      if (a >= m || seen[a]) bad = true;
      else {{
        seen[a] = 1;
        px[3 * a] = static_cast<unsigned char>(top->tap_r);
        px[3 * a + 1] = static_cast<unsigned char>(top->tap_g);
        px[3 * a + 2] = static_cast<unsigned char>(top->tap_b);
        ++written;
      }}
    }}
    top->clk = 1;
    top->eval();
    ++clocks;
    if (++k == 1) {{
      top->start = 0;
      top->eval();
    }}
    if (top->tap_done && !top->tap_busy) {{
      if (bad || written != m) fail("a pixel was not written exactly once", spans);
      for (std::uint64_t i = 0; i < 3 * m; ++i) mix(px[i]);
      mix(k);
      pixels += m;
      ++spans;
      if (clocks >= clocks_wanted) break;
      load();
    }} else if (k > (1u << 20)) {{
      fail("no done within 2^20 clocks", spans);
    }}
    top->clk = 0;
    top->eval();
  }}
  const double cpu = cpu_now() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  top->final();
  std::printf("clocks=%" PRIu64 " pixels=%" PRIu64 " hash=%016" PRIx64 " wall_s=%.6f cpu_s=%.6f\n", clocks, pixels, h,
              wall, cpu);
  return 0;
}}
)",
                     fmt::arg("n", n), fmt::arg("loads", loads));
}

std::uint64_t fnv1a(const std::string& s, std::uint64_t h) {
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

// clang-format off
const std::vector<std::string> verilator_flags{
    "--cc", "--exe", "--build", "-j", "2", "-O3", "--x-assign", "fast", "--x-initial", "fast", "-Wno-fatal",
    "-Wno-lint", "-Wno-style", "--top-module", "bench_top", "-CFLAGS", "-O3", "-MAKEFLAGS",
    "OPT_FAST=-O3 OPT_SLOW=-O3 OPT_GLOBAL=-O3", "-o", "harness"};
// clang-format on

} // namespace

ExportPeer prepare_fig4_10_export(const std::string& stimulus, std::uint64_t clocks) {
  if (!hardware::on_path("verilator")) throw std::runtime_error("bench: verilator is not on PATH");
  schematics::Params params;
  params.scheduling = Scheduling::levelised;
  hardware::Export e = hardware::export_schematic("fig4_10", params);
  auto& b = static_cast<schematics::Fig4_10Bench&>(*e.bench.top);
  const verilog::Design& d = e.design;
  for (const auto& in : d.inputs)
    if (in.width > 64)
      throw std::runtime_error(fmt::format("bench: fig4_10's input {} is wider than 64 bits", in.name));
  const auto& ik = *b.dev.bvik;
  const std::vector<Tap> taps{tap(d, "tap_we", ik.fba.valid.signal()), tap(d, "tap_addr", ik.fba.d.signal()),
                              tap(d, "tap_r", ik.fb[0].d.signal()),    tap(d, "tap_g", ik.fb[1].d.signal()),
                              tap(d, "tap_b", ik.fb[2].d.signal()),    tap(d, "tap_done", b.dev.seq.done),
                              tap(d, "tap_busy", b.dev.seq.busy)};

  // The stimulus: each span's words as load_span leaves them on the inputs.
  {
    std::vector<std::uint64_t> w;
    std::vector<const Signal*> ins;
    for (const auto& in : d.inputs)
      if (!in.clock && in.signal != &b.start()) ins.push_back(in.signal);
    w.push_back(ins.size());
    schematics::Rng rng(peers::seed);
    // A span takes more clocks than it has pixels: spans for m ≥ clocks suffice.
    for (std::uint64_t pixels = 0; pixels <= clocks;) {
      const auto in = fig4_10_span(rng);
      b.load_span(in);
      b.sim().settle(); // the host's writes committed, as before a clock
      w.push_back(static_cast<std::uint64_t>(in.m));
      for (const Signal* s : ins) w.push_back(s->read());
      pixels += static_cast<std::uint64_t>(in.m);
    }
    std::ofstream f(stimulus, std::ios::binary);
    f.write(reinterpret_cast<const char*>(w.data()), static_cast<std::streamsize>(w.size() * 8));
    if (!f.flush()) throw std::runtime_error(fmt::format("bench: cannot write {}", stimulus));
  }

  // The build, under a hash of everything that goes into it.
  const std::string top_v = wrapper(d, taps), harness_cpp = harness(d, b.start());
  const fs::path cache = fs::path(compiled::cache_dir()) / "verilator";
  fs::create_directories(cache);
  ExportPeer p;
  p.verilator = hardware::tool_version("verilator", "--version", cache);
  std::uint64_t key = fnv1a(p.verilator, 0xcbf29ce484222325ull);
  for (const auto& f : d.files) key = fnv1a(f.text, fnv1a(f.name, key));
  for (const auto& x : verilator_flags) key = fnv1a(x, key);
  key = fnv1a(harness_cpp, fnv1a(top_v, key));
  const fs::path dir = cache / fmt::format("fig4_10-{:016x}", key);
  p.dir = dir.string();
  p.exe = (dir / "obj_dir" / "harness").string();
  if (fs::exists(p.exe)) return p;

  const fs::path work = hardware::make_temp_dir((cache / "build-").string());
  struct Remove { // at the end, and by an interrupt before it
    fs::path p;
    io::Cleanup on_signal;
    ~Remove() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } remove{work, io::Cleanup::tree(work.string())};
  for (const auto& f : d.files) std::ofstream(work / f.name) << f.text;
  std::ofstream(work / "bench_top.v") << top_v;
  std::ofstream(work / "harness.cpp") << harness_cpp;
  std::vector<std::string> argv{"verilator"};
  argv.insert(argv.end(), verilator_flags.begin(), verilator_flags.end());
  argv.push_back("harness.cpp");
  for (const auto& m : d.modules) argv.push_back(m);
  argv.push_back("bench_top.v");
  const fs::path log = work / "verilator.log";
  const auto t0 = std::chrono::steady_clock::now();
  const hardware::ToolRun run = hardware::run_tool(argv, work, log, t0 + std::chrono::hours(1));
  if (run.status != 0)
    throw std::runtime_error(fmt::format("bench: Verilator's build of fig4_10's export {}: {}",
                                         run.timed_out ? "timed out" : "failed", hardware::first_error_line(log)));
  p.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::error_code ec;
  fs::rename(work, dir, ec); // another bench may have built it meanwhile: either build will do
  if (ec && !fs::exists(p.exe)) throw std::runtime_error(fmt::format("bench: cannot move the build to {}", p.dir));
  return p;
}

Run run_export_peer(const ExportPeer& p, const std::string& stimulus, std::uint64_t clocks) {
  const Spawned s = spawn({p.exe, p.dir, stimulus, std::to_string(clocks)});
  auto x = parse_result(s.out);
  if (s.status != 0 || !x) throw std::runtime_error(first_line(s.err.empty() ? s.out : s.err));
  return *x;
}

} // namespace hwsim::host::bench
