// Co-simulation under Icarus Verilog (cosim.hpp). Icarus has no model to
// drive from C++ a clock at a time, so hwsim runs the whole stretch first,
// keeping every clock's input words and every probe's word; a testbench
// reads the inputs with $readmemh, applies them around each rising edge as
// the Verilator harness does, and writes each probe's word by hierarchical
// name after each clock, which are then compared in the same order.
#include "host/hardware/cosim.hpp"

#include "host/hardware/cosim_drive.hpp"
#include "host/hardware/synth.hpp"
#include "host/hardware/tool_run.hpp"

#include <cctype>
#include <fmt/format.h>
#include <fstream>
#include <optional>
#include <sstream>

namespace hwsim::hardware {

namespace fs = std::filesystem;

namespace {

std::string range(int w) { return w == 1 ? "" : fmt::format("[{}:0] ", w - 1); }

/// A probe's variable as seen from the testbench: its scope below the
/// instance `dut`. Written whole; the probe's bits are taken here, as the
/// Verilator harness takes them (a 1-bit field of a control word cannot be
/// part-selected from a scalar, nor told from one by its width alone).
std::string reference(const verilog::Design& d, const verilog::Probe& p) {
  return "dut" + p.scope.substr(d.top.size()) + "." + p.var;
}

/// Bits lsb … lsb+width−1 of a word Icarus wrote in hex (most significant
/// digit first); nullopt if one of them is x or z.
std::optional<std::uint64_t> bits(const std::string& hex, int lsb, int width) {
  std::uint64_t w = 0;
  for (int b = 0; b < width; ++b) {
    const int i = lsb + b;
    const std::size_t at = static_cast<std::size_t>(i / 4);
    if (at >= hex.size()) break; // past the top digit: a 0 bit
    const char ch = hex[hex.size() - 1 - at];
    if (!std::isxdigit(static_cast<unsigned char>(ch))) return std::nullopt;
    const int digit = std::isdigit(static_cast<unsigned char>(ch)) ? ch - '0' : std::tolower(ch) - 'a' + 10;
    w |= static_cast<std::uint64_t>((digit >> (i % 4)) & 1) << b;
  }
  return w;
}

} // namespace

std::string icarus_testbench(const verilog::Design& d, std::uint64_t clocks) {
  std::string regs, conns, loads, probes;
  std::string clock;
  std::size_t ni = 0;
  for (const auto& in : d.inputs) {
    if (in.clock) {
      clock = in.name;
      conns += fmt::format("      .{0}(clk),\n", in.name);
      continue;
    }
    regs += fmt::format("  reg {}i_{} = 0;\n", range(in.width), in.name);
    conns += fmt::format("      .{0}(i_{0}),\n", in.name);
    loads += fmt::format("      i_{} = stim[k + {}];\n", in.name, ni);
    ++ni;
  }
  if (!conns.empty()) conns.resize(conns.size() - 2);
  // A $fwrite a few probes at a time: a line a clock, every probe in order.
  for (std::size_t i = 0; i < d.probes.size(); i += 16) {
    std::string fmt_s, args;
    for (std::size_t j = i; j < std::min(d.probes.size(), i + 16); ++j) {
      fmt_s += "%h ";
      args += ", " + reference(d, d.probes[j]);
    }
    probes += fmt::format("      $fwrite(fd, \"{}\"{});\n", fmt_s, args);
  }
  const std::uint64_t words = 2 * ni * clocks;
  const std::string edge = clock.empty() ? "      #1;\n" : "      #1 clk = 1'b1;\n      #1;\n";
  const std::string fall = clock.empty() ? "" : "      clk = 1'b0;\n";
  return fmt::format(R"(// Written by hwsim cosim: drives {top} with the words hwsim drove, clock by
// clock (stimulus.hex: the inputs before the edge, then after it), and
// writes every probe's word after each clock to probes.txt, a line a clock.
`timescale 1ns / 1ns
module cosim_tb;
  reg clk = 1'b0;
{regs}  {top} dut (
{conns});
  reg [63:0] stim [0:{last}];
  integer fd;
  integer c;
  integer k;
  initial begin
    if ({words} > 0) $readmemh("stimulus.hex", stim);
    fd = $fopen("probes.txt", "w");
    k = 0;
    for (c = 0; c < {clocks}; c = c + 1) begin
{loads}      k = k + {ni};
{edge}{loads}      k = k + {ni};
      #1;
{probes}      $fwrite(fd, "\n");
{fall}      #1;
    end
    $fclose(fd);
    $finish;
  end
endmodule
)",
                     fmt::arg("top", d.top), fmt::arg("regs", regs), fmt::arg("conns", conns),
                     fmt::arg("last", words == 0 ? 0 : words - 1), fmt::arg("words", words), fmt::arg("clocks", clocks),
                     fmt::arg("loads", loads), fmt::arg("ni", ni), fmt::arg("edge", edge), fmt::arg("probes", probes),
                     fmt::arg("fall", fall));
}

CosimResult cosim_icarus(Export& e, const CosimRequest& r) {
  const verilog::Design& d = e.design;
  if (!on_path("iverilog") || !on_path("vvp"))
    throw SynthToolError("cosim --simulator icarus needs iverilog and vvp on PATH (Debian package iverilog)");
  const CosimWork scratch(r);
  const fs::path& work = scratch.path;
  for (const auto& f : d.files) std::ofstream(work / f.name) << f.text;
  std::ofstream(work / "cosim_tb.v") << icarus_testbench(d, r.clocks);

  CosimResult res;
  res.simulator = tool_version("iverilog", "-V", work);
  res.signals = d.probes.size();
  res.inside_blocks = d.unprobed.size();

  // hwsim's run, whole, and its inputs for the testbench.
  CosimDrive drive(e, r);
  const std::size_t np = d.probes.size();
  std::vector<std::uint64_t> stim, want;
  for (std::uint64_t c = 0; c < r.clocks; ++c) drive.clock(stim, want);
  res.computations = drive.computations();
  {
    std::ofstream f(work / "stimulus.hex");
    for (const std::uint64_t w : stim) f << fmt::format("{:016x}\n", w);
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto deadline = t0 + std::chrono::milliseconds(static_cast<long long>(r.build_timeout_s * 1000));
  std::vector<std::string> argv{"iverilog", "-g2005", "-o", "cosim.vvp", "-s", "cosim_tb"};
  for (const auto& m : d.modules) argv.push_back(m);
  argv.push_back("cosim_tb.v");
  const fs::path log = work / "iverilog.log";
  const ToolRun build = run_tool(argv, work, log, deadline);
  if (build.status != 0)
    throw SynthToolError(fmt::format("cosim: iverilog {}: {} (log {})", build.timed_out ? "timed out" : "failed",
                                     first_error_line(log), log.string()));
  res.build_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const fs::path run_log = work / "vvp.log";
  const ToolRun run = run_tool({"vvp", "-n", "cosim.vvp"}, work, run_log, deadline);
  if (run.status != 0)
    throw SynthToolError(fmt::format("cosim: vvp {}: {} (log {})", run.timed_out ? "timed out" : "failed",
                                     first_error_line(run_log), run_log.string()));
  res.run_s = seconds_since(t1);

  std::ifstream in(work / "probes.txt");
  std::string line;
  for (std::uint64_t c = 0; c < r.clocks; ++c) {
    if (!std::getline(in, line))
      throw SynthToolError(
          fmt::format("cosim: the Icarus testbench stopped at clock {} (log {})", c + 1, run_log.string()));
    std::istringstream words(line);
    for (std::size_t i = 0; i < np; ++i) {
      std::string tok;
      words >> tok;
      const auto& p = d.probes[i];
      // An x or z bit is a difference whatever its neighbours: shown as 0s.
      const std::optional<std::uint64_t> word = tok.empty() ? std::nullopt : bits(tok, p.lsb, p.width);
      const bool unknown = !word;
      const std::uint64_t got = word.value_or(0);
      const std::uint64_t w = want[c * np + i];
      if (unknown || got != w) {
        res.first = divergence(d.probes[i], c + 1, w, got);
        res.clocks = c;
        return res;
      }
    }
  }
  res.clocks = r.clocks;
  return res;
}

} // namespace hwsim::hardware
