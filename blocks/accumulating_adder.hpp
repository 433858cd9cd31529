// PSm in the thesis figures: an accumulating adder — an adder with its
// register in the feedback path. Subtract mode inverts the addend and holds
// the internal carry-in P at 1 (two's complement), as Fig. 3.2 describes;
// the sign and carry out of the last accumulation serve as stop conditions.
#pragma once

#include "blocks/adder.hpp"

namespace hwsim::blocks {

class AccumulatingAdder final : public Module {
public:
  /// `f` is the accumulator's format; `fd` the addend's and `fl` the load
  /// value's (same binary point, no wider).
  AccumulatingAdder(Module& parent, std::string name, Format f, Format fd, Format fl,
                    Overflow ovf = Overflow::wrap)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), d(*this, "d", fd),
        ld(*this, "ld", fl), load(*this, "load", Format::bit()), clr(*this, "clr", Format::bit()),
        en(*this, "en", Format::bit()), sub(*this, "sub", Format::bit()), q(*this, "q", f),
        sign(*this, "sign", Format::bit()), co(*this, "co", Format::bit()), ovf_(ovf) {
    detail::require_aligned(fd, f, "accumulator addend");
    detail::require_aligned(fl, f, "accumulator load value");
    if (ovf == Overflow::error) throw std::invalid_argument("an accumulator wraps or saturates");
    process<&AccumulatingAdder::tick>(this, "tick", ProcessKind::clocked)
        .on_rise(clk).reads(d).reads(ld).reads(load).reads(clr).reads(en).reads(sub).reads(q)
        .drives(q).drives(sign).drives(co);
  }
  AccumulatingAdder(Module& parent, std::string name, Format f, Overflow ovf = Overflow::wrap)
      : AccumulatingAdder(parent, std::move(name), f, f, f, ovf) {}

  In clk;      // clock
  In d;        // addend
  In ld;       // parallel-load value
  In load;     // q <- ld on the edge (wins over en)
  In clr;      // q <- 0 on the edge (wins over load)
  In en;       // q <- q ± d on the edge
  In sub;      // subtract mode: q − d (inverted d, carry-in P = 1)
  Signal q;    // accumulator
  Signal sign; // top bit of q
  Signal co;   // carry out of the last accumulation

private:
  void tick() {
    const Format& f = q.format();
    std::uint64_t next;
    if (clr.bit()) {
      next = 0;
      co.write(0);
    } else if (load.bit()) {
      next = f.bits_of(ld.raw());
      co.write(0);
    } else if (en.bit()) {
      const bool s = sub.bit();
      if (w_.fits) {
        // An accumulator no wider than 62 bits: everything fits 64 bits.
        const std::int64_t rd = d.raw64();
        const std::uint64_t ed = (s ? ~static_cast<std::uint64_t>(rd) : static_cast<std::uint64_t>(rd)) & w_.mask;
        const std::uint64_t full = q.read() + ed + s;
        next = full & w_.mask;
        if (ovf_ == Overflow::saturate) next = w_.saturate(q.raw64() + (s ? -rd : rd));
        co.write((full >> f.width) & 1);
      } else {
        auto r = detail::add_bits(q.read(), f.bits_of(d.raw()), s, s, f.width);
        next = r.sum;
        if (ovf_ == Overflow::saturate) {
          const i128 exact = q.raw() + (s ? -d.raw() : d.raw());
          next = requantize(exact, f.frac, f, Quant::truncate, Overflow::saturate).bits;
        }
        co.write(r.carry);
      }
    } else {
      return;
    }
    q.write(next);
    sign.write((next >> (f.width - 1)) & 1);
  }
  Overflow ovf_;
  detail::Word64 w_{q.format()};
};

} // namespace hwsim::blocks
