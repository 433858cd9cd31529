// The quadratic span devices' shared set-up and sinks.
#include "blocks/figures/ch2/quad_span.hpp"

namespace hwsim::figures {

namespace {

std::vector<std::uint64_t> delta_t_table(Format fm, Format ft) {
  // Word m = 1/(m − 1), rounded half-even to T fraction bits; m < 2 has no
  // Δt (the bench rejects it) and reads 0.
  return blocks::Prom::tabulate(
      fm, ft, [](double v) { return v >= 2 ? 1 / (v - 1) : 0.0; }, Quant::round_half_even, std::size_t{1} << fm.width);
}

} // namespace

QuadraticSpan::QuadraticSpan(const Placement& at, std::string name, const Config& c, int ct_offset, int q_frac)
    : SpanNormals(at, std::move(name), c.frac), fm_(c.frac), zero(*this, "ZERO", Format::bit(), 0),
      one(*this, "ONE", Format::bit(), 1), hn(*this, "HN", clk, {&nax, &nay, &naz}, {&nbx, &nby, &nbz}, c.h, fm_.X),
      gpq(*this, "GPQ", {&nax, &nay, &naz}, {&nbx, &nby, &nbz}, {&hn.nc(0), &hn.nc(1), &hn.nc(2)}),
      qx(*this, "QX", nax, fm_.F, GpqLane::sum_format(q_frac)),
      qy(*this, "QY", nay, fm_.F, GpqLane::sum_format(q_frac)),
      qz(*this, "QZ", naz, fm_.F, GpqLane::sum_format(q_frac)),
      dt(*this, "DT", quad::Formats::m(), fm_.t(), delta_t_table(quad::Formats::m(), fm_.t())),
      kct(*this, "KCT", quad::Formats::m(), static_cast<std::uint64_t>(ct_offset)),
      smm(*this, "SmM", quad::Formats::m()), ct(*this, "CT", quad::Formats::m().width), nx(*this, "NX", fm_.unit()),
      ny(*this, "NY", fm_.unit()), nz(*this, "NZ", fm_.unit()) {
  dt.addr(m);
  smm.a(m);
  smm.b(kct.y);
  smm.subtracts(one.y);
}

void QuadraticSpan::wire_common(microcode::Sequencer& seq, std::array<const Signal*, 3> out, const Signal* ct_load) {
  ct.clk(clk);
  ct.ld(ct_load ? *ct_load : smm.sum);
  ct.load(seq.control("CT.load"));
  ct.en(seq.control("CT.en"));
  ct.clr(zero.y);
  ct.up(zero.y);
  seq.clk(clk);
  seq.start(this->start());
  seq.status("CT.tc")(ct.tc);
  blocks::Sink* s[3] = {&nx, &ny, &nz};
  for (int i = 0; i < 3; ++i) {
    s[i]->clk(clk);
    s[i]->d(*out[static_cast<std::size_t>(i)]);
    s[i]->valid(seq.control("OUT.valid"));
  }
  streams_into({&nx, &ny, &nz}, seq.done);
}

} // namespace hwsim::figures
