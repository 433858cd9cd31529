#include "host/cli/block_check.hpp"

#include "host/cli/cli_support.hpp"

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/wired_shift.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::host {

namespace {
enum class Kind : std::uint8_t { multiplier, adder, multi_adder, wired_shift };

/// `exact · 2^−exact_frac` against `out` (raw, `out_frac` fraction bits), in
/// LSBs of the output: whole LSBs in 128-bit integers, the fraction below
/// them rounded once at the end.
double err_lsb(i128 out, int out_frac, i128 exact, int exact_frac) {
  const int s = exact_frac - out_frac;
  if (s <= 0) return static_cast<double>(out - exact * (i128{1} << -s));
  const i128 whole = exact >> s;           // ⌊exact · 2^−s⌋
  const i128 below = exact - (whole << s); // 0 ≤ below < 2^s
  return static_cast<double>(static_cast<long double>(out - whole) - std::ldexp(static_cast<long double>(below), -s));
}
} // namespace

struct BlockCheck::Entry {
  Kind kind;
  std::vector<const In*> in; // the words it reads, compared with the last change
  const Signal* out;
  int exact_frac; // fraction bits of the exact value (a product's: both operands')
  std::vector<std::uint64_t> last = std::vector<std::uint64_t>(in.size());
  bool seen = false;
};

BlockCheck::BlockCheck(schematics::Bench& s) : s_(s) {
  const std::string top = s.path() + ".";
  const auto visit = [&](const auto& self, const Module& m) -> void {
    BlockStats st;
    const std::string path = m.path();
    st.instance = path.size() > top.size() ? path.substr(top.size()) : path;
    if (const auto* b = dynamic_cast<const blocks::Multiplier*>(&m); b && b->latency() == 0) {
      entries_.push_back({Kind::multiplier, {&b->a, &b->b}, &b->p, b->a.format().frac + b->b.format().frac});
      st.kind = "multiplier";
      st.formats = fmt::format("{} × {} → {}", b->a.format().str(), b->b.format().str(), b->p.format().str());
    } else if (const auto* b = dynamic_cast<const blocks::Adder*>(&m)) {
      entries_.push_back({Kind::adder, {&b->a, &b->b, &b->cin, &b->sub}, &b->sum, b->sum.format().frac});
      st.kind = "adder";
      st.formats = fmt::format("{} ± {} → {}", b->a.format().str(), b->b.format().str(), b->sum.format().str());
    } else if (const auto* b = dynamic_cast<const blocks::MultiOperandAdder*>(&m)) {
      auto* mb = const_cast<blocks::MultiOperandAdder*>(b);
      std::vector<const In*> in;
      for (unsigned i = 0; i < b->operands(); ++i) in.push_back(&mb->in(i));
      entries_.push_back({Kind::multi_adder, in, &b->sum, b->sum.format().frac});
      st.kind = "adder";
      st.formats = fmt::format("{} × {} → {}", b->operands(), in[0]->format().str(), b->sum.format().str());
    } else if (const auto* b = dynamic_cast<const blocks::WiredShift*>(&m)) {
      entries_.push_back({Kind::wired_shift, {&b->x}, &b->y, b->x.format().frac - b->shift()});
      st.kind = "wired shift";
      st.formats = fmt::format("{} · 2^{} → {}", b->x.format().str(), b->shift(), b->y.format().str());
    }
    if (!st.kind.empty()) stats_.push_back(std::move(st));
    for (const Module* c : m.children()) self(self, *c);
  };
  visit(visit, s.device());
  s_.sim().add_tracer(*this);
}

void BlockCheck::settled() {
  if (!sampled_) check();
}

void BlockCheck::finish() {
  settled(); // a combinational schematic takes no clock: its settled state is the computation
  sampled_ = false;
  ++runs_;
  start_cycles_ = s_.clock().cycles();
  // The next computation's first words count as a change whatever this one
  // left: a computation's counts do not depend on the one before.
  for (Entry& e : entries_) e.seen = false;
}

BlockCheck::~BlockCheck() { s_.sim().remove_tracer(*this); }

void BlockCheck::sample(std::uint64_t) {
  // From the computation's first clock edge on: before it the datapath
  // works on what the registers hold from reset or the computation before,
  // which this one does not use.
  if (s_.clock().cycles() != start_cycles_) check();
}

void BlockCheck::check() {
  sampled_ = true;
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    Entry& e = entries_[k];
    bool changed = !e.seen;
    for (std::size_t i = 0; i < e.in.size(); ++i) {
      changed |= e.last[i] != e.in[i]->read();
      e.last[i] = e.in[i]->read();
    }
    if (!changed) continue;
    e.seen = true;
    // The exact value, in units of 2^−exact_frac.
    i128 exact = 0;
    switch (e.kind) {
    case Kind::multiplier: exact = e.in[0]->raw() * e.in[1]->raw(); break;
    case Kind::adder:
      // The hardware's subtraction: b inverted (−b − 1 in the LSBs) plus the carry in.
      exact = e.in[0]->raw() + (e.in[3]->bit() ? -e.in[1]->raw() - 1 : e.in[1]->raw()) + (e.in[2]->bit() ? 1 : 0);
      break;
    case Kind::multi_adder:
      for (const In* i : e.in) exact += i->raw();
      break;
    case Kind::wired_shift: exact = e.in[0]->raw(); break;
    }
    double err = err_lsb(e.out->raw(), e.out->format().frac, exact, e.exact_frac);
    if (e.kind == Kind::wired_shift) {
      // Wiring: the high wires it drops are a bit field chosen on purpose
      // (an address, a bit of n), so the error counts modulo the word; what
      // is left is the truncation of the low wires it drops.
      const double word = std::ldexp(1.0, e.out->format().width);
      err = std::fmod(err, word);
      if (err > word / 2) err -= word;
      if (err <= -word / 2) err += word;
    }
    BlockStats& st = stats_[k];
    ++st.changes;
    const double a = std::fabs(err);
    if (a >= 1) ++st.overflows;
    if (a > st.max_err_lsb) {
      st.max_err_lsb = a;
      st.worst_clock = s_.clock().cycles();
      st.worst_run = runs_;
      st.worst_where = where_;
    }
  }
}

