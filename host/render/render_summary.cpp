// The report and the text summary of `hwsim render` (render_summary.hpp).
#include "host/render/render_summary.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::host {

namespace {

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json channel_json(const render::ChannelMetrics& c) {
  // clang-format off
  return {{"psnr", finite_or_null(c.psnr)},   {"nmse", finite_or_null(c.nmse)},
          {"mnse_thesis", finite_or_null(c.mnse)}, {"mnse_zero_denominator", c.mnse_skipped},
          {"mse", c.mse},                     {"rmse", c.rmse},
          {"max_abs", c.max_abs},             {"over_1", c.over_1},
          {"over_4", c.over_4}};
  // clang-format on
}

std::string seconds(double s) { return s < 10 ? fmt::format("{:.2f} s", s) : fmt::format("{:.1f} s", s); }
std::string per_s(double v) {
  return v >= 1e6   ? fmt::format("{:.2f} M", v / 1e6)
         : v >= 1e3 ? fmt::format("{:.1f} k", v / 1e3)
                    : fmt::format("{:.0f} ", v);
}

} // namespace

nlohmann::json render_report(const RenderSummary& s) {
  const render::HardwareStats& st = s.stats;
  const double pixels_shaded = static_cast<double>(st.pixels);
  const double clocks_per_pixel = st.pixels ? static_cast<double>(st.clocks) / pixels_shaded : 0;
  nlohmann::json j{
      {"scene", s.scene.name},
      {"scene_file", s.scene.file},
      {"method", s.o.method},
      {"brdf", s.o.brdf},
      {"width", s.scene.camera.width},
      {"height", s.scene.camera.height},
      // clang-format off
      {"reference", {{"model", s.o.brdf == "phong" ? "phong" : "blinn"}, {"interp", s.o.ref_interp},
                     {"viewer", "distant"}, {"wall_s", s.reference_s}}},
      // clang-format on
      {"triangles", s.method.triangles},
      {"spans", s.method.spans},
      {"pixels", s.metrics.pixels},
      {"metrics", channel_json(s.metrics.overall)},
  };
  // clang-format off
  j["metrics"]["channels"] = {{"r", channel_json(s.metrics.channel[0])}, {"g", channel_json(s.metrics.channel[1])},
                              {"b", channel_json(s.metrics.channel[2])}};
  // clang-format on
  if (s.hardware) {
    j["clocks"] = st.clocks;
    j["clocks_per_pixel"] = clocks_per_pixel;
    j["shaded_pixels"] = st.pixels;
    j["segments"] = st.segments;
    j["runs"] = st.runs;
    j["lights"] = s.scene.lights.size();
    // clang-format off
    j["suspended_specular"] = {{"pixel_runs", st.suspended},
                               {"fraction", st.pixel_runs ? double(st.suspended) / double(st.pixel_runs) : 0.0}};
    // clang-format on
    // clang-format off
    j["sim"] = {{"wall_s", s.wall},
                {"cpu_s", s.cpu},
                {"clocks_per_s", s.wall > 0 ? double(st.clocks) / s.wall : 0.0},
                {"clocks_per_cpu_s", s.cpu > 0 ? double(st.clocks) / s.cpu : 0.0},
                {"pixels_per_s", s.wall > 0 ? pixels_shaded / s.wall : 0.0},
                {"threads", std::min<std::uint64_t>(s.threads_used, (s.scene.camera.height + 7) / 8)},
                {"schedule", s.schedule},
                {"lanes", s.lanes > 1 ? s.lanes : 1},
                {"build_s", s.build_s}};
    // clang-format on
  } else {
    j["clocks"] = nullptr;
    j["clocks_per_pixel"] = nullptr;
    // clang-format off
    j["sim"] = {{"wall_s", s.wall}, {"cpu_s", s.cpu}, {"clocks_per_s", nullptr}, {"pixels_per_s", nullptr},
                {"threads", std::min<std::uint64_t>(s.threads_used, (s.scene.camera.height + 7) / 8)}};
    // clang-format on
    if (s.o.method == "adaptive") {
      const double p = double(s.counts.phong_spans), g = double(s.counts.gouraud_spans);
      // clang-format off
      j["adaptive"] = {{"rule", s.o.adaptive_rule}, {"phong_spans", s.counts.phong_spans.load()},
                       {"gouraud_spans", s.counts.gouraud_spans.load()},
                       {"gouraud_fraction", p + g > 0 ? g / (p + g) : 0.0}};
      // clang-format on
    }
  }
  // clang-format off
  j["outputs"] = {{"image", s.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.out)},
                  {"reference", s.ref.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.ref)},
                  {"diff", s.diff.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.diff)},
                  {"report", s.report.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.report)},
                  {"reference_exr", s.o.ref_exr.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.o.ref_exr)},
                  {"vcd", s.vcd.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.vcd)},
                  {"gtkw", s.gtkw.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.gtkw)}};
  // clang-format on
  if (s.o.blocks) j["blocks"] = block_json(s.blocks);
  // The stages' wall times (the report itself, written next, not counted).
  double total_s = 0;
  j["time"] = nlohmann::json::object();
  for (const RenderLap& l : s.laps) {
    j["time"][std::string(l.key) + "_s"] = l.s;
    total_s += l.s;
  }
  j["time"]["total_s"] = total_s;
  if (!s.vcd.empty())
    // clang-format off
    j["vcd_window"] = {{"x0", s.window.x0}, {"y0", s.window.y0}, {"x1", s.window.x1},
                       {"y1", s.window.y1}, {"spans", s.traced_spans}};
  // clang-format on
  return j;
}

