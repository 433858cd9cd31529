// `hwsim bench`: simulated clocks per second of hwsim against its peers —
// the same schematics as Verilog under Verilator and Icarus, as SystemC, and
// as a hand-written C++ loop (tests/peers/) — on the same stimulus
// (host/bench/workload.hpp). Every run hashes every output word of every
// clock; a peer's speed counts only when its hash equals hwsim's.
//
// A schematic joins the bench with a driver (the loop that feeds it its
// stimulus through hwsim and hashes its outputs, hwsim_drivers.cpp) and a
// row in cases(); its peers are found by name in the peers' build directory:
// peer_<id>_{handwritten,verilator,verilator_trace,systemc} and
// <id>_icarus.vvp with <id>_prom.hex / <id>_crom.hex.
#include "host/cli/commands.hpp"
#include "host/cli/progress.hpp"

#include "host/bench/bench_rows.hpp"
#include "host/bench/export_peer.hpp"
#include "host/bench/missing_peers.hpp"
#include "host/hardware/tool_run.hpp"
#include "host/io/cleanup.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <latch>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace hwsim::host {

namespace {

namespace fs = std::filesystem;
using namespace bench;

std::string self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

std::string peers_dir(const BenchOptions& o) {
  if (!o.peers.empty()) return o.peers;
#ifdef HWSIM_PEERS_DIR
  if (fs::is_directory(HWSIM_PEERS_DIR)) return HWSIM_PEERS_DIR;
#endif
  return (fs::path(self_dir()) / "tests" / "peers").string();
}

std::string machine() {
  std::ifstream in("/proc/cpuinfo");
  std::string model = "unknown CPU";
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return fmt::format("{}, {} cores, compiler {}", model, std::thread::hardware_concurrency(), __VERSION__);
}

} // namespace

