#include "blocks/benches/bench_lanes.hpp"

#include <fmt/format.h>
#include <stdexcept>
#include <vector>

namespace hwsim::schematics {

BenchLanes::BenchLanes(Bench& bench, int lanes) : bench_(bench), lanes_(bench.sim(), lanes) {}

void BenchLanes::run(std::size_t jobs, const Load& load, const Done& done, std::uint64_t max_clocks, Reads reads) {
  Bench& b = bench_;
  Simulator& sim = b.sim();
  Signal& start = b.start();
  if (b.sequencer() == nullptr) {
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
  // Each lane's job and run: the job's next run, or else the next job.
  struct At {
    std::size_t job = 0;
    int step = -1; // none yet
  };
  std::vector<At> at(static_cast<std::size_t>(lanes_.size()));
  std::size_t next = 0;
  drive(
      [&](int l) {
        At& a = at[static_cast<std::size_t>(l)];
        if (a.step >= 0 && load(a.job, a.step + 1, b, false)) {
          ++a.step;
          return true;
        }
        while (next < jobs) {
          a = {next++, 0};
          if (load(a.job, 0, b, false)) return true;
        }
        return false;
      },
      [&](int l, std::uint64_t clocks) {
        const At& a = at[static_cast<std::size_t>(l)];
        if (load(a.job, a.step, b, true)) {
          if (reads == Reads::all) lanes_.get(l);
          else lanes_.end(l);
        }
        done(a.job, a.step, b, clocks);
        return true;
      },
      ~std::uint64_t{0}, max_clocks, reads);
}

void BenchLanes::drive(const Take& take, const Finished& finished, std::uint64_t max_cycles,
                       std::uint64_t max_clocks, Reads reads) {
  Bench& b = bench_;
  Simulator& sim = b.sim();
  Signal& start = b.start();
  microcode::Sequencer* const seq = b.sequencer();
  if (seq == nullptr) throw std::logic_error("BenchLanes::drive: the device has no sequencer");
  struct Lane {
    std::uint64_t clocks = 0;
    bool first = false; // start still high: lowered after the first clock
    bool busy = false;
  };
  const int L = lanes_.size();
  std::vector<Lane> lane(static_cast<std::size_t>(L));
  int active = 0;
  // A run begins as Bench::run_loaded begins it: the inputs loaded, start
  // raised and settled, on the bench; then its lane takes the bench's state
  // (or only the inputs and cells' state, settled in the lane).
  const bool all = reads == Reads::all;
  const auto begin = [&](int l) {
    Lane& s = lane[static_cast<std::size_t>(l)];
    s = {};
    if (!take(l)) return false;
    start.write(1);
    if (all) {
      sim.settle();
      lanes_.put(l);
    } else {
      lanes_.begin(l);
    }
    s = {0, true, true};
    return true;
  };
  for (int l = 0; l < L; ++l) active += begin(l) ? 1 : 0;
  const Signal& done_s = seq->done;
  const Signal& busy_s = seq->busy;
  for (std::uint64_t cycle = 0; active > 0 && cycle < max_cycles; ++cycle) {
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
        if (all) lanes_.get(l);
        else lanes_.end(l);
        if (!finished(l, s.clocks)) return;
        if (!begin(l)) --active;
      } else if (s.clocks == max_clocks) {
        throw std::runtime_error(fmt::format("{}: no 'done' within {} clocks (lane {})", b.path(), max_clocks, l));
      }
    }
  }
}

} // namespace hwsim::schematics
