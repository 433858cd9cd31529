// The harness every bench shares: the default sweep, domain checks, the
// host's writes and the one run loop.
#include "blocks/benches/bench.hpp"

#include "blocks/benches/vec3.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/register.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

Bench::~Bench() = default;

void Bench::attach(figures::Device& top) {
  top_ = &top;
  start_ = top.start_pin();
  clock_ = top.clock_generator();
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

std::vector<const Signal*> Bench::registers() const {
  std::vector<const Signal*> out;
  find_registers(device(), out);
  return out;
}

std::vector<Values> Bench::sweep_inputs(std::size_t samples, std::uint64_t seed,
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
        const vec::Vec3 u = vec::random_unit(rng);
        v[p.name] = {u[0], u[1], u[2]};
      } else {
        const double t = grid ? (g > 1 ? static_cast<double>(k) / static_cast<double>(g - 1) : 0.5) : rng.uniform(0, 1);
        v[p.name] = {r.lo + (r.hi - r.lo) * t};
      }
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<SweepDimension> Bench::sweep_dimensions() const {
  std::vector<SweepDimension> out;
  for (const PortSpec& p : ports())
    if (p.input && p.shape == Shape::scalar)
      out.push_back({p.name, p.lo, p.hi, p.domain.empty() ? fmt::format("[{}, {}]", p.lo, p.hi) : p.domain});
  return out;
}

std::vector<SweepDimension> Bench::scalar_dimensions(std::initializer_list<const char*> names) const {
  std::vector<SweepDimension> out;
  for (const SweepDimension& d : Bench::sweep_dimensions())
    for (const char* n : names)
      if (d.name == n) out.push_back(d);
  return out;
}

std::vector<std::string> Bench::domain_warnings(const Values& in) const {
  std::vector<std::string> w;
  for (const PortSpec& p : ports()) {
    if (!p.input || p.lo == p.hi) continue;
    auto it = in.find(p.name);
    if (it == in.end()) continue;
    for (double v : it->second)
      if (v < p.lo || v > p.hi) {
        w.push_back(fmt::format("{} = {} is outside the scheme's domain {}: the result is not meaningful", p.name, v,
                                p.domain.empty() ? fmt::format("[{}, {}]", p.lo, p.hi) : p.domain));
        break;
      }
  }
  return w;
}

void Bench::put(Signal& s, const std::string& port, double v) {
  try {
    s.write(from_double(v, s.format()).bits);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("input {}: {}", port, e.what()));
  }
}

const std::vector<double>& Bench::get(const Values& in, const std::string& port, std::size_t n) {
  auto it = in.find(port);
  if (it == in.end()) throw InputError(fmt::format("input {} is missing", port));
  if (it->second.size() != n)
    throw InputError(fmt::format("input {} takes {} value{}, got {}", port, n, n == 1 ? "" : "s", it->second.size()));
  return it->second;
}

int Bench::get_whole(const Values& in, const std::string& port, int lo, int hi) {
  const double v = get(in, port, 1)[0];
  if (!(v == std::floor(v)) || v < lo || v > hi)
    throw InputError(fmt::format("input {} must be a whole number from {} to {}, not {}", port, lo, hi, v));
  return static_cast<int>(v);
}

void Bench::begin(const Values& in) {
  load(in);
  raise_start();
}

bool Bench::finished() {
  auto* seq = sequencer();
  return seq == nullptr || (seq->done.bit() && !seq->busy.bit());
}

void Bench::step_clock() {
  clock_once();
  if (const std::string what = overrun(); !what.empty())
    throw InputError(fmt::format("{}: {} (the extra write at clock {} after start)", program_file(), what,
                                 clock_->cycles() - begun_at_));
}

std::string Bench::program_file() const {
  // sequencer() is the host's non-const accessor; reading its program changes nothing.
  auto* seq = const_cast<Bench*>(this)->sequencer();
  return seq ? seq->program().file : info().id;
}

void Bench::refuse_overrun() const {
  if (const std::string what = overrun(); !what.empty())
    throw InputError(
        fmt::format("{}: {}: the microprogram writes more results than the span has", program_file(), what));
}

std::uint64_t Bench::run(const Values& in, std::uint64_t max_clocks) {
  load(in);
  return run_loaded(max_clocks, [&] { load(in); });
}

std::uint64_t Bench::run_loaded(std::uint64_t max_clocks, const std::function<void()>& reload) {
  raise_start();
  if (sequencer() == nullptr) {
    // Combinational: the result is there once the inputs settle.
    start_->write(0);
    sim().settle();
    sim().sample_tracers();
    return 0;
  }
  std::uint64_t n = 0;
  do {
    if (n == max_clocks) {
      // A built-in program that does not end is a bug here; the user's is their input.
      const std::string file = program_file();
      const std::string what =
          fmt::format("{}: no 'done' within {} clocks (microprogram {})", path(), max_clocks, file);
      if (file.rfind("builtin:", 0) == 0) throw std::runtime_error(what);
      throw InputError(what);
    }
    clock_once();
    ++n;
  } while (!finished());
  // Checked once at the end, so the loop costs nothing more; only a run that
  // wrote too much is run again to find the clock of the extra write.
  if (const std::string what = overrun(); !what.empty()) {
    reload();
    raise_start();
    for (std::uint64_t k = 0; k < kMaxClocks && overrun().empty(); ++k) clock_once();
    throw InputError(fmt::format("{}: {} (the extra write at clock {} after start)", program_file(), what,
                                 clock_->cycles() - begun_at_));
  }
  return n;
}

void Bench::raise_start() {
  begun_at_ = clock_->cycles();
  start_->write(1);
  sim().settle();
  sim().sample_tracers();
}

void Bench::clock_once() {
  clock_->step();
  if (start_->bit()) {
    start_->write(0);
    sim().settle();
    sim().sample_tracers();
  }
}

} // namespace hwsim::schematics