int cmd_bench(const BenchOptions& o) {
  if (o.render_scaling) return cmd_render_scaling(o);
  const std::string peers = peers_dir(o);
  const unsigned repeats = o.repeats ? o.repeats : o.quick ? 3 : 5;
  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  if (!o.only.empty() && std::none_of(cases().begin(), cases().end(), [&](const Case& c) { return o.only == c.id; }))
    throw UsageError(fmt::format("--schematic {}: not in the bench (fig3_2, fig3_6, fig4_10)", o.only));
  // A folder named on the command line must be there (the build's own may
  // not be: the peers are built on request).
  if (!o.peers.empty() && !fs::is_directory(o.peers))
    throw UsageError(fmt::format("--peers {}: not a directory", o.peers));
  // VCDs of traced runs: in --trace-dir, or a private temporary directory.
  std::string trace_dir = o.trace_dir;
  bool own_dir = false;
  if (trace_dir.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "hwsim-bench-XXXXXX").string();
    if (!mkdtemp(tmpl.data()))
      throw std::runtime_error(fmt::format("cannot make a temporary directory: {}", std::strerror(errno)));
    trace_dir = tmpl;
    own_dir = true;
  } else if (!fs::is_directory(trace_dir)) {
    throw UsageError(fmt::format("--trace-dir {}: not a directory", trace_dir));
  }
  struct Cleanup { // at the end, and by an interrupt before it
    std::string dir;
    io::Cleanup on_signal;
    ~Cleanup() {
      std::error_code ec;
      if (!dir.empty()) fs::remove_all(dir, ec);
    }
  } cleanup{own_dir ? trace_dir : std::string(), own_dir ? io::Cleanup::tree(trace_dir) : io::Cleanup()};
  setenv("SYSC_DISABLE_COPYRIGHT_MESSAGE", "1", 1); // SystemC's banner on stdout

  nlohmann::json jrows = nlohmann::json::array();
  std::vector<std::string> missing;
  std::vector<std::string> notes; // rows skipped, with why
  std::string text = fmt::format("hwsim bench — {}; median of {} run{}\n", machine(), repeats, repeats == 1 ? "" : "s");

  for (const Case& c : cases()) {
    if (!o.only.empty() && o.only != c.id) continue;
    const std::uint64_t n = o.clocks ? o.clocks : o.quick ? c.quick_clocks : c.clocks;
    const std::uint64_t n_trace = std::max<std::uint64_t>(n / 10, 1000);
    // The slow peers run fewer clocks, against hwsim's hash for as many.
    const std::uint64_t n_systemc = std::max<std::uint64_t>(n / 4, 1000);
    const std::uint64_t n_icarus = std::max<std::uint64_t>(n / 100, 1000);
    const std::string id = c.id;
    const fs::path dir(peers);
    const std::string vcd = (fs::path(trace_dir) / (id + ".vcd")).string();

    std::vector<Row> rows;
    const auto hwsim_row = [&](unsigned t, bool trace, std::uint64_t clocks, Scheduling sched = Scheduling::levelised) {
      Row r{"hwsim", sched == Scheduling::delta ? "delta" : sched == Scheduling::compiled ? "compiled" : "levelised",
            t,       trace,
            clocks,  {},
            {},      {},
            {}};
      if (t == 1) {
        r.run = [&c, clocks, trace, vcd, sched] {
          Run x = c.hwsim(clocks, trace ? vcd : "", nullptr, sched);
          if (trace) fs::remove(vcd);
          return x;
        };
      } else {
        r.run = [&c, clocks, t] {
          // t independent instances, one a thread, the same stimulus each.
          std::latch go(t + 1);
          std::vector<Run> out(t);
          std::vector<std::string> errors(t);
          std::vector<std::thread> pool;
          for (unsigned i = 0; i < t; ++i)
            pool.emplace_back([&, i] {
              StartLine line{go};
              try {
                out[i] = c.hwsim(clocks, "", &line, Scheduling::levelised);
              } catch (const std::exception& e) {
                errors[i] = e.what();
                if (!line.passed) go.count_down(); // or the others wait for it forever
              }
            });
          go.arrive_and_wait();
          const auto w0 = std::chrono::steady_clock::now();
          for (auto& th : pool) th.join();
          for (const auto& e : errors)
            if (!e.empty()) throw std::runtime_error(e);
          Run x = out[0];
          x.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
          x.cpu_s = 0;
          for (const Run& y : out) {
            x.cpu_s += y.cpu_s;
            if (y.hash != out[0].hash) x.hash = ~out[0].hash; // instances disagree: not identical
          }
          return x;
        };
      }
      rows.push_back(std::move(r));
    };
    // L instances in lock-step lanes on one thread (lane 0 the stimulus above).
    const auto lanes_row = [&](std::uint64_t clocks) {
      Row r{"hwsim", "lanes", 1, false, clocks, {}, {}, {}, {}};
      r.lanes = o.lanes;
      r.run = [&c, clocks, L = o.lanes] {
        const LaneRun x = c.lanes(clocks, L);
        return Run{.clocks = x.clocks,
                   .pixels = x.pixels,
                   .hash = x.hash,
                   .wall_s = x.wall_s,
                   .cpu_s = x.cpu_s,
                   .all_clocks = x.all_clocks};
      };
      rows.push_back(std::move(r));
    };
    const auto peer_row = [&](const std::string& engine, const std::string& exe, bool trace, std::uint64_t clocks) {
      const fs::path p = dir / exe;
      if (!fs::exists(p)) {
        missing.push_back(id + " " + engine + (trace ? " (traced)" : ""));
        return;
      }
      Row r{engine, {}, 1, trace, clocks, {}, {}, {}, {}};
      if (engine == "icarus") {
        r.run = [p, clocks, dir, id] {
          const Spawned s = spawn({"/usr/bin/env", "vvp", "-n", p.string(), fmt::format("+clocks={}", clocks),
                                   fmt::format("+prom={}", (dir / (id + "_prom.hex")).string()),
                                   fmt::format("+crom={}", (dir / (id + "_crom.hex")).string())});
          auto x = parse_result(s.out);
          if (s.status != 0 || !x) throw std::runtime_error(first_line(s.err.empty() ? s.out : s.err));
          x->wall_s = s.wall_s; // timed from outside: the process, start-up included
          x->cpu_s = s.cpu_s;
          return *x;
        };
      } else {
        r.run = [p, clocks, dir, trace, vcd] {
          std::vector<std::string> argv{p.string(), "--clocks", std::to_string(clocks), "--roms", dir.string()};
          if (trace) {
            argv.push_back("--vcd");
            argv.push_back(vcd);
          }
          const Spawned s = spawn(argv);
          auto x = parse_result(s.out);
          if (s.status != 0 || !x) throw std::runtime_error(first_line(s.err.empty() ? s.out : s.err));
          if (trace) {
            std::error_code ec;
            x->vcd_bytes = fs::file_size(vcd, ec);
            fs::remove(vcd, ec);
          }
          return *x;
        };
      }
      rows.push_back(std::move(r));
    };

    const auto wanted = [&](const char* e) {
      if (!c.peers && std::string(e).rfind("hwsim", 0) != 0) return false;
      return o.engines.empty() || std::find(o.engines.begin(), o.engines.end(), e) != o.engines.end();
    };
    hwsim_row(1, false, n); // always: the reference
    if (threads > 1 && wanted("hwsim")) hwsim_row(threads, false, n);
    if (wanted("hwsim-delta")) hwsim_row(1, false, n, Scheduling::delta); // the reference schedule
    if (wanted("hwsim-compiled")) hwsim_row(1, false, n, Scheduling::compiled);
    if (wanted("hwsim-lanes") && c.lanes != nullptr) lanes_row(n);
    if (wanted("handwritten")) peer_row("handwritten", "peer_" + id + "_handwritten", false, n);
    if (wanted("verilator")) peer_row("verilator", "peer_" + id + "_verilator", false, n);
    std::string export_note, stim;
    if (c.export_verilator &&
        (o.engines.empty() || std::find(o.engines.begin(), o.engines.end(), "verilator") != o.engines.end())) {
      if (!hardware::on_path("verilator")) {
        notes.push_back(id +
                        " verilator (on its export): not run, verilator is not on PATH (apt-get install verilator)");
      } else {
        std::cerr << "bench " << id << ": its export under Verilator (built once, then cached)…\n";
        stim = (fs::path(trace_dir) / (id + ".stimulus")).string();
        const ExportPeer p = prepare_fig4_10_export(stim, n);
        export_note = fmt::format(
            "verilator on {}: hwsim's export (hwsim verilog {}) under {}, -O3, one thread; {}\n", id, id, p.verilator,
            p.build_s > 0 ? fmt::format("built in {:.0f} s", p.build_s) : "built before (cached)");
        Row r{"verilator", {}, 1, false, n, {}, {}, {}, {}};
        r.exported = true;
        r.run = [p, stim, n] { return run_export_peer(p, stim, n); };
        rows.push_back(std::move(r));
      }
    }
    if (wanted("systemc")) peer_row("systemc", "peer_" + id + "_systemc", false, n_systemc);
    if (wanted("icarus")) peer_row("icarus", id + "_icarus.vvp", false, n_icarus);
    if (!o.untraced && wanted("hwsim")) hwsim_row(1, true, n_trace);
    if (!o.untraced && wanted("hwsim-compiled")) hwsim_row(1, true, n_trace, Scheduling::compiled);
    if (!o.untraced && wanted("verilator")) peer_row("verilator", "peer_" + id + "_verilator_trace", true, n_trace);

    // Repeats interleaved, so a burst of load on the machine spreads over
    // every row instead of spoiling one.
    Progress progress("bench " + id, std::uint64_t{repeats} * rows.size());
    for (unsigned k = 0; k < repeats; ++k)
      for (Row& r : rows) {
        progress.tick();
        if (!r.error.empty()) continue;
        try {
          r.runs.push_back(r.run());
        } catch (const std::exception& e) {
          r.error = e.what();
        }
      }

    // The reference: hwsim's run (one thread, untraced) for each clock count
    // a row asked for. (A driver that runs whole spans may pass the count.)
    std::map<std::uint64_t, Run> reference;
    for (const Row& r : rows)
      if (r.engine == "hwsim" && r.scheduling == "levelised" && r.threads == 1 && !r.trace && !r.runs.empty())
        reference[r.clocks] = r.runs[0];
    for (const Row& r : rows)
      if (!reference.count(r.clocks)) reference[r.clocks] = c.hwsim(r.clocks, "", nullptr, Scheduling::levelised);
    for (Row& r : rows) {
      if (!r.error.empty() || r.runs.empty()) {
        r.identical = false;
        continue;
      }
      const Run& ref = reference[r.clocks];
      bool same = true;
      for (const Run& x : r.runs) same = same && x.hash == ref.hash && x.clocks == ref.clocks;
      r.identical = same;
      r.clocks = r.runs.front().clocks; // as run
    }
    // The export is the netlist hwsim simulates: any difference is a bug, not a slow row.
    for (const Row& r : rows)
      if (r.exported && !r.identical.value_or(false))
        throw std::runtime_error(
            r.error.empty()
                ? fmt::format("bench {}: Verilator on the export and hwsim disagree over {} clocks (hash {:016x}, "
                              "hwsim's {:016x})",
                              id, r.clocks, r.runs.front().hash, reference[r.clocks].hash)
                : fmt::format("bench {}: Verilator on the export failed: {}", id, r.error));

    text += table(c, rows, jrows);
    text += export_note;
    if (!stim.empty()) {
      std::error_code ec;
      fs::remove(stim, ec);
    }
  }

  text += "\nclocks/s: per CPU second of the simulating thread for one thread, per wall-clock second (all threads\n"
          "together) for several. ratio: hwsim's clocks/s (one thread, the same tracing) ÷ the engine's — above 1\n"
          "hwsim is faster; for hwsim on several threads, its scaling over one. trace all: every signal into a VCD.\n"
          "hwsim: the levelised schedule; hwsim/delta: the same netlist with every process in delta cycles;\n"
          "hwsim/compiled: the levelised schedule built into C++ by the system's compiler (--scheduling compiled).\n"
          "compiled: the same ratio for hwsim/compiled; on its own row, its speed-up over hwsim.\n"
          "hwsim/lanes×L: L independent instances in lock-step lanes of the compiled schedule on one thread\n"
          "(lane 0 the stimulus above, whose hash it must match; lane l the same drawn from seed + l); clocks/s\n"
          "counts every lane's clocks. lanes: the same ratio for it; on its own row, its speed-up over hwsim.\n"
          "verilator: for fig3_2 and fig3_6 the hand-written Verilog of tests/peers/; for fig4_10 hwsim's export\n"
          "(hwsim verilog) driven with the input words of the same spans, which must hash equal or the bench fails.\n";
  for (const auto& n : notes) text += "not run: " + n + "\n";
  // Each missing engine once, with the step that makes it.
  std::vector<std::pair<std::string, std::string>> steps; // engine, step
  if (!missing.empty()) {
    PeerSetting ps;
#ifdef HWSIM_PEERS_CONFIGURED
    std::stringstream found(HWSIM_PEERS_CONFIGURED);
    for (std::string e; std::getline(found, e, ',');) ps.configured.push_back(e);
#endif
#if defined(HWSIM_SOURCE_ROOT) && defined(HWSIM_BUILD_ROOT)
    ps.source_dir = HWSIM_SOURCE_ROOT;
    ps.build_dir = HWSIM_BUILD_ROOT;
#else
    ps.source_dir = ".";
    ps.build_dir = "build";
#endif
    ps.own_dir = o.peers.empty();
    ps.peers_dir = peers;
    for (const auto& m : missing) {
      const std::string engine = m.substr(m.find(' ') + 1, m.find(' ', m.find(' ') + 1) - m.find(' ') - 1);
      if (std::none_of(steps.begin(), steps.end(), [&](const auto& x) { return x.first == engine; }))
        steps.emplace_back(engine, missing_peer_step(engine, ps, peer_tool_installed(engine)));
    }
    text += "not run:";
    for (const auto& m : missing) text += " " + m + ";";
    text.back() = '\n';
    // Engines that need the same step share its line.
    std::vector<std::pair<std::string, std::string>> lines; // engines, step
    for (const auto& es : steps) {                          // (no structured binding: clang 14 cannot capture one)
      auto it = std::find_if(lines.begin(), lines.end(), [&](const auto& l) { return l.second == es.second; });
      if (it == lines.end()) lines.emplace_back(es.first, es.second);
      else it->first += ", " + es.first;
    }
    for (const auto& [engines, step] : lines) text += fmt::format("  {}: {}\n", engines, step);
  }
  if (o.json) {
    nlohmann::json out{{"machine", machine()}, {"repeats", repeats}, {"rows", jrows}};
    if (!missing.empty()) {
      out["missing"] = missing;
      nlohmann::json st = nlohmann::json::object();
      for (const auto& [engine, step] : steps) st[engine] = step;
      out["missing_steps"] = st;
    }
    if (!notes.empty()) out["notes"] = notes;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << text;
  }
  return 0;
}

} // namespace hwsim::host
