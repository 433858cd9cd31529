// The span benches' pins and sinks (span_io.hpp).
#include "blocks/benches/ch2/span_io.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace hwsim::schematics {

namespace {
// The host's write of one input word (Bench::put is the benches' own).
void write(Signal& s, const std::string& port, double v) {
  try {
    s.write(from_double(v, s.format()).bits);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("input {}: {}", port, e.what()));
  }
}
} // namespace

void load_ends(figures::SpanNormals& dev, const std::vector<double>& na, const std::vector<double>& nb, double m) {
  write(dev.nax, "na", na[0]); write(dev.nay, "na", na[1]); write(dev.naz, "na", na[2]);
  write(dev.nbx, "nb", nb[0]); write(dev.nby, "nb", nb[1]); write(dev.nbz, "nb", nb[2]);
  write(dev.m, "m", m);
}

std::string span_overrun(const std::string& label, const blocks::Sink& x, const blocks::Sink& y,
                         const blocks::Sink& z, std::size_t m, const char* what) {
  const std::size_t k = std::max({x.words().size(), y.words().size(), z.words().size()});
  if (k <= m) return {};
  return fmt::format("{} holds {} {} for a span of {} pixels", label, k, what, m);
}

} // namespace hwsim::schematics
