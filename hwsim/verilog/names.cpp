// Verilog names for hwsim's (names.hpp).
#include "hwsim/verilog/names.hpp"

#include "hwsim/verilog/writer.hpp"

#include <cstdlib>
#include <cxxabi.h>
#include <memory>
#include <set>
#include <typeinfo>

namespace hwsim::verilog {

namespace {

const std::set<std::string>& keywords() {
  // clang-format off
  static const std::set<std::string> k = {
      "alias", "always", "always_comb", "always_ff", "always_latch", "and", "assert", "assign", "assume",
      "automatic", "before", "begin", "bind", "bins", "binsof", "bit", "break", "buf", "bufif0", "bufif1", "byte",
      "case", "casex", "casez", "cell", "chandle", "checker", "class", "clocking", "cmos", "config", "const",
      "constraint", "context", "continue", "cover", "covergroup", "coverpoint", "cross", "deassign", "default",
      "defparam", "design", "disable", "dist", "do", "edge", "else", "end", "endcase", "endmodule", "endfunction",
      "endgenerate", "endtask", "enum", "event", "expect", "export", "extends", "extern", "final", "first_match",
      "for", "force", "foreach", "forever", "fork", "forkjoin", "function", "generate", "genvar", "global",
      "highz0", "highz1", "if", "iff", "ifnone", "ignore_bins", "illegal_bins", "implements", "implies", "import",
      "incdir", "include", "initial", "inout", "input", "inside", "instance", "int", "integer", "interconnect",
      "interface", "intersect", "join", "join_any", "join_none", "large", "let", "liblist", "library", "local",
      "localparam", "logic", "longint", "macromodule", "matches", "medium", "modport", "module", "nand",
      "negedge", "nettype", "new", "nexttime", "nmos", "nor", "noshowcancelled", "not", "notif0", "notif1", "null",
      "or", "output", "package", "packed", "parameter", "pmos", "posedge", "primitive", "priority", "program",
      "property", "protected", "pull0", "pull1", "pulldown", "pullup", "pure", "rand", "randc", "randcase",
      "randsequence", "rcmos", "real", "realtime", "ref", "reg", "reject_on", "release", "repeat", "restrict",
      "return", "rnmos", "rpmos", "rtran", "rtranif0", "rtranif1", "scalared", "sequence", "shortint",
      "shortreal", "signed", "small", "soft", "solve", "specify", "specparam", "static", "string", "strong",
      "strong0", "strong1", "struct", "super", "supply0", "supply1", "table", "tagged", "task", "this",
      "throughout", "time", "timeprecision", "timeunit", "tran", "tranif0", "tranif1", "tri", "tri0", "tri1",
      "triand", "trior", "trireg", "type", "typedef", "union", "unique", "unique0", "unsigned", "until",
      "untyped", "use", "uwire", "var", "vectored", "virtual", "void", "wait", "wait_order", "wand", "weak",
      "weak0", "weak1", "while", "wildcard", "wire", "with", "within", "wor", "xnor", "xor"};
  // clang-format on
  return k;
}

} // namespace

namespace detail {

std::string class_name(const Module& m) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> d(abi::__cxa_demangle(typeid(m).name(), nullptr, nullptr, &status), std::free);
  std::string full = status == 0 && d ? d.get() : typeid(m).name();
  // A template names its argument too: Trio<blocks::Register> → trio_register.
  auto last = [](std::string t) {
    while (!t.empty() && (t.back() == '>' || t.back() == ' ')) t.pop_back();
    if (const auto colon = t.rfind("::"); colon != std::string::npos) t = t.substr(colon + 2);
    return t;
  };
  const auto lt = full.find('<');
  std::string n = last(full.substr(0, lt));
  if (lt != std::string::npos) n += "_" + last(full.substr(lt + 1));
  std::string out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const char c = n[i];
    if (c >= 'A' && c <= 'Z') {
      if (i > 0 && n[i - 1] >= 'a' && n[i - 1] <= 'z') out += '_';
      out += static_cast<char>(c - 'A' + 'a');
    } else {
      out += c;
    }
  }
  out = identifier(out);
  // Never a primitive library module's name.
  // clang-format off
  static const std::set<std::string> library = {
      "accumulating_adder", "adder", "comparator", "constant", "counter", "half_lsb_wire", "interval_comparator",
      "key_block", "line_buffer", "multi_operand_adder", "multiplexer", "multiplier", "prom", "register",
      "requantize", "sequencer", "wired_shift"};
  // clang-format on
  return library.count(out) != 0 ? out + "_device" : out;
}

} // namespace detail

std::string identifier(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    const char v = ok ? c : '_';
    if (v == '_' && (out.empty() || out.back() == '_')) continue;
    out += v;
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (out.empty() || (out[0] >= '0' && out[0] <= '9')) out = "n" + out;
  if (keywords().count(out) != 0) out += "_w";
  return out;
}

} // namespace hwsim::verilog
