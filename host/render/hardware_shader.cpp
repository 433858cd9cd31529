// The hardware span shader (fig4_10 per span and light) and the software
// Gouraud and adaptive shaders.
#include "host/render/hardware_shader.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace hwsim::render {

using schematics::Fig4_10Bench;

namespace {

dvec3 unit(const dvec3& v) {
  const double l = glm::length(v);
  return l > 0 ? v / l : dvec3(0);
}

schematics::subsystem::Vec3 arr(const dvec3& v) { return {v.x, v.y, v.z}; }

std::string light_name(std::size_t i) { return fmt::format("light {}", i + 1); }

} // namespace

void HardwareStats::add(const HardwareStats& o) {
  clocks += o.clocks;
  runs += o.runs;
  segments += o.segments;
  pixels += o.pixels;
  pixel_runs += o.pixel_runs;
  suspended += o.suspended;
  max_n_rounding = std::max(max_n_rounding, o.max_n_rounding);
}

schematics::Params fig4_10_params(const HardwareOptions& o) {
  schematics::Params p;
  for (const std::string& item : o.params) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument(fmt::format("--param '{}': expected NAME=VALUE", item));
    p.values[item.substr(0, eq)] = item.substr(eq + 1);
  }
  p.values["method"] = o.method;
  p.values["brdf"] = o.brdf;
  p.scheduling = o.scheduling;
  return p;
}

void check_hardware_scene(const Scene& scene, const HardwareOptions& o) {
  try {
    (void)schematics::parse_method(o.method);
    (void)schematics::parse_brdf(o.brdf);
  } catch (const schematics::InputError& e) {
    throw std::invalid_argument(e.what());
  }
  // A problem names the scene file and the line to change.
  const auto at = [&](int line, int other = 0) {
    const int l = line > 0 ? line : other;
    return l > 0 ? fmt::format("{}:{}", scene.file, l) : scene.file;
  };
  const bool angular = o.method == "angular";
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    if (l.kind == "point" && angular && !o.point_light_centre)
      throw std::invalid_argument(
          fmt::format("{}: {} is a point light, and the angular method needs L and H constant over a span "
                      "(Figs. 3.1, 3.2, 3.5 assume a directional light); use another method, a directional light, or "
                      "--point-light centre to hold L and H at each span's centre",
                      at(l.line), light_name(i)));
  }
  // The words the set-up loads, as the subsystem declares them: a value
  // passes if it rounds (to nearest, ties to even, as the set-up rounds) to
  // a word of its port's format — not a rounder bound beside it.
  HardwareOptions formats_of = o;
  formats_of.scheduling = Scheduling::levelised; // the formats are the same, nothing to compile
  schematics::Instance inst;
  try {
    inst = schematics::instantiate("fig4_10", fig4_10_params(formats_of));
  } catch (const schematics::InputError& e) {
    throw std::invalid_argument(e.what());
  }
  const auto port = [&](const char* name) {
    for (const auto& p : inst.top->ports())
      if (p.name == name) return p;
    throw std::logic_error(std::string("fig4_10 has no port ") + name);
  };
  const schematics::PortSpec amb_p = port("ambient"), kd_p = port("kd"), ks_p = port("ks"), n_p = port("n");
  const auto fits = [](double x, Format f) {
    return x >= 0 && !from_double(x, f, Quant::round_half_even, Overflow::saturate).overflow;
  };
  const auto beyond = [](const schematics::PortSpec& p) {
    return fmt::format("the word {} holds at most {}", p.format.str(), p.format.max_value());
  };
  const std::vector<Material> fallback{Material{}};
  const auto& mats = scene.materials.empty() ? fallback : scene.materials;
  for (const Material& m : mats) {
    const long n = std::lround(m.n);
    if (n < n_p.lo || n > n_p.hi)
      throw std::invalid_argument(fmt::format("{}: material '{}': n = {} does not fit the {}-bit exponent register "
                                              "(1–{}; --param n_bits=10 allows up to 1023)",
                                              at(m.line), m.name, m.n, n_p.format.width, n_p.hi));
    const dvec3 amb = ambient_term(m, scene.ambient_light);
    for (int c = 0; c < 3; ++c)
      if (!fits(amb[c], amb_p.format))
        throw std::invalid_argument(fmt::format("{}: material '{}': ka·I_a·ambient = {} is beyond BVIK's ambient "
                                                "word ({})",
                                                at(m.line, scene.ambient_line), m.name, amb[c], beyond(amb_p)));
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      const Light& l = scene.lights[i];
      const dvec3 kd = m.kd * l.colour * m.diffuse, ks = m.ks * l.colour * m.specular;
      for (int c = 0; c < 3; ++c) {
        if (!fits(kd[c], kd_p.format))
          throw std::invalid_argument(fmt::format("{}: material '{}' under {}: kd·I_d·diffuse = {} is beyond BVDS's "
                                                  "kd word ({})",
                                                  at(m.line, l.line), m.name, light_name(i), kd[c], beyond(kd_p)));
        // The specular block takes ks·I_s in [0, 1] (its word holds more).
        if (ks[c] > ks_p.hi || !fits(ks[c], ks_p.format))
          throw std::invalid_argument(fmt::format(
              "{}: material '{}' under {}: ks·I_s·specular = {} is beyond the specular block's [0, {}] (RG3–RG5)",
              at(m.line, l.line), m.name, light_name(i), ks[c], ks_p.hi));
      }
    }
  }
}

