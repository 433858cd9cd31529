// Fig. 2.9b's bench.
#include "blocks/benches/ch2/fig2_9b.hpp"

namespace hwsim::schematics {

const Info& Fig2_9bBench::static_info() {
  static const Info i{"fig2_9b", "Fig. 2.9b",
                      "span normals by Horner (G t + P) t + Q, one MUL and one adder a component, pipelined, microcoded"};
  return i;
}

} // namespace hwsim::schematics
