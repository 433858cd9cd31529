// `hwsim bench`'s table: a row's medians, and a schematic's rows as text
// and JSON with their ratios to hwsim's levelised, compiled and lane rows.
#include "host/bench/bench_rows.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <nlohmann/json.hpp>

namespace hwsim::host::bench {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

} // namespace

Summary summarise(const Row& r) {
  Summary s;
  if (r.runs.empty()) return s;
  std::vector<double> w, c;
  for (const Run& x : r.runs) {
    w.push_back(x.wall_s);
    c.push_back(x.cpu_s);
  }
  s.wall_s = median(w);
  s.cpu_s = median(c);
  s.pixels = r.runs.front().pixels;
  s.vcd_bytes = r.runs.front().vcd_bytes;
  // One thread: per CPU second (what the other tenants of a shared machine
  // disturb least). Several: throughput, per wall-clock second.
  const double t = r.threads > 1 || s.cpu_s <= 0 ? s.wall_s : s.cpu_s;
  const std::uint64_t all = r.runs.front().all_clocks;
  const double total = all != 0 ? static_cast<double>(all) : static_cast<double>(r.clocks) * r.threads;
  s.clocks_per_s = t > 0 ? total / t : 0;
  s.pixels_per_s = t > 0 ? static_cast<double>(s.pixels) * (all != 0 ? 1 : r.threads) / t : 0;
  return s;
}

std::string table(const Case& c, const std::vector<Row>& rows, nlohmann::json& jrows) {
  const std::string id = c.id;
  std::string text;
  // hwsim's speed in each tracing mode, one thread: the ratios' numerator.
  std::map<bool, Summary> base;
  std::map<bool, Summary> compiled;
  Summary laned;
  for (const Row& r : rows) {
    if (r.engine == "hwsim" && r.scheduling == "levelised" && r.threads == 1) base[r.trace] = summarise(r);
    if (r.scheduling == "compiled" && r.identical.value_or(false)) compiled[r.trace] = summarise(r);
    if (r.scheduling == "lanes" && r.identical.value_or(false)) laned = summarise(r);
  }

  text += fmt::format("\n{} — {}\n", id, c.workload);
  text += fmt::format("{:<14} {:>7}  {:<5} {:>11} {:>9} {:>9} {:>11} {:>11} {:>9} {:>9} {:>9}  {}\n", "engine",
                      "threads", "trace", "clocks", "wall_s", "cpu_s", "clocks/s", "pixels/s", "ratio", "compiled",
                      "lanes", "bit-identical");
  for (const Row& r : rows) {
    const Summary s = summarise(r);
    // clang-format off
    nlohmann::json j{{"schematic", id}, {"engine", r.engine}, {"threads", r.threads},
                     {"trace", r.trace ? "all" : "off"}, {"clocks", r.clocks}, {"wall_s", s.wall_s},
                     {"cpu_s", s.cpu_s}, {"clocks_per_s", s.clocks_per_s}, {"pixels", s.pixels},
                     {"pixels_per_s", s.pixels_per_s}, {"bit_identical", r.identical.value_or(false)},
                     {"repeats", r.runs.size()}};
    // clang-format on
    if (!r.runs.empty()) j["hash"] = fmt::format("{:016x}", r.runs.front().hash);
    if (!r.scheduling.empty()) j["scheduling"] = r.scheduling;
    const bool delta = r.scheduling == "delta", comp = r.scheduling == "compiled", lanes = r.scheduling == "lanes";
    if (lanes) j["lanes"] = r.lanes;
    if (r.exported) j["verilog"] = "export";
    std::string ratio = "-", cratio = "-", lratio = "-";
    if (!r.error.empty()) {
      j["error"] = r.error;
    } else if (r.engine == "hwsim" && !delta) {
      if (r.threads > 1 && base[false].clocks_per_s > 0) {
        const double scale = s.clocks_per_s / base[false].clocks_per_s;
        ratio = fmt::format("{:.2f}×", scale);
        j["scaling"] = scale;
      }
      if ((comp || lanes) && base[r.trace].clocks_per_s > 0 && r.identical.value_or(false)) {
        const double x = s.clocks_per_s / base[r.trace].clocks_per_s;
        (lanes ? lratio : cratio) = fmt::format("{:.2f}×", x);
        j["speedup"] = x; // over the levelised schedule
      }
    } else if (s.clocks_per_s > 0 && r.identical.value_or(false)) {
      const double x = base[r.trace].clocks_per_s / s.clocks_per_s;
      ratio = fmt::format("{:.2f}", x);
      j["hwsim_ratio"] = x;
      if (compiled[r.trace].clocks_per_s > 0) {
        const double y = compiled[r.trace].clocks_per_s / s.clocks_per_s;
        cratio = fmt::format("{:.2f}", y);
        j["hwsim_compiled_ratio"] = y;
      }
      if (!r.trace && laned.clocks_per_s > 0) {
        const double y = laned.clocks_per_s / s.clocks_per_s;
        lratio = fmt::format("{:.2f}", y);
        j["hwsim_lanes_ratio"] = y;
      }
    }
    if (r.trace) j["vcd_bytes"] = s.vcd_bytes;
    jrows.push_back(j);
    const std::string ident = !r.error.empty() ? "FAILED: " + r.error : r.identical.value_or(false) ? "yes" : "NO";
    const std::string name = delta   ? "hwsim/delta"
                             : comp  ? "hwsim/compiled"
                             : lanes ? fmt::format("hwsim/lanes×{}", r.lanes)
                                     : r.engine;
    text += fmt::format("{:<14} {:>7}  {:<5} {:>11} {:>9.3f} {:>9.3f} {:>11.3e} {:>11.3e} {:>9} {:>9} {:>9}  {}\n",
                        name, r.threads, r.trace ? "all" : "off", r.clocks, s.wall_s, s.cpu_s, s.clocks_per_s,
                        s.pixels_per_s, ratio, cratio, lratio, ident);
  }
  return text;
}

} // namespace hwsim::host::bench
