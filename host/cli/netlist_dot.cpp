// The drawing (netlist_dot.hpp). Two passes over the module tree, as the
// Verilog writer makes them: who writes each signal (a cell's calls), then
// which cells read it; devices become nested clusters on the way out.
#include "host/cli/netlist_dot.hpp"

#include "hwsim/core/cell.hpp"
#include "hwsim/core/clock.hpp"
#include "hwsim/core/signal.hpp"
#include "hwsim/verilog/names.hpp"
#include "hwsim/verilog/writer.hpp"

#include <fmt/format.h>
#include <map>
#include <set>
#include <vector>

namespace hwsim::host {

namespace {

bool is_clock(const Module* m) { return dynamic_cast<const Clock*>(m) != nullptr; }
bool kind_is(const Module* m, const char* k) { return m->cell() != nullptr && std::string(m->cell()->kind) == k; }
bool hidden(const Module* m) { return kind_is(m, "Constant") || kind_is(m, "Sink"); }

// A Trio: a device of exactly x, y and z, cells of one kind.
bool is_trio(const Module* m) {
  if (m->cell() != nullptr || m->children().size() != 3) return false;
  const char* names[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    const Module* c = m->children()[i];
    if (c->name() != names[i] || c->cell() == nullptr || hidden(c) || !c->children().empty()) return false;
    if (std::string(c->cell()->kind) != m->children()[0]->cell()->kind) return false;
  }
  return true;
}

// "MultiOperandAdder" → "multi-operand adder".
std::string kind_text(const std::string& k) {
  std::string s;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const char c = k[i];
    if (c >= 'A' && c <= 'Z') {
      if (i > 0) s += ' ';
      s += static_cast<char>(c - 'A' + 'a');
    } else {
      s += c;
    }
  }
  return s == "multi operand adder" ? "multi-operand adder" : s;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') q += "\\n";
    else q += c;
  }
  return q + "\"";
}

// The word a block is drawn with: its widest output (an adder's sum, not
// its carry), the first of equals.
const Signal* main_output(const Module* m) {
  const Signal* best = nullptr;
  for (const CellCall* call : m->cell()->calls)
    for (const Signal* s : call->out)
      if (best == nullptr || s->format().width > best->format().width) best = s;
  return best;
}

struct Node {
  const Module* block;
  std::string label;
  bool sequencer = false;
};

class Drawing {
public:
  explicit Drawing(const Module& top) : top_(top) {}

  std::string run(const std::string& title) {
    collect(&top_);
    edges();
    std::string out =
        fmt::format("digraph {} {{\n  rankdir=LR;\n  label={};\n  labelloc=t;\n  fontname=\"Helvetica\";\n"
                    "  node [shape=box, fontname=\"Helvetica\", fontsize=10];\n"
                    "  edge [color=\"#555555\", arrowsize=0.6];\n",
                    quoted(verilog::identifier(top_.name())), quoted(title));
    out += body(&top_, "  ");
    for (const auto& [name, id] : inputs_)
      out += fmt::format("  {} [label={}, shape=ellipse, style=filled, fillcolor=\"#eef3ff\"];\n", id, quoted(name));
    for (const auto& [name, id] : outputs_)
      out += fmt::format("  {} [label={}, shape=ellipse, style=filled, fillcolor=\"#fff3e0\"];\n", id, quoted(name));
    for (const auto& [key, control] : edges_)
      out += fmt::format("  {} -> {}{};\n", key.first, key.second, control ? " [style=dashed, color=\"#999999\"]" : "");
    return out + "}\n";
  }

private:
  // Nodes for the cells under `m`; every device's blocks listed under it.
  void collect(const Module* m) {
    if (is_clock(m)) return;
    if (kind_is(m, "Constant")) return;
    if (kind_is(m, "Sink")) {
      sinks_.push_back(m);
      return;
    }
    if (m->cell() != nullptr || is_trio(m)) {
      const std::size_t id = nodes_.size();
      const bool trio = m->cell() == nullptr;
      const Module* rep = trio ? m->children().front() : m;
      Node n{m, m->name() + "\n" + kind_text(rep->cell()->kind)};
      n.sequencer = kind_is(rep, "Sequencer");
      if (const Signal* o = main_output(rep); o != nullptr && !n.sequencer) n.label += " " + o->format().str();
      if (trio) n.label += " ×3";
      nodes_.push_back(n);
      members_[m->parent()].push_back(id);
      for (const Module* b : trio ? m->children() : std::vector<Module*>{const_cast<Module*>(m)}) own(b, id);
      return;
    }
    if (m != &top_) devices_[m->parent()].push_back(m);
    for (const Module* c : m->children()) collect(c);
  }

