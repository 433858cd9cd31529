// Synthesis end to end on small blocks from the Verilog library: an 8×8
// multiply-add into a register in Yosys's gates, on the HX8K (fits, every
// flip-flop accounted for, LUTs within derived bounds, an Fmax) and on the
// UP5K (the product in one DSP, the pins too many for its package); designs
// that do not fit, by pins and by DSPs; the wrapper's Verilog and the
// command's errors. Yosys and nextpnr-ice40 must be installed
// (scripts/setup.sh test installs them).
#include "host/hardware/synth.hpp"
#include "host/hardware/synth_parse.hpp"
#include "host/hardware/tool_run.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace fs = std::filesystem;
using namespace hwsim::hardware;

namespace {

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("synth_test", test); }

std::string library(const std::string& module) {
  return (fs::path(HWSIM_SOURCE_DIR) / "blocks/primitives/verilog" / (module + ".v")).string();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  REQUIRE(out.good());
}

void require_tools(bool place) {
  REQUIRE_MESSAGE(on_path("yosys"), "yosys is not installed: install it (scripts/setup.sh test does)");
  if (place)
    REQUIRE_MESSAGE(on_path("nextpnr-ice40"),
                    "nextpnr-ice40 is not installed: install it (scripts/setup.sh test does)");
}

// q = a·b + c, registered: the product's 16 bits (unsigned 8×8, exact) plus a
// 16-bit c into a 17-bit sum, which cannot overflow, into a 17-bit register.
constexpr int kN = 8, kC = 16, kQ = 17;
const char* kMac = R"(module mac8 (
    input clk,
    input [7:0] a,
    input [7:0] b,
    input [15:0] c,
    output [16:0] q
);
  wire [15:0] p;
  wire [16:0] s;
  wire co, sign;
  multiplier #(.WA(8), .FA(0), .SA(0), .WB(8), .FB(0), .SB(0), .WP(16), .FP(0), .SP(0), .QUANT(0), .OVF(0),
               .LATENCY(0)) MUL (.clk(clk), .a(a), .b(b), .p(p));
  adder #(.WA(16), .SA(0), .WB(16), .SB(0), .W(17), .S(0), .OVF(0)) SM (.a(p), .b(c), .cin(1'b0), .sub(1'b0),
      .sum(s), .co(co), .sign(sign));
  register #(.W(17)) RG (.clk(clk), .d(s), .en(1'b1), .clr(1'b0), .q(q));
endmodule
)";

SynthRequest mac_request(const fs::path& dir, const std::string& target) {
  spit(dir / "mac8.v", kMac);
  SynthRequest r;
  r.files = {library("multiplier"), library("requantize"), library("adder"), library("register"),
             (dir / "mac8.v").string()};
  r.top = "mac8";
  r.target = target;
  return r;
}

// The wrapper's registers: every input and output bit of the top.
constexpr long kInputs = 2 * kN + kC, kOutputs = kQ;

// A LUT4 network for q: each of q's 17 bits is a function of its own, so each
// needs a cell of its own driving it, a LUT, but for the top bit, which a
// carry chain's carry-out can give.
constexpr long kLeastLuts = kQ - 1;
// No more than one LUT per two-input gate of the textbook circuit: an N×N
// array multiplier (N² ANDs, N(N − 1) full adders of 5 gates) and a 17-bit
// ripple adder (17 full adders).
constexpr long kMostLuts = kN * kN + 5 * kN * (kN - 1) + 5 * kQ;

} // namespace

TEST_CASE("synthesis in Yosys's gates counts the multiply-add's 17 flip-flops apart from the wrapper's 49") {
  require_tools(false);
  const SynthReport r = hwsim_synth(mac_request(out_dir("generic"), "generic"));
  CHECK(r.clock == "clk");
  CHECK(r.input_bits == kInputs);
  CHECK(r.output_bits == kOutputs);
  CHECK(r.design.flip_flops == kQ);
  CHECK(r.wrapper.flip_flops == kInputs + kOutputs);
  CHECK(r.total.flip_flops == kInputs + kOutputs + kQ);
  CHECK(r.wrapper.gates == 0);
  // Yosys's CMOS model counts a plain D flip-flop as 16 transistors; the
  // wrapper is nothing else.
  CHECK(r.transistors_exact);
  CHECK(r.wrapper.transistors == 16 * (kInputs + kOutputs));
  CHECK(r.total.transistors == r.design.transistors + r.wrapper.transistors);
  // q[15] depends on all 32 inputs: a circuit of two-input gates needs at
  // least 31 of them for it.
  CHECK(r.design.gates >= kInputs - 1);
  CHECK(r.design.transistors > 16 * kQ);
  CHECK(r.design.gate_equivalents() == doctest::Approx(r.design.transistors / 4.0));
  CHECK_FALSE(r.yosys_version.empty());
  CHECK(r.fits);
}

