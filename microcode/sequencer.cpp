// Sequencer netlist: addr mux, CROM, field decode, and the uPC register; what
// they compute is the op's (microcode/ops/sequencer.hpp).
#include "microcode/sequencer.hpp"

#include <fmt/format.h>

namespace hwsim::microcode {

std::span<const EmbeddedFile> op_sources(); // microcode/ops/, embedded (scripts/embed.cmake)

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
    : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), start(*this, "start", Format::bit()),
      addr(*this, "addr", Format::u(width_for(program.code.size()), 0)),
      upc(*this, "uPC", Format::u(width_for(program.code.size()), 0)), busy(*this, "busy", Format::bit()),
      done(*this, "done", Format::bit()), crom(*this, "CROM", Format::u(width_for(program.code.size()), 0),
                                               Format::u(program.word_bits(), 0), contents(program)),
      program_(std::move(program)) {
  int pos = 0;
  for (auto& f : program_.fields) {
    controls_.push_back(std::make_unique<Signal>(*this, signal_name(f.name), Format::u(f.width, 0)));
    shift_.push_back(static_cast<std::uint64_t>(pos));
    mask_.push_back(controls_.back()->format().mask());
    pos += f.width;
  }
  for (auto& s : program_.status) status_.push_back(std::make_unique<In>(*this, signal_name(s.name), Format::bit()));
  const int sel_shift = pos, target_shift = pos + program_.select_bits();
  op_ = ops::Sequencer{shift_,
                       mask_,
                       sel_shift,
                       (std::uint64_t{1} << program_.select_bits()) - 1,
                       target_shift,
                       (std::uint64_t{1} << program_.target_bits()) - 1,
                       target_shift + program_.target_bits(),
                       static_cast<unsigned>(status_.size()),
                       upc.format().mask()};

  crom.addr(addr);
  // Three processes, as in the hardware: the address mux before the CROM,
  // the decode after it (one process for both would read its own output
  // through the CROM, a loop no static schedule could order), and uPC.
  cell(op_, op_sources());
  combinational<&ops::Sequencer::address>("address", {busy, upc}, {addr});
  std::vector<Drive> controls;
  for (auto& c : controls_) controls.emplace_back(*c);
  combinational<&ops::Sequencer::decode>("decode", std::vector<Wire>{crom.data, busy, start}, controls);
  std::vector<Wire> tick_in{busy, start, crom.data, upc, done};
  for (auto& s : status_) tick_in.emplace_back(*s);
  clocked<&ops::Sequencer::tick, 5>("tick", clk, tick_in, {upc, busy, done});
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

} // namespace hwsim::microcode
