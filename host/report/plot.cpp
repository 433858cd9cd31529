#include "host/report/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <initializer_list>
#include <limits>
#include <stdexcept>

namespace hwsim::plot {

namespace {

constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                                    "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#637939",
                                    "#8c6d31", "#843c39", "#7b4173", "#3182bd"};
constexpr std::size_t kColours = sizeof kPalette / sizeof kPalette[0];

/// One axis: the data range in plotted units (log10 for a log axis) and the
/// pixel range it maps to.
struct Axis {
  bool log = false;
  double lo = 0, hi = 1; // plotted units
  double p0 = 0, p1 = 1; // pixels of lo and hi
  bool usable(double v) const { return std::isfinite(v) && (!log || v > 0); }
  double unit(double v) const { return log ? std::log10(v) : v; }
  double px(double v) const { return p0 + (unit(v) - lo) / (hi - lo) * (p1 - p0); }
};

void fit_axis(Axis& a, const std::vector<double>& values, std::optional<double> vmin, std::optional<double> vmax,
              bool clip_decades) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (a.usable(v)) {
      lo = std::min(lo, a.unit(v));
      hi = std::max(hi, a.unit(v));
    }
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (clip_decades && a.log) lo = std::max(lo, hi - 10);
  if (vmin && a.usable(*vmin)) lo = a.unit(*vmin);
  if (vmax && a.usable(*vmax)) hi = a.unit(*vmax);
  if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double pad = a.log ? 0.5 : std::max(0.5 * std::fabs(hi), 0.5);
    lo -= pad;
    hi += pad;
  }
  if (a.log) {
    lo = std::floor(lo + 1e-9);
    hi = std::ceil(hi - 1e-9);
  } else if (!vmin || !vmax) {
    // Round out to the ticks.
    const auto t = nice_ticks(lo, hi);
    const double step = t.size() > 1 ? t[1] - t[0] : 1;
    if (!vmin) lo = std::floor(lo / step + 1e-9) * step;
    if (!vmax) hi = std::ceil(hi / step - 1e-9) * step;
  }
  a.lo = lo;
  a.hi = hi;
}

std::string num(double v) {
  if (v == 0) return "0";
  const double a = std::fabs(v);
  if (a >= 1e-3 && a < 1e5) {
    std::string s = fmt::format("{:.6f}", v);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  return fmt::format("{:.3g}", v);
}

/// Tick positions (plotted units) and their labels (SVG text content).
std::vector<std::pair<double, std::string>> ticks_of(const Axis& a) {
  std::vector<std::pair<double, std::string>> t;
  if (a.log) {
    const int lo = static_cast<int>(std::lround(a.lo)), hi = static_cast<int>(std::lround(a.hi));
    const int step = std::max(1, (hi - lo + 7) / 8);
    for (int k = lo; k <= hi; k += step)
      t.emplace_back(k, k == 0 ? "1" : k == 1 ? "10" : fmt::format("10<tspan dy=\"-5\" font-size=\"9\">{}</tspan>", k));
    return t;
  }
  for (double v : nice_ticks(a.lo, a.hi)) t.emplace_back(v, xml_escape(num(v)));
  return t;
}

std::string f2(double v) { return fmt::format("{:.2f}", v); }

} // namespace

std::string xml_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
    case '&': o += "&amp;"; break;
    case '<': o += "&lt;"; break;
    case '>': o += "&gt;"; break;
    case '"': o += "&quot;"; break;
    case '\'': o += "&apos;"; break;
    default: o += c;
    }
  }
  return o;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    t.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

