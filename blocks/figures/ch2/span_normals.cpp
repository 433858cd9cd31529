// The Δt table of the normal generators (span_normals.hpp).
#include "blocks/figures/ch2/span_normals.hpp"

namespace hwsim::figures {

std::vector<std::uint64_t> reciprocal_words(Format f) {
  std::vector<std::uint64_t> w(256);
  w[0] = from_double(1.0, f).bits;
  for (std::size_t k = 1; k < w.size(); ++k) w[k] = from_double(1.0 / static_cast<double>(k), f).bits;
  return w;
}

} // namespace hwsim::figures
