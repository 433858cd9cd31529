// The wrapper's Verilog, and the top's ports read from Yosys's RTLIL.
#include "host/hardware/wrapper.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

namespace hwsim::hardware {

namespace {

std::string range(long width) { return width > 1 ? fmt::format("[{}:0] ", width - 1) : ""; }

// Bits lo .. lo + width - 1 of a bus of `bus_width` bits.
std::string slice(const std::string& bus, long bus_width, long lo, long width) {
  if (bus_width == 1) return bus;
  if (width == 1) return fmt::format("{}[{}]", bus, lo);
  return fmt::format("{}[{}:{}]", bus, lo + width - 1, lo);
}

} // namespace

std::vector<Port> rtlil_ports(const std::string& rtlil) {
  // A port is a module-level line `wire [width N] [offset N] input|output|inout K [upto] [signed] \name`.
  std::map<int, Port> by_index;
  std::istringstream in(rtlil);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string w;
    if (!(words >> w) || w != "wire") continue;
    Port p;
    int index = -1;
    std::string name;
    while (words >> w) {
      if (w == "width") {
        words >> p.width;
      } else if (w == "offset") {
        int ignored = 0;
        words >> ignored;
      } else if (w == "input" || w == "output" || w == "inout") {
        p.dir = w == "input" ? Port::Dir::in : w == "output" ? Port::Dir::out : Port::Dir::inout;
        words >> index;
      } else {
        name = w;
      }
    }
    if (index < 0 || name.empty()) continue;
    p.name = name[0] == '\\' ? name.substr(1) : name;
    by_index[index] = p;
  }
  std::vector<Port> ports;
  for (auto& [i, p] : by_index) ports.push_back(p);
  return ports;
}

std::string verilog_ident(const std::string& name) {
  const bool simple = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
                      std::all_of(name.begin(), name.end(), [](char c) {
                        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$';
                      });
  return simple ? name : "\\" + name + " ";
}

long data_bits(const std::vector<Port>& ports, const std::string& clock, Port::Dir dir) {
  long n = 0;
  for (const Port& p : ports)
    if (p.dir == dir && p.name != clock) n += p.width;
  return n;
}

Wrapper make_wrapper(const std::string& top, const std::vector<Port>& ports, const std::string& clock, Pads pads) {
  Wrapper w;
  w.clock = clock.empty() ? "hwsim_clk" : clock;
  const std::string clk = verilog_ident(w.clock);
  const long ni = data_bits(ports, clock, Port::Dir::in), no = data_bits(ports, clock, Port::Dir::out);
  std::string head, body, conns;
  auto connect = [&](const Port& p, const std::string& to) {
    conns += fmt::format("{}    .{}({})", conns.empty() ? "" : ",\n", verilog_ident(p.name), to);
  };
  head = fmt::format("// hwsim synth: `{}` with a register on every input and output, so the clock\n"
                     "// nextpnr reports runs register to register; the top stays a module of its\n"
                     "// own (keep_hierarchy), so its cells are counted apart from these.\n",
                     top);
  if (pads == Pads::pins) {
    w.registers = ni + no;
    w.pins = ni + no + 1;
    std::string decl = fmt::format("    input {}", clk);
    std::string regs;
    int k = 0;
    for (const Port& p : ports) {
      if (p.name == clock) {
        connect(p, clk);
        continue;
      }
      const std::string name = verilog_ident(p.name);
      if (p.dir == Port::Dir::in) {
        decl += fmt::format(",\n    input {}{}", range(p.width), name);
        body += fmt::format("  reg {}hwsim_i{};\n", range(p.width), k);
        regs += fmt::format("    hwsim_i{} <= {};\n", k, name);
        connect(p, fmt::format("hwsim_i{}", k));
      } else {
        decl += fmt::format(",\n    output {}{}", range(p.width), name);
        body += fmt::format("  wire {}hwsim_o{};\n  reg {}hwsim_q{};\n  assign {} = hwsim_q{};\n", range(p.width), k,
                            range(p.width), k, name, k);
        regs += fmt::format("    hwsim_q{} <= hwsim_o{};\n", k, k);
        connect(p, fmt::format("hwsim_o{}", k));
      }
      ++k;
    }
    head += fmt::format("module {} (\n{}\n);\n", Wrapper::module, decl);
    body += fmt::format("  always @(posedge {}) begin\n{}  end\n", clk, regs);
  } else {
    // Inputs: one shift chain, so the top's input registers need no pins.
    // Outputs: registered as in the pins wrapper (the top's paths end at a
    // plain register either way), then shifted out through a chain that
    // XORs each in, so no output can be optimised away.
    w.registers = ni + 2 * no;
    w.luts = no - 1;
    w.pins = ni > 0 ? 3 : 2;
    std::string decl = fmt::format("    input {}", clk);
    if (ni > 0) decl += ",\n    input hwsim_sin";
    decl += ",\n    output hwsim_sout";
    head += fmt::format("// The pads are a shift chain: the top's pins do not fit the package.\n"
                        "module {} (\n{}\n);\n",
                        Wrapper::module, decl);
    std::string regs;
    if (ni > 0) {
      body += fmt::format("  reg {}hwsim_in;\n", range(ni));
      regs += ni > 1 ? fmt::format("    hwsim_in <= {{hwsim_in[{}:0], hwsim_sin}};\n", ni - 2)
                     : "    hwsim_in <= hwsim_sin;\n";
    }
    body += fmt::format("  wire {0}hwsim_out;\n  reg {0}hwsim_cap;\n  reg {0}hwsim_chain;\n", range(no));
    regs += "    hwsim_cap <= hwsim_out;\n";
    regs += no > 1 ? fmt::format("    hwsim_chain <= {{hwsim_chain[{}:0], 1'b0}} ^ hwsim_cap;\n", no - 2)
                   : "    hwsim_chain <= hwsim_cap;\n";
    body += fmt::format("  assign hwsim_sout = {};\n", no > 1 ? fmt::format("hwsim_chain[{}]", no - 1) : "hwsim_chain");
    body += fmt::format("  always @(posedge {}) begin\n{}  end\n", clk, regs);
    long in_at = 0, out_at = 0;
    for (const Port& p : ports) {
      if (p.name == clock) {
        connect(p, clk);
      } else if (p.dir == Port::Dir::in) {
        connect(p, slice("hwsim_in", ni, in_at, p.width));
        in_at += p.width;
      } else {
        connect(p, slice("hwsim_out", no, out_at, p.width));
        out_at += p.width;
      }
    }
  }
  body += fmt::format("  (* keep_hierarchy *)\n  {} {} (\n{}\n  );\n", verilog_ident(top), Wrapper::instance, conns);
  w.verilog = head + body + "endmodule\n";
  return w;
}

} // namespace hwsim::hardware
