// The synthesis driver: the top's ports from a first Yosys run, the wrapper
// written around it, Yosys's synthesis, and on an iCE40 target nextpnr's
// placement, routing and timing, all in a fresh directory under $TMPDIR.
#include "host/hardware/synth.hpp"

#include "host/hardware/synth_parse.hpp"
#include "host/hardware/tool_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace hwsim::hardware {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::vector<Target>& targets() {
  // DS1040 (iCE40 LP/HX) and FPGA-DS-02008 (iCE40 UltraPlus); the pins are
  // what nextpnr places on these packages (206 on the CT256, 39 on the SG48).
  static const std::vector<Target> t{
      {"generic", "", "", "", 0, 0, 0, 0, 0},
      {"ice40-hx8k", "iCE40HX8K", "ct256", "--hx8k", 7680, 32, 0, 206, 275},
      {"ice40-up5k", "iCE40UP5K", "sg48", "--up5k", 5280, 30, 8, 39, 275},
  };
  return t;
}

const Target* find_target(const std::string& name) {
  for (const Target& t : targets())
    if (t.name == name) return &t;
  return nullptr;
}

std::string SynthReport::fit_reason() const {
  if (fits) return "fits";
  std::string s;
  for (const Misfit& m : misfits)
    s += fmt::format("{}{}: {} needed, {} available", s.empty() ? "" : "; ", m.resource, m.needed, m.available);
  return s;
}

namespace {

// The work directory: removed when the run succeeds (unless kept) or fails
// on its input; kept with its logs when a tool fails.
class WorkDir {
public:
  explicit WorkDir(bool keep) : path_(make_temp_dir("hwsim-synth-")), keep_(keep) {}
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  ~WorkDir() {
    if (!keep_) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  void keep() { keep_ = true; }
  void discard_unless(bool keep) { keep_ = keep; }
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
  bool keep_;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) throw SynthToolError("cannot write " + p.string());
}

// Yosys's read_verilog takes a quoted file name; tee, dump and synth_ice40
// take their output's name as it is, so the work directory's path must have
// no blank in it.
std::string quoted(const fs::path& p) { return "\"" + p.string() + "\""; }
std::string bare(const fs::path& p) {
  if (p.string().find_first_of(" \t\n\"") != std::string::npos)
    throw SynthToolError("the temporary directory " + p.parent_path().string() +
                         " has a blank in its path, which Yosys's output options cannot take: set TMPDIR");
  return p.string();
}

class Driver {
public:
  Driver(const SynthRequest& r, const Target& t, WorkDir& dir)
      : r_(r), t_(t), dir_(dir.path()), work_(dir),
        deadline_(Clock::now() + std::chrono::milliseconds(static_cast<long>(std::min(r.timeout_s, 1e9) * 1000))) {
    std::error_code ec;
    cwd_ = r.readmem_dir.empty() ? fs::current_path() : fs::absolute(r.readmem_dir, ec);
    for (const std::string& f : r.files) files_ += " " + quoted(fs::absolute(f));
  }

  SynthReport run() {
    SynthReport rep;
    rep.top = r_.top;
    rep.target = t_;
    rep.freq_mhz = r_.freq_mhz;
    rep.seed = r_.seed;
    rep.yosys_version = detail::version_of(tool_version("yosys", "-V", dir_));
    if (!t_.device.empty()) rep.nextpnr_version = detail::version_of(tool_version("nextpnr-ice40", "--version", dir_));

    const std::vector<Port> ports = top_ports();
    rep.clock = clock_of(ports);
    rep.input_bits = data_bits(ports, rep.clock, Port::Dir::in);
    rep.output_bits = data_bits(ports, rep.clock, Port::Dir::out);
    rep.io_needed = rep.input_bits + rep.output_bits + 1;
    if (!t_.device.empty() && rep.io_needed > t_.pins) {
      rep.misfits.push_back({"I/O pins", rep.io_needed, t_.pins});
      rep.pads = Pads::serial;
    }
    const Wrapper w = make_wrapper(r_.top, ports, rep.clock, rep.pads);
    rep.wrapper_pins = w.pins;
    write(dir_ / "hwsim_synth_top.v", w.verilog);

    synthesise();
    const bool generic = t_.device.empty();
    const detail::CellStats cs =
        detail::read_cell_stats(dir_ / "cells.json", generic ? dir_ / "area.json" : fs::path());
    rep.design = cs.design;
    rep.wrapper = cs.wrapper;
    rep.total = cs.total;
    rep.transistors_exact = cs.transistors_exact;
    if (!generic) place(rep, w);
    rep.fits = rep.misfits.empty();
    if (r_.keep) rep.work_dir = dir_.string();
    return rep;
  }

private:
  void yosys(const std::string& stage, const std::string& script) {
    write(dir_ / (stage + ".ys"), script);
    run("yosys", {"yosys", "-s", (dir_ / (stage + ".ys")).string()}, cwd_, dir_ / (stage + ".log"));
  }

