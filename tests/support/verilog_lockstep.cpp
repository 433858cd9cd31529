// The lock-step harness: hwsim's words to files, a generated testbench per
// case, one Icarus run for them all, and its verdict parsed per case.
#include "tests/support/verilog_lockstep.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hwsim::testing {

namespace {

// A wide word built from parts, the first part in the low bits.
class Bits {
public:
  void push(std::uint64_t bits, int width) {
    for (int i = 0; i < width; ++i, ++n_) {
      if (n_ % 64 == 0) limbs_.push_back(0);
      if ((bits >> i) & 1) limbs_.back() |= std::uint64_t{1} << (n_ % 64);
    }
  }
  std::string hex() const {
    std::string s;
    for (int d = (n_ + 3) / 4 - 1; d >= 0; --d) {
      unsigned v = 0;
      for (int b = 3; b >= 0; --b) {
        const int i = d * 4 + b;
        v = v * 2 + (i < n_ && ((limbs_[i / 64] >> (i % 64)) & 1) ? 1 : 0);
      }
      s += "0123456789abcdef"[v];
    }
    return s;
  }

private:
  std::vector<std::uint64_t> limbs_;
  int n_ = 0;
};

void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

} // namespace

std::uint64_t corner_word(Rng& r, const Format& f) {
  const std::uint64_t mask = f.mask();
  const std::uint64_t any = r() & mask;
  const int w = f.width;
  switch (r() % 8) {
  case 0: { // the format's corners
    const std::uint64_t top = std::uint64_t{1} << (w - 1);
    const std::array<std::uint64_t, 6> c{0, 1, mask, top, top - 1, top + 1};
    return c[r() % c.size()] & mask;
  }
  case 1: { // ± a power of two
    const std::uint64_t p = std::uint64_t{1} << (r() % w);
    return (r() & 1 ? p : ~p + 1) & mask;
  }
  case 2: { // a small magnitude, either sign
    const std::uint64_t m = r() % 9;
    return (r() & 1 ? m : ~m + 1) & mask;
  }
  case 3: { // low bits cleared: exact ties when a block drops them
    const int k = static_cast<int>(r() % w);
    return any & ~((std::uint64_t{1} << k) - 1) & mask;
  }
  case 4: { // a modest magnitude: a product or sum that need not saturate
    const int k = 1 + static_cast<int>(r() % w);
    const std::uint64_t m = r() & (k >= 64 ? ~0ull : (std::uint64_t{1} << k) - 1);
    return (r() & 1 ? m >> 1 : ~(m >> 1)) & mask;
  }
  default: return any;
  }
}

LockStepCase::LockStepCase(Simulator& sim, std::string label, std::string module)
    : Module(sim, "top"), label_(std::move(label)), module_(std::move(module)) {}

LockStepCase::Port& LockStepCase::port(std::vector<Port>& ports, const std::string& name) {
  for (auto& p : ports)
    if (p.name == name) return p;
  ports.push_back({name, {}, 0});
  return ports.back();
}

Signal& LockStepCase::input(const std::string& name, Format f, Draw draw) {
  Port& p = port(in_, name);
  const std::string signal = p.parts.empty() ? name : fmt::format("{}_{}", name, p.parts.size());
  inputs_.push_back(std::make_unique<Signal>(*this, signal, f));
  Signal& s = *inputs_.back();
  s.set_external();
  p.parts.push_back(&s);
  p.width += f.width;
  stimuli_.push_back({&s, std::move(draw)});
  return s;
}

void LockStepCase::output(const std::string& name, const Signal& s) {
  Port& p = port(out_, name);
  p.parts.push_back(&s);
  p.width += s.format().width;
}

std::string verilog_hex(const std::vector<i128>& words, int width) {
  Bits b;
  for (i128 w : words) {
    const auto u = static_cast<u128>(w);
    b.push(static_cast<std::uint64_t>(u), width < 64 ? width : 64);
    if (width > 64) b.push(static_cast<std::uint64_t>(u >> 64), width - 64);
  }
  return fmt::format("{}'h{}", static_cast<long>(words.size()) * width, b.hex());
}

std::filesystem::path verilog_dir() { return std::filesystem::path(HWSIM_SOURCE_DIR) / "blocks/primitives/verilog"; }

int run_in(const std::filesystem::path& dir, const std::string& command, std::string& output) {
  const auto log = dir / "command.log";
  const std::string cmd = fmt::format("cd '{}' && ( {} ) > '{}' 2>&1", dir.string(), command, log.string());
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  output = s.str();
  return rc;
}

bool have_tool(const std::string& tool) {
  return std::system(fmt::format("command -v '{}' > /dev/null 2>&1", tool).c_str()) == 0;
}

