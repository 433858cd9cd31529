#include "host/report/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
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
  double lo = 0, hi = 1;     // plotted units
  double p0 = 0, p1 = 1;     // pixels of lo and hi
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

std::string to_svg(const Plot& p) {
  for (const Series& s : p.series)
    if (s.x.size() != s.y.size())
      throw std::invalid_argument("plot '" + p.title + "': series '" + s.label + "' has x and y of different lengths");
  // Many series: the legend goes to the right of the plot, widening the image.
  std::size_t longest = 0;
  for (const Series& s : p.series) longest = std::max(longest, s.label.size());
  const double legend_w = 34 + 6.6 * static_cast<double>(longest);
  const bool outside = p.legend_outside || p.series.size() > 6;
  const double W = p.width + (outside ? legend_w + 12 : 0), H = p.height;
  const double left = 74, right = 16 + (outside ? legend_w + 12 : 0), top = p.title.empty() ? 16 : 36, bottom = 48;
  Axis ax, ay;
  ax.log = p.log_x;
  ay.log = p.log_y;
  ax.p0 = left;
  ax.p1 = W - right;
  ay.p0 = H - bottom;
  ay.p1 = top;
  std::vector<double> xs, ys;
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (ax.usable(s.x[i]) && ay.usable(s.y[i])) {
        xs.push_back(s.x[i]);
        ys.push_back(s.y[i]);
      }
  fit_axis(ax, xs, p.xmin, p.xmax, false);
  // Point plots: room on the right for the last point's label.
  const bool any_points = std::any_of(p.series.begin(), p.series.end(), [](const Series& s) { return s.points; });
  if (any_points && !p.xmax && !ax.log) ax.hi += 0.15 * (ax.hi - ax.lo);
  fit_axis(ay, ys, p.ymin, p.ymax, true);

  std::string o = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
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
    o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", f2(px_of(ax, v)), f2(top), f2(H - bottom));
  for (const auto& [v, label] : ticks_of(ay))
    o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\"/>\n", f2(left), f2(px_of(ay, v)), f2(W - right));
  o += "</g>\n";
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", f2(left),
                   f2(top), f2(W - left - right), f2(H - top - bottom));
  o += "<g>\n";
  for (const auto& [v, label] : ticks_of(ax))
    o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", f2(px_of(ax, v)), f2(H - bottom + 16),
                     label);
  for (const auto& [v, label] : ticks_of(ay))
    o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", f2(left - 6), f2(px_of(ay, v) + 4), label);
  o += "</g>\n";
  o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", f2((left + W - right) / 2), f2(H - 10),
                   xml_escape(p.xlabel));
  o += fmt::format("<text x=\"16\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {0})\">{1}</text>\n",
                   f2((top + H - bottom) / 2), xml_escape(p.ylabel));

  // Series: lines clipped to the plot area; point labels drawn after, unclipped.
  std::vector<std::string> colours;
  std::size_t next = 0;
  for (const Series& s : p.series) colours.push_back(s.colour.empty() ? kPalette[next++ % kColours] : s.colour);
  std::string labels;
  std::vector<std::array<double, 4>> placed; // x, baseline y, width, height of each point label
  o += "<g clip-path=\"url(#area)\" fill=\"none\" stroke-width=\"1.6\">\n";
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    if (s.points) {
      // Labels placed greedily in x order: above, below, then further out,
      // the first spot that overlaps no label already placed.
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (ax.usable(s.x[i]) && ay.usable(s.y[i])) order.push_back(i);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
      for (const std::size_t i : order) {
        const double x = ax.px(s.x[i]), y = ay.px(s.y[i]);
        o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\" stroke=\"black\" stroke-width=\"0.6\"/>\n",
                         f2(x), f2(y), colours[k]);
        if (i >= s.point_labels.size() || s.point_labels[i].empty()) continue;
        const double w = 5.6 * static_cast<double>(s.point_labels[i].size()), h = 11;
        double by = y - 7;
        for (const double dy : {-7.0, 15.0, -20.0, 28.0, -33.0, 41.0}) {
          by = y + dy;
          bool clash = false;
          for (const auto& b : placed)
            clash |= x + 6 < b[0] + b[2] && b[0] < x + 6 + w && by - h < b[1] && b[1] - b[3] < by;
          if (!clash) break;
        }
        placed.push_back({x + 6, by, w, h});
        labels += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"10\">{}</text>\n", f2(x + 6), f2(by),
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
      // Clamp far-off values so a path never carries huge coordinates.
      const double x = std::clamp(ax.px(s.x[i]), -W, 2 * W), y = std::clamp(ay.px(s.y[i]), -H, 2 * H);
      d += fmt::format("{}{} {} ", pen ? "L" : "M", f2(x), f2(y));
      pen = true;
    }
    if (!d.empty())
      o += fmt::format("<path d=\"{}\" stroke=\"{}\"{}/>\n", d.substr(0, d.size() - 1), colours[k],
                       s.dashed ? " stroke-dasharray=\"6 4\"" : "");
  }
  o += "</g>\n";
  if (!labels.empty()) o += "<g>\n" + labels + "</g>\n";

  // Legend: top right inside the plot area, or right of it.
  if (!p.series.empty()) {
    const double lw = legend_w, lh = 8 + 16.0 * static_cast<double>(p.series.size());
    const double lx = outside ? W - lw - 12 : W - right - lw - 6, ly = top + 6;
    o += fmt::format("<g><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" fill-opacity=\"0.88\" "
                     "stroke=\"#999999\"/>\n",
                     f2(lx), f2(ly), f2(lw), f2(lh));
    for (std::size_t k = 0; k < p.series.size(); ++k) {
      const double y = ly + 14 + 16.0 * static_cast<double>(k);
      const Series& s = p.series[k];
      if (s.points)
        o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"4\" fill=\"{}\" stroke=\"black\" stroke-width=\"0.6\"/>\n",
                         f2(lx + 15), f2(y - 4), colours[k]);
      else
        o += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2\"{}/>\n",
                         f2(lx + 6), f2(y - 4), f2(lx + 26), f2(y - 4), colours[k],
                         s.dashed ? " stroke-dasharray=\"6 4\"" : "");
      o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", f2(lx + 30), f2(y), xml_escape(s.label));
    }
    o += "</g>\n";
  }
  o += "</svg>\n";
  return o;
}

} // namespace hwsim::plot
