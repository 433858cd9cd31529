// The speed half of the claims: the span workloads, the kernels by name, a
// short timing loop (repeated rounds, each kernel once a round in a shuffled
// order), the summary JSON that bench/cpu_bench writes and `hwsim claims
// --bench` reads, the ratios from the least disturbed runs with their
// spread, and how a spread is judged.
#include "host/report/claims.hpp"

#include "host/io/input.hpp"
#include "host/render/raster.hpp"
#include "host/render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <glm/glm.hpp>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

namespace hwsim::claims {

namespace {

using cpu::SpanIn;
using cpu::V3;

V3 to_v3(const glm::dvec3& v) {
  const glm::dvec3 u = glm::normalize(v);
  return {static_cast<float>(u.x), static_cast<float>(u.y), static_cast<float>(u.z)};
}

std::vector<SpanIn> scene_spans(const std::string& scene_name) {
  const render::Scene scene = render::load_scene(scene_name);
  const auto spans = render::walk_triangles(render::transform(scene));
  std::vector<SpanIn> out;
  out.reserve(spans.size());
  for (const render::Span& s : spans) {
    const int m = s.xr - s.xl + 1;
    if (m < 2 || glm::length(s.nl) == 0 || glm::length(s.nr) == 0) continue;
    out.push_back({to_v3(s.nl), to_v3(s.nr), m});
  }
  return out;
}

std::vector<SpanIn> pow2_of(std::vector<SpanIn> spans) {
  for (SpanIn& s : spans) {
    const int k = std::max(1, static_cast<int>(std::lround(std::log2(static_cast<double>(s.m - 1)))));
    s.m = (1 << k) + 1;
  }
  return spans;
}

template <void (*K)(const SpanIn&, V3*)> std::size_t run_pixels(const std::vector<SpanIn>& spans, V3* out) {
  std::size_t n = 0;
  for (const SpanIn& s : spans) {
    K(s, out + n);
    n += static_cast<std::size_t>(s.m);
  }
  return n;
}

template <V3 (*C)(V3, V3)> std::size_t run_centres(const std::vector<SpanIn>& spans, V3* out) {
  for (std::size_t i = 0; i < spans.size(); ++i) out[i] = C(spans[i].na, spans[i].nb);
  return spans.size();
}

// A kernel giving one normal per pixel (K), or one per span (C).
template <void (*K)(const SpanIn&, V3*)> Kernel per_pixel(const char* name, const char* what, bool pow2_only = false) {
  return {name, what, false, pow2_only, &run_pixels<K>};
}
template <V3 (*C)(V3, V3)> Kernel per_span(const char* name, const char* what) {
  return {name, what, true, false, &run_centres<C>};
}

/// Keeps the compiler from dropping the stores into `p` (GCC/Clang).
inline void clobber(const void* p) { __asm__ __volatile__("" : : "r"(p) : "memory"); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

std::optional<double> SpeedResults::ns(const std::string& w, const std::string& k) const {
  for (const Timing& t : timings)
    if (t.workload == w && t.kernel == k) return t.ns_per_item;
  return std::nullopt;
}

std::vector<std::string> workload_names() { return {"teapot", "triangle", "pow2"}; }

const std::vector<SpanIn>& workload(const std::string& name) {
  // Built once per process: the rasteriser's output for shipped scenes.
  static const std::vector<SpanIn> teapot = scene_spans("teapot");
  static const std::vector<SpanIn> triangle = scene_spans("thesis-triangle");
  static const std::vector<SpanIn> pow2 = pow2_of(teapot);
  if (name == "teapot") return teapot;
  if (name == "triangle") return triangle;
  if (name == "pow2") return pow2;
  throw std::invalid_argument("no workload '" + name + "' (workloads: teapot, triangle, pow2)");
}

std::size_t pixels_of(const std::vector<SpanIn>& spans) {
  std::size_t n = 0;
  for (const SpanIn& s : spans) n += static_cast<std::size_t>(s.m);
  return n;
}

const std::vector<Kernel>& kernels() {
  static const std::vector<Kernel> k{
      per_pixel<&cpu::lerp_sqrt>("lerp_sqrt", "linear interpolation, v/|v| with std::sqrt (the conventional way)"),
      per_pixel<&cpu::lerp_rsqrt>("lerp_rsqrt",
                                  "linear interpolation, v·rsqrt(v·v) with the fast reciprocal square root"),
      per_pixel<&cpu::bisect>("bisect", "binary angle division with the thesis's 1/sqrt(2+z) polynomial (§2.1)", true),
      per_pixel<&cpu::quad_direct>("quad_direct", "quadratic interpolation, N = (Gt + P)t + Q per pixel (§2.2)"),
      per_pixel<&cpu::quad_fwd>("quad_fwd", "quadratic interpolation by forward differences (§2.2)"),
      per_pixel<&cpu::angular>("angular", "spherical-angular recurrence N(t+1) = 2cos θ N(t) − N(t−1) (§3.3)"),
      per_span<&cpu::centre_sqrt>("centre_sqrt", "span centre normal (N_l + N_p)/|N_l + N_p| with std::sqrt"),
      per_span<&cpu::centre_poly>("centre_poly", "span centre normal h(N_l·N_p)·(N_l + N_p), second-order h (§2.2)"),
  };
  return k;
}

const Kernel& kernel(const std::string& name) {
  for (const Kernel& k : kernels())
    if (name == k.name) return k;
  throw std::invalid_argument("no kernel '" + name + "'");
}

std::string compiler_id() {
#if defined(__clang__)
  return fmt::format("Clang {}.{}.{}", __clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
  return fmt::format("GCC {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
  return "unknown compiler";
#endif
}

std::string build_flags() {
#ifdef HWSIM_CXX_FLAGS
  return HWSIM_CXX_FLAGS;
#else
  std::string f;
#ifdef __OPTIMIZE__
  f += "optimised (-O2 or higher)";
#else
  f += "not optimised";
#endif
#ifdef NDEBUG
  f += ", NDEBUG";
#endif
#ifdef __FAST_MATH__
  f += ", -ffast-math";
#endif
#if defined(__AVX2__)
  f += ", AVX2";
#elif defined(__SSE2__)
  f += ", SSE2 (no -march)";
#endif
  return f;
#endif
}

namespace {
/// This thread's CPU time in seconds: a loaded machine's other work does not count.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
} // namespace

SpeedResults time_builtin(double min_seconds, int repeats) {
  SpeedResults r;
  r.source = fmt::format("built-in timing loop (CPU time; {} rounds, every kernel once a round in a shuffled "
                         "order, ≥ {:g} ms each)",
                         repeats, min_seconds * 1e3);
  r.compiler = compiler_id();
  r.flags = build_flags();
  std::mt19937 shuffle(20250101); // the same orders on every run
  for (const std::string& w : workload_names()) {
    const auto& spans = workload(w);
    std::vector<V3> buf(pixels_of(spans));
    std::vector<const Kernel*> ks;
    for (const Kernel& k : kernels())
      if (!k.pow2_only || w == "pow2") ks.push_back(&k);
    std::vector<std::vector<double>> runs(ks.size());
    std::vector<std::size_t> items(ks.size()), order(ks.size());
    for (std::size_t i = 0; i < ks.size(); ++i) items[i] = ks[i]->run(spans, buf.data()); // warm up
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    // Rounds interleaved across kernels, so a change in machine load hits all
    // alike; the order shuffled, so no kernel always follows the same one.
    for (int rep = 0; rep < repeats; ++rep) {
      std::shuffle(order.begin(), order.end(), shuffle);
      for (const std::size_t i : order) {
        std::size_t passes = 0;
        const double t0 = cpu_seconds();
        double elapsed = 0;
        do {
          ks[i]->run(spans, buf.data());
          clobber(buf.data());
          ++passes;
          elapsed = cpu_seconds() - t0;
        } while (elapsed < min_seconds);
        runs[i].push_back(elapsed * 1e9 / (static_cast<double>(passes) * static_cast<double>(items[i])));
      }
    }
    for (std::size_t i = 0; i < ks.size(); ++i)
      r.timings.push_back({w, ks[i]->name, median(runs[i]), items[i], runs[i]});
  }
  return r;
}

nlohmann::json speed_json(const SpeedResults& r) {
  nlohmann::json t = nlohmann::json::array();
  for (const Timing& x : r.timings)
    // clang-format off
    t.push_back({{"workload", x.workload}, {"kernel", x.kernel}, {"ns_per_item", x.ns_per_item}, {"items", x.items},
                 {"runs", x.runs}});
  // clang-format on
  // clang-format off
  return {{"format", "hwsim-cpu-bench-1"}, {"source", r.source}, {"compiler", r.compiler}, {"flags", r.flags},
          {"timings", t}};
  // clang-format on
}

SpeedResults read_speed(const std::string& path) {
  const std::string text = host::io::read_input(path, host::io::kSummaryLimit, "bench summary");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: not JSON ({})", path, e.what()));
  }
  if (!j.is_object() || j.value("format", "") != "hwsim-cpu-bench-1" || !j.contains("timings") ||
      !j["timings"].is_array())
    throw std::runtime_error(fmt::format("{}: not a cpu_bench summary (format hwsim-cpu-bench-1)", path));
  SpeedResults r;
  // How the timings were taken (cpu_bench writes it), and the file they came from.
  r.source = j.contains("source") && j["source"].is_string() ? j["source"].get<std::string>() : "";
  if (r.source.empty()) r.source = "an unnamed method";
  r.file = std::filesystem::path(path).filename().string();
  r.compiler = j.value("compiler", "");
  r.flags = j.value("flags", "");
  for (const auto& t : j["timings"]) {
    if (!t.is_object() || !t.contains("workload") || !t.contains("kernel") || !t.contains("ns_per_item") ||
        !t["ns_per_item"].is_number() || !(t["ns_per_item"].get<double>() > 0))
      throw std::runtime_error(fmt::format("{}: a timing lacks workload, kernel or a positive ns_per_item", path));
    Timing x{t["workload"].get<std::string>(),
             t["kernel"].get<std::string>(),
             t["ns_per_item"].get<double>(),
             t.value("items", std::size_t{0}),
             {}};
    // Each repeated run, if the summary has them (else the median alone).
    if (t.contains("runs")) {
      if (!t["runs"].is_array()) throw std::runtime_error(fmt::format("{}: a timing's runs are not an array", path));
      for (const auto& v : t["runs"]) {
        if (!v.is_number() || !(v.get<double>() > 0))
          throw std::runtime_error(fmt::format("{}: a timing's runs hold a value that is not a positive number", path));
        x.runs.push_back(v.get<double>());
      }
    }
    if (x.runs.empty()) x.runs.push_back(x.ns_per_item);
    r.timings.push_back(std::move(x));
  }
  return r;
}

std::vector<Ratio> speed_ratios(const SpeedResults& r) {
  struct Want {
    const char *claim, *workload, *baseline, *method;
  };
  static constexpr Want wants[] = {
      {"C3", "pow2", "lerp_sqrt", "bisect"},          {"C3", "pow2", "lerp_rsqrt", "bisect"},
      {"C4", "teapot", "centre_sqrt", "centre_poly"}, {"C4", "triangle", "centre_sqrt", "centre_poly"},
      {"C6", "triangle", "lerp_sqrt", "quad_fwd"},    {"C6", "triangle", "lerp_rsqrt", "quad_fwd"},
      {"C6", "triangle", "lerp_sqrt", "quad_direct"}, {"C6", "teapot", "lerp_sqrt", "quad_fwd"},
      {"C6", "teapot", "lerp_rsqrt", "quad_fwd"},     {"C7", "triangle", "lerp_sqrt", "angular"},
      {"C7", "triangle", "lerp_rsqrt", "angular"},    {"C7", "teapot", "lerp_sqrt", "angular"},
      {"C7", "teapot", "lerp_rsqrt", "angular"},
  };
  const auto timing = [&](const std::string& wl, const std::string& k) -> const Timing* {
    for (const Timing& t : r.timings)
      if (t.workload == wl && t.kernel == k) return &t;
    return nullptr;
  };
  std::vector<Ratio> out;
  for (const Want& w : wants) {
    const Timing *b = timing(w.workload, w.baseline), *m = timing(w.workload, w.method);
    if (!b || !m) continue;
    Ratio x{w.claim, w.workload, w.baseline, w.method, b->ns_per_item / m->ns_per_item, 0, 0, 0, 0, 1};
    if (!b->runs.empty() && !m->runs.empty()) {
      std::vector<double> bs = b->runs, ms = m->runs;
      std::sort(bs.begin(), bs.end());
      std::sort(ms.begin(), ms.end());
      const std::size_t kb = fastest_share(bs.size()), km = fastest_share(ms.size());
      x.ratio = bs.front() / ms.front();
      x.lo = bs.front() / ms[km - 1];
      x.hi = bs[kb - 1] / ms.front();
      x.min = bs.front() / ms.back();
      x.max = bs.back() / ms.front();
      x.runs = std::min(bs.size(), ms.size());
    } else {
      x.lo = x.hi = x.min = x.max = x.ratio;
    }
    out.push_back(x);
  }
  return out;
}

std::size_t fastest_share(std::size_t n) { return std::min(n, std::max<std::size_t>(2, (n + 7) / 8)); }

Side side_of(const Ratio* r, double claimed) {
  if (!r) return Side::straddles;
  const double bar = kSpeedTolerance * claimed;
  if (r->lo >= bar) return Side::above;
  if (r->hi < bar) return Side::below;
  return Side::straddles;
}

Verdict judge_speed(const std::vector<std::pair<const Ratio*, double>>& ratios_and_claims,
                    const std::function<Verdict(const std::vector<bool>& meets)>& rule) {
  std::vector<std::size_t> open;
  std::vector<bool> meets;
  for (std::size_t i = 0; i < ratios_and_claims.size(); ++i) {
    const Side s = side_of(ratios_and_claims[i].first, ratios_and_claims[i].second);
    meets.push_back(s == Side::above);
    if (s == Side::straddles) open.push_back(i);
  }
  std::optional<Verdict> agreed;
  for (std::size_t mask = 0; mask < (std::size_t{1} << open.size()); ++mask) {
    for (std::size_t k = 0; k < open.size(); ++k) meets[open[k]] = (mask >> k) & 1;
    const Verdict v = rule(meets);
    if (agreed && *agreed != v) return Verdict::inconclusive;
    agreed = v;
  }
  return *agreed;
}

KernelAccuracy kernel_accuracy(const std::string& name, const std::string& wl) {
  const Kernel& k = kernel(name);
  const auto& spans = workload(wl);
  std::vector<V3> buf(pixels_of(spans));
  k.run(spans, buf.data());
  const auto d = [](const V3& v) { return glm::dvec3(v.x, v.y, v.z); };
  const auto angle = [](const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180 / std::numbers::pi;
  };
  KernelAccuracy acc;
  std::size_t at = 0;
  for (const SpanIn& s : spans) {
    const glm::dvec3 a = d(s.na), b = d(s.nb);
    const double phi = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)), sp = std::sin(phi);
    const int count = k.per_span ? 1 : s.m;
    for (int i = 0; i < count; ++i) {
      const double t = k.per_span ? 0.5 : static_cast<double>(i) / (s.m - 1);
      const glm::dvec3 lerp = glm::normalize(a + (b - a) * t);
      const glm::dvec3 slerp = sp < 1e-9 ? lerp : (std::sin((1 - t) * phi) * a + std::sin(t * phi) * b) / sp;
      const glm::dvec3 got = d(buf[at++]);
      acc.max_angle_lerp_deg = std::max(acc.max_angle_lerp_deg, angle(got, lerp));
      acc.max_angle_slerp_deg = std::max(acc.max_angle_slerp_deg, angle(got, slerp));
      acc.max_len_err = std::max(acc.max_len_err, std::fabs(glm::length(got) - 1));
    }
  }
  return acc;
}

} // namespace hwsim::claims
