// The bench of `cosn`.
#include "blocks/benches/ch3/cosn.hpp"

namespace hwsim::schematics {

const Info& CosnBench::static_info() {
  static const Info i{"cosn", "cos^n", "exact cos^n γ by repeated squaring, one pass a clock per bit of n, microcoded"};
  return i;
}

figures::Cosn::Config CosnBench::config(ParamReader& r) {
  figures::Cosn::Config c;
  c.frac = frac_param(r);
  c.n_bits = n_bits_param(r);
  c.guard_bits = r.whole("guard_bits", 0, 0, 16);
  c.program = r.program("cosn");
  return c;
}

CosnBench::CosnBench(Simulator& sim, const Params& p) : CosnBench(sim, ParamReader(p, "cosn"), p) {}

CosnBench::CosnBench(Simulator& sim, ParamReader r, const Params& p)
    : FigureBench(r, p), cfg_(config(r)), dev(sim, "cosn", cfg_) {
  bind(dev, r);
}

} // namespace hwsim::schematics