TEST_CASE("on the iCE40 HX8K the multiply-add fits: LUTs within derived bounds, every flip-flop accounted for, Fmax "
          "below the device's") {
  require_tools(true);
  const SynthReport r = hwsim_synth(mac_request(out_dir("hx8k"), "ice40-hx8k"));
  CAPTURE(to_text(r));
  CHECK(r.fits);
  CHECK(r.misfits.empty());
  CHECK(r.pads == Pads::pins);
  CHECK(r.io_needed == kInputs + kOutputs + 1);
  CHECK(r.io_used == kInputs + kOutputs + 1);
  CHECK(r.placed);
  CHECK(r.design.flip_flops == kQ);
  CHECK(r.wrapper.flip_flops == kInputs + kOutputs);
  CHECK(r.total.flip_flops == kInputs + kOutputs + kQ);
  CHECK(r.design.dsps == 0);
  CHECK(r.wrapper.luts == 0);
  CHECK(r.design.luts >= kLeastLuts);
  CHECK(r.design.luts <= kMostLuts);
  CHECK(r.design.carries <= kQ + kN * kN);
  // Every LUT and flip-flop sits in a logic cell; a cell holds one of each.
  CHECK(r.logic_cells_used >= std::max(r.total.luts, r.total.flip_flops));
  CHECK(r.logic_cells_used <= r.total.luts + r.total.flip_flops + r.total.carries);
  REQUIRE(r.fmax_mhz.has_value());
  CHECK(*r.fmax_mhz > 0);
  CHECK(*r.fmax_mhz < r.target.max_clock_mhz);
  CHECK(r.fmax_note.empty());
  CHECK_FALSE(r.nextpnr_version.empty());
}

TEST_CASE("on the iCE40 UP5K the 8×8 product maps to one SB_MAC16, and the 50 pins the SG48 package lacks are named") {
  require_tools(true);
  const SynthReport r = hwsim_synth(mac_request(out_dir("up5k"), "ice40-up5k"));
  CAPTURE(to_text(r));
  CHECK_FALSE(r.fits);
  REQUIRE(r.misfits.size() == 1);
  CHECK(r.misfits[0].resource == "I/O pins");
  CHECK(r.misfits[0].needed == kInputs + kOutputs + 1);
  CHECK(r.misfits[0].available == 39);
  CHECK(r.fit_reason() == "I/O pins: 50 needed, 39 available");
  // The logic alone, through the serial wrapper: the clock, a shift-in pin,
  // a shift-out pin.
  CHECK(r.pads == Pads::serial);
  CHECK(r.io_used == 3);
  CHECK(r.wrapper.flip_flops == kInputs + 2 * kOutputs);
  CHECK(r.wrapper.luts == kOutputs - 1);
  CHECK(r.design.dsps == 1);
  CHECK(r.total.dsps == 1);
  // The multiplier takes no LUT; at most the sum's bits are outside the DSP.
  CHECK(r.design.luts <= kQ);
  REQUIRE(r.fmax_mhz.has_value());
  CHECK(*r.fmax_mhz > 0);
  CHECK(*r.fmax_mhz < r.target.max_clock_mhz);
  CHECK(r.fmax_note.find("SB_MAC16") != std::string::npos);
}

TEST_CASE("a 200-input parity does not fit the SG48's pins, and alone takes at least ceil(199/3) LUTs") {
  require_tools(true);
  const fs::path dir = out_dir("parity");
  spit(dir / "parity.v", "module parity (input [199:0] x, output p);\n  assign p = ^x;\nendmodule\n");
  SynthRequest q;
  q.files = {(dir / "parity.v").string()};
  q.top = "parity";
  q.target = "ice40-up5k";
  const SynthReport r = hwsim_synth(q);
  CAPTURE(to_text(r));
  CHECK(r.clock.empty());
  CHECK_FALSE(r.fits);
  REQUIRE(r.misfits.size() == 1);
  CHECK(r.misfits[0].resource == "I/O pins");
  CHECK(r.misfits[0].needed == 202);
  CHECK(r.misfits[0].available == 39);
  CHECK(r.pads == Pads::serial);
  CHECK(r.design.flip_flops == 0);
  CHECK(r.wrapper.flip_flops == 200 + 2);
  // Each LUT4 takes four signals and gives one: from 200 to 1 takes at
  // least ceil(199 / 3) = 67 of them; a chain of two-input XORs, the worst
  // sensible mapping, 199.
  CHECK(r.design.luts >= 67);
  CHECK(r.design.luts <= 199);
  REQUIRE(r.fmax_mhz.has_value());
  CHECK(*r.fmax_mhz > 0);
  CHECK(*r.fmax_mhz < r.target.max_clock_mhz);
}

