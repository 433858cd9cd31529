// `hwsim bench --render-scaling`: the default scene rendered at sizes from
// 320×240 to 1920×1080, one thread, each size in its own `hwsim render`
// process (so one size's caches and heap do not flatter the next), and the
// simulation's CPU time set against the pixels it shaded. The hardware
// shades a pixel in a fixed number of clocks past its span's set-up, so the
// time per shaded pixel should stay flat as the image grows: the table's
// last column is that time over the smallest size's.
#include "host/cli/commands.hpp"

#include "host/bench/bench_rows.hpp"
#include "host/hardware/tool_run.hpp"
#include "host/io/cleanup.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace hwsim::host {

namespace {

namespace fs = std::filesystem;

struct Size {
  int w, h;
};

struct Sample {
  double sim_cpu_s = 0, clocks = 0, shaded = 0, pixels = 0, spans = 0;
  std::string schedule;
};

Sample render_once(const std::string& self, const Size& s, const fs::path& dir) {
  const fs::path png = dir / fmt::format("{}x{}.png", s.w, s.h);
  const bench::Spawned r = bench::spawn({self, "render", "--width", std::to_string(s.w), "--height",
                                         std::to_string(s.h), "--threads", "1", "--json", "--out", png.string()});
  if (r.status != 0)
    throw std::runtime_error(
        fmt::format("render at {}×{}: {}", s.w, s.h, bench::first_line(r.err.empty() ? r.out : r.err)));
  const nlohmann::json j = nlohmann::json::parse(r.out);
  fs::remove(png);
  Sample x;
  x.sim_cpu_s = j.at("sim").at("cpu_s").get<double>();
  x.schedule = j.at("sim").at("schedule").get<std::string>();
  if (j.at("sim").contains("lanes")) x.schedule += fmt::format("×{}", j.at("sim").at("lanes").get<int>());
  x.clocks = j.at("clocks").get<double>();
  x.shaded = j.at("shaded_pixels").get<double>();
  x.pixels = j.at("pixels").get<double>();
  x.spans = j.at("spans").get<double>();
  return x;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

} // namespace

int cmd_render_scaling(const BenchOptions& o) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const unsigned repeats = o.repeats ? o.repeats : o.quick ? 1 : 3;
  std::vector<Size> sizes{{320, 240}, {640, 480}, {1280, 720}, {1920, 1080}};
  if (o.quick) sizes.pop_back();
  const fs::path dir = hardware::make_temp_dir("hwsim-scaling-");
  const io::Cleanup on_signal = io::Cleanup::tree(dir.string());
  struct Remove {
    fs::path d;
    ~Remove() {
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  } remove{dir};

  nlohmann::json rows = nlohmann::json::array();
  std::string text = fmt::format("hwsim bench --render-scaling — the default scene, one thread, median of {} run{}\n",
                                 repeats, repeats == 1 ? "" : "s");
  text += fmt::format("{:>11} {:>9} {:>9} {:>7} {:>10} {:>9} {:>10} {:>8} {:>8}\n", "size", "pixels", "shaded", "spans",
                      "clocks", "sim CPU s", "Mclocks/s", "ns/px", "÷ first");
  double first = 0;
  std::string schedule;
  for (const Size& s : sizes) {
    std::vector<double> cpu;
    Sample last;
    // Interleaving the sizes would not help here: each size is its own
    // process, so the repeats of one size run back to back.
    for (unsigned i = 0; i < repeats; ++i) {
      last = render_once(self, s, dir);
      cpu.push_back(last.sim_cpu_s);
    }
    schedule = last.schedule;
    const double t = median(cpu);
    const double per_px = t / last.shaded * 1e9;
    if (first == 0) first = per_px;
    text += fmt::format("{:>11} {:>9.0f} {:>9.0f} {:>7.0f} {:>10.0f} {:>9.3f} {:>10.2f} {:>8.1f} {:>8.2f}\n",
                        fmt::format("{}×{}", s.w, s.h), last.pixels, last.shaded, last.spans, last.clocks, t,
                        last.clocks / t / 1e6, per_px, per_px / first);
    // clang-format off
    rows.push_back({{"width", s.w}, {"height", s.h}, {"pixels", last.pixels}, {"shaded_pixels", last.shaded},
                    {"spans", last.spans}, {"clocks", last.clocks}, {"sim_cpu_s", t},
                    {"clocks_per_cpu_s", last.clocks / t}, {"ns_per_shaded_pixel", per_px},
                    {"relative", per_px / first}});
    // clang-format on
  }
  text += fmt::format("schedule: {} (the render's default); sim CPU s: the simulation's, set-up and files aside\n",
                      schedule);
  if (o.json) std::cout << nlohmann::json{{"render_scaling", rows}, {"schedule", schedule}}.dump(2) << "\n";
  else std::cout << text;
  return 0;
}

} // namespace hwsim::host