// --------------------------------------------------------------- hardware ----

HardwareShader::HardwareShader(const HardwareOptions& o, std::shared_ptr<HardwareFrame> frame)
    : frame_(std::move(frame)), px_(3 * Fig4_10Bench::max_m) {
  const bool lanes = ((o.lanes > 1 && o.host_scope_width == 0) || o.traced_lane) && !o.blocks;
  if (o.host_scope_width > 0) {
    // As schematics::instantiate builds it, with the host's scope added
    // beside the subsystem before the netlist is elaborated.
    schematics::Params p = fig4_10_params(o);
    if (lanes) p.scheduling = Scheduling::levelised; // (as below)
    inst_.sim = std::make_unique<Simulator>(1000, p.scheduling);
    inst_.top = schematics::find("fig4_10")->make(*inst_.sim, p);
    hw_ = &static_cast<Fig4_10Bench&>(*inst_.top);
    host_ = std::make_unique<HostScope>(*inst_.sim, inst_.top->device(), o.host_scope_width);
    inst_.sim->elaborate();
  } else {
    // The lanes' template only loads, settles and is read: the levelised
    // schedule, nothing compiled for one instance.
    HardwareOptions one = o;
    if (lanes) one.scheduling = Scheduling::levelised;
    inst_ = schematics::instantiate("fig4_10", fig4_10_params(one));
    hw_ = &static_cast<Fig4_10Bench&>(*inst_.top);
  }
  if (o.blocks && frame_) check_ = std::make_unique<host::BlockCheck>(*inst_.top);
  if (lanes) lanes_ = std::make_unique<schematics::BenchLanes>(*inst_.top, o.traced_lane ? 1 : o.lanes);
  traced_lane_ = lanes && o.traced_lane;
}

HardwareShader::~HardwareShader() {
  if (!frame_) return;
  const std::lock_guard lock(frame_->mutex);
  frame_->stats.add(stats_);
  if (check_) frame_->blocks = check_->stats(); // --blocks renders on one shader
}

