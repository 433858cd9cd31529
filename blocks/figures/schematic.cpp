// The harness shared by every schematic, and the catalogue.
#include "blocks/figures/schematic.hpp"

#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/register.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

Schematic::Schematic(Simulator& sim, const std::string& id)
    : Module(sim, id), clk(*this, "clk", Format::bit()), start(*this, "start", Format::bit()),
      clock(*this, clk) {
  start.set_external();
}

namespace {
void find_registers(const Module& m, std::vector<const Signal*>& out) {
  if (auto* r = dynamic_cast<const blocks::Register*>(&m)) out.push_back(&r->q);
  if (auto* a = dynamic_cast<const blocks::AccumulatingAdder*>(&m)) out.push_back(&a->q);
  if (auto* c = dynamic_cast<const blocks::Counter*>(&m)) out.push_back(&c->q);
  if (auto* s = dynamic_cast<const microcode::Sequencer*>(&m)) out.push_back(&s->upc);
  for (const Module* c : m.children()) find_registers(*c, out);
}
} // namespace

std::vector<const Signal*> Schematic::registers() const {
  std::vector<const Signal*> out;
  find_registers(*this, out);
  return out;
}

std::vector<Values> Schematic::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                            const std::map<std::string, Range>& ranges) const {
  Rng rng(seed);
  std::vector<Values> out;
  const auto specs = ports();
  for (std::size_t k = 0; k < samples; ++k) {
    Values v;
    // The first half is a grid over each scalar's range (ends included), the
    // rest random; vectors are random unit vectors.
    const bool grid = k < samples / 2;
    const std::size_t g = samples / 2;
    for (const auto& p : specs) {
      if (!p.input) continue;
      Range r{p.lo, p.hi};
      if (auto it = ranges.find(p.name); it != ranges.end()) r = it->second;
      if (p.shape == Shape::vector3) {
        double x, y, z, n2;
        do {
          x = rng.uniform(-1, 1), y = rng.uniform(-1, 1), z = rng.uniform(-1, 1);
          n2 = x * x + y * y + z * z;
        } while (n2 < 1e-6 || n2 > 1);
        const double n = std::sqrt(n2);
        v[p.name] = {x / n, y / n, z / n};
      } else {
        const double t = grid ? (g > 1 ? static_cast<double>(k) / static_cast<double>(g - 1) : 0.5) : rng.uniform(0, 1);
        v[p.name] = {r.lo + (r.hi - r.lo) * t};
      }
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<SweepDimension> Schematic::sweep_dimensions() const {
  std::vector<SweepDimension> out;
  for (const PortSpec& p : ports())
    if (p.input && p.shape == Shape::scalar)
      out.push_back({p.name, p.lo, p.hi, p.domain.empty() ? fmt::format("[{}, {}]", p.lo, p.hi) : p.domain});
  return out;
}

std::vector<SweepDimension> Schematic::scalar_dimensions(std::initializer_list<const char*> names) const {
  std::vector<SweepDimension> out;
  for (const SweepDimension& d : Schematic::sweep_dimensions())
    for (const char* n : names)
      if (d.name == n) out.push_back(d);
  return out;
}

std::vector<std::string> Schematic::domain_warnings(const Values& in) const {
  std::vector<std::string> w;
  for (const PortSpec& p : ports()) {
    if (!p.input || p.lo == p.hi) continue;
    auto it = in.find(p.name);
    if (it == in.end()) continue;
    for (double v : it->second)
      if (v < p.lo || v > p.hi) {
        w.push_back(fmt::format("{} = {} is outside the scheme's domain {}: the result is not meaningful",
                                p.name, v, p.domain.empty() ? fmt::format("[{}, {}]", p.lo, p.hi) : p.domain));
        break;
      }
  }
  return w;
}

void Schematic::put(Signal& s, const std::string& port, double v) {
  try {
    s.write(from_double(v, s.format()).bits);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("input {}: {}", port, e.what()));
  }
}

const std::vector<double>& Schematic::get(const Values& in, const std::string& port, std::size_t n) {
  auto it = in.find(port);
  if (it == in.end()) throw InputError(fmt::format("input {} is missing", port));
  if (it->second.size() != n)
    throw InputError(fmt::format("input {} takes {} value{}, got {}", port, n, n == 1 ? "" : "s",
                                 it->second.size()));
  return it->second;
}

void Schematic::check_params(const Params& p, std::initializer_list<const char*> known, const std::string& id) {
  for (auto& [k, v] : p.values) {
    bool ok = false;
    std::string list;
    for (const char* n : known) {
      ok |= k == n;
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    if (!ok)
      throw InputError(fmt::format("{} has no parameter '{}' (parameters: {})", id, k, list.empty() ? "none" : list));
  }
}

void Schematic::begin(const Values& in) {
  load(in);
  start.write(1);
  sim().settle();
  sim().sample_tracers();
}

bool Schematic::finished() {
  auto* seq = sequencer();
  return seq == nullptr || (seq->done.bit() && !seq->busy.bit());
}

void Schematic::step_clock() {
  clock.step();
  if (start.bit()) {
    start.write(0);
    sim().settle();
    sim().sample_tracers();
  }
}

std::uint64_t Schematic::run(const Values& in, std::uint64_t max_clocks) {
  begin(in);
  if (sequencer() == nullptr) {
    // Combinational: the result is there once the inputs settle.
    start.write(0);
    sim().settle();
    sim().sample_tracers();
    return 0;
  }
  std::uint64_t n = 0;
  do {
    if (n == max_clocks) throw std::runtime_error(fmt::format("{}: no 'done' within {} clocks", path(), max_clocks));
    step_clock();
    ++n;
  } while (!finished());
  return n;
}

} // namespace hwsim::schematics
