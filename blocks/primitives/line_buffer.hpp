// CGB / ACC in Fig. 4.10: a line buffer, `words` words of format f with one
// write port (written on the rising edge when we) and one asynchronous read
// port. A read of the address being written sees the new word in the next
// delta, as a write-through RAM.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/line_buffer.hpp"
#include "hwsim/core/module.hpp"

#include <vector>

namespace hwsim::blocks {

class LineBuffer final : public Module {
public:
  LineBuffer(Module& parent, std::string name, Format f, int addr_bits)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()),
        waddr(*this, "waddr", Format::u(addr_bits, 0)), wdata(*this, "wdata", f), we(*this, "we", Format::bit()),
        raddr(*this, "raddr", Format::u(addr_bits, 0)), rdata(*this, "rdata", f), mem_(std::size_t{1} << addr_bits, 0),
        wseq_(*this, "wseq", Format::bit()), op_{f, addr_bits} {
    cell(op_, op_sources()).internal.push_back(&wseq_);
    const int mem = state("mem", mem_);
    clocked<&ops::LineBuffer::tick>("tick", clk, {we, waddr, wdata, wseq_}, {wseq_}, mem);
    combinational<&ops::LineBuffer::read>("read", {raddr, wseq_}, {rdata}, mem);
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
  std::vector<std::uint64_t> mem_;
  Signal wseq_; // toggles on every write, so the read port re-reads
  ops::LineBuffer op_;
};

} // namespace hwsim::blocks