TEST_CASE("nine 8×8 products need nine SB_MAC16s, one more than the UP5K has: reported unplaced, the resource named") {
  require_tools(true);
  const fs::path dir = out_dir("nine");
  std::string v = "module nine (input clk, input [143:0] a, input [71:0] b, output [143:0] p);\n";
  for (int i = 0; i < 9; ++i)
    v += "  multiplier #(.WA(16), .FA(0), .SA(0), .WB(8), .FB(0), .SB(0), .WP(16), .FP(0), .SP(0), .QUANT(0), .OVF(0), "
         ".LATENCY(1)) MUL" +
         std::to_string(i) + " (.clk(clk), .a(a[" + std::to_string(16 * i + 15) + ":" + std::to_string(16 * i) +
         "]), .b(b[" + std::to_string(8 * i + 7) + ":" + std::to_string(8 * i) + "]), .p(p[" +
         std::to_string(16 * i + 15) + ":" + std::to_string(16 * i) + "]));\n";
  v += "endmodule\n";
  spit(dir / "nine.v", v);
  SynthRequest q;
  q.files = {library("multiplier"), library("requantize"), (dir / "nine.v").string()};
  q.top = "nine";
  q.target = "ice40-up5k";
  const SynthReport r = hwsim_synth(q);
  CAPTURE(to_text(r));
  CHECK_FALSE(r.fits);
  CHECK(r.design.dsps == 9);
  CHECK_FALSE(r.placed);
  CHECK_FALSE(r.fmax_mhz.has_value());
  bool dsps = false;
  for (const Misfit& m : r.misfits)
    if (m.resource == "DSPs") {
      dsps = true;
      CHECK(m.needed == 9);
      CHECK(m.available == 8);
    }
  CHECK(dsps);
  CHECK(r.fit_reason().find("DSPs: 9 needed, 8 available") != std::string::npos);
}

TEST_CASE("the wrapper reads the top's ports from Yosys's RTLIL and registers each bit, or chains them when serial") {
  const std::string rtlil = "module \\top\n"
                            "  wire width 16 $auto$internal\n"
                            "  wire input 1 \\clk\n"
                            "  wire width 8 input 2 \\a\n"
                            "  wire width 17 output 3 \\q\n"
                            "  wire width 4 offset 2 upto input 4 \\odd[0]\n"
                            "  wire width 3 \\s\n"
                            "end\n";
  const std::vector<Port> ports = rtlil_ports(rtlil);
  REQUIRE(ports.size() == 4);
  CHECK(ports[0].name == "clk");
  CHECK(ports[1].name == "a");
  CHECK(ports[1].width == 8);
  CHECK(ports[2].dir == Port::Dir::out);
  CHECK(ports[2].width == 17);
  CHECK(ports[3].name == "odd[0]");
  CHECK(ports[3].width == 4);
  CHECK(data_bits(ports, "clk", Port::Dir::in) == 12);

  const Wrapper w = make_wrapper("top", ports, "clk", Pads::pins);
  CHECK(w.clock == "clk");
  CHECK(w.registers == 12 + 17);
  CHECK(w.pins == 12 + 17 + 1);
  CHECK(w.luts == 0);
  CHECK(w.verilog.find("(* keep_hierarchy *)\n  top hwsim_dut (") != std::string::npos);
  CHECK(w.verilog.find(".clk(clk)") != std::string::npos);
  CHECK(w.verilog.find("input [3:0] \\odd[0] ") != std::string::npos);

  const Wrapper s = make_wrapper("top", ports, "", Pads::serial);
  CHECK(s.clock == "hwsim_clk");
  CHECK(s.registers == 13 + 2 * 17);
  CHECK(s.luts == 16);
  CHECK(s.pins == 3);
  CHECK(s.verilog.find("hwsim_in <= {hwsim_in[11:0], hwsim_sin};") != std::string::npos);
  CHECK(s.verilog.find(".a(hwsim_in[8:1])") != std::string::npos);
  CHECK(s.verilog.find(".q(hwsim_out[16:0])") != std::string::npos);
}

namespace {

using Result = hwsim::testing::Exit;
using hwsim::testing::slurp;

Result run_hwsim(const fs::path& dir, const std::string& args) {
  const Result x = hwsim::testing::hwsim_shell(dir, args);
  REQUIRE(x.signal == 0);
  return x;
}

long lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

} // namespace

