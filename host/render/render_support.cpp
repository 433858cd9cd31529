#include "host/render/render_support.hpp"

#include "host/cli/cli_support.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <fmt/format.h>
#include <thread>

namespace hwsim::render {

using host::UsageError;

Window parse_window(const std::string& text, int w, int h) {
  Window win;
  int* v[] = {&win.x0, &win.y0, &win.x1, &win.y1};
  std::size_t pos = 0;
  for (int k = 0; k < 4; ++k) {
    const auto comma = text.find(',', pos);
    const std::string part = text.substr(pos, k < 3 ? comma - pos : std::string::npos);
    if ((k < 3 && comma == std::string::npos) || part.empty())
      throw UsageError(fmt::format("--vcd-window '{}': expected X0,Y0,X1,Y1 (pixels, inclusive)", text));
    try {
      std::size_t used = 0;
      *v[k] = std::stoi(part, &used);
      if (used != part.size()) throw std::invalid_argument("");
    } catch (...) {
      throw UsageError(fmt::format("--vcd-window '{}': '{}' is not a whole number", text, part));
    }
    pos = comma + 1;
  }
  if (win.x0 > win.x1 || win.y0 > win.y1 || win.x0 < 0 || win.y0 < 0 || win.x1 >= w || win.y1 >= h)
    throw UsageError(
        fmt::format("--vcd-window '{}': need 0 ≤ X0 ≤ X1 < {} and 0 ≤ Y0 ≤ Y1 < {} (the image)", text, w, h));
  if (static_cast<long>(win.x1 - win.x0 + 1) * (win.y1 - win.y0 + 1) > 4096)
    throw UsageError(fmt::format("--vcd-window '{}': at most 4096 pixels (a frame's VCD would be gigabytes)", text));
  return win;
}

Window highlight_window(const Frame& ref) {
  int best = -1, bx = 0, by = 0;
  for (int y = 0; y < ref.image.height; ++y)
    for (int x = 0; x < ref.image.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * ref.image.width + x;
      if (!ref.coverage.covered[p]) continue;
      const auto& c = ref.image.pixels[p];
      const int l = c.r + c.g + c.b;
      if (l > best) best = l, bx = x, by = y;
    }
  Window w;
  w.x0 = std::max(0, bx - 3);
  w.x1 = std::min(ref.image.width - 1, w.x0 + 7);
  w.y0 = by;
  w.y1 = std::min(ref.image.height - 1, by + 1);
  return w;
}

void side_by_side(const std::vector<std::function<void()>>& jobs, unsigned threads,
                  const std::function<void()>& meanwhile) {
  std::vector<std::exception_ptr> errors(jobs.size());
  {
    std::atomic<std::size_t> taken{0};
    const auto work = [&] {
      for (std::size_t k; (k = taken++) < jobs.size();) {
        try {
          jobs[k]();
        } catch (...) {
          errors[k] = std::current_exception();
        }
      }
    };
    std::vector<std::jthread> helpers;
    for (std::size_t k = 1; k < std::min<std::size_t>(threads, jobs.size()); ++k) helpers.emplace_back(work);
    meanwhile();
    work();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

} // namespace hwsim::render
