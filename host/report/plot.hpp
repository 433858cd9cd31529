// A small SVG plot writer for the report: axes with ticks and labels
// (linear or log10), several series as lines or labelled points, a legend.
// Text only, deterministic (the same plot gives the same bytes), no fonts
// or scripts beyond the SVG itself.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hwsim::plot {

struct Series {
  std::string label;
  std::vector<double> x, y; ///< same length; a non-finite y breaks the line
  bool points = false;      ///< markers instead of a line
  bool dashed = false;
  std::vector<std::string> point_labels; ///< with points: a label beside each (may be empty)
  std::string colour;                    ///< "#rrggbb"; empty: the next colour of the palette
};

struct Plot {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool log_x = false, log_y = false;            ///< log axes skip values ≤ 0
  std::optional<double> xmin, xmax, ymin, ymax; ///< default: the data's range (log y: clipped to 10 decades)
  int width = 640, height = 400;
  bool legend_outside = false; ///< the legend right of the plot (always with more than 6 series)
  /// A marker of its own shape at every point of every line, so a line
  /// running under another still shows where it was measured.
  bool markers = false;
};

/// The SVG document of `p`. Lines that coincide on the page (every point
/// within a pixel of the other's) are drawn once, with their labels together
/// in the legend ("= label, the same line"). Point labels go inside the plot
/// area, clear of the axes' tick labels, of each other and of other points
/// where there is room. Throws std::invalid_argument for a series whose x and
/// y lengths differ.
std::string to_svg(const Plot& p);

/// Which line series of `p` coincide on the page: for each series the index
/// of the first series it is drawn as (itself if it is drawn).
std::vector<std::size_t> coinciding(const Plot& p);

/// About `target` round tick values (1, 2, 5 × 10^k steps) covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// Escapes &, <, >, " and ' for XML text and attributes.
std::string xml_escape(const std::string& s);

} // namespace hwsim::plot
