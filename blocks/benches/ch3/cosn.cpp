// The bench of `cosn`.
#include "blocks/benches/ch3/cosn.hpp"

namespace hwsim::schematics {

figures::Cosn::Config CosnBench::config(ParamReader& r) {
  figures::Cosn::Config c;
  c.frac = frac_param(r);
  c.n_bits = n_bits_param(r);
  c.guard_bits = r.whole("guard_bits", 0, 0, 16);
  c.program = r.program("cosn");
  return c;
}

} // namespace hwsim::schematics