LockStep::LockStep(const std::string& name)
    : dir_(std::filesystem::path(HWSIM_TEST_OUT) / "verilog_primitives" / name) {
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

LockStepCase& LockStep::add(const std::string& label, const std::string& module) {
  for (auto& e : cases_)
    if (e.bench->label() == label) throw std::invalid_argument("two lock-step cases labelled " + label);
  Entry e;
  e.sim = std::make_unique<Simulator>();
  e.bench = std::make_unique<LockStepCase>(*e.sim, label, module);
  cases_.push_back(std::move(e));
  return *cases_.back().bench;
}

// The testbench of case k: the module with the case's parameters, the
// vectors applied while clk is low, every output compared one step later
// (before the edge) and one step after the rising edge.
std::string LockStep::testbench(std::size_t k, const Entry& e, long vectors) const {
  const LockStepCase& c = *e.bench;
  int in_w = 0, out_w = 0;
  for (auto& p : c.in_) in_w += p.width;
  if (in_w == 0) in_w = 1; // a module with no inputs (a constant): one idle bit
  for (auto& p : c.out_) out_w += p.width;
  std::string t;
  t += fmt::format("// {}\nmodule tb_{};\n", c.label_, k);
  t += "  reg clk = 1'b0;\n";
  t += fmt::format("  reg [{}:0] vin [0:{}];\n  reg [{}:0] vout [0:{}];\n", in_w - 1, vectors - 1, 2 * out_w - 1,
                   vectors - 1);
  t += fmt::format("  reg [{}:0] cur;\n  reg [{}:0] want;\n", in_w - 1, 2 * out_w - 1);
  for (auto& p : c.out_) t += fmt::format("  wire [{}:0] o_{};\n", p.width - 1, p.name);
  std::string params;
  for (auto& [n, v] : c.params_) params += fmt::format("{}.{}({})", params.empty() ? "" : ", ", n, v);
  t += fmt::format("  {} #({}) DUT (", c.module_, params);
  std::string conns = c.clocked_ ? ".clk(clk)" : "";
  int off = 0;
  for (auto& p : c.in_) {
    conns += fmt::format("{}.{}(cur[{}:{}])", conns.empty() ? "" : ", ", p.name, off + p.width - 1, off);
    off += p.width;
  }
  for (auto& p : c.out_) conns += fmt::format("{}.{}(o_{})", conns.empty() ? "" : ", ", p.name, p.name);
  t += conns + ");\n";
  t += "  integer k, bad;\n";
  t += "  task check;\n    input integer v;\n    input integer phase;\n    begin\n";
  off = 0;
  for (int phase = 0; phase < 2; ++phase) {
    for (auto& p : c.out_) {
      t += fmt::format("      if (phase == {} && o_{} !== want[{}:{}]) begin\n", phase, p.name, off + p.width - 1, off);
      t += "        if (bad == 0)\n";
      t += fmt::format("          $display(\"CASE {} MISMATCH vector %0d {} port {}: hwsim %h verilog %h\", v, "
                       "want[{}:{}], o_{});\n",
                       k, phase == 0 ? "before the edge" : "after the edge", p.name, off + p.width - 1, off, p.name);
      t += "        bad = bad + 1;\n      end\n";
      off += p.width;
    }
  }
  t += "    end\n  endtask\n";
  t += "  initial begin\n";
  t += fmt::format("    $readmemh(\"case{}.in\", vin);\n    $readmemh(\"case{}.out\", vout);\n", k, k);
  t += "    bad = 0;\n";
  t += fmt::format("    for (k = 0; k < {}; k = k + 1) begin\n", vectors);
  t += "      cur = vin[k];\n      want = vout[k];\n";
  t += "      #1 check(k, 0);\n      clk = 1'b1;\n      #1 check(k, 1);\n      clk = 1'b0;\n      #1;\n    end\n";
  t += fmt::format("    if (bad == 0) $display(\"CASE {} PASS {} {}\");\n", k, vectors, 2 * vectors * c.out_.size());
  t += fmt::format("    else $display(\"CASE {} FAIL %0d {} {}\", bad);\n", k, vectors, 2 * vectors * c.out_.size());
  t += "  end\nendmodule\n\n";
  return t;
}

// One module instantiating every case, each port a port of its own, so that
// Verilator's lint sees each parameterisation with every pin connected.
std::string LockStep::lint_wrapper() const {
  std::string ports = "input clk", body;
  for (std::size_t k = 0; k < cases_.size(); ++k) {
    const LockStepCase& c = *cases_[k].bench;
    std::string params, conns = c.clocked_ ? ".clk(clk)" : "";
    for (auto& [n, v] : c.params_) params += fmt::format("{}.{}({})", params.empty() ? "" : ", ", n, v);
    for (auto& p : c.in_) {
      ports += fmt::format(",\n    input [{}:0] c{}_{}", p.width - 1, k, p.name);
      conns += fmt::format("{}.{}(c{}_{})", conns.empty() ? "" : ", ", p.name, k, p.name);
    }
    for (auto& p : c.out_) {
      ports += fmt::format(",\n    output [{}:0] c{}_{}", p.width - 1, k, p.name);
      conns += fmt::format("{}.{}(c{}_{})", conns.empty() ? "" : ", ", p.name, k, p.name);
    }
    body += fmt::format("  {} #({}) C{} ({});\n", c.module_, params, k, conns);
  }
  bool any_clock = false;
  for (auto& e : cases_) any_clock = any_clock || e.bench->clocked_;
  if (!any_clock) body += "  wire unused_clk = clk; // no case here is clocked\n";
  return "module lint_top (\n    " + ports + ");\n" + body + "endmodule\n";
}

// Runs case k for `vectors` clocks and writes its inputs and outputs as
// $readmemh images, one line a clock.
void LockStep::record(std::size_t k, long vectors, std::uint64_t seed) {
  Entry& e = cases_[k];
  LockStepCase& c = *e.bench;
  e.sim->elaborate();
  Rng rng(seed + k);
  std::string in_text = "// inputs, port 0 in the low bits:";
  std::string out_text = "// outputs before the edge, then after, port 0 in the low bits:";
  for (auto& p : c.in_) in_text += fmt::format(" {}[{}]", p.name, p.width);
  for (auto& p : c.out_) out_text += fmt::format(" {}[{}]", p.name, p.width);
  in_text += "\n";
  out_text += "\n";
  for (long v = 0; v < vectors; ++v) {
    Bits in;
    if (c.in_.empty()) in.push(0, 1);
    for (auto& s : c.stimuli_) {
      const Format& f = s.signal->format();
      const std::uint64_t w = (s.draw.fn ? s.draw.fn(rng, f) : corner_word(rng, f)) & f.mask();
      s.signal->write(w);
    }
    e.sim->settle();
    for (auto& p : c.in_)
      for (const Signal* s : p.parts) in.push(s->read(), s->format().width);
    Bits out;
    for (auto& p : c.out_)
      for (const Signal* s : p.parts) out.push(s->read(), s->format().width);
    c.gen.step();
    for (auto& p : c.out_)
      for (const Signal* s : p.parts) out.push(s->read(), s->format().width);
    in_text += in.hex() + "\n";
    out_text += out.hex() + "\n";
  }
  write_file(dir_ / fmt::format("case{}.in", k), in_text);
  write_file(dir_ / fmt::format("case{}.out", k), out_text);
  for (auto& [name, text] : c.files_) write_file(dir_ / name, text);
}

LockStepReport LockStep::run(long vectors, std::uint64_t seed, const std::vector<std::string>& sources) {
  LockStepReport report;
  std::string tb;
  for (std::size_t k = 0; k < cases_.size(); ++k) {
    record(k, vectors, seed);
    tb += testbench(k, cases_[k], vectors);
  }
  write_file(dir_ / "tb.v", tb);
  if (!have_tool("iverilog") || !have_tool("vvp")) {
    report.error = "iverilog is not installed: install it (apt-get install iverilog; scripts/setup.sh test does)";
    return report;
  }
  std::string files;
  for (auto& s : sources) files += " '" + (verilog_dir() / s).string() + "'";
  std::string out;
  if (run_in(dir_, "iverilog -g2005 -Wall -o tb.vvp tb.v" + files, out) != 0 || !out.empty()) {
    report.error = "iverilog failed or warned:\n" + out;
    report.log = out;
    return report;
  }
  report.log = out;
  if (run_in(dir_, "vvp -n tb.vvp", out) != 0) {
    report.error = "vvp failed:\n" + out;
    report.log += out;
    return report;
  }
  report.log += out;
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream l(line);
    std::string tag, verdict;
    std::size_t k = 0;
    if (!(l >> tag >> k >> verdict) || tag != "CASE" || k >= cases_.size()) continue;
    CaseResult& r = report.cases[cases_[k].bench->label()];
    if (verdict == "MISMATCH") r.first = line.substr(line.find("vector"));
    else if (verdict == "PASS") {
      r.pass = true;
      l >> r.vectors >> r.words;
    } else if (verdict == "FAIL") l >> r.mismatches >> r.vectors >> r.words;
  }
  for (auto& e : cases_)
    if (!report.cases.count(e.bench->label())) report.error += "no verdict for " + e.bench->label() + "\n";
  if (!have_tool("verilator")) {
    report.lint_error =
        "verilator is not installed: install it (apt-get install verilator; scripts/setup.sh test does)";
    return report;
  }
  write_file(dir_ / "lint_top.v", lint_wrapper());
  std::string lint;
  const int rc = run_in(dir_, "verilator --lint-only -Wall --top-module lint_top lint_top.v" + files, lint);
  report.lint = rc != 0 && lint.empty() ? "verilator failed" : lint;
  return report;
}

} // namespace hwsim::testing