  // Block `b` (and the cells inside it, a sequencer's CROM) drawn as node `id`.
  void own(const Module* b, std::size_t id) {
    owned_.emplace_back(b, id);
    for (const CellCall* call : b->cell()->calls)
      for (const Signal* s : call->out) writer_[s] = id;
    for (const Module* c : b->children())
      if (c->cell() != nullptr) own(c, id);
  }

  std::string source(const Signal& s, bool& control) {
    control = false;
    if (const auto it = writer_.find(&s); it != writer_.end()) {
      control = nodes_[it->second].sequencer;
      return "n" + std::to_string(it->second);
    }
    if (!s.external()) return ""; // a constant, the clock, an unconnected pin
    const auto [it, fresh] = inputs_.emplace(s.name(), "in" + std::to_string(inputs_.size()));
    return it->second;
  }

  void edges() {
    for (const auto& [b, id] : owned_)
      for (const CellCall* call : b->cell()->calls)
        for (const Wire& w : call->in) {
          bool control = false;
          const std::string from = source(w.signal(), control);
          const std::string to = "n" + std::to_string(id);
          if (!from.empty() && from != to) edges_.emplace(std::make_pair(from, to), control);
        }
    for (const Module* sink : sinks_)
      for (const In* in : sink->inputs()) {
        bool control = false;
        const std::string from = source(in->signal(), control);
        if (from.empty()) continue;
        const auto [it, fresh] =
            outputs_.emplace(sink->path().substr(top_.path().size() + 1), "out" + std::to_string(outputs_.size()));
        edges_.emplace(std::make_pair(from, it->second), false);
      }
  }

  std::string body(const Module* d, const std::string& indent) {
    std::string out;
    for (const std::size_t id : members_[d]) {
      const Node& n = nodes_[id];
      out += fmt::format("{}n{} [label={}{}];\n", indent, id, quoted(n.label), n.sequencer ? ", style=dashed" : "");
    }
    for (const Module* sub : devices_[d]) {
      const std::string inner = body(sub, indent + "  ");
      if (inner.empty()) continue; // a device of constants only
      out += fmt::format("{}subgraph {} {{\n{}  label={};\n{}  style=rounded;\n{}  color=\"#7a8fb0\";\n{}{}}}\n",
                         indent, quoted("cluster_" + sub->path()), indent,
                         quoted(sub->name() + ": " + verilog::detail::class_name(*sub)), indent, indent, inner, indent);
    }
    return out;
  }

  const Module& top_;
  std::vector<Node> nodes_;
  std::vector<std::pair<const Module*, std::size_t>> owned_; // in the walk's order
  std::map<const Signal*, std::size_t> writer_;
  std::map<const Module*, std::vector<std::size_t>> members_;
  std::map<const Module*, std::vector<const Module*>> devices_;
  std::vector<const Module*> sinks_;
  std::map<std::string, std::string> inputs_, outputs_;
  std::map<std::pair<std::string, std::string>, bool> edges_;
};

} // namespace

std::string netlist_dot(const Module& top, const std::string& title) { return Drawing(top).run(title); }

} // namespace hwsim::host
