// `hwsim report`: the comparison of the thesis's methods as one
// self-contained HTML page and the same content as Markdown — the claims
// table, CPU timings, hardware cost per method, SVG plots drawn here, the
// rendered contact sheet and the prior art. Every file the page references
// is written beside it; nothing is fetched from elsewhere.
#include "host/cli/commands.hpp"
#include "host/cli/progress.hpp"
#include "host/render/scene.hpp"
#include "host/report/claims.hpp"
#include "host/report/report_doc.hpp"
#include "host/report/report_hardware.hpp"
#include "host/report/report_plots.hpp"
#include "host/report/report_sections.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <numbers>
#include <system_error>

namespace hwsim::host {

namespace {

namespace fs = std::filesystem;
using report::Doc;
using report::Output;

// ---------------------------------------------------------- images, costs ---

/// The complete methods the contact sheet and the cost plot show, with the
/// cost row (claims::method_costs) of each.
const std::vector<std::pair<claims::MethodSpec, std::vector<std::string>>> kSheet{
    {{"baseline", "blinn"}, {"conventional"}},
    {{"baseline", "cq2"}, {"conventional + cq2"}},
    {{"bisect", "cq2"}, {"bisection"}},
    {{"quadratic", "cq2"}, {"quadratic, direct", "quadratic, Horner"}},
    {{"fwd-diff", "cq2"}, {"forward differences"}},
    {{"angular", "cq2"}, {"angular"}},
};

std::string file_stem(const claims::MethodSpec& m) { return m.normals + "_" + m.specular; }

struct SceneImages {
  std::string scene;
  std::vector<std::pair<claims::MethodSpec, render::Metrics>> metrics;
  std::vector<std::string> sources;
};

SceneImages render_scene(const std::string& name, bool quick, const claims::MethodRenderer& renderer, Output& out,
                         std::vector<std::vector<std::pair<std::string, std::string>>>& cells) {
  render::Scene scene = render::load_scene(name);
  if (quick) {
    scene.camera.width = std::max(16, scene.camera.width / 4);
    scene.camera.height = std::max(16, scene.camera.height / 4);
  }
  const render::Frame ref = claims::render_reference(scene);
  out.png.emplace_back(name + "_reference.png", ref.image);
  cells.push_back({{name + "_reference.png", name + ": reference (exact Blinn–Phong)"}});
  SceneImages si;
  si.scene = name;
  // The hardware's image where the renderer gives one, else the formulas'.
  const auto image = [&](const claims::MethodSpec& m) -> std::pair<render::Image, std::string> {
    if (renderer)
      if (std::optional<render::Image> img = renderer(scene, m)) return {std::move(*img), "hardware"};
    return {claims::render_formulas(scene, m).image, "formulas"};
  };
  for (const auto& [m, rows] : kSheet) {
    const auto [img, source] = image(m);
    const render::Metrics met = render::compare(ref.image, img, &ref.coverage);
    si.metrics.emplace_back(m, met);
    si.sources.push_back(source);
    const std::string stem = name + "_" + file_stem(m);
    out.png.emplace_back(stem + ".png", img);
    out.png.emplace_back(stem + "_diff.png", render::heat_map(ref.image, img, 16, &ref.coverage));
    cells.push_back(
        {{stem + ".png", fmt::format("{}: {} ({}; PSNR {:.1f} dB)", name, m.label(), source, met.overall.psnr)},
         {stem + "_diff.png",
          fmt::format("{}: difference from the reference, max {} levels", name, met.overall.max_abs)}});
  }
  // The normal paths alone (exact cos^n): metrics only, for the cost plot.
  for (const std::string normals : {"bisect", "quadratic", "fwd-diff", "angular"}) {
    const claims::MethodSpec m{normals, "blinn"};
    const auto [img, source] = image(m);
    si.metrics.emplace_back(m, render::compare(ref.image, img, &ref.coverage));
    si.sources.push_back(source);
  }
  return si;
}

/// The GE of one stage of a method, 0 if absent.
double stage_ge(const claims::MethodCost& m, const std::string& id) {
  for (const auto& s : m.stages)
    if (s.id == id) return s.count * s.gates.ge;
  return 0;
}

plot::Plot cost_plot(const SceneImages& si, const std::vector<claims::MethodCost>& costs) {
  plot::Plot p;
  p.title = "Image error against hardware cost, " + si.scene;
  p.xlabel = "gate equivalents (thousands)";
  p.ylabel = "RMSE against the reference (8-bit levels)";
  p.ymin = 0;
  p.legend_outside = true;
  double cosn_ge = 0;
  for (const auto& c : costs)
    if (c.name == "conventional") cosn_ge = stage_ge(c, "cosn");
  plot::Series with, alone;
  with.label = "complete method (its specular model)";
  with.points = true;
  alone.label = "its normal path with exact cos^n";
  alone.points = true;
  for (std::size_t i = 0; i < kSheet.size(); ++i)
    for (const std::string& row : kSheet[i].second)
      for (const auto& c : costs) {
        if (c.name != row || !c.complete) continue;
        with.x.push_back(c.ge / 1000);
        with.y.push_back(si.metrics[i].second.overall.rmse);
        with.point_labels.push_back(c.name);
        // The same normal path with exact cos^n: fig3_6 swapped for cosn in the cost.
        const std::string normals = kSheet[i].first.normals;
        if (kSheet[i].first.specular == "blinn" || normals == "baseline") continue;
        for (std::size_t j = 0; j < si.metrics.size(); ++j)
          if (si.metrics[j].first.normals == normals && si.metrics[j].first.specular == "blinn") {
            alone.x.push_back((c.ge - stage_ge(c, "fig3_6") + cosn_ge) / 1000);
            alone.y.push_back(si.metrics[j].second.overall.rmse);
            alone.point_labels.push_back(c.name + " + cos^n");
          }
      }
  p.series.push_back(with);
  p.series.push_back(alone);
  return p;
}

} // namespace

int cmd_report(const ReportOptions& ro) {
  using namespace report;
  claims::SpeedResults storage;
  claims::Options options;
  as_usage_error("--bench", [&] {
    options = claims::make_options(ro.bench, ro.quick ? std::min(ro.samples, 2001) : ro.samples, storage, !ro.formulas);
  });
  // The folder only once the options are good: a bad --bench leaves none.
  const fs::path dir = ro.out;
  {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
      throw UsageError(fmt::format("--out {}: cannot create the folder ({})", ro.out,
                                   ec ? ec.message() : "a file of that name exists"));
  }
  // The quick look renders C10's triangle from the formulas (the hardware
  // images of the contact sheet stay, at a quarter of the size).
  const claims::MethodRenderer renderer = options.renderer;
  if (ro.quick) {
    options.span_samples = 20;
    options.renderer = {};
  }
  Progress progress("report");
  const claims::Evaluation ev = claims::evaluate(options);
  const auto costs = claims::method_costs();

  Output out;
  Doc d;
  d.heading(1, "Dembitsky (VNTU, 2025), measured: errors, CPU speed, hardware cost", "top");
  d.para("This page compares the methods of O. M. Dembitsky's thesis High-performance software and hardware for "
         "rendering graphic scenes with the conventional way, on three counts: their error (the formulas in double "
         "and the simulated fixed-point hardware), their speed as software on a CPU, and their cost as hardware. "
         "It is generated by hwsim report; regenerate it with:");
  d.code("cmake --build build --target hwsim cpu_bench\n"
         "scripts/synth-ice40.sh   # optional, minutes a method: the FPGA section's data; then build hwsim again\n"
         "build/bench/cpu_bench --summary cpu_bench.json   # optional: Google Benchmark timings\n"
         "build/hwsim report --out docs/report --bench cpu_bench.json");
  const bool hw_images = static_cast<bool>(renderer);
  if (!hw_images)
    d.para("Images in this version come from each method's formulas in double (the normal path and specular model "
           "the hardware implements, without its fixed-point rounding): the simulated render pipeline is not "
           "wired into the report yet. The claims and costs are complete.");
  d.contents();

  claims_section(d, ev);
  speed_section(d, ev.speed);
  cost_section(d, costs);
  const std::string synth_text = embedded_synth_data();
  hardware_section(d, read_synth_data(synth_text, "docs/report/synth-ice40.json"), costs);

  d.heading(2, "Plots", "plots");
  const int n = ro.quick ? 201 : 801, hw_n = ro.quick ? 41 : 201;
  const auto back = [](const std::vector<std::string>& ids) {
    std::string s;
    for (const auto& id : ids) s += (s.empty() ? "" : ", ") + Doc::link(id, "claim-" + id);
    return "For " + s + " (the " + Doc::link("claims table", "claims") + ").";
  };
  d.heading(3, "Approximation error against its input", "plot-approx");
  d.anchor("plot-inv-sqrt");
  d.para(back({"C1", "C2"}));
  out.svg("approx_inv_sqrt.svg", inv_sqrt_plot(n, hw_n));
  d.figure("approx_inv_sqrt.svg", "1/sqrt(2+z) of §2.1: the printed first- and second-order sets, fitted sets, "
                                  "and the fig2_5 schematic at 16 fraction bits (dashed).");
  d.anchor("plot-h");
  d.para(back({"C4", "C5"}));
  out.svg("approx_h.svg", h_plot(n, hw_n));
  d.figure("approx_h.svg", "h(r) of §2.2: the printed cubic, fitted quadratics and cubics, and the h schematic "
                           "(dashed).");
  d.anchor("plot-arccos");
  d.para(back({"C8"}));
  out.svg("approx_arccos.svg", arccos_plot(n, hw_n));
  d.figure("approx_arccos.svg", "arccos of Table 3.1 (§3.2), piecewise: as printed and fitted, and the fig3_3 "
                                "schematic (dashed). The last row, [0.96, 1], is not a fit.");

  d.heading(3, "Specular models against cos^n γ", "plot-specular");
  for (const double nn : {10.0, 50.0, 100.0}) {
    const std::string f = fmt::format("specular_n{}.svg", nn);
    out.svg(f, specular_plot(nn, ro.quick ? 121 : 481));
    d.figure(f, fmt::format("The specular models against the exact cos^n γ for n = {}.", nn));
  }

  d.heading(3, "Error against fraction bits", "plot-bits");
  std::vector<std::string> bit_notes;
  const std::vector<int> fracs = ro.quick ? std::vector<int>{8, 16} : std::vector<int>{8, 10, 12, 14, 16, 18, 20};
  out.svg("frac_bits.svg", frac_bits_plot(ro.quick ? 6 : 120, fracs, bit_notes));
  d.figure("frac_bits.svg", "Each scheme swept (its sweep inputs, default parameters) at several --frac-bits: the "
                            "error falls with the word until it meets the approximation's own. Lines that coincide "
                            "within a pixel are drawn once, their labels listed together in the legend; each line "
                            "has its own marker at every measured width, so a line under another still shows.");
  if (!bit_notes.empty()) d.list(bit_notes);

  d.heading(2, "Rendered comparison", "images");
  d.para("Each complete method against the exact Blinn–Phong reference on the same pixels; beside each image its "
         "difference as a heat map (0 black … 16 levels and above pale yellow). " +
         back({"C10"}));
  std::vector<SceneImages> scenes;
  for (const std::string name : {"spheres", "teapot"}) {
    std::vector<std::vector<std::pair<std::string, std::string>>> cells;
    scenes.push_back(render_scene(name, ro.quick, renderer, out, cells));
    d.heading(3, name, "images-" + name);
    d.sheet(cells);
    std::vector<std::vector<std::string>> mt;
    for (std::size_t i = 0; i < scenes.back().metrics.size(); ++i) {
      const auto& [m, met] = scenes.back().metrics[i];
      mt.push_back({m.label(), scenes.back().sources[i], fmt::format("{:.3f}", met.overall.rmse),
                    fmt::format("{:.2f}", met.overall.psnr), std::to_string(met.overall.max_abs),
                    fmt::format("{:.4g}", met.overall.nmse), fmt::format("{:.2f} %", 100 * met.overall.over_1)});
    }
    d.table({"method", "image from", "RMSE", "PSNR dB", "max", "NMSE", "pixels > 1 level"}, mt);
  }
  d.heading(3, "Image error against cost", "plot-cost");
  for (const auto& si : scenes) {
    const std::string f = "cost_" + si.scene + ".svg";
    out.svg(f, cost_plot(si, costs));
    d.figure(f, "Image error (RMSE in 8-bit levels) against the method's gate equivalents, " + si.scene +
                    (hw_images ? " (quadratic, Horner shares the direct quadratic's image: Fig. 4.10 has no Fig. "
                                 "2.9b path, and the two differ only in rounding)."
                               : "; images from the methods' formulas in double."));
  }

  prior_art_section(d, ev);

  out.text.emplace_back("claims.json", claims::claims_json(ev.claims).dump(2) + "\n");
  out.text.emplace_back("synth-ice40.json", synth_text);
  out.text.emplace_back("cpu_timings.json", claims::speed_json(ev.speed).dump(2) + "\n");
  std::vector<std::string> files;
  for (const auto& [name, text] : out.text) files.push_back(name);
  for (const auto& [name, img] : out.png) files.push_back(name);
  d.heading(2, "Files", "files");
  d.para("Everything this page shows, written beside it by hwsim report: " + [&] {
    std::string s;
    for (const auto& f : files) s += (s.empty() ? "" : ", ") + f;
    return s;
  }() + ".");

  const auto page = d.finish();
  const std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>hwsim report: the thesis's methods measured</title>\n<style>\n"
      "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;line-height:1.4;color:#222}\n"
      "table{border-collapse:collapse;margin:1em 0;font-size:90%}\n"
      "th,td{border:1px solid #bbb;padding:4px 6px;vertical-align:top;text-align:left}\n"
      "th{background:#eee}\ntd.holds{background:#d7f0d7;font-weight:bold}\n"
      "td.fails{background:#f6d3d3;font-weight:bold}\ntd.conditional{background:#f7ecc8;font-weight:bold}\n"
      "td.inconclusive{background:#dde4f0;font-weight:bold}\n"
      "figure{margin:1em 0}\nfigcaption{font-size:90%;color:#444}\nimg{max-width:100%}\n"
      "table.sheet td{border:none}\n"
      "pre{background:#f4f4f4;padding:8px;overflow-x:auto}\nnav ul{margin:0.2em 0}\n</style>\n</head>\n<body>\n" +
      page.first + "</body>\n</html>\n";
  out.text.emplace_back("index.html", html);
  out.text.emplace_back("report.md", page.second);

  progress.stop();
  // Everything is computed: write (each file through a temporary, renamed).
  for (const auto& [name, img] : out.png) render::write_png(img, dir / name);
  for (const auto& [name, text] : out.text) write_file_atomic((dir / name).string(), text);
  std::cout << fmt::format("report: {} ({} files; open {})\n", dir.string(), out.text.size() + out.png.size(),
                           (dir / "index.html").string());
  return 0;
}

} // namespace hwsim::host
