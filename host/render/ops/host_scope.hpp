// The render's host scope's words (host/render/host_scope.hpp): a segment's
// pixel at frame-buffer address `addr` is at screen x = x0 + addr, index
// i0 + addr along its span, and image index y·width + x.
#pragma once

#include <cstdint>

namespace hwsim::ops {

struct HostScope {
  static constexpr const char* kind = "HostScope";
  std::uint64_t width;       // the image's, in pixels
  std::uint64_t screen_mask; // x and i: 12-bit screen addresses
  std::uint64_t pixel_mask;  // the image index's width

  template <class V> constexpr void visit(V&& v) const {
    v("width", width);
    v("screen_mask", screen_mask);
    v("pixel_mask", pixel_mask);
  }

  /// in: y, x0, i0, addr; out: x, i, pixel.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    const std::uint64_t x = (in[1] + in[3]) & screen_mask;
    out[0] = x;
    out[1] = (in[2] + in[3]) & screen_mask;
    out[2] = (in[0] * width + x) & pixel_mask;
  }
};

} // namespace hwsim::ops
