// What a bench speaks to the host in: values (each port a list of doubles),
// the port table, sweep ranges and dimensions, tables of results, the
// parameters and microcode a user gives, and the error for bad input.
#pragma once

#include "blocks/numerics/splitmix.hpp"
#include "hwsim/core/simulator.hpp"
#include "hwsim/fixed/format.hpp"

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace hwsim::schematics {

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

/// Sweeps draw from SplitMix64, so they give the same points on every
/// platform for the same seed.
using Rng = numerics::SplitMix64;

struct PortSpec {
  std::string name;
  bool input = true;
  Shape shape = Shape::scalar;
  Format format;
  std::string meaning;
  double lo = 0, hi = 0;       ///< documented domain of each element (inputs)
  std::string domain;          ///< the domain in words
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
  std::map<std::string, std::string> values;     ///< --param NAME=VALUE
  std::string microcode_text;                    ///< empty: the built-in program
  std::string microcode_file;                    ///< its name in error messages
  Scheduling scheduling = Scheduling::levelised; ///< how the simulator schedules it
};

struct Info {
  std::string id;     ///< "fig3_3"
  std::string figure; ///< "Fig. 3.3"
  std::string title;
};
/// A bench type's Info as literals, so that the type states it at compile
/// time (FigureBench::static_info makes the Info of it).
struct About {
  const char* id;
  const char* figure;
  const char* title;
};

} // namespace hwsim::schematics
