// The normal generators' common pins (span_normals.hpp).
#include "blocks/figures/ch2/span_normals.hpp"

namespace hwsim::figures {

SpanNormals::SpanNormals(Simulator& sim, std::string name, const Signal*, const Signal*, int frac)
    : Device(sim, std::move(name)), nax(*this, "nax", unit(frac)), nay(*this, "nay", unit(frac)),
      naz(*this, "naz", unit(frac)), nbx(*this, "nbx", unit(frac)), nby(*this, "nby", unit(frac)),
      nbz(*this, "nbz", unit(frac)), m(*this, "m", m_format()) {
  pins();
}

SpanNormals::SpanNormals(Module& parent, std::string name, const Signal* clk, const Signal* start, int frac)
    : Device(parent, std::move(name), *clk, *start, Pins::keep), nax(*this, "nax", unit(frac)),
      nay(*this, "nay", unit(frac)), naz(*this, "naz", unit(frac)), nbx(*this, "nbx", unit(frac)),
      nby(*this, "nby", unit(frac)), nbz(*this, "nbz", unit(frac)), m(*this, "m", m_format()) {
  pins();
}

void SpanNormals::pins() {
  for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz, &m}) s->set_external();
}

std::vector<std::uint64_t> reciprocal_words(Format f) {
  std::vector<std::uint64_t> w(256);
  w[0] = from_double(1.0, f).bits;
  for (std::size_t k = 1; k < w.size(); ++k) w[k] = from_double(1.0 / static_cast<double>(k), f).bits;
  return w;
}

} // namespace hwsim::figures
