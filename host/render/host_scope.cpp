#include "host/render/host_scope.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace hwsim::render {

namespace {
// 12-bit screen addresses (the scene's limit), a 24-bit image index.
constexpr Format screen = Format::u(12, 0);
const Signal& frame_buffer_address(const Module& hw) {
  const Signal* s = hw.find_signal("BVSS.ADS.q");
  if (!s) throw std::logic_error("fig4_10 has no BVSS.ADS.q: the host scope cannot follow the frame buffer's address");
  return *s;
}
} // namespace

HostScope::HostScope(Simulator& sim, const Module& hw, int width)
    : Module(sim, "host"), y(*this, "y", screen), x0(*this, "x0", screen), i0(*this, "i0", screen),
      addr(*this, "addr", frame_buffer_address(hw).format()), x(*this, "x", screen), i(*this, "i", screen),
      pixel(*this, "pixel", Format::u(24, 0)), width_(static_cast<std::uint64_t>(width)) {
  y.set_external();
  x0.set_external();
  i0.set_external();
  addr(frame_buffer_address(hw));
  process<&HostScope::eval>(this, "eval")
      .sensitive(y).sensitive(x0).sensitive(i0).sensitive(addr)
      .drives(x).drives(i).drives(pixel)
      .emits<&HostScope::emit_eval>();
}

void HostScope::segment(int row, int first_x, int first_i) {
  y.write(static_cast<std::uint64_t>(row));
  x0.write(static_cast<std::uint64_t>(first_x));
  i0.write(static_cast<std::uint64_t>(first_i));
}

void HostScope::eval() {
  const std::uint64_t a = addr.read(), px = (x0.read() + a) & screen.mask();
  x.write(px);
  i.write((i0.read() + a) & screen.mask());
  pixel.write((y.read() * width_ + px) & pixel.format().mask());
}

void HostScope::emit_eval(Emitter& e) const {
  const std::string px = e.local();
  e.line(fmt::format("const u64 {} = ({} + {}) & {};", px, e.word(x0), e.word(addr), Emitter::u64(screen.mask())));
  e.write(x, px);
  e.write(i, fmt::format("{} + {}", e.word(i0), e.word(addr)));
  e.write(pixel, fmt::format("{} * {} + {}", e.word(y), Emitter::u64(width_), px));
}

} // namespace hwsim::render
