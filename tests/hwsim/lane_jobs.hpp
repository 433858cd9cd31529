// The lanes' tests' shared pieces. show_words: every output's words as the
// bench reads them (as doubles of exact words: equal doubles, equal words).
// two_light_jobs: fig4_10 spans of two lights each (the second
// light's run starts from the pixels the first left in ACC), `count` of
// them, the k-th of 5 + m_step·k pixels, so runs differ in length.
// load_jobs: BenchLanes' load of such jobs into fig4_10; load_once: its
// load of one set of inputs per job.
#pragma once

#include "blocks/benches/bench_lanes.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace hwsim::testing {

inline std::string show_words(const schematics::Values& v) {
  std::string s;
  for (const auto& [name, xs] : v) {
    s += name + ":";
    for (double x : xs) s += fmt::format(" {:a}", x);
    s += "\n";
  }
  return s;
}

inline std::vector<std::vector<schematics::Fig4_10Bench::SpanInput>> two_light_jobs(int count, int m_step) {
  using SpanInput = schematics::Fig4_10Bench::SpanInput;
  std::vector<std::vector<SpanInput>> jobs;
  for (int k = 0; k < count; ++k) {
    SpanInput a;
    a.m = 5 + m_step * k;
    a.na = {0.3, 0.2 - 0.02 * k, 0.933};
    a.nb = {-0.25, 0.15, 0.956};
    a.la = a.lb = {0.2, 0.3 + 0.05 * k, 0.932};
    a.v = {0, 0, 1};
    a.ambient = {0.05, 0.04, 0.03};
    a.kd = {0.6, 0.25, 0.15};
    a.ks = {0.5, 0.5, 0.5};
    a.n = 20 + 5 * k;
    a.first = true;
    a.last = false;
    SpanInput b = a;
    b.la = b.lb = {-0.4, 0.5, 0.77};
    b.ambient = {0, 0, 0};
    b.kd = {0.2, 0.3, 0.4};
    b.first = false;
    b.last = true;
    jobs.push_back({a, b});
  }
  return jobs;
}

// Loads run `step` of job j, its step-th span, into `hw`; false past the
// job's last span, and false when asked again at a run's end (a span's
// load has nothing to redo).
inline schematics::BenchLanes::Load
load_jobs(schematics::Fig4_10Bench& hw, const std::vector<std::vector<schematics::Fig4_10Bench::SpanInput>>& jobs) {
  return [&hw, &jobs](std::size_t j, int step, schematics::Bench&, bool again) {
    if (again || static_cast<std::size_t>(step) == jobs[j].size()) return false;
    hw.load_span(jobs[j][static_cast<std::size_t>(step)]);
    return true;
  };
}

// Loads job j's `inputs[j]` as its one run; false for any later step. Asked
// again at the run's end it loads again: a span bench's outputs need its
// length.
inline schematics::BenchLanes::Load load_once(const std::vector<schematics::Values>& inputs) {
  return [&inputs](std::size_t j, int step, schematics::Bench& b, bool) {
    if (step > 0) return false;
    b.load(inputs[j]);
    return true;
  };
}

} // namespace hwsim::testing
