// The module hierarchy, signals and ports: the parent names the child, and
// the names make every path.
#include "hwsim/core/module.hpp"
#include "hwsim/core/simulator.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <stdexcept>
#include <string_view>

namespace hwsim {

Module::Module(Simulator& sim, std::string name) : sim_(&sim), name_(std::move(name)) {
  sim.require_not_elaborated("add a module");
  sim.register_top(*this);
}

Module::Module(Module& parent, std::string name) : sim_(parent.sim_), parent_(&parent), name_(std::move(name)) {
  sim_->require_not_elaborated("add a module");
  parent.children_.push_back(this);
}

Module::Module(Simulator& sim, Module* parent, std::string name) : sim_(&sim), parent_(parent), name_(std::move(name)) {
  sim.require_not_elaborated("add a module");
  if (parent == nullptr) {
    sim.register_top(*this);
    return;
  }
  if (parent->sim_ != &sim)
    throw std::invalid_argument(
        fmt::format("{}: cannot hold {}: it belongs to another simulator", parent->path(), name_));
  parent->children_.push_back(this);
}

void Module::adopt(Module& child, std::string name) {
  sim_->require_not_elaborated("adopt a module");
  if (child.sim_ != sim_ || child.parent_ != nullptr)
    throw std::invalid_argument(
        fmt::format("{}: cannot adopt {}: not a top-level module of this simulator", path(), child.path()));
  for (const Module* m = this; m != nullptr; m = m->parent_)
    if (m == &child) throw std::invalid_argument(fmt::format("{}: cannot adopt its own ancestor", path()));
  auto& tops = sim_->tops_;
  tops.erase(std::remove(tops.begin(), tops.end(), &child), tops.end());
  child.parent_ = this;
  child.name_ = std::move(name);
  children_.push_back(&child);
}

std::string Module::path() const { return parent_ ? parent_->path() + "." + name_ : name_; }

Signal* Module::find_signal(const std::string& rel) const {
  auto dot = rel.find('.');
  if (dot == std::string::npos) {
    for (Signal* s : signals_)
      if (s->name() == rel) return s;
    return nullptr;
  }
  const std::string head = rel.substr(0, dot);
  for (Module* c : children_)
    if (c->name() == head) return c->find_signal(rel.substr(dot + 1));
  return nullptr;
}

Process& Module::add_process(void (*fn)(void*), void* obj, std::string name, ProcessKind kind) {
  Process& p = sim_->new_process();
  p.fn = fn;
  p.obj = obj;
  p.owner = this;
  p.name = std::move(name);
  p.kind = kind;
  return p;
}

namespace {
// The op's header among `sources`: the one at ops/<kind in snake case>.hpp.
const char* op_header(const char* kind, std::span<const EmbeddedFile> sources) {
  std::string file = "/ops/";
  for (const char* k = kind; *k != '\0'; ++k) {
    if (std::isupper(static_cast<unsigned char>(*k)) && k != kind) file += '_';
    file += static_cast<char>(std::tolower(static_cast<unsigned char>(*k)));
  }
  file += ".hpp";
  for (const EmbeddedFile& f : sources)
    if (std::string_view(f.path).ends_with(file)) return f.path;
  throw std::logic_error(fmt::format("cell kind {}: no {} among its op sources", kind, file.substr(1)));
}
} // namespace

Cell& Module::new_cell(const char* kind, std::span<const EmbeddedFile> sources, const void* op) {
  sim_->require_not_elaborated("declare a cell");
  if (cell_) throw std::logic_error(fmt::format("{}: declares its cell twice", path()));
  const char* header = op_header(kind, sources);
  cell_ = std::make_unique<Cell>();
  cell_->module = this;
  cell_->kind = kind;
  cell_->header = header;
  cell_->sources = sources;
  cell_->op = op;
  sim_->cells_.push_back(cell_.get());
  return *cell_;
}

int Module::state(const char* name, std::vector<std::uint64_t>& words, bool grows) {
  if (!cell_) throw std::logic_error(fmt::format("{}: state before its cell", path()));
  cell_->state.push_back({name, &words, grows});
  return static_cast<int>(cell_->state.size() - 1);
}

Process& Module::add_call(detail::Thunks thunk,
                          bool (*invoke)(const void*, void*, const std::uint64_t*, std::uint64_t*), bool holds,
                          const char* state_type, std::string fn, const In* clk, std::span<const Wire> in,
                          std::span<const Drive> out, int state) {
  if (!cell_) throw std::logic_error(fmt::format("{}: a call before its cell", path()));
  const bool takes = *state_type != '\0', record = std::string_view(state_type).starts_with("std::vector");
  if (takes != (state >= 0) ||
      (state >= 0 && (state >= static_cast<int>(cell_->state.size()) || cell_->state[state].grows != record)))
    throw std::logic_error(fmt::format("{}: {} takes {} state", path(), fn, takes ? state_type : "no"));
  auto& c = *cell_->call_storage.emplace_back(std::make_unique<CellCall>());
  cell_->calls.push_back(&c);
  c.cell = cell_.get();
  c.fn = fn;
  c.in.assign(in.begin(), in.end());
  for (const Drive& d : out) c.out.push_back(d.signal);
  c.state_index = state;
  c.state_type = state_type;
  c.invoke = invoke;
  c.holds = holds;
  if (state >= 0) {
    const CellState& st = cell_->state[state];
    c.state = st.grows ? static_cast<void*>(st.words) : static_cast<void*>(st.words->data());
  }

  // (Its object is the call's frame, laid out at elaboration.)
  Process& p = add_process(thunk.general, nullptr, std::move(fn),
                           clk != nullptr ? ProcessKind::clocked : ProcessKind::combinational);
  p.call = &c;
  p.direct_fn = thunk.direct;
  p.queued_fn = thunk.queued;
  if (clk != nullptr) {
    p.on_rise(*clk);
    for (const Wire& w : c.in) w.port() != nullptr ? p.reads(*w.port()) : p.reads(w.signal());
    p.reads_declared = true; // (reading nothing is declaring it)
  } else {
    for (const Wire& w : c.in) w.port() != nullptr ? p.sensitive(*w.port()) : p.sensitive(w.signal());
  }
  for (Signal* s : c.out) p.drives(*s);
  return p;
}

Signal::Signal(Module& owner, std::string name, Format format, std::uint64_t init)
    : cur_(&own_), next_(init & format.mask()), mask_(format.mask()), updates_(&owner.sim().updates_),
      signed_(format.is_signed),
      sext_(static_cast<std::uint8_t>(format.is_signed && format.width < 64 ? 64 - format.width : 0)), format_(format),
      any_wake_(&owner.sim().static_.scratch), hosted_dirty_(&owner.sim().static_.scratch), own_(init & format.mask()),
      owner_(&owner), name_(std::move(name)) {
  format.validate();
  owner.signals_.push_back(this);
  owner.sim().register_signal(*this);
}

std::string Signal::path() const { return owner_->path() + "." + name_; }

In::In(Module& owner, std::string name, Format expect) : owner_(&owner), name_(std::move(name)), expect_(expect) {
  owner.inputs_.push_back(this);
}

In::In(Module& owner, std::string name, AnyFormat) : owner_(&owner), name_(std::move(name)), any_(true) {
  owner.inputs_.push_back(this);
}

std::string In::path() const { return owner_->path() + "." + name_; }

std::string process_label(const Process& p) { return fmt::format("{} (process {})", p.owner->path(), p.name); }

} // namespace hwsim
