// The bench of Schlick's model.
#include "blocks/benches/ch3/schlick.hpp"

namespace hwsim::schematics {

figures::Schlick::Config SchlickBench::config(ParamReader& r) {
  figures::Schlick::Config c;
  c.frac = frac_param(r);
  c.n_bits = n_bits_param(r);
  c.newton = r.choice("newton", {"1", "0"}) == "1";
  c.recip_bits = r.whole("recip_bits", figures::Schlick::default_recip_bits(c.newton, c.frac), 2, 16);
  c.program = load_program(r);
  return c;
}

} // namespace hwsim::schematics
