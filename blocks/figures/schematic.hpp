// What every schematic (one thesis figure) offers the host: its port table,
// a float reference beside it, its cost, and a start/done handshake so one
// harness can run, step, trace and sweep any of them.
#pragma once

#include "hwsim/core/clock.hpp"
#include "hwsim/core/module.hpp"
#include "hwsim/core/simulator.hpp"
#include "microcode/sequencer.hpp"

#include <initializer_list>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hwsim::figures {}

namespace hwsim::schematics {

// The schematics not yet split into a device and a bench use the devices
// (blocks/figures, namespace figures) as their own.
using namespace figures;

/// Values at the host boundary: each port a list of doubles (a scalar has
/// one, a vector three, a span m or 3·m).
using Values = std::map<std::string, std::vector<double>>;

enum class Shape : std::uint8_t {
  scalar,      ///< one value
  vector3,     ///< x, y, z
  span,        ///< one value per pixel of a span (m values)
  vector_span, ///< one vector per pixel of a span (3·m values, x y z per pixel)
};

/// A sweep's range for one input ("--param x=0:0.5").
struct Range {
  double lo = 0, hi = 0;
};

/// What `hwsim sweep --param NAME=LO:HI` may narrow: one quantity a sweep
/// draws its inputs from, and the range it may take.
struct SweepDimension {
  std::string name;
  double lo = 0, hi = 0;
  std::string domain; ///< the range in words, for errors
};

/// A tiny portable generator (SplitMix64) so sweeps give the same points on
/// every platform for the same seed.
class Rng {
public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi].
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1p-53; }

private:
  std::uint64_t s_;
};

struct PortSpec {
  std::string name;
  bool input = true;
  Shape shape = Shape::scalar;
  Format format;
  std::string meaning;
  double lo = 0, hi = 0; ///< documented domain of each element (inputs)
  std::string domain;    ///< the domain in words
  std::vector<double> example; ///< inputs: the value `run` uses when none is given
  /// A vector of R, G, B (not a direction): no angle or length to compare.
  bool colour = false;
};

/// A user error in the inputs (a value outside its format, a missing port).
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A small table of results: printed as text, emitted as JSON rows.
struct Table {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows; ///< cells as formatted text
};

struct Params {
  std::map<std::string, std::string> values; ///< --param NAME=VALUE
  std::string microcode_text;                ///< empty: the built-in program
  std::string microcode_file;                ///< its name in error messages
  Scheduling scheduling = Scheduling::levelised; ///< how the simulator schedules it
};

struct Info {
  std::string id;     ///< "fig3_3"
  std::string figure; ///< "Fig. 3.3"
  std::string title;
};

class Schematic : public Module {
public:
  Schematic(Simulator& sim, const std::string& id);

  virtual const Info& info() const = 0;
  virtual std::vector<PortSpec> ports() const = 0;
  /// Writes the input signals; throws InputError naming the port.
  virtual void load(const Values& in) = 0;
  virtual Values outputs() const = 0;
  /// The exact mathematics the scheme approximates, in double.
  virtual Values reference(const Values& in) const = 0;
  /// The sequencer for microcoded schematics, else nullptr.
  virtual microcode::Sequencer* sequencer() { return nullptr; }
  /// Parameters and their values in force (for describe and reports).
  virtual std::map<std::string, std::string> parameters() const { return {}; }
  /// Registers, in the order `regs` prints them.
  virtual std::vector<const Signal*> registers() const;
  /// Inputs for `hwsim sweep`: a grid over each scalar input's domain (or
  /// the given range) and random points, `samples` in all. Schematics with
  /// constrained inputs (unit vectors, span angles) override it.
  virtual std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                           const std::map<std::string, Range>& ranges) const;
  /// The quantities `sweep_inputs` draws and a range may narrow: by default
  /// every scalar input over its domain. Schematics that derive their inputs
  /// (a span's set-up from its end normals) name what they draw instead.
  virtual std::vector<SweepDimension> sweep_dimensions() const;
  /// The default dimensions of these scalar inputs only (for overrides).
  std::vector<SweepDimension> scalar_dimensions(std::initializer_list<const char*> names) const;
  /// The parameter a sweep compares side by side by default ("coeffs") and
  /// its values; empty when there is none.
  virtual std::pair<std::string, std::vector<std::string>> sweep_variants() const { return {}; }
  /// Scheme-specific analyses `hwsim sweep` prints after its error table
  /// (e.g. a specular lobe's clamp and half-maximum angles per n, a
  /// recurrence's drift over span length); empty by default. `samples` is
  /// the sweep's --samples.
  virtual std::vector<Table> sweep_analysis(std::size_t samples) { (void)samples; return {}; }
  /// Warnings about inputs outside the documented domain. The base checks
  /// each element against its PortSpec's [lo, hi]; schematics whose domain
  /// couples inputs (the angle between two end normals) extend it.
  virtual std::vector<std::string> domain_warnings(const Values& in) const;

  Signal clk;   ///< the schematic's clock
  Signal start; ///< driven by the host: begin a computation
  Clock clock;

  /// Runs one computation: load, start, clock until done. Returns clocks.
  std::uint64_t run(const Values& in, std::uint64_t max_clocks = 1u << 20);
  /// Loads inputs and raises start (the first step then begins the program).
  void begin(const Values& in);
  /// True once the computation has finished (always, for combinational ones).
  bool finished();
  /// One clock of an interactive session; lowers start after the first.
  void step_clock();

protected:
  /// Writes port `name`'s value `v` (a double) into `s`; InputError if it
  /// does not fit the signal's format.
  static void put(Signal& s, const std::string& port, double v);
  static const std::vector<double>& get(const Values& in, const std::string& port, std::size_t n);
  /// Rejects parameters the schematic does not know.
  static void check_params(const Params& p, std::initializer_list<const char*> known, const std::string& id);
};

/// The schematics not yet split into a device and a bench (the benches'
/// catalogue, blocks/benches/catalogue.hpp, wraps them), and the figures
/// that still build them by id.
namespace legacy {
struct Entry {
  Info info;
  std::unique_ptr<Schematic> (*make)(Simulator&, const Params&);
};
const std::vector<Entry>& catalogue();
const Entry* find(const std::string& id);

/// A simulator with one elaborated schematic in it.
struct Instance {
  std::unique_ptr<Simulator> sim;
  std::unique_ptr<Schematic> top;
};
/// Builds and elaborates `id`; throws std::invalid_argument for an unknown id.
Instance instantiate(const std::string& id, const Params& params = {});
} // namespace legacy

} // namespace hwsim::schematics
