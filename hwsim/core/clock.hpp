// The clock is an ordinary timed process driving a 1-bit signal. It starts
// low; rising edges fall at phase + k·period. Stepping "one clock" means
// running until the next rising edge has settled.
#pragma once

#include "hwsim/core/module.hpp"
#include "hwsim/core/simulator.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hwsim {

class Clock final : public Module {
public:
  /// Drives `clk` (a 1-bit signal the parent owns, so its path is the
  /// parent's `clk`). `period_ps` ≥ 2; first rising edge at `phase_ps`
  /// (default: half a period).
  Clock(Module& parent, Signal& clk, std::uint64_t period_ps = 10000, std::int64_t phase_ps = -1,
        std::string name = "CLKGEN")
      : Module(parent, std::move(name)), clk_(clk), period_(period_ps),
        first_rise_(phase_ps < 0 ? period_ps / 2 : static_cast<std::uint64_t>(phase_ps)) {
    if (period_ps < 2) throw std::invalid_argument("clock period must be at least 2 ps");
    if (clk.format().width != 1) throw std::invalid_argument("a clock drives a 1-bit signal");
    self_ = &process<&Clock::toggle>(this, "gen", ProcessKind::timed).drives(clk);
    self_->clock = this;
  }

  Signal& signal() const { return clk_; }

  std::uint64_t period() const { return period_; }
  /// Rising edges so far (the clock number).
  std::uint64_t cycles() const { return cycles_; }
  /// Time of the next rising edge.
  std::uint64_t next_rise() const { return next_rise_; }

  /// Before elaboration: never run, so `clk` stays low and costs no events
  /// (a schematic adopted into a larger one runs on its parent's clock).
  void stop() { stopped_ = true; }

  /// Runs `n` clocks: until the n-th next rising edge has settled.
  void step(std::uint64_t n = 1) {
    if (n == 0) return;
    if (n == 1 && sim().compiled_clock(*this)) return;
    sim().run_until(next_rise_ + (n - 1) * period_);
  }

  /// Steps one clock at a time until `done()` holds; returns the clocks run.
  /// Throws std::runtime_error after `max_clocks` without it.
  template <class Pred> std::uint64_t run_until(Pred done, std::uint64_t max_clocks) {
    std::uint64_t n = 0;
    while (!done()) {
      if (n == max_clocks)
        throw std::runtime_error("condition not reached within " + std::to_string(max_clocks) + " clocks");
      step();
      ++n;
    }
    return n;
  }

private:
  friend class Simulator; // runs an edge inline: advance(), then commits clk itself

  void toggle() {
    if (stopped_) return;
    // First activation (initialisation): schedule the first rising edge.
    if (!started_) {
      started_ = true;
      next_rise_ = first_rise_;
      sim().schedule(*self_, next_rise_);
      return;
    }
    const std::uint64_t next = advance();
    clk_.write(level_ ? 1 : 0);
    sim().schedule(*self_, next);
  }
  // One edge: flips the level and returns when the next edge falls.
  std::uint64_t advance() {
    if (!level_) {
      level_ = true;
      ++cycles_;
      next_rise_ += period_;
      return next_rise_ - period_ + period_ / 2;
    }
    level_ = false;
    return next_rise_;
  }
  // A falling edge, then the rising one (from high, so high again): returns
  // when the next edge falls, as advance() twice would.
  std::uint64_t whole_cycle() {
    const std::uint64_t rise = next_rise_;
    ++cycles_;
    next_rise_ = rise + period_;
    return rise + period_ / 2;
  }
  Signal& clk_;
  std::uint64_t period_;
  std::uint64_t first_rise_;
  std::uint64_t next_rise_ = 0;
  std::uint64_t cycles_ = 0;
  bool level_ = false;
  bool started_ = false;
  bool stopped_ = false;
  Process* self_ = nullptr;
};

inline void Simulator::compiled_cycle(Event& ev, Clock& c) {
  now_ = c.next_rise_;
  ev.time = c.whole_cycle();
  ev.seq = seq_ + 1; // each edge its number, as in clock_edge()
  seq_ += 2;
  direct_edges_ += 2;
  deltas_ += 2;
  const int written = compiled_.hosted_dirty;
  compiled_.hosted_dirty = 0;
  compiled_.lib.cycle(words_.data(), compiled_.ctx.data(), written);
}

inline bool Simulator::compiled_clock(Clock& c) {
  if (!compiled_cycles_ready() || !c.level_ || events_.front().p != c.self_) return false;
  compiled_cycle(events_.front(), c);
  return true;
}

} // namespace hwsim
