// CGB / ACC in Fig. 4.10: a line buffer, `words` words of format f with one
// write port (written on the rising edge when we) and one asynchronous read
// port. A read of the address being written sees the new word in the next
// delta, as a write-through RAM.
#pragma once

#include "hwsim/core/module.hpp"

#include <vector>

namespace hwsim::blocks {

class LineBuffer final : public Module {
public:
  LineBuffer(Module& parent, std::string name, Format f, int addr_bits)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), waddr(*this, "waddr", Format::u(addr_bits, 0)),
        wdata(*this, "wdata", f), we(*this, "we", Format::bit()), raddr(*this, "raddr", Format::u(addr_bits, 0)),
        rdata(*this, "rdata", f), mem_(std::size_t{1} << addr_bits, 0), wseq_(*this, "wseq", Format::bit()) {
    process<&LineBuffer::tick>(this, "tick", ProcessKind::clocked)
        .on_rise(clk).reads(we).reads(waddr).reads(wdata).reads(wseq_).drives(wseq_)
        .emits<&LineBuffer::emit_tick>();
    process<&LineBuffer::read>(this, "read").sensitive(raddr).sensitive(wseq_).drives(rdata)
        .emits<&LineBuffer::emit_read>();
  }

  In clk;       // clock
  In waddr;     // write address
  In wdata;     // word to write
  In we;        // write on this edge
  In raddr;     // read address
  Signal rdata; // word at raddr
  std::size_t words() const { return mem_.size(); }
  std::size_t bits() const { return mem_.size() * static_cast<std::size_t>(rdata.format().width); }

private:
  void tick() {
    if (!we.bit()) return;
    mem_[waddr.read()] = wdata.read();
    wseq_.write(wseq_.read() ^ 1); // the read port looks again
  }
  void read() { rdata.write(mem_[raddr.read()]); }
  void emit_tick(Emitter& e) const {
    e.line(fmt::format("if ({}) {{", e.bit(we)));
    e.line(fmt::format("{}[{}] = {};", e.pointer(mem_.data(), "u64*"), e.word(waddr), e.word(wdata)));
    e.write(wseq_, fmt::format("{} ^ 1", e.word(wseq_)));
    e.line("}");
  }
  void emit_read(Emitter& e) const {
    e.write(rdata, fmt::format("{}[{}]", e.pointer(mem_.data(), "const u64*"), e.word(raddr)));
  }
  std::vector<std::uint64_t> mem_;
  Signal wseq_; // toggles on every write, so the read port re-reads
};

} // namespace hwsim::blocks
