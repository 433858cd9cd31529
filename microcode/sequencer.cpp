// Sequencer netlist: addr mux, CROM, field decode, and the uPC register.
#include "microcode/sequencer.hpp"

#include <fmt/format.h>

namespace hwsim::microcode {

namespace {
int width_for(std::size_t n) {
  int w = 1;
  while ((std::size_t{1} << w) < n) ++w;
  return w;
}
std::string signal_name(const std::string& field) {
  std::string s = field;
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}
} // namespace

std::vector<std::uint64_t> Sequencer::contents(const Program& p) {
  std::vector<std::uint64_t> w;
  for (std::size_t pc = 0; pc < p.code.size(); ++pc) w.push_back(p.encode(pc));
  return w;
}

Sequencer::Sequencer(Module& parent, std::string name, Program program)
    : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()),
      start(*this, "start", Format::bit()), addr(*this, "addr", Format::u(width_for(program.code.size()), 0)),
      upc(*this, "uPC", Format::u(width_for(program.code.size()), 0)), busy(*this, "busy", Format::bit()),
      done(*this, "done", Format::bit()),
      crom(*this, "CROM", Format::u(width_for(program.code.size()), 0), Format::u(program.word_bits(), 0),
           contents(program)),
      program_(std::move(program)) {
  int pos = 0;
  for (auto& f : program_.fields) {
    controls_.push_back(std::make_unique<Signal>(*this, signal_name(f.name), Format::u(f.width, 0)));
    shift_.push_back(pos);
    pos += f.width;
  }
  sel_shift_ = pos;
  sel_mask_ = (std::uint64_t{1} << program_.select_bits()) - 1;
  target_shift_ = pos + program_.select_bits();
  target_mask_ = (std::uint64_t{1} << program_.target_bits()) - 1;
  done_shift_ = target_shift_ + program_.target_bits();
  for (auto& s : program_.status) status_.push_back(std::make_unique<In>(*this, signal_name(s.name), Format::bit()));

  crom.addr(addr);
  // Two processes, as in the hardware: the address mux before the CROM and
  // the decode after it (one process for both would read its own output
  // through the CROM, a loop no static schedule could order).
  process<&Sequencer::address>(this, "address").sensitive(busy).sensitive(upc).drives(addr)
      .emits<&Sequencer::emit_address>();
  auto& d = process<&Sequencer::decode>(this, "decode").sensitive(crom.data).sensitive(busy).sensitive(start)
      .emits<&Sequencer::emit_decode>();
  for (auto& c : controls_) d.drives(*c);
  auto& t = process<&Sequencer::tick>(this, "tick", ProcessKind::clocked).on_rise(clk).emits<&Sequencer::emit_tick>();
  t.reads(busy).reads(start).reads(crom.data).reads(upc).drives(upc).drives(busy).drives(done);
  for (auto& s : status_) t.reads(*s);
}

Signal& Sequencer::control(const std::string& name) {
  for (std::size_t i = 0; i < program_.fields.size(); ++i)
    if (program_.fields[i].name == name) return *controls_[i];
  throw std::out_of_range(fmt::format("{}: no control '{}'", path(), name));
}

In& Sequencer::status(const std::string& name) {
  for (std::size_t i = 0; i < program_.status.size(); ++i)
    if (program_.status[i].name == name) return *status_[i];
  throw std::out_of_range(fmt::format("{}: no status '{}'", path(), name));
}

void Sequencer::address() {
  // The CROM is addressed by uPC while running and by 0 when starting.
  addr.write(busy.bit() ? upc.read() : 0);
}

void Sequencer::decode() {
  // An idle sequencer drives every control low.
  const bool active = busy.bit() || start.bit();
  const std::uint64_t word = crom.data.read();
  for (std::size_t i = 0; i < controls_.size(); ++i) {
    const std::uint64_t mask = controls_[i]->format().mask();
    controls_[i]->write(active ? (word >> shift_[i]) & mask : 0);
  }
}

void Sequencer::tick() {
  if (!busy.bit() && !start.bit()) return;
  const std::uint64_t word = crom.data.read();
  if ((word >> done_shift_) & 1) {
    busy.write(0);
    done.write(1);
    upc.write(0);
    return;
  }
  const std::uint64_t sel = (word >> sel_shift_) & sel_mask_;
  bool taken = sel == 1;
  if (sel >= 2) {
    const bool s = status_[(sel - 2) / 2]->bit();
    taken = (sel & 1) ? !s : s;
  }
  const std::uint64_t here = busy.bit() ? upc.read() : 0;
  upc.write(taken ? (word >> target_shift_) & target_mask_ : here + 1);
  busy.write(1);
  done.write(0);
}

// The compiled forms, statement by statement as above.
void Sequencer::emit_address(Emitter& e) const {
  e.write(addr, fmt::format("{} ? {} : 0", e.bit(busy), e.word(upc)));
}

void Sequencer::emit_decode(Emitter& e) const {
  const std::string active = e.local(), word = e.local();
  e.line(fmt::format("const u64 {} = {} | {};", active, e.bit(busy), e.bit(start)));
  e.line(fmt::format("const u64 {} = {};", word, e.word(crom.data)));
  for (std::size_t i = 0; i < controls_.size(); ++i)
    e.write(*controls_[i], fmt::format("{} ? ({} >> {}) & {} : 0", active, word, shift_[i],
                                       Emitter::u64(controls_[i]->format().mask())));
}

void Sequencer::emit_tick(Emitter& e) const {
  const std::string word = e.local(), sel = e.local(), taken = e.local(), here = e.local();
  e.line(fmt::format("if ({} | {}) {{", e.bit(busy), e.bit(start)));
  e.line(fmt::format("const u64 {} = {};", word, e.word(crom.data)));
  e.line(fmt::format("if (({} >> {}) & 1) {{", word, done_shift_));
  e.write(busy, "0");
  e.write(done, "1");
  e.write(upc, "0");
  e.line("} else {");
  e.line(fmt::format("const u64 {} = ({} >> {}) & {};", sel, word, sel_shift_, Emitter::u64(sel_mask_)));
  e.line(fmt::format("bool {} = {} == 1;", taken, sel));
  if (!status_.empty()) {
    // Status input (sel − 2)/2, inverted for an odd select.
    std::string s;
    for (std::size_t i = 0; i < status_.size(); ++i)
      s += fmt::format("({} - 2) / 2 == {} ? {} : ", sel, i, e.bit(*status_[i]));
    e.line(fmt::format("if ({} >= 2) {{ const u64 st = {}0; {} = ({} & 1) ? !st : st; }}", sel, s, taken, sel));
  }
  e.line(fmt::format("const u64 {} = {} ? {} : 0;", here, e.bit(busy), e.word(upc)));
  e.write(upc, fmt::format("{} ? ({} >> {}) & {} : {} + 1", taken, word, target_shift_, Emitter::u64(target_mask_), here));
  e.write(busy, "1");
  e.write(done, "0");
  e.line("}");
  e.line("}");
}

} // namespace hwsim::microcode
