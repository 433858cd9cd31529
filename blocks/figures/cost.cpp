// The cost walk: one row per primitive instance, by its kind.
#include "blocks/figures/cost.hpp"

#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/line_buffer.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "microcode/sequencer.hpp"

#include <fmt/format.h>

namespace hwsim::figures {

namespace {

void walk(const Module& m, Cost& c) {
  using namespace blocks;
  auto add = [&](std::string kind, std::string detail, std::size_t bits = 0) {
    c.parts.push_back({m.path(), std::move(kind), std::move(detail), bits});
  };
  if (auto* x = dynamic_cast<const Multiplier*>(&m)) {
    ++c.multipliers;
    add("multiplier", fmt::format("{}×{} → {}{}", x->a.format().width, x->b.format().width, x->p.format().width,
                                  x->latency() ? fmt::format(", {} stage(s)", x->latency()) : ""));
    if (x->latency()) {
      c.registers += static_cast<int>(x->latency());
      c.register_bits += x->latency() * x->p.format().width;
    }
  } else if (auto* x = dynamic_cast<const Adder*>(&m)) {
    ++c.adders;
    add("adder", fmt::format("{}-bit", x->sum.format().width));
  } else if (auto* x = dynamic_cast<const MultiOperandAdder*>(&m)) {
    c.adders += static_cast<int>(x->operands()) - 1;
    add("adder", fmt::format("{} operands, {}-bit", x->operands(), x->sum.format().width));
  } else if (auto* x = dynamic_cast<const AccumulatingAdder*>(&m)) {
    ++c.adders;
    ++c.registers;
    c.register_bits += x->q.format().width;
    add("accumulator", fmt::format("{}-bit adder + register", x->q.format().width), x->q.format().width);
  } else if (auto* x = dynamic_cast<const Register*>(&m)) {
    ++c.registers;
    c.register_bits += x->q.format().width;
    add("register", fmt::format("{}-bit", x->q.format().width), x->q.format().width);
  } else if (auto* x = dynamic_cast<const Counter*>(&m)) {
    ++c.registers;
    c.register_bits += x->q.format().width;
    add("counter", fmt::format("{}-bit", x->q.format().width), x->q.format().width);
  } else if (auto* x = dynamic_cast<const Multiplexer*>(&m)) {
    ++c.muxes;
    add("mux", fmt::format("{} × {}-bit", x->channels(), x->y.format().width));
  } else if (auto* x = dynamic_cast<const Comparator*>(&m)) {
    ++c.comparators;
    add("comparator", fmt::format("{}-bit", x->a.format().width));
  } else if (auto* x = dynamic_cast<const IntervalComparator*>(&m)) {
    c.comparators += static_cast<int>(x->comparators());
    add("comparator", fmt::format("{} × {}-bit against constants", x->comparators(), x->x.format().width));
  } else if (auto* x = dynamic_cast<const Prom*>(&m)) {
    c.prom_bits += x->bits();
    add("prom", fmt::format("{} words × {} bits", x->words().size(), x->data.format().width), x->bits());
  } else if (auto* x = dynamic_cast<const blocks::LineBuffer*>(&m)) {
    c.ram_bits += x->bits();
    add("ram", fmt::format("{} words × {} bits", x->words(), x->rdata.format().width), x->bits());
  } else if (auto* x = dynamic_cast<const KeyBlock*>(&m)) {
    add("key", fmt::format("{}-bit", x->y.format().width));
  } else if (auto* x = dynamic_cast<const microcode::Sequencer*>(&m)) {
    const std::size_t bits = x->upc.format().width + 2; // uPC, busy, done
    ++c.registers;
    c.register_bits += bits;
    add("register", fmt::format("uPC {}-bit + busy + done", x->upc.format().width), bits);
  }
  for (const Module* ch : m.children()) walk(*ch, c);
}

} // namespace

Cost cost_of(const Module& top) {
  Cost c;
  walk(top, c);
  return c;
}

} // namespace hwsim::figures
