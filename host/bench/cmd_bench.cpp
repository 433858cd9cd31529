// `hwsim bench`: simulated clocks per second of hwsim against its peers —
// the same schematics as Verilog under Verilator and Icarus, as SystemC, and
// as a hand-written C++ loop (tests/peers/) — on the same stimulus
// (host/bench/workload.hpp). Every run hashes every output word of every
// clock; a peer's speed counts only when its hash equals hwsim's.
//
// A schematic joins the bench with a driver (the loop that feeds it its
// stimulus through hwsim and hashes its outputs) and a row in `cases`; its
// peers are found by name in the peers' build directory:
// peer_<id>_{handwritten,verilator,verilator_trace,systemc} and
// <id>_icarus.vvp with <id>_prom.hex / <id>_crom.hex.
#include "host/cli/commands.hpp"
#include "host/cli/progress.hpp"

#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"
#include "hwsim/trace/vcd.hpp"
#include "host/bench/missing_peers.hpp"
#include "host/bench/workload.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <iostream>
#include <latch>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <spawn.h>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace hwsim::host {

namespace {

namespace fs = std::filesystem;

/// One run of one engine: what it did, what it hashed, how long its clock
/// loop took (elaboration, ROM loading and file opening excluded).
struct Run {
  std::uint64_t clocks = 0;
  std::uint64_t pixels = 0; ///< results delivered (frame-buffer writes, pixels)
  std::uint64_t hash = 0;
  double wall_s = 0;
  double cpu_s = 0;         ///< CPU time of the simulating thread(s)
  std::uint64_t vcd_bytes = 0;
};

double thread_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Times the clock loop: wall clock and this thread's CPU time.
struct Timer {
  std::chrono::steady_clock::time_point w0 = std::chrono::steady_clock::now();
  double c0 = thread_cpu_now();
  void stop(Run& r) const {
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    r.cpu_s = thread_cpu_now() - c0;
  }
};

// ---- hwsim drivers ----------------------------------------------------------
// Each builds its schematic, attaches a VCD of every signal when asked, waits
// at `go` (so parallel instances start together) and times its clock loop,
// the VCD's close (its last flush) included.

/// Where parallel instances wait for each other once built.
struct StartLine {
  std::latch& all;
  bool passed = false;
  void wait() {
    passed = true;
    all.arrive_and_wait();
  }
};

struct Traced {
  std::unique_ptr<VcdWriter> vcd;
  std::string path;
  Traced(Simulator& sim, const std::string& p) : path(p) {
    if (!p.empty()) vcd = std::make_unique<VcdWriter>(sim, p);
  }
  void close(Run& r) {
    if (!vcd) return;
    vcd->close();
    r.vcd_bytes = fs::file_size(path);
  }
};

using Driver = Run (*)(std::uint64_t clocks, const std::string& vcd, StartLine* go, Scheduling scheduling);

schematics::Params with(Scheduling scheduling) {
  schematics::Params p;
  p.scheduling = scheduling;
  return p;
}

Run hwsim_fig3_2(std::uint64_t clocks, const std::string& vcd_path, StartLine* go, Scheduling scheduling) {
  auto inst = schematics::instantiate("fig3_2", with(scheduling));
  auto& b = static_cast<schematics::Fig3_2Bench&>(*inst.top);
  auto& s = b.dev;
  Traced tr(*inst.sim, vcd_path);
  if (go) go->wait();
  peers::SplitMix64 rng(peers::seed);
  peers::Hash h;
  Run r;
  const Timer t;
  bool first = true;
  while (r.clocks < clocks) {
    const peers::Span32 sp = peers::next_span(rng);
    s.dphi.write(sp.dphi);
    s.phi.write(sp.phi);
    s.psi.write(sp.psi);
    s.cos_beta.write(sp.cos_beta);
    s.m1.write(sp.m1);
    s.fbx.clear(sp.m1 + 1);
    s.fbd.clear(sp.m1 + 1);
    b.start().write(1);
    // A later span is written after a rising edge and committed with the
    // falling one; the first must settle before the first edge.
    if (first) inst.sim->settle();
    first = false;
    std::uint64_t k = 0;
    bool done = false;
    while (r.clocks < clocks) {
      b.clock().step();
      ++k;
      ++r.clocks;
      if (k == 1) b.start().write(0);
      if ((done = b.finished())) break;
    }
    const auto& x = s.fbx.words();
    const auto& d = s.fbd.words();
    for (std::size_t i = 0; i < x.size(); ++i) {
      h.mix(x[i]);
      h.mix(d[i]);
    }
    r.pixels += x.size();
    if (done) h.mix(k);
  }
  tr.close(r);
  t.stop(r);
  r.hash = h.h;
  return r;
}

Run hwsim_fig3_6(std::uint64_t clocks, const std::string& vcd_path, StartLine* go, Scheduling scheduling) {
  auto inst = schematics::instantiate("fig3_6", with(scheduling));
  auto& b = static_cast<schematics::Fig3_6Bench&>(*inst.top);
  auto& s = b.dev;
  Traced tr(*inst.sim, vcd_path);
  if (go) go->wait();
  peers::SplitMix64 rng(peers::seed);
  peers::Hash h;
  Run r;
  const Timer t;
  const auto put = [&](const peers::Pixel36& p) {
    s.cos_gamma.write(p.cos_gamma);
    s.n.write(p.n);
    s.ks_r.write(p.ks_r);
    s.ks_g.write(p.ks_g);
    s.ks_b.write(p.ks_b);
  };
  b.start().write(1);
  put(peers::next_pixel(rng));
  inst.sim->settle();
  const Signal& w = s.w_word();
  for (; r.clocks < clocks; ++r.clocks) {
    b.clock().step();
    h.mix(w.read());
    h.mix(s.mul3.p.read());
    h.mix(s.mul4.p.read());
    h.mix(s.mul5.p.read());
    // Pixel k+1's words, committed with the falling edge before edge k+1.
    put(peers::next_pixel(rng));
  }
  r.pixels = r.clocks;
  tr.close(r);
  t.stop(r);
  r.hash = h.h;
  return r;
}

// The whole Fig. 4.10 subsystem (its default method and model), span after
// span as the renderer drives it: one light, end normals up to 60° apart, H
// anywhere, m = 2 … 256. No peer models the subsystem: its rows are hwsim's.
Run hwsim_fig4_10(std::uint64_t clocks, const std::string& vcd_path, StartLine* go, Scheduling scheduling) {
  auto inst = schematics::instantiate("fig4_10", with(scheduling));
  auto& s = static_cast<schematics::Fig4_10Bench&>(*inst.top);
  Traced tr(*inst.sim, vcd_path);
  if (go) go->wait();
  schematics::Rng rng(peers::seed);
  peers::Hash h;
  Run r;
  std::vector<std::uint8_t> px(3 * schematics::Fig4_10Bench::max_m);
  const auto unit = [&] {
    for (;;) {
      const schematics::subsystem::Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.2, 1)};
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (n > 0.3 && n <= 1) return schematics::subsystem::Vec3{v[0] / n, v[1] / n, v[2] / n};
    }
  };
  const Timer t;
  while (r.clocks < clocks) {
    schematics::Fig4_10Bench::SpanInput in;
    in.m = 2 + static_cast<int>(rng.next() % 255);
    in.na = unit();
    do in.nb = unit();
    while (in.na[0] * in.nb[0] + in.na[1] * in.nb[1] + in.na[2] * in.nb[2] < 0.5); // ≤ 60° apart
    in.la = in.lb = unit();
    in.v = {0, 0, 1};
    in.ambient = {0.1, 0.1, 0.1};
    in.kd = {rng.uniform(0, 0.6), rng.uniform(0, 0.6), rng.uniform(0, 0.6)};
    in.ks = {rng.uniform(0, 0.3), rng.uniform(0, 0.3), rng.uniform(0, 0.3)};
    in.n = static_cast<double>(1 + rng.next() % 200);
    const std::uint64_t k = s.run_span(in);
    if (!s.read_pixels(px.data())) throw std::runtime_error("fig4_10: a pixel was not written exactly once");
    for (int i = 0; i < 3 * in.m; ++i) h.mix(px[static_cast<std::size_t>(i)]);
    h.mix(k);
    r.clocks += k;
    r.pixels += static_cast<std::uint64_t>(in.m);
  }
  tr.close(r);
  t.stop(r);
  r.hash = h.h;
  return r;
}

