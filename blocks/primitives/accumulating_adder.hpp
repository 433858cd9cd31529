// PSm in the thesis figures: an accumulating adder — an adder with its
// register in the feedback path. Subtract mode inverts the addend and holds
// the internal carry-in P at 1 (two's complement), as Fig. 3.2 describes;
// the sign and carry out of the last accumulation serve as stop conditions.
#pragma once

#include "blocks/primitives/adder.hpp"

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
        .drives(q).drives(sign).drives(co).emits<&AccumulatingAdder::emit_tick>();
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
  void emit_tick(Emitter& e) const {
    const Format& f = q.format();
    if (!w_.fits) return e.decline("an accumulator wider than 62 bits");
    const std::string m = Emitter::u64(w_.mask);
    const std::string next = e.local(), s = e.local(), rd = e.local(), full = e.local();
    e.line(fmt::format("u64 {};", next));
    e.line(fmt::format("if ({}) {{", e.bit(clr)));
    e.line(fmt::format("{} = 0;", next));
    e.write(co, "0");
    e.line(fmt::format("}} else if ({}) {{", e.bit(load)));
    // ld shares q's binary point and is no wider: its raw value in q's bits.
    e.line(fmt::format("{} = (u64){} & {};", next, e.raw(ld), m));
    e.write(co, "0");
    e.line(fmt::format("}} else if ({}) {{", e.bit(en)));
    e.line(fmt::format("const u64 {} = {};", s, e.bit(sub)));
    e.line(fmt::format("const i64 {} = {};", rd, e.raw(d)));
    e.line(fmt::format("const u64 {} = {} + (({} ? ~(u64){} : (u64){}) & {}) + {};", full, e.word(q), s, rd, rd, m, s));
    if (ovf_ == Overflow::saturate)
      e.line(fmt::format("{} = {};", next,
                         Emitter::saturate(fmt::format("{} + ({} ? -{} : {})", e.raw(q), s, rd, rd), w_.lo, w_.hi,
                                           w_.mask)));
    else
      e.line(fmt::format("{} = {} & {};", next, full, m));
    e.write(co, fmt::format("({} >> {}) & 1", full, f.width));
    e.line("} else {");
    e.line(fmt::format("{} = ~0ull;", next)); // no word is all ones above q's width: q and sign unchanged
    e.line("}");
    e.line(fmt::format("if ({} != ~0ull) {{", next));
    e.write(q, next);
    e.write(sign, fmt::format("({} >> {}) & 1", next, f.width - 1));
    e.line("}");
  }
  Overflow ovf_;
  detail::Word64 w_{q.format()};
};

} // namespace hwsim::blocks
