// A bench: what a user drives one device with. It steps the clock on the
// device's clk pin, drives the host's side of its pins, and offers the host one
// interface for every figure: the port table, loading inputs and reading
// outputs as values, the float reference, the sweep's inputs, dimensions,
// variants and analyses, the domain warnings, the parameters in force, and
// the one run loop (load, start, clock until done).
#pragma once

#include "blocks/benches/params.hpp"
#include "blocks/benches/ports.hpp"
#include "blocks/figures/cost.hpp"
#include "blocks/figures/device.hpp"
#include "hwsim/core/clock.hpp"
#include "microcode/sequencer.hpp"

#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace hwsim::schematics {

using figures::Component;
using figures::Cost;

/// The mark of a shared bench built from the bench's ParamReader (it reads
/// parameters of its own first): DeviceBench gives it the reader.
struct ReadsParams {};

class Bench {
public:
  virtual ~Bench();
  Bench(const Bench&) = delete;
  Bench& operator=(const Bench&) = delete;

  virtual const Info& info() const = 0;
  virtual std::vector<PortSpec> ports() const = 0;
  /// Writes the input pins; throws InputError naming the port.
  virtual void load(const Values& in) = 0;
  virtual Values outputs() const = 0;
  /// The exact mathematics the scheme approximates, in double.
  virtual Values reference(const Values& in) const = 0;
  /// The sequencer of a microcoded device, else nullptr.
  virtual microcode::Sequencer* sequencer() { return nullptr; }
  /// Parameters and their values in force (for describe and reports): by
  /// default what the reader given to attach() read.
  virtual std::map<std::string, std::string> parameters() const { return in_force_; }
  /// Registers, in the order `regs` prints them.
  virtual std::vector<const Signal*> registers() const;
  /// Inputs for `hwsim sweep`: a grid over each scalar input's domain (or
  /// the given range) and random points, `samples` in all. Benches with
  /// constrained inputs (unit vectors, span angles) override it.
  virtual std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                           const std::map<std::string, Range>& ranges) const;
  /// The quantities `sweep_inputs` draws and a range may narrow: by default
  /// every scalar input over its domain. Benches that derive their inputs (a
  /// span's set-up from its end normals) name what they draw instead.
  virtual std::vector<SweepDimension> sweep_dimensions() const;
  /// The default dimensions of these scalar inputs only (for overrides).
  std::vector<SweepDimension> scalar_dimensions(std::initializer_list<const char*> names) const;
  /// The parameter a sweep compares side by side by default ("coeffs") and
  /// its values; empty when there is none.
  virtual std::pair<std::string, std::vector<std::string>> sweep_variants() const { return {}; }
  /// Scheme-specific analyses `hwsim sweep` prints after its error table;
  /// `samples` is the sweep's --samples.
  virtual std::vector<Table> sweep_analysis(std::size_t samples) {
    (void)samples;
    return {};
  }
  /// Warnings about inputs outside the documented domain. The base checks
  /// each element against its PortSpec's [lo, hi]; benches whose domain
  /// couples inputs (the angle between two end normals) or whose device
  /// saturates on some inputs inside it extend it.
  virtual std::vector<std::string> domain_warnings(const Values& in) const;

  /// The device: the simulator's top module.
  Module& device() const { return *top_; }
  Simulator& sim() const { return top_->sim(); }
  std::string path() const { return top_->path(); }
  Clock& clock() const { return *clock_; }
  const Signal& clk() const { return clock_->signal(); }
  Signal& start() const { return *start_; }

  /// Runs one computation: load, start, clock until done. Returns clocks.
  /// Throws std::runtime_error naming the microprogram if `done` does not
  /// come within `max_clocks`, and InputError if the microprogram writes
  /// more results than the span has (see overrun()).
  std::uint64_t run(const Values& in, std::uint64_t max_clocks = kMaxClocks);
  /// Loads inputs and raises start (the first step then begins the program).
  void begin(const Values& in);
  /// True once the computation has finished (always, for combinational ones).
  bool finished();
  /// One clock of an interactive session; lowers start after the first.
  /// Throws InputError, naming the clock, when the microprogram writes past
  /// the span (overrun()).
  void step_clock();

  /// The bench's and its simulator's state between clocks (save, restore).
  struct Saved {
    Snapshot sim;
    std::uint64_t begun_at = 0;
  };
  Saved save() const { return {sim().snapshot(), begun_at_}; }
  /// Back to `s`, given `in`, the inputs last loaded before it was saved.
  /// A bench's own state (the span's length, its set-up, the sinks' sizes)
  /// is what loading those inputs made it, so they are loaded again, and
  /// the simulator's state, restored over it, undoes what loading wrote.
  void restore(const Saved& s, const Values& in) {
    load(in);
    sim().restore(s.sim);
    begun_at_ = s.begun_at;
  }

  static constexpr std::uint64_t kMaxClocks = 1u << 20;

  /// Writes port `name`'s value `v` into `s` (rounded to the nearest word);
  /// InputError if it does not fit the signal's format. The benches' write
  /// of an input word, and their helpers' (span_io, span_setup).
  static void put(Signal& s, const std::string& port, double v);

protected:
  Bench() = default;
  /// Binds the bench to `top`, the device at the top of the simulator: its
  /// clock generator the bench's to step, its start pin the host's.
  void attach(figures::Device& top);
  /// The same, once `r` has read every parameter: refuses one nobody read
  /// (ParamReader::finish) and keeps those read as parameters().
  void attach(figures::Device& top, const ParamReader& r) {
    r.finish();
    in_force_ = r.in_force();
    attach(top);
  }

  /// Empty while the device's outputs fit the span loaded; else what has
  /// more results than the span ("NX–NZ hold 17 normals for a span of 16
  /// pixels"): a microprogram that writes too often, not a hardware fault.
  virtual std::string overrun() const { return {}; }
  /// Throws the InputError of overrun(), if any: outputs() of a span bench
  /// calls it, so no caller sees more results than the span has.
  void refuse_overrun() const;

  static const std::vector<double>& get(const Values& in, const std::string& port, std::size_t n);
  /// The one value of port `name`, a whole number in [lo, hi]; else InputError.
  static int get_whole(const Values& in, const std::string& port, int lo, int hi);

  /// The one run loop: raises start on the inputs already loaded and clocks
  /// until done (run() after its load; a bench that loads otherwise, as
  /// Fig. 4.10's spans, after its own). `reload` loads the same inputs again
  /// (to find the clock of an extra write).
  std::uint64_t run_loaded(std::uint64_t max_clocks, const std::function<void()>& reload);

private:
  void raise_start();
  void clock_once();
  std::string program_file() const;

  Module* top_ = nullptr;
  Signal* start_ = nullptr;
  Clock* clock_ = nullptr;
  std::uint64_t begun_at_ = 0; // the clock count at the last begin()
  std::map<std::string, std::string> in_force_;
};

/// The device's cost, counted from its instances.
inline Cost cost_of(const Bench& b) { return figures::cost_of(b.device()); }

} // namespace hwsim::schematics
