// What every figure's device starts from: a module with a clock and a start.
// A device is built in one of two places, and its constructor says which:
//  - at the top of a simulator, as its bench's device: it then owns a clk
//    pin, the clock generator on it (CLKGEN, which the bench steps) and a
//    start pin (the bench raises it for the first clock), and runs on them.
//    The generator is built right after the pins, so that it is the
//    netlist's first process as in every top-level figure: the levelised
//    schedule runs fig3_2 some 25 % slower with it last;
//  - inside a parent device, which hands it the clock and start it runs on
//    (its own clock, a control of its sequencer). The parent also says
//    whether the child keeps its own clk and start pins, unconnected: Fig.
//    4.10 keeps them for the figures it holds, so that a figure's VCD scope
//    lists the same signals alone and inside the subsystem.
// Everything else a device takes is typed: formats, fraction bits, variants,
// coefficient sets and its assembled microprogram as constructor arguments,
// the words a host holds as Signal members (its input registers), the nets of
// other blocks as Signal references or as port functions the parent calls.
#pragma once

#include "hwsim/core/clock.hpp"
#include "hwsim/core/module.hpp"

#include <array>
#include <memory>
#include <string>

namespace hwsim::figures {

/// Three nets of a vector, x y z.
using Signals3 = std::array<const Signal*, 3>;

/// Whether a device inside another keeps its own clk and start pins.
enum class Pins : std::uint8_t {
  none, ///< only the parent's nets
  keep, ///< its clk and start pins stay, unconnected (see the file comment)
};

/// Where a device is built, as a value, for a device whose caller chooses:
/// at the top of `sim` (converted from the Simulator), or inside `parent` on
/// the parent's `clock` and `go`, keeping its own pins or not.
struct Placement {
  Placement(Simulator& sim) : sim(&sim) {} // NOLINT(google-explicit-constructor): a device "on" a simulator
  Placement(Module& parent, const Signal& clock, const Signal& go, Pins pins = Pins::keep)
      : sim(&parent.sim()), parent(&parent), clock(&clock), go(&go), pins(pins) {}

  Simulator* sim;
  Module* parent = nullptr; ///< nullptr: the top
  const Signal* clock = nullptr;
  const Signal* go = nullptr;
  Pins pins = Pins::none;
};

class Device : public Module {
  // First, so that they exist when the references below bind to them.
  std::unique_ptr<Signal> clk_pin_, start_pin_;
  std::unique_ptr<Clock> clock_gen_;

public:
  /// The clock the device runs on: its clk pin at the top, else the parent's.
  const Signal& clk;
  /// Its start: the start pin at the top, else the parent's net (a
  /// combinational device inside a parent has none, nor one whose parent
  /// binds its sequencer's start later; asking then throws).
  const Signal& start() const;

  /// The pins of a device at the top (the bench drives them); nullptr inside
  /// a parent that keeps none.
  Signal* clk_pin() const { return clk_pin_.get(); }
  Signal* start_pin() const { return start_pin_.get(); }
  /// The clock generator on the clk pin (at the top only).
  Clock* clock_generator() const { return clock_gen_.get(); }

protected:
  /// At the top of `sim`: clk and start pins, the device runs on them.
  Device(Simulator& sim, std::string name);
  /// Inside `parent`, on the parent's `clock` and `go` (nullptr: the parent
  /// binds the start later, through a port of the device).
  Device(Module& parent, std::string name, const Signal& clock, const Signal* go, Pins pins);
  /// Inside `parent`, combinational: a clock (its multipliers' latency
  /// input) and no start, no pins.
  Device(Module& parent, std::string name, const Signal& clock);
  /// The first two as one, where `at` says which.
  explicit Device(const Placement& at, std::string name);
  /// The first two with one parameter list, for a device's constructor
  /// template over its place (Simulator or Module): at the top `clock`, `go`
  /// and `pins` are not used.
  Device(Simulator& sim, std::string name, const Signal* clock, const Signal* go, Pins pins);
  Device(Module& parent, std::string name, const Signal* clock, const Signal* go, Pins pins);

private:
  const Signal* start_;
};

} // namespace hwsim::figures
