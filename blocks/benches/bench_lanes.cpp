#include "blocks/benches/bench_lanes.hpp"

#include <fmt/format.h>
#include <stdexcept>
#include <vector>

namespace hwsim::schematics {

BenchLanes::BenchLanes(Bench& bench, int lanes) : bench_(bench), lanes_(bench.sim(), lanes) {}

void BenchLanes::run(std::size_t jobs, const Load& load, const Done& done, std::uint64_t max_clocks) {
  Bench& b = bench_;
  Simulator& sim = b.sim();
  Signal& start = b.start();
  microcode::Sequencer* const seq = b.sequencer();
  if (seq == nullptr) {
    // Combinational: the result is there once the inputs settle (Bench::run_loaded).
    for (std::size_t j = 0; j < jobs; ++j)
      for (int step = 0; load(j, step, b, false); ++step) {
        start.write(1);
        sim.settle();
        start.write(0);
        sim.settle();
        done(j, step, b, 0);
      }
    return;
  }
  struct Lane {
    std::size_t job = 0;
    int step = 0;
    std::uint64_t clocks = 0;
    bool first = false; // start still high: lowered after the first clock
    bool busy = false;
  };
  const int L = lanes_.size();
  std::vector<Lane> lane(static_cast<std::size_t>(L));
  std::size_t next = 0;
  int active = 0;
  // A run begins as Bench::run_loaded begins it: the inputs loaded, start
  // raised and settled, on the bench; then its lane takes the bench's state.
  const auto begin = [&](int l, std::size_t job, int step) {
    if (!load(job, step, b, false)) return false;
    start.write(1);
    sim.settle();
    lanes_.put(l);
    lane[static_cast<std::size_t>(l)] = {job, step, 0, true, true};
    return true;
  };
  const auto take_next = [&](int l) {
    while (next < jobs)
      if (begin(l, next++, 0)) return true;
    lane[static_cast<std::size_t>(l)].busy = false;
    return false;
  };
  for (int l = 0; l < L; ++l) active += take_next(l) ? 1 : 0;
  const Signal& done_s = seq->done;
  const Signal& busy_s = seq->busy;
  while (active > 0) {
    lanes_.cycle();
    ++cycles_;
    // Bench::clock_once: start lowered, and settled, after a run's first clock.
    for (int l = 0; l < L; ++l) {
      Lane& s = lane[static_cast<std::size_t>(l)];
      if (!s.busy) continue;
      ++s.clocks;
      if (s.first) {
        lanes_.write(start, l, 0);
        s.first = false;
      }
    }
    lanes_.settle();
    for (int l = 0; l < L; ++l) {
      Lane& s = lane[static_cast<std::size_t>(l)];
      if (!s.busy) continue;
      if ((lanes_.word(done_s, l) & 1) != 0 && (lanes_.word(busy_s, l) & 1) == 0) {
        lanes_.get(l);
        if (load(s.job, s.step, b, true)) lanes_.get(l);
        done(s.job, s.step, b, s.clocks);
        if (!begin(l, s.job, s.step + 1) && !take_next(l)) --active;
      } else if (s.clocks == max_clocks) {
        throw std::runtime_error(fmt::format("{}: no 'done' within {} clocks (lane {}, job {})", b.path(), max_clocks, l, s.job));
      }
    }
  }
}

} // namespace hwsim::schematics