std::string render_text(const RenderSummary& s, const nlohmann::json& j) {
  const render::HardwareStats& st = s.stats;
  const double pixels_shaded = static_cast<double>(st.pixels);
  const double clocks_per_pixel = st.pixels ? static_cast<double>(st.clocks) / pixels_shaded : 0;
  double total_s = 0; // summed as the report sums it
  for (const RenderLap& l : s.laps) total_s += l.s;
  const auto& m = s.metrics.overall;
  std::string t = fmt::format("hwsim render: {} ({}×{}), method {}, brdf {}\n", s.scene.name, s.scene.camera.width,
                              s.scene.camera.height, s.o.method, s.o.brdf);
  t += fmt::format("  reference: exact {} per pixel, normals {}, distant viewer ({})\n",
                   s.o.brdf == "phong" ? "Phong (R·V)" : "Blinn–Phong (N·H)",
                   s.o.ref_interp == "slerp" ? "by slerp" : "interpolated linearly and normalised",
                   seconds(s.reference_s));
  t += fmt::format("  triangles {}, spans {}, covered pixels {}\n", s.method.triangles, s.method.spans,
                   s.metrics.pixels);
  if (s.hardware) {
    t += fmt::format("  hardware: {} runs of fig4_10 ({} lights × {} segments), {} pixels shaded\n", st.runs,
                     s.scene.lights.size(), st.segments, st.pixels);
    t +=
        fmt::format("  clocks {} ({:.2f} a pixel); specular blocks suspended on {} of {} pixel-light runs ({:.1f} %)\n",
                    st.clocks, clocks_per_pixel, st.suspended, st.pixel_runs,
                    st.pixel_runs ? 100.0 * double(st.suspended) / double(st.pixel_runs) : 0.0);
    t += fmt::format("  simulation: {} on {} thread{} ({} of CPU): {}clocks/s, {}pixels/s ({}clocks per CPU second)\n",
                     seconds(s.wall), j["sim"]["threads"].get<std::uint64_t>(),
                     j["sim"]["threads"].get<std::uint64_t>() == 1 ? "" : "s", seconds(s.cpu),
                     per_s(s.wall > 0 ? double(st.clocks) / s.wall : 0), per_s(s.wall > 0 ? pixels_shaded / s.wall : 0),
                     per_s(s.cpu > 0 ? double(st.clocks) / s.cpu : 0));
    t += s.lanes > 1
             ? fmt::format("  schedule: compiled, {} spans at a time in lock-step lanes ({} {}){}\n", s.lanes,
                           s.built ? "its library built once, in" : "its library from the cache,", seconds(s.build_s),
                           !s.traced          ? ""
                           : s.traced_in_lane ? fmt::format("; the traced pass in one lane of its own{}",
                                                            s.traced_built ? fmt::format(", its library built in {}",
                                                                                         seconds(s.traced_build_s))
                                                                           : "")
                                              : "; the traced pass on one instance")
             : fmt::format("  schedule: {}, one instance a thread\n", s.schedule);
    if (!s.schedule_note.empty()) t += "  " + s.schedule_note + "\n";
    if (st.max_n_rounding > 0)
      t += fmt::format("  note: a material's n is not whole; the exponent register takes it rounded (by up to {})\n",
                       st.max_n_rounding);
  } else {
    t += fmt::format("  software method: {} ({} of CPU)\n", seconds(s.wall), seconds(s.cpu));
    if (s.o.method == "adaptive")
      t += fmt::format("  adaptive ({} rule): {} spans Gouraud, {} Phong\n", s.o.adaptive_rule,
                       s.counts.gouraud_spans.load(), s.counts.phong_spans.load());
  }
  if (s.metrics.pixels == 0) {
    t += "  against the reference: no covered pixel to compare (no triangle of the scene in view)\n";
  } else {
    t += fmt::format("  against the reference (8-bit levels, covered pixels): PSNR {} dB, RMSE {:.3f}, max {}, "
                     ">1 level {:.2f} %, >4 levels {:.2f} %\n",
                     std::isfinite(m.psnr) ? fmt::format("{:.2f}", m.psnr) : "∞", m.rmse, m.max_abs, 100 * m.over_1,
                     100 * m.over_4);
    // Both divide by the reference's deviation: over a uniform reference
    // (every covered pixel one level, black say) there is none to divide by.
    const auto ratio = [](double v) { return std::isnan(v) ? std::string("undefined") : fmt::format("{:.3e}", v); };
    t += fmt::format("  NMSE {}, the thesis's MNSE {} ({} zero-denominator terms skipped){}\n", ratio(m.nmse),
                     ratio(m.mnse), m.mnse_skipped,
                     std::isnan(m.nmse) || std::isnan(m.mnse) ? ": the reference has no deviation to divide by" : "");
  }
  std::string outs;
  for (const std::string* p : {&s.out, &s.ref, &s.diff, &s.report, &s.o.ref_exr, &s.vcd})
    if (!p->empty()) outs += (outs.empty() ? "" : ", ") + *p;
  if (s.traced)
    outs += fmt::format(" (window {},{}–{},{}: {} spans{})", s.window.x0, s.window.y0, s.window.x1, s.window.y1,
                        s.traced_spans, s.gtkw.empty() ? "" : "; gtkwave " + s.gtkw);
  if (!outs.empty()) t += "  outputs: " + outs + "\n";
  std::string stages;
  for (const RenderLap& l : s.laps)
    if (l.in_text) stages += fmt::format("{}{} {:.2f}", stages.empty() ? "" : ", ", l.label, l.s);
  t += fmt::format("  time: {} in all ({} s)\n", seconds(total_s), stages);
  if (s.o.blocks) t += "\n" + block_table(s.blocks, BlockWhere::place);
  return t;
}

} // namespace hwsim::host
