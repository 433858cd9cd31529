// Hardware cost of the complete methods: each method's schematics from the
// catalogue, their component counts (schematics::cost_of), a gate-equivalent
// estimate, and their clocks per pixel measured by running them.
//
// The gate-equivalent model (1 GE = the area of a two-input NAND; GateModel
// holds the numbers, those of a generic static-CMOS standard-cell library):
//   n-bit adder, subtractor        n full adders          7 GE a bit
//   k-operand n-bit adder          (k − 1)·n full adders
//   a×b multiplier                 a·b array cells        8 GE a cell (AND + full adder)
//   register / accumulator bit     D flip-flop + enable   6 + 2 GE (+ 7 for the accumulator's adder)
//   counter bit                    flip-flop, enable, half adder  6 + 2 + 3.5 GE
//   k-channel n-bit multiplexer    (k − 1)·n 2:1 muxes    2.25 GE each
//   n-bit comparator               a carry chain          3.5 GE a bit (against a constant too)
//   key block                      an AND a bit           1.25 GE
//   PROM                           a transistor a bit     0.25 GE (mask ROM; decoder not counted)
//   wired shifts, constants, sinks nothing
// Not counted: wiring, clock tree, the PROMs' address decoders. An array
// multiplier dominates every datapath here, so the estimate is good to the
// factor that the choice of multiplier architecture (array, Booth, Wallace)
// makes, about ±30 %; the comparison between methods is what it is for.
#include "host/report/claims.hpp"

#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_5.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "microcode/sequencer.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <sstream>

namespace hwsim::claims {

namespace {

void walk(const Module& m, const GateModel& g, GateCount& c) {
  using namespace blocks;
  const double reg_bit = g.flip_flop + g.enable;
  if (auto* x = dynamic_cast<const Multiplier*>(&m)) {
    c.ge_multipliers += g.mult_cell * x->a.format().width * x->b.format().width;
    c.ge_registers += reg_bit * x->latency() * x->p.format().width;
  } else if (auto* x = dynamic_cast<const Adder*>(&m)) {
    c.ge_adders += g.full_adder * x->sum.format().width;
  } else if (auto* x = dynamic_cast<const MultiOperandAdder*>(&m)) {
    c.ge_adders += g.full_adder * (x->operands() - 1) * x->sum.format().width;
  } else if (auto* x = dynamic_cast<const AccumulatingAdder*>(&m)) {
    c.ge_adders += g.full_adder * x->q.format().width;
    c.ge_registers += reg_bit * x->q.format().width;
  } else if (auto* x = dynamic_cast<const Register*>(&m)) {
    c.ge_registers += reg_bit * x->q.format().width;
  } else if (auto* x = dynamic_cast<const Counter*>(&m)) {
    c.ge_registers += (reg_bit + g.half_adder) * x->q.format().width;
  } else if (auto* x = dynamic_cast<const Multiplexer*>(&m)) {
    c.ge_other += g.mux2 * (x->channels() - 1) * x->y.format().width;
  } else if (auto* x = dynamic_cast<const Comparator*>(&m)) {
    c.ge_other += g.comparator * x->a.format().width;
  } else if (auto* x = dynamic_cast<const IntervalComparator*>(&m)) {
    c.ge_other += g.comparator * static_cast<double>(x->comparators()) * x->x.format().width;
  } else if (auto* x = dynamic_cast<const Prom*>(&m)) {
    c.ge_prom += g.prom_bit * static_cast<double>(x->bits());
    c.proms.emplace_back(x->words().size(), x->data.format().width);
  } else if (auto* x = dynamic_cast<const KeyBlock*>(&m)) {
    c.ge_other += g.key * x->y.format().width;
  } else if (auto* x = dynamic_cast<const microcode::Sequencer*>(&m)) {
    c.ge_registers += reg_bit * (x->upc.format().width + 2);
  }
  for (const Module* ch : m.children()) walk(*ch, g, c);
}

using Vec = std::array<double, 3>;

Vec unit(Vec v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / l, v[1] / l, v[2] / l};
}

// The span every stage is clocked on: the Fig. 4.9 triangle's normals at A
// and B (18° apart), H between the light and the viewer above it.
const Vec kNa = unit({0.1, 0.12, 0.7}), kNb = unit({-0.13, 0.03, 0.8}), kH = unit({0.05, 0.1, 1.0});
constexpr unsigned kN = 50; // the specular exponent the scalar stages run with

bool has_input(const schematics::Bench& s, const std::string& name) {
  for (const auto& p : s.ports())
    if (p.input && p.name == name) return true;
  return false;
}

schematics::Values example_inputs(const schematics::Bench& s) {
  schematics::Values in;
  for (const auto& p : s.ports())
    if (p.input && !p.example.empty()) in[p.name] = p.example;
  return in;
}

/// Inputs of a span stage for a span of m pixels.
schematics::Values span_inputs(const std::string& id, const schematics::Bench& s, int m) {
  if (id == "fig3_2") return schematics::Fig3_2Bench::inputs_for(kNa, kNb, kH, m);
  if (id == "fig3_5") return schematics::Fig3_5Bench::inputs_for(kNa, kNb, kH, m, false);
  schematics::Values in = example_inputs(s);
  in["na"] = {kNa[0], kNa[1], kNa[2]};
  in["nb"] = {kNb[0], kNb[1], kNb[2]};
  in["m"] = {static_cast<double>(m)};
  return in;
}

/// Clocks and gates of schematic `st.id` built with `params`.
void measure_stage(Stage& st, const GateModel& g, const schematics::Params& params = {}) {
  if (!schematics::find(st.id)) {
    st.note = "not in the catalogue yet";
    return;
  }
  try {
    auto inst = schematics::instantiate(st.id, params);
    auto& s = *inst.top;
    st.gates = gate_count(s.device(), g);
    if (has_input(s, "m")) {
      // clocks(m) = a + b·m: b clocks a pixel, a + b to the first one.
      const double c9 = static_cast<double>(s.run(span_inputs(st.id, s, 9)));
      const double c33 = static_cast<double>(s.run(span_inputs(st.id, s, 33)));
      const double b = (c33 - c9) / 24.0;
      st.clocks_per_pixel = b;
      st.latency = c9 - 9 * b + b;
      st.note = fmt::format("{} clocks at m = 9, {} at m = 33", c9, c33);
    } else {
      auto in = example_inputs(s);
      if (has_input(s, "n")) in["n"] = {static_cast<double>(kN)};
      const double c = static_cast<double>(s.run(in));
      st.clocks_per_pixel = c;
      st.latency = c;
      st.note = c == 0 ? "combinational" : has_input(s, "n") ? fmt::format("at n = {}", kN) : "";
    }
    st.available = true;
  } catch (const std::exception& e) {
    st.available = false;
    st.note = std::string("does not run: ") + e.what();
  }
}

} // namespace