TEST_CASE("hwsim synth-verilog: bad input exits 2 with one line, a tool's failure 1 with its error and its log") {
  const fs::path dir = out_dir("cli");
  const SynthRequest mac = mac_request(dir, "generic");
  std::string files;
  for (const std::string& f : mac.files) files += " '" + f + "'";

  Result r = run_hwsim(dir, "synth-verilog '" + (dir / "missing.v").string() + "' --top mac8");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(lines(r.err) == 1);
  CHECK(r.err == "hwsim: " + (dir / "missing.v").string() + ": no such file\n");

  r = run_hwsim(dir, "synth-verilog" + files + " --top mac8 --target ice40-hx1k");
  CHECK(r.status == 2);
  CHECK(r.err == "hwsim: unknown target 'ice40-hx1k' (targets: generic, ice40-hx8k, ice40-up5k)\n");

  require_tools(false);
  r = run_hwsim(dir, "synth-verilog" + files + " --top nope");
  CHECK(r.status == 2);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("no module nope in the files") != std::string::npos);

  r = run_hwsim(dir, "synth-verilog" + files + " --top mac8 --clock a");
  CHECK(r.status == 2);
  CHECK(r.err == "hwsim: --clock a: mac8.a is not a one-bit input\n");

  spit(dir / "broken.v", "module broken (input a, output b);\n  assign b = a +;\nendmodule\n");
  r = run_hwsim(dir, "synth-verilog '" + (dir / "broken.v").string() + "' --top broken");
  CHECK(r.status == 1);
  CHECK(lines(r.err) == 1);
  CAPTURE(r.err);
  CHECK(r.err.rfind("hwsim: error: yosys failed: ", 0) == 0);
  CHECK(r.err.find("ERROR") != std::string::npos);
  const auto at = r.err.find("(log: "), end = r.err.rfind(')');
  REQUIRE(at != std::string::npos);
  const fs::path log = r.err.substr(at + 6, end - at - 6);
  CHECK(fs::exists(log));
  CHECK(slurp(log).find("syntax error") != std::string::npos);
  fs::remove_all(log.parent_path());
}

TEST_CASE("hwsim synth-verilog --json gives the cells as numbers, the fit with its reason and the tools' versions") {
  require_tools(false);
  const fs::path dir = out_dir("json");
  const SynthRequest mac = mac_request(dir, "generic");
  std::string files;
  for (const std::string& f : mac.files) files += " '" + f + "'";
  const Result r = run_hwsim(dir, "synth-verilog" + files + " --top mac8 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["top"] == "mac8");
  CHECK(j["target"] == "generic");
  CHECK(j["fits"] == true);
  CHECK(j["reason"] == "fits");
  CHECK(j["design"]["flip_flops"].is_number_integer());
  CHECK(j["design"]["flip_flops"] == kQ);
  CHECK(j["wrapper"]["flip_flops"] == kInputs + kOutputs);
  CHECK(j["wrapper"]["pads"] == "pins");
  CHECK(j["total"]["transistors"].is_number_integer());
  CHECK(j["tools"]["yosys"].is_string());
  CHECK_FALSE(j.contains("work_dir"));
}

TEST_CASE("nextpnr's utilisation table names each resource used past the device's, and the tools' versions read") {
  const fs::path dir = out_dir("overuse");
  spit(dir / "nextpnr.log", "Info: Device utilisation:\n"
                            "Info: \t         ICESTORM_LC:  6001/ 5280   113%\n"
                            "Info: \t        ICESTORM_RAM:     0/   30     0%\n"
                            "Info: \t        ICESTORM_DSP:     9/    8   112%\n"
                            "Info: \t               SB_IO:     3/   96     3%\n"
                            "ERROR: Unable to place cell 's_SB_DFF_Q_575_DFFLC', no BELs remaining\n");
  const std::vector<Misfit> m = detail::read_overuse(dir / "nextpnr.log");
  REQUIRE(m.size() == 2);
  CHECK(m[0].resource == "logic cells");
  CHECK(m[0].needed == 6001);
  CHECK(m[0].available == 5280);
  CHECK(m[1].resource == "DSPs");
  CHECK(m[1].needed == 9);
  CHECK(first_error_line(dir / "nextpnr.log") ==
        "ERROR: Unable to place cell 's_SB_DFF_Q_575_DFFLC', no BELs remaining");
  CHECK(detail::version_of("Yosys 0.23 (git sha1 7ce5011c24b)") == "0.23 (git sha1 7ce5011c24b)");
  CHECK(detail::version_of("nextpnr-ice40 -- Next Generation Place and Route (Version 0.4-1+b1)") == "0.4-1+b1");
}
