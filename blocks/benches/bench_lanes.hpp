// A bench's computations run many at a time: the device's netlist in L
// lock-step lanes (hwsim/compiled/lanes.hpp), each lane running the bench's
// loop — load, start, clock until done — on a job of its own, and a lane
// that finishes taking the next job at once. The bench itself loads every
// run's inputs and reads its outputs, on its own simulator (the lanes'
// template), as it does for one instance; so every lane's results are a
// single instance's, bit for bit.
#pragma once

#include "blocks/benches/bench.hpp"
#include "hwsim/compiled/lanes.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace hwsim::schematics {

class BenchLanes {
public:
  /// Lanes of `bench`'s device (its simulator elaborated, levelised or
  /// compiled). Throws what compiled::Lanes throws.
  BenchLanes(Bench& bench, int lanes);

  /// Loads run `step` of job `job` into the bench (as Bench::load or a
  /// bench's own load does); false when the job has no such run. Called
  /// again (`again`) when the run has finished, before `done`: a bench whose
  /// outputs depend on what its load noted beside the netlist (a span's
  /// length) loads the run once more (true: the lane's state then goes back
  /// into the bench, whatever the load cleared); false: nothing to redo.
  using Load = std::function<bool(std::size_t job, int step, Bench& bench, bool again)>;
  /// Run `step` of `job` has finished: the bench holds its state (read its
  /// outputs); `clocks` as Bench::run returns them.
  using Done = std::function<void(std::size_t job, int step, Bench& bench, std::uint64_t clocks)>;

  /// Runs jobs 0 … jobs − 1, each on one lane, its runs one after another
  /// there (a later run starts from the state the earlier left, as on one
  /// instance); `done` is called in the order runs finish. A device with
  /// no sequencer runs each on the bench itself. Throws std::runtime_error
  /// if a run has no `done` within `max_clocks`.
  /// What a run's end gives the bench: all of the lane's state
  /// (compiled::Lanes::get), or, cheaper, only its inputs and cells' state
  /// (a sink's record: Lanes::end; loads then go in by Lanes::begin).
  enum class Reads { all, state };
  /// Tracing: `show(job, lane)`, called as lane `lane` takes job `job`
  /// (before its first load), names the bench whose tracers see the job
  /// (its simulator of the same netlist: a fresh instance with a VcdWriter,
  /// say), or nullptr: untraced. A bench other than this one is a single
  /// instance the job starts on: the lane takes its state (so a fresh one's
  /// VCD is a fresh single instance's run, byte for byte); this one
  /// continues from the state and time the last job it saw left (one VCD
  /// over jobs run one after another, as one instance runs them — with one
  /// lane, or one such job at a time). See show().
  using Show = std::function<Bench*(std::size_t job, int lane)>;
  void run(std::size_t jobs, const Load& load, const Done& done, std::uint64_t max_clocks = Bench::kMaxClocks,
           Reads reads = Reads::all, const Show& show = {});

  /// Lane `l`'s runs from its next on are shown to `to`'s simulator
  /// (compiled::Lanes::show) at every point a single instance's tracers
  /// sample — after the host's load and start, after each falling and
  /// rising edge, after start is lowered — at the time a single instance on
  /// `to`'s clock would stand; nullptr: no longer. The traced lane's state
  /// goes through the bench whole (Reads::all), whatever `reads` says.
  void show(int l, Bench* to);

  /// The loop run() is made of, for a caller that feeds each lane a stream
  /// of its own: `take(l)` loads lane l's next run into the bench (false:
  /// the lane has none; it idles); `finished(l, clocks)` follows a run of
  /// lane l, the bench holding its state — false stops every lane there.
  /// Stops too when no lane has a run, or after `max_cycles` cycles (the
  /// lanes then hold their runs' state as it stands). Needs a sequencer.
  /// `reads`: what `finished` finds in the bench (as for run()).
  using Take = std::function<bool(int lane)>;
  using Finished = std::function<bool(int lane, std::uint64_t clocks)>;
  void drive(const Take& take, const Finished& finished, std::uint64_t max_cycles = ~std::uint64_t{0},
             std::uint64_t max_clocks = Bench::kMaxClocks, Reads reads = Reads::all);

  int size() const { return lanes_.size(); }
  compiled::Lanes& lanes() { return lanes_; }
  const compiled::Lanes& lanes() const { return lanes_; }
  /// Clock cycles the lanes ran (each cycle runs every lane).
  std::uint64_t cycles() const { return cycles_; }

private:
  // Where a shown bench's time stands: its clock's next rising edge, and
  // whether the clock is high (it has risen: a bench stops at rising edges).
  struct Time {
    const Bench* of = nullptr;
    std::uint64_t now = 0, next_rise = 0;
    bool high = false;
    bool fell = false; // this cycle's falling edge was shown
  };
  Time& time_of(const Bench& b);
  void sample(int l, std::uint64_t t, compiled::Lanes::Since since);

  Bench& bench_;
  compiled::Lanes lanes_;
  std::uint64_t cycles_ = 0;
  std::vector<Bench*> shown_; // per lane
  int n_shown_ = 0;           // lanes shown to a bench
  std::vector<Time> times_;
};

} // namespace hwsim::schematics
