// The host's scope in a render's VCD: which pixel of the image the
// subsystem shades at each clock, so "where is pixel (183, 291)?" is one
// search (host.pixel == 291·width + 183, or host.y and host.x). A module of
// its own beside fig4_10 (a second top of its simulator, so its VCD scope is
// `host`): the row and the segment's place are the host's words; the
// pixel's x, index and image index follow the address at which the frame
// buffer takes it (BVIK.FBA's, which is BVSS.ADS.q).
#pragma once

#include "host/render/ops/host_scope.hpp"
#include "hwsim/core/embedded.hpp"
#include "hwsim/core/module.hpp"

#include <span>

namespace hwsim::render {

/// The host ops' text (CMakeLists.txt embeds it), for the compiled schedule.
std::span<const EmbeddedFile> host_op_sources();

class HostScope final : public Module {
public:
  /// In `sim` beside `hw`, before elaboration; `width` is the image's.
  HostScope(Simulator& sim, const Module& hw, int width);

  /// The segment shaded next: row `y`, its first pixel at screen x `x0`,
  /// pixel `i0` of its span.
  void segment(int y, int x0, int i0);

  Signal y;     // the span's row (screen y)
  Signal x0;    // the segment's first pixel's screen x
  Signal i0;    // that pixel's index along the span
  In addr;      // BVSS.ADS.q: the frame buffer's address, the pixel within the segment
  Signal x;     // the screen x of the pixel at that address
  Signal i;     // its index along the span
  Signal pixel; // its index in the image, y·width + x

private:
  ops::HostScope op_;
};

} // namespace hwsim::render