/// A schematic in the bench. To add one: a driver like the two above (and
/// the stimulus in host/bench/workload.hpp), a row here, and its peers in
/// tests/peers/.
struct Case {
  const char* id;
  const char* workload;
  std::uint64_t clocks, quick_clocks; ///< untraced runs; traced ones run a tenth
  Driver hwsim;
  bool peers = true; ///< false: no peer models it (hwsim's rows only)
};

const Case cases[] = {
    {"fig3_2", "cos γ along spans of 2–257 pixels back to back (microcoded: m + 2 … m + 5 clocks a span)", 4'000'000,
     1'000'000, &hwsim_fig3_2},
    {"fig3_6", "specular W and R, G, B, one pixel a clock (RG1–RG5 load every clock)", 4'000'000, 1'000'000,
     &hwsim_fig3_6},
    {"fig4_10", "the whole subsystem, span after span (m = 2 … 256, one light; whole spans, so a run may pass N clocks)",
     400'000, 100'000, &hwsim_fig4_10, false},
};

// ---- peers --------------------------------------------------------------------

struct Spawned {
  int status = -1; ///< exit status, or -1 if it could not run or was killed
  std::string out, err;
  double wall_s = 0, cpu_s = 0; ///< of the whole process
};

/// Runs argv[0] with its standard output and error captured.
Spawned spawn(const std::vector<std::string>& argv) {
  Spawned r;
  int out[2], err[2];
  if (pipe(out) != 0) return r;
  if (pipe(err) != 0) {
    close(out[0]);
    close(out[1]);
    return r;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, err[1], 2);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  posix_spawn_file_actions_addclose(&fa, err[0]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto w0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(out[1]);
  close(err[1]);
  if (rc != 0) {
    close(out[0]);
    close(err[0]);
    r.err = std::strerror(rc);
    return r;
  }
  // The outputs are a line or two: read stdout to its end, then stderr.
  char buf[4096];
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;) r.out.append(buf, static_cast<std::size_t>(n));
  for (ssize_t n; (n = read(err[0], buf, sizeof buf)) > 0;) r.err.append(buf, static_cast<std::size_t>(n));
  close(out[0]);
  close(err[0]);
  int st = 0;
  rusage ru{};
  if (wait4(pid, &st, 0, &ru) == pid && WIFEXITED(st)) r.status = WEXITSTATUS(st);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return r;
}