  void run(const std::string& tool, const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& log) {
    const ToolRun tr = run_tool(argv, cwd, log, deadline_);
    if (tr.status == 0) return;
    work_.keep();
    if (tr.timed_out)
      throw SynthToolError(
          fmt::format("{} ran past the time limit ({:g} s); its log: {}", tool, r_.timeout_s, log.string()));
    throw SynthToolError(fmt::format("{} failed: {} (log: {})", tool, first_error_line(log), log.string()));
  }

  // The top's ports, from Yosys's elaboration of it (parameters at their
  // defaults); reading with -defer elaborates only the modules the top uses.
  std::vector<Port> top_ports() {
    const fs::path modules = dir_ / "modules.txt", il = dir_ / "top.il";
    const std::string script = fmt::format("read_verilog -defer{}\ntee -q -o {} ls\nhierarchy -top {}\ndump -o {} {}\n",
                                           files_, bare(modules), r_.top, bare(il), r_.top);
    try {
      yosys("ports", script);
    } catch (const SynthToolError&) {
      // A top that is not among the modules read is the caller's mistake.
      const std::string listed = slurp(modules);
      std::istringstream in(listed);
      std::vector<std::string> names;
      std::string line, word;
      std::getline(in, line); // "N modules:"
      while (in >> word) names.push_back(word.rfind("$abstract\\", 0) == 0 ? word.substr(10) : word);
      if (!listed.empty() && std::find(names.begin(), names.end(), r_.top) == names.end()) {
        std::string all;
        for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
        throw SynthInputError(fmt::format("no module {} in the files (they define: {})", r_.top, all));
      }
      throw;
    }
    const std::vector<Port> ports = rtlil_ports(slurp(il));
    long outputs = 0;
    for (const Port& p : ports) {
      if (p.dir == Port::Dir::inout)
        throw SynthInputError(
            fmt::format("{}.{} is an inout: the wrapper registers inputs and outputs only", r_.top, p.name));
      if (p.name.rfind("hwsim_", 0) == 0)
        throw SynthInputError(fmt::format("{}.{}: names beginning hwsim_ are the wrapper's", r_.top, p.name));
      if (p.dir == Port::Dir::out) outputs += p.width;
    }
    if (outputs == 0) throw SynthInputError(fmt::format("{} has no outputs: synthesis would leave nothing", r_.top));
    return ports;
  }

  std::string clock_of(const std::vector<Port>& ports) const {
    const std::string want = r_.clock.empty() ? "clk" : r_.clock;
    for (const Port& p : ports)
      if (p.name == want) {
        if (p.dir != Port::Dir::in || p.width != 1)
          throw SynthInputError(fmt::format("--clock {}: {}.{} is not a one-bit input", want, r_.top, want));
        return want;
      }
    if (!r_.clock.empty()) throw SynthInputError(fmt::format("--clock {}: {} has no such port", want, r_.top));
    return "";
  }

  void synthesise() {
    const std::string read = fmt::format("read_verilog -defer{} {}\n", files_, quoted(dir_ / "hwsim_synth_top.v"));
    const std::string cells = bare(dir_ / "cells.json");
    if (t_.device.empty()) {
      // The area: every flip-flop legalised to a plain D flip-flop (enables
      // and resets become the gates they cost), so Yosys's CMOS estimate
      // has a count for every cell but latches and asynchronous resets.
      yosys("synth", read + fmt::format("synth -flatten -top {}\ntee -o {} stat -json\n"
                                        "dfflegalize -cell $_DFF_P_ 01 -cell $_DFF_N_ 01 -cell $_DFFSR_PPP_ 01 "
                                        "-cell $_DLATCH_P_ 01 -cell $_DLATCH_N_ 01\n"
                                        "tee -o {} stat -json -tech cmos\n",
                                        Wrapper::module, cells, bare(dir_ / "area.json")));
    } else {
      yosys("synth", read + fmt::format("synth_ice40 -top {}{} -json {}\ntee -o {} stat -json\n", Wrapper::module,
                                        t_.dsps > 0 ? " -dsp" : "", bare(dir_ / "netlist.json"), cells));
    }
  }

