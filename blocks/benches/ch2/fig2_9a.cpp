// Fig. 2.9a's bench.
#include "blocks/benches/ch2/fig2_9a.hpp"

namespace hwsim::schematics {

const Info& Fig2_9aBench::static_info() {
  static const Info i{"fig2_9a", "Fig. 2.9a", "span normals by direct evaluation of G t² + P t + Q, microcoded"};
  return i;
}

} // namespace hwsim::schematics
