// .gtkw writer. Trace flags are GTKWave's TR_* bits: 0x20 right-justify,
// 0x2 hex, 0x4 decimal, 0x8 binary, 0x400 signed, 0x800200 group begin
// (blank + group), 0x1000200 group end; a fixed-point shift is TR_FPDECSHIFT
// (0x40000000) with the count on a `[fpshift_count]` line between the `@`
// line and the trace name (see tests/support/GTKW_NOTES.md).
#include "hwsim/trace/gtkw.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim {

namespace {

struct Ctx {
  const std::vector<const Signal*>& dumped;
  const GtkwOptions& opt;
  std::string out;
};

bool dumped_below(const Module& m, const std::vector<const Signal*>& d) {
  for (const Signal* s : m.signals())
    if (std::find(d.begin(), d.end(), s) != d.end()) return true;
  for (const Module* c : m.children())
    if (dumped_below(*c, d)) return true;
  return false;
}

std::string trace_name(const Signal& s) {
  const int w = s.format().width;
  return w == 1 ? s.path() : fmt::format("{}[{}:0]", s.path(), w - 1);
}

void emit_signal(Ctx& c, const Signal& s) {
  const Format& f = s.format();
  if (f.width == 1) {
    c.out += fmt::format("@28\n{}\n", trace_name(s));
    return;
  }
  if (f.frac > 0) {
    // With reals in the dump, the real alone (GTKWave shows it as the decimal
    // it is); otherwise the word, as a decimal with its binary point
    // applied: TR_FPDECSHIFT + shift count.
    if (c.opt.reals) {
      c.out += fmt::format("@40024\n{}_real\n", s.path());
      return;
    }
    const unsigned long flags = 0x40000000ul | (f.is_signed ? 0x420ul : 0x24ul);
    c.out += fmt::format("@{:x}\n[fpshift_count] {}\n{}\n", flags, f.frac, trace_name(s));
  } else {
    const unsigned flags = f.is_signed ? 0x420u : 0x24u;
    c.out += fmt::format("@{:x}\n{}\n", flags, trace_name(s));
  }
}

void emit_module(Ctx& c, const Module& m, bool group) {
  if (!dumped_below(m, c.dumped)) return;
  if (group) c.out += fmt::format("@800200\n-{}\n", m.name());
  for (const Signal* s : m.signals())
    if (std::find(c.dumped.begin(), c.dumped.end(), s) != c.dumped.end()) emit_signal(c, *s);
  for (const Module* ch : m.children()) emit_module(c, *ch, true);
  if (group) c.out += fmt::format("@1000200\n-{}\n", m.name());
}

} // namespace

double gtkw_zoom(std::uint64_t span, int width) {
  return -std::log2(static_cast<double>(span + 1) * 200.0 / static_cast<double>(width));
}

std::string gtkw_text(const std::vector<const Module*>& tops, const std::string& vcd_path,
                      const std::vector<const Signal*>& dumped, const GtkwOptions& opt) {
  Ctx c{dumped, opt, {}};
  c.out += "[*] GTKWave save file written by hwsim\n";
  c.out += fmt::format("[dumpfile] \"{}\"\n", vcd_path);
  if (!opt.save_path.empty()) c.out += fmt::format("[savefile] \"{}\"\n", opt.save_path);
  c.out += fmt::format("[timestart] {}\n[size] 1400 900\n", opt.begin);
  // The zoom, the primary marker, then the 26 named markers A–Z (−1: unset).
  const std::size_t named = std::min<std::size_t>(opt.markers.size(), 26);
  c.out += fmt::format("*{:.6f} {}", gtkw_zoom(opt.end > opt.begin ? opt.end - opt.begin : 0),
                       named ? std::to_string(opt.markers[named - 1].time) : "-1");
  for (std::size_t i = 0; i < 26; ++i) c.out += i < named ? fmt::format(" {}", opt.markers[i].time) : " -1";
  c.out += "\n";
  for (std::size_t i = 0; i < named; ++i)
    c.out += fmt::format("[markername] {}{}\n", static_cast<char>('A' + i), opt.markers[i].name);
  c.out += "[signals_width] 260\n[sst_expanded] 1\n";
  for (const Module* top : tops)
    if (dumped_below(*top, dumped)) c.out += fmt::format("[treeopen] {}.\n", top->name());
  for (const Module* top : tops) emit_module(c, *top, tops.size() > 1);
  return c.out;
}

std::string gtkw_text(const Module& top, const std::string& vcd_path, const std::vector<const Signal*>& dumped,
                      const GtkwOptions& opt) {
  return gtkw_text(std::vector<const Module*>{&top}, vcd_path, dumped, opt);
}

} // namespace hwsim
