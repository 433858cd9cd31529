// Pieces of `hwsim render` beside the command: the traced window of pixels,
// and its outputs written side by side.
#pragma once

#include "host/render/reference.hpp"

#include <functional>
#include <string>
#include <vector>

namespace hwsim::render {

/// Pixels x0…x1, y0…y1 inclusive; empty while x1 < x0.
struct Window {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0; }
};

/// --vcd-window's X0,Y0,X1,Y1 in an image w × h (at most 4096 pixels);
/// throws host::UsageError.
Window parse_window(const std::string& text, int w, int h);

/// The brightest covered pixel of the reference (the first in scan order), a
/// window of 8 × 2 pixels from it: a highlight.
Window highlight_window(const Frame& ref);

/// Runs `jobs` on up to `threads` threads, the caller's one of them, which
/// first runs `meanwhile`; then rethrows the first job's failure in the
/// order given (so that the error reported does not depend on timing).
void side_by_side(const std::vector<std::function<void()>>& jobs, unsigned threads,
                  const std::function<void()>& meanwhile);

} // namespace hwsim::render