void HardwareShader::shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) {
  if (queue(span, ctx, out)) return flush();
  const int m = ctx.m;
  // Spans of more than 256 pixels go in nearly equal segments, none shorter
  // than 128 pixels; the end normals of a cut are the walked (screen-linear)
  // values there, as the reference interpolates them.
  const int count = (m + Fig4_10Bench::max_m - 1) / Fig4_10Bench::max_m;
  for (int k = 0; k < count; ++k) {
    const int a = static_cast<int>(static_cast<long>(m) * k / count);
    const int b = static_cast<int>(static_cast<long>(m) * (k + 1) / count) - 1;
    shade_segment(segment(span, ctx, a, b, out));
  }
  if (frame_) frame_->pixels_done += static_cast<std::uint64_t>(m);
}

bool HardwareShader::queue(const Span& span, const SpanContext& ctx, std::span<RGB8> out) {
  if (!lanes_) return false;
  const int m = ctx.m;
  const int count = (m + Fig4_10Bench::max_m - 1) / Fig4_10Bench::max_m; // (as shade() cuts it)
  for (int k = 0; k < count; ++k) {
    const int a = static_cast<int>(static_cast<long>(m) * k / count);
    const int b = static_cast<int>(static_cast<long>(m) * (k + 1) / count) - 1;
    queued_.push_back(segment(span, ctx, a, b, out));
  }
  return true;
}

void HardwareShader::flush() {
  if (queued_.empty()) return;
  std::size_t at = 0; // the segment a failure belongs to
  try {
    lanes_->run(
        queued_.size(),
        [&](std::size_t j, int step, schematics::Bench&, bool again) {
          Segment& s = queued_[j];
          // (read_pixels takes the span's length: nothing to load again)
          if (again || static_cast<std::size_t>(step) == s.runs.size()) return false;
          at = j;
          if (host_ && step == 0) host_->segment(s.y, s.x0, s.a);
          hw_->load_span(s.runs[static_cast<std::size_t>(step)]);
          s.highlight.push_back(hw_->highlight() ? 1 : 0);
          return true;
        },
        [&](std::size_t j, int step, schematics::Bench&, std::uint64_t clocks) {
          at = j;
          const Segment& s = queued_[j];
          stats_.clocks += clocks;
          if (!s.highlight[static_cast<std::size_t>(step)]) stats_.suspended += static_cast<std::uint64_t>(s.pixels);
          if (static_cast<std::size_t>(step) + 1 < s.runs.size()) return;
          if (!hw_->read_pixels(px_.data(), s.runs.back().m)) throw std::runtime_error("");
          for (int i = 0; i < s.pixels; ++i) s.out[i] = {px_[3 * i], px_[3 * i + 1], px_[3 * i + 2]};
          stats_.segments += 1;
          stats_.runs += s.runs.size();
          stats_.pixels += static_cast<std::uint64_t>(s.pixels);
          stats_.pixel_runs += s.runs.size() * static_cast<std::uint64_t>(s.pixels);
          if (frame_) frame_->pixels_done += static_cast<std::uint64_t>(s.pixels);
        },
        schematics::Fig4_10Bench::kMaxClocks, schematics::BenchLanes::Reads::state, // (the pixels are FB's record)
        traced_lane_ ? schematics::BenchLanes::Show([&](std::size_t, int) { return inst_.top.get(); })
                     : schematics::BenchLanes::Show());
  } catch (const std::exception&) {
    // The segment that failed, again on the one instance: its message is
    // the one a render on one instance gives.
    const Segment s = queued_[at];
    queued_.clear();
    lanes_->lanes().get(0); // (a whole lane's state: the bench holds only some of one)
    shade_segment(s);
    throw;
  }
  queued_.clear();
}

