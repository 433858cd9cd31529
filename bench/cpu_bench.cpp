// Google Benchmark micro-benchmarks of the thesis's software speed claims
// (docs/THESIS.md §6: C3, C4, C6, C7, C11): every kernel of host/report/cpu_kernels.hpp on
// every workload it applies to, repeated with the repetitions randomly
// interleaved, then the ratios with their spread side by side and a summary
// file `hwsim claims --bench` reads (each repetition's time kept, so the
// claims judge the same spread).
//
//   cpu_bench [--summary FILE] [--repeats N] [Google Benchmark flags]
//
// --summary (default cpu_bench.json) is written through a temporary file.
#include "host/cli/cli_support.hpp"
#include "host/report/claims.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace hwsim;

/// Console output as usual, and every iteration run's CPU time kept for the summary.
class Collector final : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && !r.error_occurred)
        times_[r.run_name.function_name].push_back(r.GetAdjustedCPUTime());
    ConsoleReporter::ReportRuns(runs);
  }
  /// Every repetition's time per benchmark name, in the order they ran, in
  /// the runs' unit (ns).
  const std::map<std::string, std::vector<double>>& times() const { return times_; }

private:
  std::map<std::string, std::vector<double>> times_;
};

} // namespace

int main(int argc, char** argv) {
  std::string summary = "cpu_bench.json";
  int repeats = 21;
  std::vector<char*> args{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--summary") && i + 1 < argc) {
      summary = argv[++i];
    } else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else {
      args.push_back(argv[i]);
    }
  }
  // Repetitions interleaved at random across the benchmarks, so a change in
  // the machine's load falls on every kernel alike; CPU time, not wall time.
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  args.insert(args.begin() + 1, interleave);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;

  struct Item {
    std::string workload, kernel;
    std::size_t items;
  };
  std::vector<Item> items;
  for (const std::string& w : claims::workload_names()) {
    const auto& spans = claims::workload(w);
    for (const claims::Kernel& k : claims::kernels()) {
      if (k.pow2_only && w != "pow2") continue;
      const std::size_t count = k.per_span ? spans.size() : claims::pixels_of(spans);
      items.push_back({w, k.name, count});
      benchmark::RegisterBenchmark((w + "/" + k.name).c_str(),
                                   [&spans, &k](benchmark::State& state) {
                                     std::vector<cpu::V3> buf(claims::pixels_of(spans));
                                     std::size_t made = 0;
                                     for (auto _ : state) {
                                       made = k.run(spans, buf.data());
                                       benchmark::DoNotOptimize(buf.data());
                                       benchmark::ClobberMemory();
                                     }
                                     state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * made));
                                   })
          ->Unit(benchmark::kNanosecond)
          ->Repetitions(repeats)
          ->MinTime(0.02)
          ->MeasureProcessCPUTime();
    }
  }
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();

  claims::SpeedResults r;
  r.source = fmt::format("Google Benchmark (CPU time; {} repetitions, randomly interleaved)", repeats);
  r.compiler = claims::compiler_id();
#ifdef HWSIM_BENCH_FLAGS
  r.flags = HWSIM_BENCH_FLAGS;
#else
  r.flags = claims::build_flags();
#endif
  for (const Item& it : items) {
    const auto found = collector.times().find(it.workload + "/" + it.kernel);
    if (found == collector.times().end() || found->second.empty()) continue;
    std::vector<double> runs;
    for (double t : found->second) runs.push_back(t / static_cast<double>(it.items));
    std::vector<double> sorted = runs;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    r.timings.push_back({it.workload, it.kernel, median, it.items, runs});
  }
  std::printf("\nns per result over %d repetitions:\n  %-9s %-12s %9s %9s %9s\n", repeats, "workload", "kernel",
              "median", "min", "max");
  for (const auto& t : r.timings)
    std::printf("  %-9s %-12s %9.3f %9.3f %9.3f\n", t.workload.c_str(), t.kernel.c_str(), t.ns_per_item,
                *std::min_element(t.runs.begin(), t.runs.end()), *std::max_element(t.runs.begin(), t.runs.end()));
  std::printf("\nratios, baseline ÷ method: of the fastest repetitions, over each one's fastest eighth, over all "
              "(compiler %s; flags %s):\n",
              r.compiler.c_str(), r.flags.c_str());
  for (const auto& x : claims::speed_ratios(r))
    std::printf("  %-4s %-9s %11s ÷ %-12s %6.2f×  %6.2f–%-6.2f  %6.2f %6.2f\n", x.claim.c_str(), x.workload.c_str(),
                x.baseline.c_str(), x.method.c_str(), x.ratio, x.lo, x.hi, x.min, x.max);
  try {
    host::write_file_atomic(summary, claims::speed_json(r).dump(2) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cpu_bench: %s\n", e.what());
    return 1;
  }
  std::printf("\nsummary: %s (hwsim claims --bench %s)\n", summary.c_str(), summary.c_str());
  return 0;
}