namespace {

/// The page: its size, the plot area and the axes mapped onto it.
struct Layout {
  double W = 0, H = 0, left = 0, right = 0, top = 0, bottom = 0, legend_w = 0;
  bool outside = false;
  Axis ax, ay;
};

/// The longest legend row in characters; a line drawn as an earlier one
/// (`drawn_as`, if known) is listed as "= label (the same line)".
std::size_t legend_chars(const Plot& p, const std::vector<std::size_t>& drawn_as) {
  std::size_t longest = 0;
  for (std::size_t k = 0; k < p.series.size(); ++k)
    longest = std::max(longest, p.series[k].label.size() + (k < drawn_as.size() && drawn_as[k] != k ? 18 : 0));
  return longest;
}

Layout layout(const Plot& p, const std::vector<std::size_t>& drawn_as = {}) {
  Layout l;
  l.legend_w = 34 + 6.4 * static_cast<double>(legend_chars(p, drawn_as));
  l.outside = p.legend_outside || p.series.size() > 6;
  l.W = p.width + (l.outside ? l.legend_w + 12 : 0);
  l.H = p.height;
  l.left = 74;
  l.right = 16 + (l.outside ? l.legend_w + 12 : 0);
  l.top = p.title.empty() ? 16 : 36;
  l.bottom = 48;
  l.ax.log = p.log_x;
  l.ay.log = p.log_y;
  l.ax.p0 = l.left;
  l.ax.p1 = l.W - l.right;
  l.ay.p0 = l.H - l.bottom;
  l.ay.p1 = l.top;
  std::vector<double> xs, ys;
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (l.ax.usable(s.x[i]) && l.ay.usable(s.y[i])) {
        xs.push_back(s.x[i]);
        ys.push_back(s.y[i]);
      }
  fit_axis(l.ax, xs, p.xmin, p.xmax, false);
  // Point plots: room on the right and at the top for the points' labels.
  const bool any_points = std::any_of(p.series.begin(), p.series.end(), [](const Series& s) { return s.points; });
  if (any_points && !p.xmax && !l.ax.log) l.ax.hi += 0.15 * (l.ax.hi - l.ax.lo);
  fit_axis(l.ay, ys, p.ymin, p.ymax, true);
  if (any_points && !p.ymax && !l.ay.log) l.ay.hi += 0.1 * (l.ay.hi - l.ay.lo);
  return l;
}

/// A line's points on the page (usable ones), kept inside a margin around
/// the plot area so a far-off value does not carry huge coordinates.
std::vector<std::array<double, 2>> page_points(const Layout& l, const Series& s) {
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (l.ax.usable(s.x[i]) && l.ay.usable(s.y[i]))
      out.push_back({std::clamp(l.ax.px(s.x[i]), -l.W, 2 * l.W), std::clamp(l.ay.px(s.y[i]), -l.H, 2 * l.H)});
  return out;
}

std::vector<std::size_t> coinciding_in(const Plot& p, const Layout& l) {
  std::vector<std::size_t> drawn_as(p.series.size());
  std::vector<std::vector<std::array<double, 2>>> pts;
  for (const Series& s : p.series) pts.push_back(page_points(l, s));
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    drawn_as[k] = k;
    const Series& s = p.series[k];
    if (s.points || pts[k].empty()) continue;
    for (std::size_t r = 0; r < k; ++r) {
      const Series& q = p.series[r];
      if (drawn_as[r] != r || q.points || pts[r].size() != pts[k].size()) continue;
      bool same = true;
      for (std::size_t i = 0; i < pts[k].size() && same; ++i)
        same = std::fabs(pts[k][i][0] - pts[r][i][0]) <= 0.5 && std::fabs(pts[k][i][1] - pts[r][i][1]) <= 1.0;
      if (same) {
        drawn_as[k] = r;
        break;
      }
    }
  }
  return drawn_as;
}

/// Marker `shape` (cycling through seven) at (x, y): hollow, in the line's colour.
std::string marker(std::size_t shape, double x, double y, const std::string& colour) {
  const double r = 3.5;
  const std::string style = fmt::format("fill=\"white\" stroke=\"{}\" stroke-width=\"1.3\"", colour);
  const auto poly = [&](std::initializer_list<std::array<double, 2>> v) {
    std::string pts;
    for (const auto& [dx, dy] : v) pts += fmt::format("{}{},{}", pts.empty() ? "" : " ", f2(x + dx), f2(y + dy));
    return fmt::format("<polygon points=\"{}\" {}/>\n", pts, style);
  };
  switch (shape % 7) {
  case 0: return fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {}/>\n", f2(x), f2(y), r, style);
  case 1:
    return fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {}/>\n", f2(x - r), f2(y - r), 2 * r, 2 * r,
                       style);
  case 2: return poly({{0, -r - 1}, {r + 0.5, r}, {-r - 0.5, r}});
  case 3: return poly({{0, -r - 1}, {r + 1, 0}, {0, r + 1}, {-r - 1, 0}});
  case 4: return poly({{0, r + 1}, {r + 0.5, -r}, {-r - 0.5, -r}});
  case 5: return poly({{-r, -r}, {r, -r}, {-r, r}, {r, r}});                                 // an hourglass
  default: return poly({{-r - 1, 0}, {0, -r}, {r + 1, 0}, {0, r}, {-r - 1, 0}, {r + 1, 0}}); // a flat diamond
  }
}

