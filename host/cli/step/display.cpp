#include "host/cli/step/display.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace hwsim::host::step {

Radix radix_of(const std::string& suffix) {
  if (suffix == "f") return Radix::f;
  if (suffix == "x") return Radix::x;
  if (suffix == "b") return Radix::b;
  if (suffix == "d") return Radix::d;
  if (suffix == "all" || suffix == "a") return Radix::all;
  throw std::invalid_argument(
      fmt::format("no format '/{}' (/f decimal, /x hex, /b binary, /d raw integer, /all)", suffix));
}

std::string radix_name(Radix r) {
  switch (r) {
  case Radix::f: return "f";
  case Radix::x: return "x";
  case Radix::b: return "b";
  case Radix::d: return "d";
  case Radix::all: return "all";
  }
  return "f";
}

namespace {

std::string hex(const Format& f, std::uint64_t bits) { return fmt::format("0x{:0{}x}", bits, (f.width + 3) / 4); }
std::string bin(const Format& f, std::uint64_t bits) { return fmt::format("0b{:0{}b}", bits, f.width); }
std::string raw(const Format& f, std::uint64_t bits) {
  const i128 r = f.raw(bits);
  // Every format is at most 64 bits wide: its raw integer fits one of these.
  return r < 0 ? fmt::format("{}", static_cast<std::int64_t>(r)) : fmt::format("{}", static_cast<std::uint64_t>(r));
}
bool integer(const Format& f) { return f.frac == 0 && !f.is_signed; }
std::string decimal(const Format& f, std::uint64_t bits) {
  return integer(f) ? fmt::format("{}", bits) : fmt::format("{:.9g}", f.to_double(bits));
}

} // namespace

std::string show(const std::string& name, const Format& f, std::uint64_t bits, Radix r) {
  switch (r) {
  case Radix::f:
    return integer(f) ? fmt::format("{} = {} ({})", name, bits, hex(f, bits))
                      : fmt::format("{} = {} ({} {})", name, decimal(f, bits), hex(f, bits), f.str());
  case Radix::x: return fmt::format("{} = {}", name, hex(f, bits));
  case Radix::b: return fmt::format("{} = {}", name, bin(f, bits));
  case Radix::d: return fmt::format("{} = {}", name, raw(f, bits));
  case Radix::all:
    return fmt::format("{} = {}  raw {}  {}  {}  {}", name, decimal(f, bits), raw(f, bits), hex(f, bits), bin(f, bits),
                       f.str());
  }
  return name;
}

std::string inputs_text(const schematics::Values& in) {
  std::string out;
  for (const auto& [name, v] : in) {
    std::string vs;
    for (double d : v) vs += (vs.empty() ? "" : ",") + fmt::format("{}", d);
    out += (out.empty() ? "" : " ") + name + "=" + vs;
  }
  return out;
}

std::string time_text(std::uint64_t ps) {
  if (ps == 0) return "0 ns";
  if (ps % 1000000 == 0) return fmt::format("{} us", ps / 1000000);
  if (ps % 1000 == 0) return fmt::format("{} ns", ps / 1000);
  return fmt::format("{} ps", ps);
}

std::string disassemble(const microcode::Program& p, std::uint64_t word) {
  std::string out;
  const auto add = [&](const std::string& s) { out += (out.empty() ? "" : " ") + s; };
  int pos = 0;
  for (const auto& f : p.fields) {
    const std::uint64_t mask = f.width >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << f.width) - 1;
    const std::uint64_t v = (word >> pos) & mask;
    if (v != 0) add(f.width == 1 ? f.name : fmt::format("{}={}", f.name, v));
    pos += f.width;
  }
  const std::uint64_t sel = (word >> pos) & ((std::uint64_t{1} << p.select_bits()) - 1);
  pos += p.select_bits();
  const std::uint64_t target = (word >> pos) & ((std::uint64_t{1} << p.target_bits()) - 1);
  pos += p.target_bits();
  std::string to = std::to_string(target);
  for (const auto& [label, pc] : p.labels)
    if (static_cast<std::uint64_t>(pc) == target) to = label;
  if (sel == 1) add("goto " + to);
  if (sel >= 2) {
    const std::size_t s = (sel - 2) / 2;
    const std::string name = s < p.status.size() ? p.status[s].name : fmt::format("status{}", s);
    add(fmt::format("if {}{} goto {}", sel & 1 ? "!" : "", name, to));
  }
  if ((word >> pos) & 1) add("done");
  return out.empty() ? "(no control asserted)" : out;
}

std::string source_of(const microcode::Program& p, std::size_t pc) {
  // A built-in program is named "builtin:microcode/NAME.uc": the file it was built from.
  const std::string file = p.file.rfind("builtin:", 0) == 0 ? p.file.substr(8) : p.file;
  return pc < p.code.size() ? fmt::format("{}:{}", file, p.code[pc].line) : file;
}

std::string stop_line(schematics::Bench& s) {
  const std::string clock = fmt::format("clock {}", s.clock().cycles()), time = time_text(s.sim().now());
  microcode::Sequencer* seq = s.sequencer();
  if (seq == nullptr) return clock + "  " + time;
  if (!seq->busy.bit() && !s.start().bit())
    return fmt::format("{}  uPC={} ({})  {}", clock, seq->upc.read(), seq->done.bit() ? "done" : "idle", time);
  // The instruction the CROM presents: what the next clock executes.
  const std::uint64_t pc = seq->addr.read();
  const auto& p = seq->program();
  const auto& mi = p.code.at(pc);
  return fmt::format("{}  uPC={}  {}  {}  {}{}", clock, pc, time, source_of(p, pc),
                     mi.label.empty() ? "" : mi.label + ": ", disassemble(p, seq->crom.data.read()));
}

} // namespace hwsim::host::step