  void place(SynthReport& rep, const Wrapper& w) {
    // What cannot fit is known before placement: each LUT, flip-flop and
    // carry takes a logic cell of its own kind's slot.
    const Cells& c = rep.total;
    const long lc_least = std::max({c.luts, c.flip_flops, c.carries});
    if (lc_least > t_.logic_cells) rep.misfits.push_back({"logic cells", lc_least, t_.logic_cells});
    if (c.dsps > t_.dsps) rep.misfits.push_back({"DSPs", c.dsps, t_.dsps});
    if (c.ram_blocks > t_.ram_blocks) rep.misfits.push_back({"RAM blocks", c.ram_blocks, t_.ram_blocks});
    const bool cells_fit =
        std::none_of(rep.misfits.begin(), rep.misfits.end(), [](const Misfit& m) { return m.resource != "I/O pins"; });
    if (!cells_fit) {
      rep.fmax_note = "not placed: the logic does not fit the device; the cells are Yosys's";
      return;
    }
    const fs::path log = dir_ / "nextpnr.log", report = dir_ / "report.json";
    const ToolRun tr =
        run_tool({"nextpnr-ice40", t_.nextpnr_chip, "--package", t_.package, "--json", (dir_ / "netlist.json").string(),
                  "--pcf-allow-unconstrained", "--freq", fmt::format("{:g}", r_.freq_mhz), "--seed",
                  std::to_string(r_.seed), "--timing-allow-fail", "--report", report.string()},
                 dir_, log, deadline_);
    if (tr.status != 0) {
      const std::vector<Misfit> over = tr.timed_out ? std::vector<Misfit>{} : detail::read_overuse(log);
      if (over.empty()) {
        work_.keep();
        if (tr.timed_out)
          throw SynthToolError(
              fmt::format("nextpnr-ice40 ran past the time limit ({:g} s); its log: {}", r_.timeout_s, log.string()));
        throw SynthToolError(fmt::format("nextpnr-ice40 failed: {} (log: {})", first_error_line(log), log.string()));
      }
      rep.misfits.insert(rep.misfits.end(), over.begin(), over.end());
      rep.fmax_note = "not placed: the logic does not fit the device; the cells are Yosys's";
      return;
    }
    const detail::PlaceStats ps = detail::read_place_report(report, w.clock);
    rep.placed = true;
    rep.fmax_mhz = ps.fmax_mhz;
    rep.logic_cells_used = ps.logic_cells;
    rep.io_used = ps.io;
    if (!ps.fmax_mhz) rep.fmax_note = "no register-to-register path on the clock";
    else if (c.dsps > 0)
      rep.fmax_note = fmt::format("nextpnr-ice40 times every SB_MAC16 port as a register (a 0.1 ns set-up, its "
                                  "clock-to-out), so the multiply inside the {} DSP{} is not in this Fmax",
                                  c.dsps, c.dsps > 1 ? "s" : "");
    if (rep.pads == Pads::serial && ps.fmax_mhz)
      rep.fmax_note += std::string(rep.fmax_note.empty() ? "" : "; ") +
                       "the pads are a shift chain, so the clock is the design's own, its inputs and outputs "
                       "registered on chip";
  }

  const SynthRequest& r_;
  const Target& t_;
  fs::path dir_, cwd_;
  WorkDir& work_;
  Clock::time_point deadline_;
  std::string files_;
};

void check_request(const SynthRequest& r) {
  if (r.files.empty()) throw SynthInputError("no Verilog files given");
  for (const std::string& f : r.files) {
    if (f.find('"') != std::string::npos) throw SynthInputError(f + ": a file name with a quote in it");
    std::error_code ec;
    if (!fs::exists(f, ec)) throw SynthInputError(f + ": no such file");
    if (fs::is_directory(f, ec)) throw SynthInputError(f + ": a directory, not a Verilog file");
  }
  if (r.top.empty()) throw SynthInputError("no top module given");
  if (r.top.find_first_of(" \t\n\"") != std::string::npos)
    throw SynthInputError("--top '" + r.top + "': not a module name");
  if (!r.readmem_dir.empty() && !fs::is_directory(r.readmem_dir))
    throw SynthInputError(r.readmem_dir + ": no such directory");
  if (!(r.freq_mhz > 0)) throw SynthInputError(fmt::format("--freq {:g}: not a positive frequency", r.freq_mhz));
  if (!(r.timeout_s > 0)) throw SynthInputError(fmt::format("--timeout {:g}: not a positive time", r.timeout_s));
}

} // namespace

SynthReport hwsim_synth(const SynthRequest& r) {
  const Target* t = find_target(r.target);
  if (t == nullptr) {
    std::string names;
    for (const Target& x : targets()) names += (names.empty() ? "" : ", ") + x.name;
    throw SynthInputError(fmt::format("unknown target '{}' (targets: {})", r.target, names));
  }
  check_request(r);
  for (const char* tool : {"yosys", "nextpnr-ice40"}) {
    if (std::string(tool) == "nextpnr-ice40" && t->device.empty()) continue;
    if (!on_path(tool))
      throw SynthToolError(
          fmt::format("{} is not installed (the Debian package {}; scripts/setup.sh synth installs it)", tool, tool));
  }
  WorkDir dir(r.keep);
  try {
    return Driver(r, *t, dir).run();
  } catch (const SynthInputError&) {
    dir.discard_unless(r.keep); // nothing of a bad input is left behind
    throw;
  }
}

} // namespace hwsim::hardware
