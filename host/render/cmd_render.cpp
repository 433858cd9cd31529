// `hwsim render`: a scene through the simulated shading subsystem (fig4_10)
// or a software method, beside the float reference; images, a difference
// heat map, a report, and a VCD of a window of pixels.
//
// Stages: scene → transform and edge walk (once, shared) → the reference's
// frame → the method's frame (the hardware on N threads, one fig4_10 per
// thread, built once) → metrics over the covered pixels → the traced pass
// (the spans touching the VCD window, again, on one traced instance) →
// every output file, each into a temporary opened before the render began,
// all renamed into place together at the end (or none, on an error or an
// interrupt: host/io/output.hpp).
#include "host/cli/commands.hpp"
#include "host/cli/progress.hpp"
#include "host/cli/trace.hpp"
#include "host/image/image.hpp"
#include "host/io/output.hpp"
#include "host/render/hardware_shader.hpp"
#include "host/render/raster.hpp"
#include "host/render/reference.hpp"
#include "host/render/render_summary.hpp"
#include "host/render/render_support.hpp"
#include "host/render/scene.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <tuple>
#include <vector>

namespace hwsim::host {

namespace fs = std::filesystem;
using render::Frame;
using render::Scene;
using render::Window;

namespace {

const std::vector<std::string> kHardware{"baseline", "bisect", "quadratic", "fwd-diff", "angular"};
const std::vector<std::string> kSoftware{"gouraud", "adaptive"};
const std::vector<std::string> kBrdfs{"phong", "blinn", "cq2", "cq7", "lyon4", "lyon8", "schlick"};

bool one_of(const std::string& s, const std::vector<std::string>& v) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// An output given to render: its extension checked, and opened now (its
// temporary made, or the device opened), so that one that cannot be written
// fails the command before anything is rendered.
std::unique_ptr<io::OutputFile> open_output(const std::string& path, const char* option, const char* ext) {
  if (path.empty()) return nullptr;
  if (!path.ends_with("/") && fs::path(path).extension() != ext)
    throw UsageError(fmt::format("{} {}: the file name must end in {}", option, clip(path), ext));
  return std::make_unique<io::OutputFile>(option, path);
}

/// A shader that forwards to one it does not own (the traced instance).
class Borrowed final : public render::SpanShader {
public:
  explicit Borrowed(render::SpanShader& s) : s_(s) {}
  void shade(const render::Span& span, const render::SpanContext& ctx, std::span<render::RGB8> out) override {
    s_.shade(span, ctx, out);
  }
  bool queue(const render::Span& span, const render::SpanContext& ctx, std::span<render::RGB8> out) override {
    return s_.queue(span, ctx, out);
  }
  void flush() override { s_.flush(); }

private:
  render::SpanShader& s_;
};

} // namespace

int cmd_render(const RenderCmdOptions& o) {
  // Where the command's time goes, stage by stage: the report's "time"
  // (key_s) and the text's "time:" line (label).
  std::vector<RenderLap> laps;
  auto t_lap = std::chrono::steady_clock::now();
  const auto lap = [&](const char* key, const char* label, bool in_text = true) {
    const auto now = std::chrono::steady_clock::now();
    laps.push_back({key, label, std::chrono::duration<double>(now - t_lap).count(), in_text});
    t_lap = now;
    return laps.back().s;
  };
  // ---- options, all checked before anything is computed or written ----
  const bool default_job = o.scene.empty();
  const std::string scene_name = default_job ? "default" : o.scene;
  const bool hardware = one_of(o.method, kHardware);
  if (!hardware && !one_of(o.method, kSoftware))
    throw UsageError(
        fmt::format("--method '{}': unknown (hardware: {}; software: {})", o.method, list(kHardware), list(kSoftware)));
  if (!one_of(o.brdf, kBrdfs)) throw UsageError(fmt::format("--brdf '{}': unknown (models: {})", o.brdf, list(kBrdfs)));
  if (!hardware && o.brdf != "phong" && o.brdf != "blinn")
    throw UsageError(
        fmt::format("--brdf '{}': the software method {} shades with the exact phong or blinn lobe", o.brdf, o.method));
  if (o.ref_interp != "linear" && o.ref_interp != "slerp")
    throw UsageError(fmt::format("--ref-interp '{}': linear or slerp", o.ref_interp));
  if (o.adaptive_rule != "corrected" && o.adaptive_rule != "literal")
    throw UsageError(fmt::format("--adaptive-rule '{}': corrected or literal", o.adaptive_rule));
  if (!o.point_light.empty() && o.point_light != "centre")
    throw UsageError(fmt::format("--point-light '{}': the only choice is centre", o.point_light));
  if (!hardware && (!o.vcd.empty() || !o.vcd_window.empty() || !o.params.empty() || o.blocks))
    throw UsageError(
        fmt::format("--vcd, --vcd-window, --param and --blocks are for the hardware methods, not {}", o.method));
  if (!o.vcd_window.empty() && o.vcd.empty() && !default_job) throw UsageError("--vcd-window needs --vcd FILE");
  if (o.width < 0 || o.height < 0) throw UsageError("--width and --height are positive");
  if (o.threads < 0) throw UsageError("--threads is 0 (every core) or more");
  if (!o.ref_exr.empty() && !render::image_module_built())
    throw UsageError(fmt::format("--ref-exr {}: {}", clip(o.ref_exr), render::kNoImageModule));

  // The scene first: outputs are named after it.
  Scene scene;
  try {
    scene = render::load_scene(scene_name);
  } catch (const render::SceneError& e) {
    throw UsageError(e.what());
  }
  // A perspective frame's clip edge x = width is itself a screen address.
  const int max_size = scene.camera.kind == "screen" ? render::kMaxScreenAddress + 1 : render::kMaxScreenAddress;
  for (const auto& [option, v] : {std::pair{"--width", o.width}, std::pair{"--height", o.height}})
    if (v > max_size)
      throw UsageError(fmt::format("{} {}: a {} camera's image is 1…{} pixels (12-bit screen addresses{})", option, v,
                                   scene.camera.kind, max_size,
                                   scene.camera.kind == "screen" ? "" : "; its clip edge at x = width is one"));
  if (o.width > 0) scene.camera.width = o.width;
  if (o.height > 0) scene.camera.height = o.height;

  // Outputs: as given; with none given, the image set into out/ (and, for the
  // default job, the VCD into waveforms/).
  std::string out = o.out, ref = o.ref, diff = o.diff, report = o.report, vcd = o.vcd;
  const bool none = out.empty() && ref.empty() && diff.empty() && report.empty() && o.ref_exr.empty() && vcd.empty();
  const std::string stem = fs::path(scene_name).stem().string();
  if (none) {
    out = "out/" + stem + ".png";
    ref = "out/" + stem + "-ref.png";
    diff = "out/" + stem + "-diff.png";
    report = "out/" + stem + ".json";
    if (default_job && hardware) vcd = "waveforms/" + stem + ".vcd";
  }
  // Every output is opened now and committed together at the end: all of
  // them in place, or (after an error or an interrupt) none.
  const auto out_file = open_output(out, "--out", ".png");
  const auto ref_file = open_output(ref, "--ref", ".png");
  const auto diff_file = open_output(diff, "--diff", ".png");
  const auto report_file = open_output(report, "--report", ".json");
  const auto exr_file = open_output(o.ref_exr, "--ref-exr", ".exr");
  VcdRequest req;
  req.path = vcd;
  req.globs = o.vcd_signals;
  req.reals = o.vcd_reals;
  Trace::Files vcd_files;
  if (!vcd.empty()) {
    if (fs::path(vcd).extension() != ".vcd" && !vcd.ends_with("/"))
      throw UsageError(fmt::format("--vcd {}: the file name must end in .vcd", clip(vcd)));
    vcd_files = Trace::open_files(vcd, "--vcd");
  }
  {
    // Two outputs onto one file would leave one of them (which, by chance).
    const io::OutputFile* files[] = {out_file.get(), ref_file.get(),      diff_file.get(),     report_file.get(),
                                     exr_file.get(), vcd_files.vcd.get(), vcd_files.gtkw.get()};
    for (std::size_t i = 0; i < std::size(files); ++i)
      for (std::size_t k = 0; k < i; ++k)
        if (files[i] && files[k] && !files[i]->in_place() &&
            fs::path(files[i]->target()).lexically_normal() == fs::path(files[k]->target()).lexically_normal())
          throw UsageError(fmt::format("{} {}: the same file as {} {}", files[i]->option(), clip(files[i]->path()),
                                       files[k]->option(), clip(files[k]->path())));
  }

  // PNGs go through libpng; only an EXR (--ref-exr) needs the image module,
  // OpenImageIO and the ~260 libraries Debian's build brings, all bound at
  // load: 0.2–0.55 s of one core. A core the render leaves idle loads it
  // meanwhile; with every core rendering, loading it beside the render's
  // threads slows them by as much or more (docs/PERFORMANCE.md), so then it
  // is loaded when the EXR is written.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  // --blocks renders on one instance: a block's counts depend on what its
  // instance computed before (registers a span does not reload), so with
  // bands taken by whichever thread is free they would change run to run.
  const int method_threads = o.blocks ? 1 : o.threads;
  const unsigned threads_used = static_cast<unsigned>(method_threads > 0 ? method_threads : cores);
  std::optional<render::ImageModulePreload> preload;
  const bool exr = !o.ref_exr.empty();

  render::HardwareOptions hw;
  hw.method = o.method;
  hw.brdf = o.brdf;
  hw.params = o.params;
  // The schedule: by default the compiled one in lanes (a one-instance part
  // of the render — the traced pass, --blocks — levelised).
  const bool auto_schedule = o.scheduling.empty();
  hw.scheduling =
      auto_schedule ? (o.lanes > 1 ? Scheduling::levelised : Scheduling::compiled) : scheduling_of(o.scheduling);
  hw.lanes = (auto_schedule || hw.scheduling == Scheduling::compiled) && !o.blocks ? o.lanes : 0;
  hw.point_light_centre = o.point_light == "centre";
  hw.blocks = o.blocks;
  std::string schedule_note;
  double build_s = 0;
  bool built = false;
  if (hardware) {
    try {
      render::check_hardware_scene(scene, hw);
      (void)schematics::instantiate("fig4_10", render::fig4_10_params(hw)); // every parameter checked
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    } catch (const schematics::InputError& e) {
      throw UsageError(e.what());
    }
    if (hw.lanes > 1) {
      try {
        std::tie(build_s, built) = render::prepare_lanes(hw);
      } catch (const std::exception& e) {
        if (!auto_schedule) throw std::runtime_error(e.what());
        std::string why = e.what();
        if (why.rfind("compiled schedule: ", 0) == 0) why.erase(0, 19);
        schedule_note = fmt::format("note: no compiled schedule ({}); the levelised schedule ran", why);
        hw.scheduling = Scheduling::levelised;
        hw.lanes = 0;
      }
    }
  }
  const std::string schedule = hw.lanes > 1                            ? "compiled"
                               : hw.scheduling == Scheduling::compiled ? "compiled"
                               : hw.scheduling == Scheduling::delta    ? "delta"
                                                                       : "levelised";
  // Only now: under --scheduling compiled the check above loaded the
  // netlist's library, which would have waited for the dynamic loader's
  // lock while the image module held it.
  if (threads_used < cores && exr) preload.emplace();

  // ---- the software half, once ----
  std::vector<render::ScreenTriangle> triangles;
  std::vector<render::Span> spans;
  try {
    triangles = render::transform(scene);
    spans = render::walk_triangles(triangles);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("{}: {}", scene.file, e.what()));
  } catch (const std::out_of_range& e) {
    throw UsageError(fmt::format("{}: {}", scene.file, e.what()));
  }
  Window win;
  if (!o.vcd_window.empty()) win = render::parse_window(o.vcd_window, scene.camera.width, scene.camera.height);

