// A bench whose ports are its device's pins, one signal an element: it states
// each port once, beside the signals that carry it (pins()), and this base
// answers ports(), load() and outputs() from that one table, so the three
// cannot disagree. Benches whose inputs are set up (spans) write their own.
#pragma once

#include "blocks/benches/figure_bench.hpp"

#include <string>
#include <utility>
#include <vector>

namespace hwsim::schematics {

/// One row of the port table and its signals, element by element (x, y, z of
/// a vector). The format is the first signal's.
struct Pin {
  PortSpec spec;
  std::vector<const Signal*> signals;
};

/// An input pin: a scalar on one signal, a vector on three.
inline Pin input(std::string name, std::vector<const Signal*> s, std::string meaning, double lo, double hi,
                 std::string domain, std::vector<double> example) {
  const Shape shape = s.size() == 3 ? Shape::vector3 : Shape::scalar;
  return {{std::move(name), true, shape, s.front()->format(), std::move(meaning), lo, hi, std::move(domain),
           std::move(example)},
          std::move(s)};
}

/// An output pin: a scalar on one signal, a vector on three.
inline Pin output(std::string name, std::vector<const Signal*> s, std::string meaning) {
  const Shape shape = s.size() == 3 ? Shape::vector3 : Shape::scalar;
  return {{std::move(name), false, shape, s.front()->format(), std::move(meaning), 0, 0, "", {}}, std::move(s)};
}

/// `Base` is the bench's FigureBench, or its DeviceBench (DevicePinBench).
template <class Self, class Base = FigureBench<Self>> class PinBench : public Base {
public:
  std::vector<PortSpec> ports() const final {
    std::vector<PortSpec> out;
    for (auto& p : self().pins()) out.push_back(std::move(p.spec));
    return out;
  }

  void load(const Values& in) final {
    // Every input's presence and length first, then the writes: a missing
    // port is named whatever the others hold.
    const auto pins = self().pins();
    std::vector<const std::vector<double>*> given;
    for (const auto& p : pins)
      if (p.spec.input) given.push_back(&Bench::get(in, p.spec.name, p.signals.size()));
    auto v = given.begin();
    for (const auto& p : pins) {
      if (!p.spec.input) continue;
      // The table is read by const members too, so it holds its signals
      // const; an input pin's are the nets the host, this bench, drives.
      for (std::size_t i = 0; i < p.signals.size(); ++i)
        Bench::put(const_cast<Signal&>(*p.signals[i]), p.spec.name, (**v)[i]);
      ++v;
    }
  }

  Values outputs() const final {
    Values v;
    for (const auto& p : self().pins())
      if (!p.spec.input)
        for (const Signal* s : p.signals) v[p.spec.name].push_back(s->to_double());
    return v;
  }

protected:
  using Base::Base;

private:
  const Self& self() const { return static_cast<const Self&>(*this); }
};

/// A pin bench that builds its device from one configuration (DeviceBench).
template <class Self, class Device, class Config = typename Device::Config> using DevicePinBench =
    PinBench<Self, DeviceBench<Self, Device, Bench, Config>>;

} // namespace hwsim::schematics