nlohmann::json block_json(const std::vector<BlockStats>& stats) {
  nlohmann::json b = nlohmann::json::array();
  for (const auto& st : stats)
    // clang-format off
    b.push_back({{"instance", st.instance}, {"kind", st.kind}, {"formats", st.formats}, {"changes", st.changes},
                 {"max_err_lsb", st.max_err_lsb}, {"worst_clock", st.worst_clock}, {"worst_sample", st.worst_run},
                 {"worst_at", st.worst_where}, {"overflows", st.overflows}});
  // clang-format on
  return b;
}

std::string block_table(const std::vector<BlockStats>& stats, BlockWhere where) {
  // Columns by code points: the formats hold "×", "±", "→", "·".
  std::size_t wi = 8, wk = 4, wf = 7;
  for (const auto& st : stats) {
    wi = std::max(wi, display_width(st.instance));
    wk = std::max(wk, display_width(st.kind));
    wf = std::max(wf, display_width(st.formats));
  }
  std::string t = "blocks: each output against exact arithmetic on the block's input words, at every change\n";
  const char* at = where == BlockWhere::clock ? "at clock" : where == BlockWhere::sample ? "at sample" : "worst at";
  t += pad_right("instance", wi) + "  " + pad_right("kind", wk) + "  " + pad_right("formats", wf) +
       fmt::format("  {:>7}  {:>13}  {:>9}  {}\n", "changes", "max err (LSB)", "overflows", at);
  for (const auto& st : stats) {
    std::string place = "-";
    if (st.max_err_lsb > 0)
      place = where == BlockWhere::clock    ? std::to_string(st.worst_clock)
              : where == BlockWhere::sample ? std::to_string(st.worst_run)
                                            : st.worst_where;
    t += pad_right(st.instance, wi) + "  " + pad_right(st.kind, wk) + "  " + pad_right(st.formats, wf) +
         fmt::format("  {:>7}  {:>13.3f}  {:>9}  {}\n", st.changes, st.max_err_lsb, st.overflows, place);
  }
  if (stats.empty()) t += "(no multiplier, adder or wired shift outside the registers)\n";
  return t;
}

} // namespace hwsim::host
