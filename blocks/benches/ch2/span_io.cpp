// The span benches' pins and sinks (span_io.hpp).
#include "blocks/benches/ch2/span_io.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace hwsim::schematics {

void load_ends(figures::SpanNormals& dev, std::span<const double> na, std::span<const double> nb, double m) {
  Bench::put(dev.nax, "na", na[0]);
  Bench::put(dev.nay, "na", na[1]);
  Bench::put(dev.naz, "na", na[2]);
  Bench::put(dev.nbx, "nb", nb[0]);
  Bench::put(dev.nby, "nb", nb[1]);
  Bench::put(dev.nbz, "nb", nb[2]);
  Bench::put(dev.m, "m", m);
}

std::string span_overrun(const std::string& label, const blocks::Sink& x, const blocks::Sink& y, const blocks::Sink& z,
                         std::size_t m, const char* what) {
  const std::size_t k = std::max({x.words().size(), y.words().size(), z.words().size()});
  if (k <= m) return {};
  return fmt::format("{} holds {} {} for a span of {} pixels", label, k, what, m);
}

} // namespace hwsim::schematics
