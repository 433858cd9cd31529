// The two places a device is built (device.hpp).
#include "blocks/figures/device.hpp"

#include <stdexcept>

namespace hwsim::figures {

namespace {
std::unique_ptr<Signal> pin(Module& m, const char* name) { return std::make_unique<Signal>(m, name, Format::bit()); }
} // namespace

Device::Device(Simulator& sim, std::string name)
    : Module(sim, std::move(name)), clk_pin_(pin(*this, "clk")), start_pin_(pin(*this, "start")),
      clock_gen_(std::make_unique<Clock>(*this, *clk_pin_)), clk(*clk_pin_), start_(start_pin_.get()) {
  start_pin_->set_external();
}

Device::Device(Module& parent, std::string name, const Signal& clock, const Signal* go, Pins pins)
    : Module(parent, std::move(name)), clk_pin_(pins == Pins::keep ? pin(*this, "clk") : nullptr),
      start_pin_(pins == Pins::keep ? pin(*this, "start") : nullptr), clk(clock), start_(go) {}

Device::Device(Module& parent, std::string name, const Signal& clock)
    : Module(parent, std::move(name)), clk(clock), start_(nullptr) {}

Device::Device(Simulator& sim, std::string name, const Signal*, const Signal*, Pins) : Device(sim, std::move(name)) {}

Device::Device(Module& parent, std::string name, const Signal* clock, const Signal* go, Pins pins)
    : Device(parent, std::move(name), *clock, go, pins) {}

Device::Device(const Placement& at, std::string name)
    : Module(*at.sim, at.parent, std::move(name)),
      clk_pin_(at.parent == nullptr || at.pins == Pins::keep ? pin(*this, "clk") : nullptr),
      start_pin_(at.parent == nullptr || at.pins == Pins::keep ? pin(*this, "start") : nullptr),
      clock_gen_(at.parent == nullptr ? std::make_unique<Clock>(*this, *clk_pin_) : nullptr),
      clk(at.parent == nullptr ? *clk_pin_ : *at.clock), start_(at.parent == nullptr ? start_pin_.get() : at.go) {
  if (at.parent == nullptr) start_pin_->set_external();
}

const Signal& Device::start() const {
  if (!start_) throw std::logic_error(path() + ": no start was given to this device");
  return *start_;
}

} // namespace hwsim::figures
