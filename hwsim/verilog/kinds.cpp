// The kind table (kinds.hpp): parameters from the cell's fields, ports by
// the block's port names, which are the library's (its README's
// conventions). Variable-count ports (a multiplexer's in0 … inN−1, the
// sequencer's status inputs and controls) are packed buses.
#include "hwsim/verilog/kinds.hpp"

#include "hwsim/verilog/writer.hpp"

#include <cstring>
#include <functional>
#include <map>

namespace hwsim::verilog::detail {

namespace {

const CellField& field(const Cell& c, const char* name) {
  for (const CellField& f : c.fields)
    if (std::strcmp(f.name, name) == 0) return f;
  throw ExportError(std::string(c.module->path()) + ": cell " + c.kind + " has no constant '" + name + "'");
}
Format fmt_of(const Cell& c, const char* name) { return field(c, name).format; }
long long int_of(const Cell& c, const char* name) { return static_cast<long long>(field(c, name).value); }

std::string num(long long v) { return std::to_string(v); }
std::string bit(bool v) { return v ? "1" : "0"; }
int ovf_param(const Cell& c, const char* name) {
  return static_cast<Overflow>(int_of(c, name)) == Overflow::saturate ? 1 : 0;
}

// A constant of `width` bits as a sized hex literal.
std::string hex_literal(int width, const std::vector<bool>& bits) {
  std::string digits;
  const int n = (width + 3) / 4;
  for (int d = n - 1; d >= 0; --d) {
    int v = 0;
    for (int b = 3; b >= 0; --b) {
      const int i = d * 4 + b;
      v = v * 2 + (i < width && bits[static_cast<std::size_t>(i)] ? 1 : 0);
    }
    digits += "0123456789abcdef"[v];
  }
  return std::to_string(width) + "'h" + digits;
}
std::string hex_word(int width, std::uint64_t w) {
  std::vector<bool> bits(static_cast<std::size_t>(width));
  for (int i = 0; i < width && i < 64; ++i) bits[static_cast<std::size_t>(i)] = (w >> i) & 1;
  return hex_literal(width, bits);
}

const In& in_port(const Module& m, const std::string& name) {
  for (const In* p : m.inputs())
    if (p->name() == name) return *p;
  throw ExportError(m.path() + ": no input '" + name + "'");
}
const Signal& out_sig(const Module& m, const std::string& name) {
  for (const Signal* s : m.signals())
    if (s->name() == name) return *s;
  throw ExportError(m.path() + ": no signal '" + name + "'");
}

struct Builder {
  const Module& m;
  Instance inst;
  Builder& param(std::string n, std::string v) {
    inst.params.emplace_back(std::move(n), std::move(v));
    return *this;
  }
  Builder& in(const std::string& name) {
    inst.ports.push_back({port_name(name), false, {&in_port(m, name).signal()}, 0});
    return *this;
  }
  Builder& out(const std::string& name) {
    const Signal& s = out_sig(m, name);
    const std::string port = port_name(name);
    inst.ports.push_back({port, true, {&s}, 0});
    inst.probes.push_back({&s, "", port, 0});
    return *this;
  }
  // A block's port x or y is the library's x_in or y_out: a Trio's members
  // are named x, y and z, and an instance named like a port of its module
  // is a name Verilator sees hidden (VARHIDDEN).
  static std::string port_name(const std::string& name) { return name == "x" ? "x_in" : name == "y" ? "y_out" : name; }
  // The inputs named prefix0, prefix1, … as one bus.
  Builder& packed_in(const std::string& port, const std::string& prefix, long long n) {
    PortMap p{port, false, {}, 0};
    for (long long i = 0; i < n; ++i) p.nets.push_back(&in_port(m, prefix + std::to_string(i)).signal());
    inst.ports.push_back(std::move(p));
    return *this;
  }
  Builder& format(const std::string& w, const std::string& s, Format f, const std::string& fr = "") {
    param(w, num(f.width));
    if (!fr.empty()) param(fr, num(f.frac));
    if (!s.empty()) param(s, bit(f.is_signed));
    return *this;
  }
};

using Mapper = std::function<void(Builder&, const Cell&, bool fault)>;

void sequencer(Builder& b, const Cell& c) {
  // The CROM is the sequencer's child block; the library's sequencer holds
  // its own prom instance of the same name.
  const Module* crom = nullptr;
  for (const Module* ch : b.m.children())
    if (ch->cell() != nullptr && std::strcmp(ch->cell()->kind, "Prom") == 0) crom = ch;
  if (crom == nullptr) throw ExportError(b.m.path() + ": a sequencer without its CROM");
  const CellField& words = field(*crom->cell(), "words");
  const long long ns = int_of(c, "status");
  b.param("N", num(static_cast<long long>(words.words.size())))
      .param("FW", num(int_of(c, "sel_shift")))
      .param("NS", num(ns))
      .param("CROM_FILE", "");
  b.inst.memories.push_back(
      {"CROM_FILE", crom->name(), {words.words.begin(), words.words.end()}, fmt_of(*crom->cell(), "fdata").width});
  b.in("clk").in("start");
  PortMap st{"status", false, {}, 0};
  // The status inputs are the block's inputs after clk and start, in the program's order.
  for (const In* p : b.m.inputs())
    if (p->name() != "clk" && p->name() != "start") st.nets.push_back(&p->signal());
  if (st.nets.empty()) st.tie = 1;
  b.inst.ports.push_back(std::move(st));
  b.out("addr").out("uPC").out("busy").out("done");
  // The controls: every other signal of the block, field 0 lowest.
  PortMap ctrl{"ctrl", true, {}, 0};
  int lsb = 0;
  for (const Signal* s : b.m.signals()) {
    const std::string& n = s->name();
    if (n == "addr" || n == "uPC" || n == "busy" || n == "done") continue;
    ctrl.nets.push_back(s);
    b.inst.probes.push_back({s, "", "ctrl", lsb});
    lsb += s->format().width;
  }
  if (lsb != int_of(c, "sel_shift")) throw ExportError(b.m.path() + ": the controls do not fill the control fields");
  b.inst.ports.push_back(std::move(ctrl));
  const Signal& data = out_sig(*crom, "data");
  b.inst.probes.push_back({&data, crom->name(), "data", 0});
  b.inst.library = {"sequencer.v", "prom.v"};
}

const std::map<std::string, std::pair<std::string, Mapper>>& table() {
  static const std::map<std::string, std::pair<std::string, Mapper>> t = {
      {"Register",
       {"register",
        [](Builder& b, const Cell& c, bool) {
          b.param("W", num(fmt_of(c, "f").width)).in("clk").in("d").in("en").in("clr").out("q");
        }}},
      {"Adder",
       {"adder",
        [](Builder& b, const Cell& c, bool fault) {
          const Format sum = fmt_of(c, "sum");
          b.format("WA", "SA", fmt_of(c, "a")).format("WB", "SB", fmt_of(c, "b"));
          b.param("W", num(sum.width - (fault ? 1 : 0))).param("S", bit(sum.is_signed));
          b.param("OVF", num(ovf_param(c, "ovf")));
          b.in("a").in("b").in("cin").in("sub").out("sum").out("co").out("sign");
        }}},
      {"AccumulatingAdder",
       {"accumulating_adder",
        [](Builder& b, const Cell& c, bool) {
          b.format("W", "S", fmt_of(c, "f")).format("WD", "SD", fmt_of(c, "fd")).format("WL", "SL", fmt_of(c, "fl"));
          b.param("OVF", num(ovf_param(c, "ovf")));
          b.in("clk").in("d").in("ld").in("load").in("clr").in("en").in("sub").out("q").out("sign").out("co");
        }}},
      {"MultiOperandAdder",
       {"multi_operand_adder",
        [](Builder& b, const Cell& c, bool) {
          const long long n = int_of(c, "operands");
          b.format("WI", "SI", fmt_of(c, "fin")).param("N", num(n)).format("W", "S", fmt_of(c, "sum"));
          b.param("OVF", num(ovf_param(c, "ovf")));
          b.packed_in("in", "in", n).out("sum");
        }}},
      {"Multiplier",
       {"multiplier",
        [](Builder& b, const Cell& c, bool fault) {
          b.format("WA", "SA", fmt_of(c, "a"), "FA").format("WB", "SB", fmt_of(c, "b"), "FB");
          Format p = fmt_of(c, "p");
          if (fault) p.frac -= 1; // (the product half what it is: a test's broken export)
          b.format("WP", "SP", p, "FP");
          b.param("QUANT", num(int_of(c, "quant"))).param("OVF", num(ovf_param(c, "ovf")));
          b.param("LATENCY", num(int_of(c, "latency")));
          b.in("clk").in("a").in("b").out("p");
        }}},
      {"Multiplexer",
       {"multiplexer",
        [](Builder& b, const Cell& c, bool) {
          const long long n = int_of(c, "channels");
          b.param("W", num(fmt_of(c, "f").width)).param("N", num(n));
          b.packed_in("in", "in", n).in("sel").out("y");
        }}},
      {"Comparator",
       {"comparator", [](Builder& b, const Cell& c,
                         bool) { b.format("W", "S", fmt_of(c, "f")).in("a").in("b").out("lt").out("eq").out("gt"); }}},
      {"IntervalComparator",
       {"interval_comparator",
        [](Builder& b, const Cell& c, bool) {
          const Format f = fmt_of(c, "f");
          const auto bounds = field(c, "bounds").wide;
          // |x| < 2^W: a boundary above counts as 2^W (never reached), one below 0 as 0.
          const i128 limit = static_cast<i128>(1) << f.width;
          const int bw = f.width + 1;
          std::vector<bool> bits(bounds.size() * static_cast<std::size_t>(bw));
          for (std::size_t i = 0; i < bounds.size(); ++i) {
            const i128 v = bounds[i] < 0 ? 0 : bounds[i] > limit ? limit : bounds[i];
            for (int k = 0; k < bw; ++k)
              bits[i * static_cast<std::size_t>(bw) + static_cast<std::size_t>(k)] = (v >> k) & 1;
          }
          b.format("W", "S", f).param("N", num(static_cast<long long>(bounds.size())));
          b.param("BOUNDS", hex_literal(static_cast<int>(bits.size()), bits));
          b.in("x").out("code").out("neg");
        }}},
      {"Counter",
       {"counter",
        [](Builder& b, const Cell& c, bool) {
          b.param("W", num(int_of(c, "width"))).in("clk").in("ld").in("load").in("clr").in("en").in("up");
          b.out("q").out("tc");
        }}},
      {"Prom",
       {"prom",
        [](Builder& b, const Cell& c, bool) {
          const CellField& words = field(c, "words");
          const int wd = fmt_of(c, "fdata").width;
          b.param("WA", num(fmt_of(c, "faddr").width)).param("WD", num(wd));
          b.param("N", num(static_cast<long long>(words.words.size())));
          b.param("PAST_END", bit(field(c, "last_word").value != 0)).param("FILE", "");
          b.inst.memories.push_back({"FILE", "", {words.words.begin(), words.words.end()}, wd});
          b.in("addr").out("data");
        }}},
      {"KeyBlock",
       {"key_block",
        [](Builder& b, const Cell& c, bool) { b.param("W", num(fmt_of(c, "f").width)).in("d").in("open").out("y"); }}},
      {"WiredShift",
       {"wired_shift",
        [](Builder& b, const Cell& c, bool) {
          b.format("WX", "SX", fmt_of(c, "fx"), "FX").param("K", num(int_of(c, "k")));
          b.format("WY", "SY", fmt_of(c, "fy"), "FY").in("x").out("y");
        }}},
      {"Constant",
       {"constant",
        [](Builder& b, const Cell& c, bool) {
          const int w = fmt_of(c, "f").width;
          b.param("W", num(w)).param("VALUE", hex_word(w, static_cast<std::uint64_t>(field(c, "bits").value)));
          b.out("y");
        }}},
      {"LineBuffer",
       {"line_buffer",
        [](Builder& b, const Cell& c, bool) {
          b.param("W", num(fmt_of(c, "f").width)).param("AB", num(int_of(c, "addr_bits")));
          b.in("clk").in("waddr").in("wdata").in("we").in("raddr").out("rdata");
        }}},
      {"HalfLsbWire",
       {"half_lsb_wire",
        [](Builder& b, const Cell& c, bool) {
          const Format fy = fmt_of(c, "fy");
          b.format("WX", "SX", fmt_of(c, "fx"), "FX").param("R", num(int_of(c, "round_frac")));
          b.param("WY", num(fy.width)).param("FY", num(fy.frac)).in("x").out("y");
        }}},
      {"Sequencer", {"sequencer", [](Builder& b, const Cell& c, bool) { sequencer(b, c); }}},
  };
  return t;
}

} // namespace

Instance map_cell(const Module& m, const Cell& c, bool fault) {
  if (std::strcmp(c.kind, "Sink") == 0) {
    Instance skip;
    skip.skip = true;
    return skip;
  }
  const auto it = table().find(c.kind);
  if (it == table().end()) throw ExportError(m.path() + ": no Verilog module for a cell of kind " + c.kind);
  Builder b{m, {}};
  b.inst.module = it->second.first;
  it->second.second(b, c, fault);
  if (b.inst.library.empty()) b.inst.library.push_back(b.inst.module + ".v");
  if (b.inst.module == "adder" || b.inst.module == "accumulating_adder" || b.inst.module == "multi_operand_adder" ||
      b.inst.module == "multiplier" || b.inst.module == "wired_shift")
    b.inst.library.push_back("requantize.v");
  return b.inst;
}

} // namespace hwsim::verilog::detail