  // The angular schemes assume a distant viewer; every method and the
  // reference use one (V constant, toward the camera from the scene centre),
  // so differences come from shading alone.
  render::RenderOptions ropt;
  ropt.viewer = render::ViewerMode::distant;
  ropt.linear = !o.ref_exr.empty();
  render::ReferenceOptions refo;
  refo.model = o.brdf == "phong" ? render::LightingModel::phong : render::LightingModel::blinn;
  refo.interp = o.ref_interp == "slerp" ? render::NormalInterp::slerp : render::NormalInterp::linear;

  lap("setup", "set-up");
  const Frame rf = render::render_spans(scene, triangles, spans, render::reference_factory(refo), o.threads, ropt);
  const double ref_s = lap("reference", "reference");

  // ---- the method ----
  std::uint64_t total = 0;
  for (const auto& s : spans)
    if (s.y >= 0 && s.y < scene.camera.height) {
      const int l = std::max(s.xl, 0), r = std::min(s.xr, scene.camera.width - 1);
      if (l <= r) total += static_cast<std::uint64_t>(r - l + 1);
    }
  auto frame = std::make_shared<render::HardwareFrame>();
  auto counts = std::make_shared<render::AdaptiveCounts>();
  render::ShaderFactory factory;
  if (hardware) factory = render::hardware_factory(hw, frame);
  else if (o.method == "gouraud") factory = [m = refo.model] { return std::make_unique<render::GouraudShader>(m); };
  else
    factory = [refo, counts,
               rule = o.adaptive_rule == "literal" ? render::AdaptiveRule::literal : render::AdaptiveRule::corrected] {
      return std::make_unique<render::AdaptiveShader>(refo, rule, counts);
    };
  Frame tf;
  double wall = 0, cpu = 0;
  {
    Progress progress("render", frame->pixels_done, hardware ? total : 0);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      tf = render::render_spans(scene, triangles, spans, factory, method_threads, ropt);
    } catch (const std::runtime_error& e) {
      progress.stop();
      throw std::runtime_error(fmt::format("{} ({} method): {}", scene.name, o.method, e.what()));
    }
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu = tf.cpu_s; // the shading threads' alone
  }
  lap("method", hardware ? "simulation" : "method");
  const render::HardwareStats st = frame->stats;
  const render::Metrics mx = render::compare(rf.image, tf.image, &rf.coverage);
  lap("metrics", "metrics");

  // ---- the traced pass: the spans touching the window, on one instance ----
  std::unique_ptr<render::HardwareShader> traced;
  std::unique_ptr<Trace> trace;
  std::size_t traced_spans = 0;
  bool traced_in_lane = false, traced_built = false;
  double traced_build_s = 0;
  if (hardware && !vcd.empty()) {
    if (win.empty()) win = render::highlight_window(rf);
    std::vector<render::Span> wspans;
    for (const auto& s : spans)
      if (s.y >= win.y0 && s.y <= win.y1 && s.xr >= win.x0 && s.xl <= win.x1) wspans.push_back(s);
    traced_spans = wspans.size();
    render::HardwareOptions traced_hw = hw;
    traced_hw.lanes = 0;
    traced_hw.host_scope_width = scene.camera.width; // host.y, host.x, host.pixel: where each clock's pixel is
    // One instance under the schedule one instance takes: the levelised
    // schedule runs only what changed, faster than a lane's whole edge, and
    // needs no library of its own. With --vcd-lane, rendered in lanes, one
    // lane of its own shown to this instance (BenchLanes::show): the same
    // VCD, byte for byte; if that lane has no library, the instance itself.
    traced_hw.traced_lane = o.vcd_lane && hw.lanes > 1;
    if (traced_hw.traced_lane) {
      try {
        traced = std::make_unique<render::HardwareShader>(traced_hw, nullptr);
      } catch (const std::exception&) {
        traced_hw.traced_lane = false;
      }
    }
    if (!traced) traced = std::make_unique<render::HardwareShader>(traced_hw, nullptr);
    if (const auto* tl = traced->lanes(); tl != nullptr) {
      traced_in_lane = true;
      traced_build_s = tl->lanes().build_seconds();
      traced_built = tl->lanes().library().built;
    }
    // The host's scope whatever the globs choose of the subsystem (if they
    // choose nothing, the error says so).
    const auto& sigs = traced->hardware().sim().signals();
    if (!req.globs.empty() && std::any_of(sigs.begin(), sigs.end(), [&](const Signal* sg) {
          return &sg->owner() != traced->host_scope() && glob_match_any(req.globs, sg->path());
        }))
      req.globs.push_back("host.*");
    trace = std::make_unique<Trace>(traced->hardware(), req, "--vcd", std::move(vcd_files));
    const Frame wf = render::render_spans(
        scene, triangles, wspans, [&] { return std::make_unique<Borrowed>(*traced); }, 1, ropt);
    // The same spans give the same pixels whichever instance shades them.
    for (int y = win.y0; y <= win.y1; ++y)
      for (int x = win.x0; x <= win.x1; ++x)
        if (wf.coverage.covered[static_cast<std::size_t>(y) * wf.image.width + x] &&
            !(wf.image.at(x, y) == tf.image.at(x, y)))
          throw std::runtime_error(fmt::format("the traced pass shaded pixel ({}, {}) differently", x, y));
  }

  lap("traced", "traced pass");

  // ---- outputs ----
  if (exr) {
    try {
      render::ensure_image_module(); // or the write reports why not
    } catch (const std::exception&) {}
  }
  lap("library", "loading OpenImageIO", exr);
  // The images are independent of each other and of the VCD: written side
  // by side on the render's threads (PNG compression is ~25 ms an image),
  // the VCD finished meanwhile, each into its temporary. The first failure
  // in option order is reported.
  std::vector<std::function<void()>> jobs;
  if (out_file) jobs.push_back([&] { render::write_png(tf.image, *out_file); });
  if (ref_file) jobs.push_back([&] { render::write_png(rf.image, *ref_file); });
  if (diff_file)
    jobs.push_back(
        [&] { render::write_png(render::heat_map(rf.image, tf.image, o.diff_levels, &rf.coverage), *diff_file); });
  if (exr_file) jobs.push_back([&] { render::write_exr(rf.linear, *exr_file); });
  render::side_by_side(jobs, threads_used, [&] {
    if (trace) trace->finish();
  });
  lap("files", "files");

  const RenderSummary sum{.o = o,
                          .scene = scene,
                          .hardware = hardware,
                          .method = tf,
                          .metrics = mx,
                          .stats = st,
                          .counts = *counts,
                          .blocks = frame->blocks,
                          .reference_s = ref_s,
                          .wall = wall,
                          .cpu = cpu,
                          .threads_used = threads_used,
                          .schedule = schedule,
                          .lanes = hw.lanes,
                          .build_s = build_s,
                          .built = built,
                          .schedule_note = schedule_note,
                          .laps = laps,
                          .out = out,
                          .ref = ref,
                          .diff = diff,
                          .report = report,
                          .vcd = vcd,
                          .gtkw = trace ? trace->gtkw_path() : std::string(),
                          .traced = trace != nullptr,
                          .traced_in_lane = traced_in_lane,
                          .traced_build_s = traced_build_s,
                          .traced_built = traced_built,
                          .window = win,
                          .traced_spans = traced_spans};
  const nlohmann::json j = render_report(sum);
  if (report_file) report_file->write(j.dump(2) + "\n");
  // All in place together, or none: the old images never beside a new report.
  std::vector<io::OutputFile*> set{out_file.get(), ref_file.get(), diff_file.get(), report_file.get(), exr_file.get()};
  if (trace)
    for (io::OutputFile* f : trace->outputs()) set.push_back(f);
  io::commit(set);

  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << render_text(sum, j);
  return 0;
}

} // namespace hwsim::host
