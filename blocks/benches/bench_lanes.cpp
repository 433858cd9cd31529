#include "blocks/benches/bench_lanes.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hwsim::schematics {

BenchLanes::BenchLanes(Bench& bench, int lanes)
    : bench_(bench), lanes_(bench.sim(), lanes), shown_(static_cast<std::size_t>(lanes), nullptr) {}

void BenchLanes::show(int l, Bench* to) {
  Bench*& at = shown_.at(static_cast<std::size_t>(l));
  n_shown_ += (to != nullptr ? 1 : 0) - (at != nullptr ? 1 : 0);
  at = to;
  // A single instance of its own starts where its clock stands (a bench
  // made since may have the address of one seen before).
  if (to != nullptr && to != &bench_) std::erase_if(times_, [&](const Time& t) { return t.of == to; });
}

BenchLanes::Time& BenchLanes::time_of(const Bench& b) {
  for (Time& t : times_)
    if (t.of == &b) return t;
  // First seen: where its own clock stands.
  return times_.emplace_back(Time{&b, b.sim().now(), b.clock().next_rise(), b.clock().cycles() > 0});
}

void BenchLanes::sample(int l, std::uint64_t t, compiled::Lanes::Since since) {
  Bench& to = *shown_[static_cast<std::size_t>(l)];
  lanes_.show(l, to.sim(), t, since);
}

void BenchLanes::run(std::size_t jobs, const Load& load, const Done& done, std::uint64_t max_clocks, Reads reads,
                     const Show& show) {
  Bench& b = bench_;
  Simulator& sim = b.sim();
  for (int l = 0; l < lanes_.size(); ++l) this->show(l, nullptr); // (what a run cut short left)
  if (b.sequencer() == nullptr) {
    // Combinational: the result is there once the inputs settle
    // (Bench::run_loaded), on the bench — or, traced, on the bench shown.
    for (std::size_t j = 0; j < jobs; ++j) {
      Bench* const to = show ? show(j, 0) : nullptr;
      Bench& on = to != nullptr ? *to : b;
      for (int step = 0; load(j, step, on, false); ++step) {
        on.start().write(1);
        on.sim().settle();
        if (to != nullptr) on.sim().sample_tracers();
        on.start().write(0);
        on.sim().settle();
        if (to != nullptr) on.sim().sample_tracers();
        done(j, step, on, 0);
      }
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
          if (show) {
            Bench* const to = show(a.job, l);
            this->show(l, to);
            // A single instance of its own: the job starts from its state.
            if (to != nullptr && to != &b) sim.restore(to->sim().snapshot());
          }
          if (load(a.job, 0, b, false)) return true;
        }
        if (show) this->show(l, nullptr);
        return false;
      },
      [&](int l, std::uint64_t clocks) {
        const At& a = at[static_cast<std::size_t>(l)];
        if (load(a.job, a.step, b, true)) {
          if (reads == Reads::all || shown_[static_cast<std::size_t>(l)] != nullptr) lanes_.get(l);
          else lanes_.end(l);
        }
        done(a.job, a.step, b, clocks);
        return true;
      },
      ~std::uint64_t{0}, max_clocks, reads);
}

void BenchLanes::drive(const Take& take, const Finished& finished, std::uint64_t max_cycles, std::uint64_t max_clocks,
                       Reads reads) {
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
  const auto shown = [&](int l) { return shown_[static_cast<std::size_t>(l)] != nullptr; };
  const auto begin = [&](int l) {
    Lane& s = lane[static_cast<std::size_t>(l)];
    s = {};
    if (!take(l)) return false;
    start.write(1);
    if (all || shown(l)) {
      sim.settle();
      lanes_.put(l);
    } else {
      lanes_.begin(l);
    }
    // Bench::raise_start's sample, at the time the shown bench stands.
    if (shown(l)) sample(l, time_of(*shown_[static_cast<std::size_t>(l)]).now, compiled::Lanes::Since::put);
    s = {0, true, true};
    return true;
  };
  for (int l = 0; l < L; ++l) active += begin(l) ? 1 : 0;
  const Signal& done_s = seq->done;
  const Signal& busy_s = seq->busy;
  std::vector<char> lowered(static_cast<std::size_t>(L), 0);
  for (std::uint64_t cycle = 0; active > 0 && cycle < max_cycles; ++cycle) {
    const bool any_shown = n_shown_ > 0; // (a shown lane is busy: one that idles is shown nothing)
    if (!any_shown) {
      lanes_.cycle();
    } else {
      // The two edges apart, each shown where a single instance samples it:
      // the falling edge (none before its clock's first rise), the rising.
      lanes_.fall();
      for (int l = 0; l < L; ++l) {
        Bench* const to = shown_[static_cast<std::size_t>(l)];
        if (to == nullptr) continue;
        Time& t = time_of(*to);
        const std::uint64_t period = to->clock().period();
        t.fell = t.high;
        if (t.high) sample(l, t.next_rise - period + period / 2, compiled::Lanes::Since::fall);
      }
      lanes_.rise();
      for (int l = 0; l < L; ++l) {
        Bench* const to = shown_[static_cast<std::size_t>(l)];
        if (to == nullptr) continue;
        Time& t = time_of(*to);
        t.now = t.next_rise;
        t.next_rise += to->clock().period();
        t.high = true;
        // (After a fall not shown, whatever it changed too.)
        sample(l, t.now, t.fell ? compiled::Lanes::Since::rise : compiled::Lanes::Since::all);
      }
    }
    ++cycles_;
    // Bench::clock_once: start lowered, and settled, after a run's first clock.
    bool any_lowered = false;
    for (int l = 0; l < L; ++l) {
      Lane& s = lane[static_cast<std::size_t>(l)];
      if (!s.busy) continue;
      ++s.clocks;
      if (s.first) {
        lanes_.write(start, l, 0);
        s.first = false;
        if (shown(l)) {
          lowered[static_cast<std::size_t>(l)] = 1;
          any_lowered = true;
        }
      }
    }
    lanes_.settle();
    // (Bench::clock_once's sample, at the rising edge's time.)
    if (any_lowered)
      for (int l = 0; l < L; ++l)
        if (std::exchange(lowered[static_cast<std::size_t>(l)], 0) != 0)
          sample(l, time_of(*shown_[static_cast<std::size_t>(l)]).now, compiled::Lanes::Since::settle);
    for (int l = 0; l < L; ++l) {
      Lane& s = lane[static_cast<std::size_t>(l)];
      if (!s.busy) continue;
      if ((lanes_.word(done_s, l) & 1) != 0 && (lanes_.word(busy_s, l) & 1) == 0) {
        if (all || shown(l)) lanes_.get(l);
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