std::string HostWork::ops() const { return fmt::format("{} mul, {} add, {} div, {} sqrt", mul, add, div, sqrt); }

std::string HostWork::short_ops() const {
  return what.empty() ? "—" : fmt::format("{}×, {}+, {}÷, {}√", mul, add, div, sqrt);
}

HostWork host_work(const std::string& id) {
  HostWork w;
  if (id != "fig4_10") return w;
  // Fig4_10::load_span: unit3(s.na), unit3(s.nb) — each |v|² (3 mul, 2 add),
  // √, 1/|v| (a division) and v·(1/|v|) (3 mul).
  w.what = "normalising the span's end normals N_a, N_b in double (fig4_10's set-up): per normal |v|² = v·v, "
           "√, 1/|v|, v·(1/|v|)";
  w.mul = 2 * (3 + 3);
  w.add = 2 * 2;
  w.div = 2;
  w.sqrt = 2;
  return w;
}

GateCount gate_count(const Module& top, const GateModel& model) {
  GateCount c;
  c.cost = figures::cost_of(top);
  walk(top, model, c);
  c.ge = c.ge_multipliers + c.ge_adders + c.ge_registers + c.ge_other + c.ge_prom;
  return c;
}

std::vector<MethodCost> method_costs(const GateModel& model) {
  using Stages = std::vector<std::pair<const char*, const char*>>; // id, role
  struct Def {
    const char *name, *normals, *specular;
    Stages stages;
    const char* subsystem; // fig4_10's method and brdf, or nullptr
  };
  // A method that interpolates normals: its normal unit, N·L and N·H by
  // Fig. 2.4's dot product, then its specular unit.
  const auto by_normals = [](const char* normals, const char* specular) -> Stages {
    return {{normals, "normals"}, {"fig2_4", "N·L"}, {"fig2_4", "N·H"}, {specular, "specular"}};
  };
  const std::vector<Def> defs{
      {"conventional", "linear interpolation + 1/sqrt (PROM seed, Newton–Raphson)", "exact cos^n (repeated squaring)",
       by_normals("baseline_norm", "cosn"), "method=baseline brdf=blinn"},
      {"conventional + cq2", "linear interpolation + 1/sqrt (PROM seed, Newton–Raphson)", "cosine-quadratic (Fig. 3.6)",
       by_normals("baseline_norm", "fig3_6"), "method=baseline brdf=cq2"},
      {"bisection", "adaptive binary angle division (Fig. 2.7)", "cosine-quadratic (Fig. 3.6)",
       by_normals("fig2_7", "fig3_6"), "method=bisect brdf=cq2"},
      {"quadratic, direct", "G t² + P t + Q evaluated directly (Fig. 2.9a)", "cosine-quadratic (Fig. 3.6)",
       by_normals("fig2_9a", "fig3_6"), "method=quadratic brdf=cq2"},
      {"quadratic, Horner", "(G t + P) t + Q, one multiplier (Fig. 2.9b)", "cosine-quadratic (Fig. 3.6)",
       by_normals("fig2_9b", "fig3_6"), nullptr},
      {"forward differences", "accumulating adders (Figs. 2.10, 2.11)", "cosine-quadratic (Fig. 3.6)",
       by_normals("fig2_10", "fig3_6"), "method=fwd-diff brdf=cq2"},
      {"angular",
       "none: cos γ by angular interpolation (Fig. 3.2), N·L by the recurrence (Fig. 3.5)",
       "cosine-quadratic (Fig. 3.6)",
       {{"fig3_2", "cos γ"}, {"fig3_5", "diffuse"}, {"fig3_6", "specular"}},
       "method=angular brdf=cq2"},
  };
  // Each schematic measured once, then shared by the methods that use it.
  std::map<std::string, Stage> measured;
  std::vector<MethodCost> out;
  for (const Def& d : defs) {
    MethodCost mc;
    mc.name = d.name;
    mc.normals = d.normals;
    mc.specular = d.specular;
    for (const auto& [id, role] : d.stages) {
      auto it = measured.find(id);
      if (it == measured.end()) {
        Stage st;
        st.id = id;
        measure_stage(st, model);
        it = measured.emplace(id, st).first;
      }
      Stage st = it->second;
      st.role = role;
      // The same schematic twice in one role-kind (two dot products): one row, count 2.
      bool merged = false;
      for (Stage& s : mc.stages)
        if (s.id == st.id && s.id == "fig2_4") {
          ++s.count;
          s.role += ", " + st.role;
          merged = true;
        }
      if (!merged) mc.stages.push_back(st);
    }
    mc.complete = true;
    std::map<std::string, int> proms; // "words×bits" → count
    for (const Stage& s : mc.stages) {
      mc.complete &= s.available;
      if (!s.available) continue;
      const auto& c = s.gates.cost;
      mc.clocks_per_pixel = std::max(mc.clocks_per_pixel, s.clocks_per_pixel);
      mc.latency += s.latency;
      mc.multipliers += s.count * c.multipliers;
      mc.adders += s.count * c.adders;
      mc.registers += s.count * c.registers;
      mc.muxes += s.count * c.muxes;
      mc.comparators += s.count * c.comparators;
      mc.register_bits += static_cast<std::size_t>(s.count) * c.register_bits;
      mc.prom_bits += static_cast<std::size_t>(s.count) * c.prom_bits;
      mc.ge += s.count * s.gates.ge;
      for (const auto& [w, b] : s.gates.proms) proms[fmt::format("{}×{}", w, b)] += s.count;
    }
    for (const auto& [k, n] : proms)
      mc.prom_words += (mc.prom_words.empty() ? "" : " + ") + (n > 1 ? fmt::format("{}·", n) : "") + k;
    if (mc.prom_words.empty()) mc.prom_words = "none";
    // Every method's spans go through fig4_10's set-up (and the stage
    // schematics take unit end normals): its software normalisation is part
    // of the method's cost, outside the gates.
    mc.host = host_work("fig4_10");
    if (d.subsystem) {
      // The whole Fig. 4.10 subsystem with this method and specular model.
      mc.subsystem.params = d.subsystem;
      Stage st;
      st.id = "fig4_10";
      schematics::Params p;
      std::istringstream words(d.subsystem);
      for (std::string w; words >> w;) p.values[w.substr(0, w.find('='))] = w.substr(w.find('=') + 1);
      measure_stage(st, model, p);
      mc.subsystem.available = st.available;
      mc.subsystem.clocks_per_pixel = st.clocks_per_pixel;
      mc.subsystem.latency = st.latency;
      mc.subsystem.gates = st.gates;
      mc.subsystem.note = st.note;
    }
    out.push_back(std::move(mc));
  }
  return out;
}

} // namespace hwsim::claims