/// The layout and which lines coincide on it: found on a first layout, then
/// again on the one whose legend has room for the rows they make.
std::pair<Layout, std::vector<std::size_t>> settle(const Plot& p) {
  const std::vector<std::size_t> first = coinciding_in(p, layout(p));
  Layout l = layout(p, first);
  return {l, coinciding_in(p, l)};
}

} // namespace

std::vector<std::size_t> coinciding(const Plot& p) { return settle(p).second; }

std::string to_svg(const Plot& p) {
  for (const Series& s : p.series)
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot '" + p.title + "': series '" + s.label + "' has x and y of different lengths");
  const auto [l, drawn_as] = settle(p);
  const double W = l.W, H = l.H, left = l.left, right = l.right, top = l.top, bottom = l.bottom;
  const Axis &ax = l.ax, &ay = l.ay;

  std::string o =
      fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
                  "font-family=\"sans-serif\" font-size=\"12\">\n",
                  static_cast<int>(std::lround(W)), p.height);
  o += fmt::format("<title>{}</title>\n", xml_escape(p.title));
  o += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n", f2(W), p.height);
  o += fmt::format("<clipPath id=\"area\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n", f2(left),
                   f2(top), f2(W - left - right), f2(H - top - bottom));
  if (!p.title.empty())
    o += fmt::format("<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">{}</text>\n",
                     f2(W / 2), xml_escape(p.title));

  // Grid and ticks.
  const auto px_of = [](const Axis& a, double unit) { return a.p0 + (unit - a.lo) / (a.hi - a.lo) * (a.p1 - a.p0); };
  o += "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (const auto& [v, label] : ticks_of(ax))
    o +=
        fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", f2(px_of(ax, v)), f2(top), f2(H - bottom));
  for (const auto& [v, label] : ticks_of(ay))
    o +=
        fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\"/>\n", f2(left), f2(px_of(ay, v)), f2(W - right));
  o += "</g>\n";
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", f2(left),
                   f2(top), f2(W - left - right), f2(H - top - bottom));
  o += "<g>\n";
  for (const auto& [v, label] : ticks_of(ax))
    o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", f2(px_of(ax, v)),
                     f2(H - bottom + 16), label);
  for (const auto& [v, label] : ticks_of(ay))
    o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", f2(left - 6), f2(px_of(ay, v) + 4),
                     label);
  o += "</g>\n";
  o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", f2((left + W - right) / 2), f2(H - 10),
                   xml_escape(p.xlabel));
  o += fmt::format("<text x=\"16\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {0})\">{1}</text>\n",
                   f2((top + H - bottom) / 2), xml_escape(p.ylabel));

  // Series: lines clipped to the plot area; point labels drawn after, unclipped.
  std::vector<std::string> colours;
  std::size_t next = 0;
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    colours.push_back(drawn_as[k] != k   ? colours[drawn_as[k]]
                      : s.colour.empty() ? kPalette[next++ % kColours]
                                         : s.colour);
  }
  // Every point of every points series, for the labels to keep clear of.
  std::vector<std::array<double, 2>> dots;
  for (const Series& s : p.series)
    if (s.points)
      for (const auto& d : page_points(l, s)) dots.push_back(d);
  std::string labels, marks;
  std::vector<std::array<double, 4>> placed; // left x, baseline y, width, height of each point label
  o += "<g clip-path=\"url(#area)\" fill=\"none\" stroke-width=\"1.6\">\n";
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    if (drawn_as[k] != k) continue; // drawn as an earlier line
    if (s.points) {
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (ax.usable(s.x[i]) && ay.usable(s.y[i])) order.push_back(i);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
      for (const std::size_t i : order) {
        const double x = ax.px(s.x[i]), y = ay.px(s.y[i]);
        o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\" stroke=\"black\" stroke-width=\"0.6\"/>\n",
                         f2(x), f2(y), colours[k]);
        if (i >= s.point_labels.size() || s.point_labels[i].empty()) continue;
        // The first spot, nearest first, inside the plot area (so clear of
        // the tick labels outside it) that overlaps no label placed and no
        // other point; failing that the first inside the area.
        const double w = 5.6 * static_cast<double>(s.point_labels[i].size()), h = 11;
        const auto inside = [&](double bx, double by) {
          return bx >= left + 2 && bx + w <= W - right - 2 && by - h >= top + 2 && by <= H - bottom - 3;
        };
        const auto clear = [&](double bx, double by) {
          for (const auto& b : placed)
            if (bx < b[0] + b[2] && b[0] < bx + w && by - h < b[1] && b[1] - b[3] < by) return false;
          for (const auto& d : dots)
            if ((d[0] != x || d[1] != y) && d[0] + 4 > bx && d[0] - 4 < bx + w && d[1] + 4 > by - h && d[1] - 4 < by)
              return false;
          return true;
        };
        std::vector<std::array<double, 2>> spots;
        for (const double r : {0.0, 12.0, 24.0, 36.0})
          for (const auto& [dx, dy] : std::initializer_list<std::array<double, 2>>{
                   {6, -7 - r}, {6, 15 + r}, {-w / 2, -9 - r}, {-w / 2, 19 + r}, {-6 - w, -7 - r}, {-6 - w, 15 + r}})
            spots.push_back({x + dx, y + dy});
        std::size_t pick = spots.size();
        for (std::size_t j = 0; j < spots.size() && pick == spots.size(); ++j)
          if (inside(spots[j][0], spots[j][1]) && clear(spots[j][0], spots[j][1])) pick = j;
        for (std::size_t j = 0; j < spots.size() && pick == spots.size(); ++j)
          if (inside(spots[j][0], spots[j][1])) pick = j;
        if (pick == spots.size()) pick = 0;
        const std::array<double, 2> at = spots[pick];
        // A label pushed out of the first ring gets a leader to its point.
        if (pick >= 6) {
          const double lx = std::clamp(x, at[0], at[0] + w), ly = at[1] < y ? at[1] + 2 : at[1] - h;
          labels += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#888888\" "
                                "stroke-width=\"0.7\"/>\n",
                                f2(x), f2(y), f2(lx), f2(ly));
        }
        placed.push_back({at[0], at[1], w, h});
        labels += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"10\">{}</text>\n", f2(at[0]), f2(at[1]),
                              xml_escape(s.point_labels[i]));
      }
      continue;
    }
    std::string d;
    bool pen = false;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!ax.usable(s.x[i]) || !ay.usable(s.y[i])) {
        pen = false;
        continue;
      }
      const double x = std::clamp(ax.px(s.x[i]), -W, 2 * W), y = std::clamp(ay.px(s.y[i]), -H, 2 * H);
      d += fmt::format("{}{} {} ", pen ? "L" : "M", f2(x), f2(y));
      if (p.markers) marks += marker(k, x, y, colours[k]);
      pen = true;
    }
    if (!d.empty())
      o += fmt::format("<path d=\"{}\" stroke=\"{}\"{}/>\n", d.substr(0, d.size() - 1), colours[k],
                       s.dashed ? " stroke-dasharray=\"6 4\"" : "");
  }
  o += marks + "</g>\n";
  if (!labels.empty()) o += "<g>\n" + labels + "</g>\n";

  // Legend: top right inside the plot area, or right of it. A line drawn as
  // an earlier one is listed under it: "= label (the same line)".
  if (!p.series.empty()) {
    std::vector<std::size_t> rows; // series in legend order
    for (std::size_t k = 0; k < p.series.size(); ++k) {
      if (drawn_as[k] != k) continue;
      rows.push_back(k);
      for (std::size_t j = k + 1; j < p.series.size(); ++j)
        if (drawn_as[j] == k) rows.push_back(j);
    }
    const double lw = l.legend_w, lh = 8 + 16.0 * static_cast<double>(rows.size());
    const double lx = l.outside ? W - lw - 12 : W - right - lw - 6, ly = top + 6;
    o += fmt::format("<g><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" fill-opacity=\"0.88\" "
                     "stroke=\"#999999\"/>\n",
                     f2(lx), f2(ly), f2(lw), f2(lh));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const std::size_t k = rows[r];
      const double y = ly + 14 + 16.0 * static_cast<double>(r);
      const Series& s = p.series[k];
      if (drawn_as[k] != k) {
        o += fmt::format("<text x=\"{}\" y=\"{}\">= {} (the same line)</text>\n", f2(lx + 30), f2(y),
                         xml_escape(s.label));
        continue;
      }
      if (s.points) {
        o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\" stroke=\"black\" stroke-width=\"0.6\"/>\n",
                         f2(lx + 15), f2(y - 4), colours[k]);
      } else {
        o += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2\"{}/>\n",
                         f2(lx + 6), f2(y - 4), f2(lx + 26), f2(y - 4), colours[k],
                         s.dashed ? " stroke-dasharray=\"6 4\"" : "");
        if (p.markers) o += marker(k, lx + 16, y - 4, colours[k]);
      }
      o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", f2(lx + 30), f2(y), xml_escape(s.label));
    }
    o += "</g>\n";
  }
  o += "</svg>\n";
  return o;
}

} // namespace hwsim::plot