HardwareShader::Segment HardwareShader::segment(const Span& span, const SpanContext& ctx, int a, int b,
                                                std::span<RGB8> out) {
  const int m = ctx.m;
  const Material& mat = *ctx.material;
  const auto at = [&](int i) { return m > 1 ? static_cast<double>(i) / (m - 1) : 0.0; };
  const double ta = at(a), tb = at(b);
  const dvec3 na = ctx.n_walked[0] + (ctx.n_walked[1] - ctx.n_walked[0]) * ta;
  const dvec3 nb = ctx.n_walked[0] + (ctx.n_walked[1] - ctx.n_walked[0]) * tb;
  const dvec3 wa = span.wl + (span.wr - span.wl) * ta, wb = span.wl + (span.wr - span.wl) * tb;
  Segment seg;
  seg.y = span.y;
  seg.x0 = span.xl + a;
  seg.x1 = span.xl + b;
  seg.a = a;
  seg.pixels = b - a + 1;
  seg.out = out.data() + a;
  const int pixels = seg.pixels;
  SpanInput s;
  s.m = std::max(2, pixels); // a one-pixel span runs as two equal pixels
  s.na = arr(na);
  s.nb = arr(pixels > 1 ? nb : na);
  s.v = arr(unit(ctx.v[0] + ctx.v[1]));
  const long n = std::lround(mat.n);
  s.n = static_cast<double>(n);
  stats_.max_n_rounding = std::max(stats_.max_n_rounding, std::fabs(mat.n - static_cast<double>(n)));
  const std::size_t lights = ctx.lights.size();
  const std::size_t runs = std::max<std::size_t>(1, lights);
  for (std::size_t k = 0; k < runs; ++k) {
    s.first = k == 0;
    s.last = k + 1 == runs;
    s.ambient = arr(k == 0 ? ambient_term(mat, ctx.ambient_light) : dvec3(0));
    if (lights == 0) {
      s.la = s.lb = {0, 0, 1};
      s.kd = s.ks = {0, 0, 0};
    } else {
      const LightAtEnds& l = ctx.lights[k];
      if (l.point) {
        s.la = arr(l.light->position - wa);
        s.lb = arr(pixels > 1 ? l.light->position - wb : l.light->position - wa);
      } else {
        s.la = s.lb = arr(l.l[0]);
      }
      s.kd = arr(mat.kd * l.colour * mat.diffuse);
      s.ks = arr(mat.ks * l.colour * mat.specular);
    }
    seg.runs.push_back(s);
  }
  return seg;
}

void HardwareShader::shade_segment(const Segment& seg) {
  const int pixels = seg.pixels;
  if (check_)
    check_->set_where(seg.x0 == seg.x1 ? fmt::format("row {}, pixel {}", seg.y, seg.x0)
                                       : fmt::format("row {}, pixels {}–{}", seg.y, seg.x0, seg.x1));
  if (host_) host_->segment(seg.y, seg.x0, seg.a);
  for (const SpanInput& s : seg.runs) {
    try {
      stats_.clocks += hw_->run_span(s);
      if (check_) check_->finish();
    } catch (const schematics::InputError& e) {
      throw std::runtime_error(fmt::format("span at row {}, pixels {}–{}: {}", seg.y, seg.x0, seg.x1, e.what()));
    }
    if (!hw_->highlight()) stats_.suspended += static_cast<std::uint64_t>(pixels);
  }
  if (!hw_->read_pixels(px_.data()))
    throw std::runtime_error(fmt::format("span at row {}, pixels {}–{}: the subsystem did not write every pixel once",
                                         seg.y, seg.x0, seg.x1));
  for (int i = 0; i < pixels; ++i) seg.out[i] = {px_[3 * i], px_[3 * i + 1], px_[3 * i + 2]};
  stats_.segments += 1;
  stats_.runs += seg.runs.size();
  stats_.pixels += static_cast<std::uint64_t>(pixels);
  stats_.pixel_runs += seg.runs.size() * static_cast<std::uint64_t>(pixels);
}

ShaderFactory hardware_factory(const HardwareOptions& o, std::shared_ptr<HardwareFrame> frame) {
  return [o, frame] { return std::make_unique<HardwareShader>(o, frame); };
}

std::pair<double, bool> prepare_lanes(const HardwareOptions& o) {
  const HardwareShader probe(o, nullptr);
  if (probe.lanes() == nullptr) return {0.0, false};
  return {probe.lanes()->lanes().build_seconds(), probe.lanes()->lanes().library().built};
}

