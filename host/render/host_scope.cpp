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
      pixel(*this, "pixel", Format::u(24, 0)), op_{static_cast<std::uint64_t>(width), screen.mask(),
                                                   Format::u(24, 0).mask()} {
  y.set_external();
  x0.set_external();
  i0.set_external();
  addr(frame_buffer_address(hw));
  cell(op_, host_op_sources());
  combinational<&ops::HostScope::eval>("eval", {y, x0, i0, addr}, {x, i, pixel});
}

void HostScope::segment(int row, int first_x, int first_i) {
  y.write(static_cast<std::uint64_t>(row));
  x0.write(static_cast<std::uint64_t>(first_x));
  i0.write(static_cast<std::uint64_t>(first_i));
}

} // namespace hwsim::render