/// The result line: clocks=N pixels=P hash=H [wall_s=T cpu_s=C].
std::optional<Run> parse_result(const std::string& out) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("clocks=", 0) != 0) continue;
    std::map<std::string, std::string> kv;
    std::istringstream words(line);
    for (std::string w; words >> w;)
      if (auto eq = w.find('='); eq != std::string::npos) kv[w.substr(0, eq)] = w.substr(eq + 1);
    try {
      Run r;
      r.clocks = std::stoull(kv.at("clocks"));
      r.pixels = std::stoull(kv.at("pixels"));
      r.hash = std::stoull(kv.at("hash"), nullptr, 16);
      if (kv.count("wall_s")) r.wall_s = std::stod(kv["wall_s"]);
      if (kv.count("cpu_s")) r.cpu_s = std::stod(kv["cpu_s"]);
      return r;
    } catch (...) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::string first_line(const std::string& s) {
  std::string l = s.substr(0, s.find('\n'));
  return l.empty() ? "no output" : l;
}

/// One row of the table: an engine in one configuration, run `repeats` times.
struct Row {
  std::string engine;
  std::string scheduling; ///< hwsim's: levelised or delta; empty for the peers
  unsigned threads = 1;
  bool trace = false;
  std::uint64_t clocks = 0;
  std::function<Run()> run; ///< throws std::runtime_error with a one-line reason
  std::vector<Run> runs;
  std::string error;        ///< the peer failed; its speed does not count
  std::optional<bool> identical;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

struct Summary {
  double wall_s = 0, cpu_s = 0, clocks_per_s = 0, pixels_per_s = 0;
  std::uint64_t pixels = 0, vcd_bytes = 0;
};

Summary summarise(const Row& r) {
  Summary s;
  if (r.runs.empty()) return s;
  std::vector<double> w, c;
  for (const Run& x : r.runs) {
    w.push_back(x.wall_s);
    c.push_back(x.cpu_s);
  }
  s.wall_s = median(w);
  s.cpu_s = median(c);
  s.pixels = r.runs.front().pixels;
  s.vcd_bytes = r.runs.front().vcd_bytes;
  // One thread: per CPU second (what the other tenants of a shared machine
  // disturb least). Several: throughput, per wall-clock second.
  const double t = r.threads > 1 || s.cpu_s <= 0 ? s.wall_s : s.cpu_s;
  const double total = static_cast<double>(r.clocks) * r.threads;
  s.clocks_per_s = t > 0 ? total / t : 0;
  s.pixels_per_s = t > 0 ? static_cast<double>(s.pixels) * r.threads / t : 0;
  return s;
}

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
  const std::string peers = peers_dir(o);
  const unsigned repeats = o.repeats ? o.repeats : o.quick ? 3 : 5;
  const unsigned threads = o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  if (!o.only.empty() && std::none_of(std::begin(cases), std::end(cases), [&](const Case& c) { return o.only == c.id; }))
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
    if (!mkdtemp(tmpl.data())) throw std::runtime_error(fmt::format("cannot make a temporary directory: {}", std::strerror(errno)));
    trace_dir = tmpl;
    own_dir = true;
  } else if (!fs::is_directory(trace_dir)) {
    throw UsageError(fmt::format("--trace-dir {}: not a directory", trace_dir));
  }
  struct Cleanup {
    std::string dir;
    ~Cleanup() {
      std::error_code ec;
      if (!dir.empty()) fs::remove_all(dir, ec);
    }
  } cleanup{own_dir ? trace_dir : std::string()};
  setenv("SYSC_DISABLE_COPYRIGHT_MESSAGE", "1", 1); // SystemC's banner on stdout

  nlohmann::json jrows = nlohmann::json::array();
  std::vector<std::string> missing;
  std::string text = fmt::format("hwsim bench — {}; median of {} run{}\n", machine(), repeats, repeats == 1 ? "" : "s");

  for (const Case& c : cases) {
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
    const auto hwsim_row = [&](unsigned t, bool trace, std::uint64_t clocks,
                               Scheduling sched = Scheduling::levelised) {
      Row r{"hwsim", sched == Scheduling::delta ? "delta" : sched == Scheduling::compiled ? "compiled" : "levelised",
            t, trace, clocks, {}, {}, {}, {}};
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
    if (wanted("handwritten")) peer_row("handwritten", "peer_" + id + "_handwritten", false, n);
    if (wanted("verilator")) peer_row("verilator", "peer_" + id + "_verilator", false, n);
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

    // hwsim's speed in each tracing mode, one thread: the ratios' numerator.
    std::map<bool, Summary> base;
    std::map<bool, Summary> compiled;
    for (const Row& r : rows) {
      if (r.engine == "hwsim" && r.scheduling == "levelised" && r.threads == 1) base[r.trace] = summarise(r);
      if (r.scheduling == "compiled" && r.identical.value_or(false)) compiled[r.trace] = summarise(r);
    }

    text += fmt::format("\n{} — {}\n", id, c.workload);
    text += fmt::format("{:<14} {:>7}  {:<5} {:>11} {:>9} {:>9} {:>11} {:>11} {:>9} {:>9}  {}\n", "engine", "threads",
                        "trace", "clocks", "wall_s", "cpu_s", "clocks/s", "pixels/s", "ratio", "compiled", "bit-identical");
    for (const Row& r : rows) {
      const Summary s = summarise(r);
      nlohmann::json j{{"schematic", id}, {"engine", r.engine}, {"threads", r.threads},
                       {"trace", r.trace ? "all" : "off"}, {"clocks", r.clocks}, {"wall_s", s.wall_s},
                       {"cpu_s", s.cpu_s}, {"clocks_per_s", s.clocks_per_s}, {"pixels", s.pixels},
                       {"pixels_per_s", s.pixels_per_s}, {"bit_identical", r.identical.value_or(false)},
                       {"repeats", r.runs.size()}};
      if (!r.runs.empty()) j["hash"] = fmt::format("{:016x}", r.runs.front().hash);
      if (!r.scheduling.empty()) j["scheduling"] = r.scheduling;
      const bool delta = r.scheduling == "delta", comp = r.scheduling == "compiled";
      std::string ratio = "-", cratio = "-";
      if (!r.error.empty()) {
        j["error"] = r.error;
      } else if (r.engine == "hwsim" && !delta) {
        if (r.threads > 1 && base[false].clocks_per_s > 0) {
          const double scale = s.clocks_per_s / base[false].clocks_per_s;
          ratio = fmt::format("{:.2f}×", scale);
          j["scaling"] = scale;
        }
        if (comp && base[r.trace].clocks_per_s > 0 && r.identical.value_or(false)) {
          const double x = s.clocks_per_s / base[r.trace].clocks_per_s;
          cratio = fmt::format("{:.2f}×", x);
          j["speedup"] = x; // over the levelised schedule
        }
      } else if (s.clocks_per_s > 0 && r.identical.value_or(false)) {
        const double x = base[r.trace].clocks_per_s / s.clocks_per_s;
        ratio = fmt::format("{:.2f}", x);
        j["hwsim_ratio"] = x;
        if (compiled[r.trace].clocks_per_s > 0) {
          const double y = compiled[r.trace].clocks_per_s / s.clocks_per_s;
          cratio = fmt::format("{:.2f}", y);
          j["hwsim_compiled_ratio"] = y;
        }
      }
      if (r.trace) j["vcd_bytes"] = s.vcd_bytes;
      jrows.push_back(j);
      const std::string ident = !r.error.empty() ? "FAILED: " + r.error : r.identical.value_or(false) ? "yes" : "NO";
      text += fmt::format("{:<14} {:>7}  {:<5} {:>11} {:>9.3f} {:>9.3f} {:>11.3e} {:>11.3e} {:>9} {:>9}  {}\n",
                          delta ? "hwsim/delta" : comp ? "hwsim/compiled" : r.engine, r.threads,
                          r.trace ? "all" : "off", r.clocks, s.wall_s, s.cpu_s, s.clocks_per_s, s.pixels_per_s, ratio,
                          cratio, ident);
    }
  }

  text += "\nclocks/s: per CPU second of the simulating thread for one thread, per wall-clock second (all threads\n"
          "together) for several. ratio: hwsim's clocks/s (one thread, the same tracing) ÷ the engine's — above 1\n"
          "hwsim is faster; for hwsim on several threads, its scaling over one. trace all: every signal into a VCD.\n"
          "hwsim: the levelised schedule; hwsim/delta: the same netlist with every process in delta cycles;\n"
          "hwsim/compiled: the levelised schedule built into C++ by the system's compiler (--scheduling compiled).\n"
          "compiled: the same ratio for hwsim/compiled; on its own row, its speed-up over hwsim.\n";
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
    for (const auto& es : steps) { // (no structured binding: clang 14 cannot capture one)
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
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << text;
  }
  return 0;
}

} // namespace hwsim::host