// ---------------------------------------------------------------- Gouraud ----

namespace {

dvec3 vertex_view(const Viewer& v, const dvec3& p) { return v.distant ? v.direction : unit(v.position - p); }
dvec3 vertex_light(const LightAtEnds& l, const dvec3& p) {
  return l.point ? unit(l.light->position - p) : unit(l.light->direction);
}

} // namespace

void GouraudShader::shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) {
  const ScreenTriangle& t = *ctx.triangle;
  const Material& mat = *ctx.material;
  dvec3 I[3];
  for (int k = 0; k < 3; ++k) {
    const dvec3 N = unit(t.v[k].normal), P = t.v[k].world, V = vertex_view(ctx.viewer, P);
    I[k] = ambient_term(mat, ctx.ambient_light);
    for (const LightAtEnds& l : ctx.lights) {
      const LightTerms lt = light_terms(N, vertex_light(l, P), V, mat, l.colour, l.colour, model_);
      I[k] += lt.diffuse + lt.specular;
    }
  }
  // Barycentric coordinates of the pixel centre in the snapped screen
  // triangle: screen-linear, as the edge walk's interpolation is.
  const double x0 = t.v[0].screen.x, y0 = t.v[0].screen.y, x1 = t.v[1].screen.x, y1 = t.v[1].screen.y;
  const double x2 = t.v[2].screen.x, y2 = t.v[2].screen.y;
  const double d = (y1 - y2) * (x0 - x2) + (x2 - x1) * (y0 - y2);
  const double y = span.y;
  for (int i = 0; i < ctx.m; ++i) {
    const double x = span.xl + i;
    const double b0 = ((y1 - y2) * (x - x2) + (x2 - x1) * (y - y2)) / d;
    const double b1 = ((y2 - y0) * (x - x2) + (x0 - x2) * (y - y2)) / d;
    const dvec3 c = b0 * I[0] + b1 * I[1] + (1 - b0 - b1) * I[2];
    out[static_cast<std::size_t>(i)] = {to_8bit(c.r), to_8bit(c.g), to_8bit(c.b)};
  }
}

// --------------------------------------------------------------- adaptive ----

bool AdaptiveShader::choose_phong(const ScreenTriangle& t, const SpanContext& ctx, AdaptiveRule rule) {
  constexpr double opt_m = 0.9, opt_q = 0.004, opt_p = 0.008;
  dvec3 n[3];
  for (int k = 0; k < 3; ++k) n[k] = unit(t.v[k].normal);
  const int pairs[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  for (const auto& pr : pairs) {
    const double mij = glm::dot(n[pr[0]], n[pr[1]]);
    if (rule == AdaptiveRule::literal ? std::fabs(mij) > opt_m : mij < opt_m) return true;
  }
  for (const LightAtEnds& l : ctx.lights) {
    double q[3], p[3];
    for (int k = 0; k < 3; ++k) {
      const dvec3 P = t.v[k].world, L = vertex_light(l, P), V = vertex_view(ctx.viewer, P);
      const dvec3 H = rule == AdaptiveRule::literal ? L + V : unit(L + V);
      q[k] = glm::dot(n[k], H);
      p[k] = glm::dot(n[k], L);
    }
    for (const auto& pr : pairs)
      if (std::fabs(q[pr[0]] - q[pr[1]]) > opt_q) return true;
    for (const auto& pr : pairs)
      if (std::fabs(p[pr[0]] - p[pr[1]]) > opt_p) return true;
  }
  return false;
}

void AdaptiveShader::shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) {
  if (choose_phong(*ctx.triangle, ctx, rule_)) {
    if (counts_) ++counts_->phong_spans;
    phong_.shade(span, ctx, out);
  } else {
    if (counts_) ++counts_->gouraud_spans;
    gouraud_.shade(span, ctx, out);
  }
}

} // namespace hwsim::render
