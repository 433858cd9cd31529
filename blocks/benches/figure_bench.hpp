// What a figure's bench says by its type alone, written once: its Info (from
// the constant `about`, so that the catalogue lists benches without building
// them) and its device's sequencer, where the device `dev` has one. A
// bench derives from FigureBench<itself> (or <itself, a shared bench>), or
// from DeviceBench when it builds its device from one configuration, or
// from PinBench (pin_bench.hpp) when its ports are its device's pins, and
// states only its ports, loading, outputs and reference; the parameters in
// force are what its constructor's ParamReader read (Bench::attach).
#pragma once

#include "blocks/benches/bench.hpp"

#include <type_traits>

namespace hwsim::schematics {

template <class Self, class Base = Bench> class FigureBench : public Base {
public:
  static const Info& static_info() {
    static const Info i{Self::about.id, Self::about.figure, Self::about.title};
    return i;
  }
  const Info& info() const final { return static_info(); }
  microcode::Sequencer* sequencer() override {
    if constexpr (requires(Self & s) { s.dev.seq; }) return &static_cast<Self*>(this)->dev.seq;
    else return Base::sequencer();
  }

protected:
  using Base::Base;
};

/// The bench of a device built from one configuration: `Self::config(r)`
/// reads the parameters it is built from (kept as cfg_), the device is named
/// by the bench's id, and once it is built the bench attaches to it (Base's
/// attach: a shared bench's keeps its typed device too), which refuses a
/// parameter nobody read. A Base that reads parameters of its own (marked
/// ReadsParams: the specular models') is given the reader first.
template <class Self, class Device, class Base = Bench, class Config = typename Device::Config> class DeviceBench
    : public FigureBench<Self, Base> {
public:
  DeviceBench(Simulator& sim, ParamReader r) : DeviceBench(sim, r, std::is_base_of<ReadsParams, Base>{}) {}

protected:
  const Config cfg_;

public:
  Device dev;

private:
  DeviceBench(Simulator& sim, ParamReader& r, std::true_type)
      : FigureBench<Self, Base>(r), cfg_(Self::config(r)), dev(sim, Self::about.id, cfg_) {
    this->attach(dev, r);
  }
  DeviceBench(Simulator& sim, ParamReader& r, std::false_type) : cfg_(Self::config(r)), dev(sim, Self::about.id, cfg_) {
    this->attach(dev, r);
  }
};

} // namespace hwsim::schematics
