// Snapshots: the simulator's mutable state saved and put back. Between time
// steps nothing is runnable or pending (settle() leaves none), so the state
// is the words, the host's uncommitted writes, time and the event heap, the
// clocks' places and the cells' private state; the rest — sensitivity, the
// static order, the calls' frames — is fixed at elaboration.
#include "hwsim/core/clock.hpp"
#include "hwsim/core/module.hpp"
#include "hwsim/core/simulator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string_view>

namespace hwsim {

std::size_t Snapshot::bytes() const {
  return sizeof(*this) + words_.size() * sizeof(std::uint64_t) + queued_.size() * sizeof(Pending) +
         hosted_.size() * sizeof(std::uint64_t) + events_.size() * sizeof(Event) + clocks_.size() * sizeof(ClockState) +
         state_.size() * sizeof(std::uint64_t) + records_.size() * sizeof(std::size_t);
}

namespace {

// FNV-1a, 64 bits: enough to tell netlists apart, not a defence.
struct Fingerprint {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  }
  void text(std::string_view s) {
    bytes(s.data(), s.size());
    word(s.size());
  }
  void word(std::uint64_t w) { bytes(&w, sizeof w); }
  void wide(i128 v) { bytes(&v, sizeof v); }
};

} // namespace

// Signals (path, format), processes (owner, name, kind), the scheduling and
// every cell's kind, constants (a PROM's words among them) and state's
// shape: a snapshot of the same schematic built with another microprogram
// or other formats is refused, one built again the same way is not.
std::uint64_t Simulator::netlist_id() const {
  if (netlist_id_ != 0) return netlist_id_;
  Fingerprint f;
  f.word(static_cast<std::uint64_t>(scheduling_));
  f.word(signals_.size());
  for (const Signal* s : signals_) {
    f.text(s->path());
    f.text(s->format().str());
  }
  f.word(processes_.size());
  for (const Process& p : processes_) {
    f.text(p.owner->path());
    f.text(p.name);
    f.word(static_cast<std::uint64_t>(p.kind));
  }
  f.word(cells_.size());
  for (const Cell* c : cells_) {
    f.text(c->kind);
    for (const CellField& x : c->fields) {
      f.text(x.name);
      f.word(static_cast<std::uint64_t>(x.kind));
      f.wide(x.value);
      f.text(x.format.str());
      f.word(x.words.size());
      for (const std::uint64_t w : x.words) f.word(w);
      f.word(x.wide.size());
      for (const i128 w : x.wide) f.wide(w);
    }
    for (const CellState& st : c->state) {
      f.text(st.name);
      f.word(st.grows ? ~std::uint64_t{0} : st.words->size());
    }
  }
  netlist_id_ = f.h == 0 ? 1 : f.h;
  return netlist_id_;
}

Snapshot Simulator::snapshot() const {
  if (!elaborated_) throw std::logic_error("a snapshot before elaboration");
  if (n_runnable_ != 0 || static_.any)
    throw std::logic_error("a snapshot in the middle of a time step (a process is runnable or pending)");
  Snapshot s;
  s.netlist_ = netlist_id();
  s.now_ = now_;
  s.seq_ = seq_;
  s.deltas_ = deltas_;
  s.direct_edges_ = direct_edges_;
  s.words_ = words_;
  for (std::size_t i = 0; i < updates_.n; ++i)
    s.queued_.push_back({updates_.items[i]->index_, updates_.items[i]->next_});
  for (const Signal* h : compiled_.hosted) s.hosted_.push_back(h->next_);
  s.hosted_dirty_ = compiled_.hosted_dirty;
  for (const Event& e : events_) s.events_.push_back({e.time, e.seq, e.p->index});
  for (const Process& p : processes_)
    if (p.clock != nullptr) {
      const Clock& c = *p.clock;
      s.clocks_.push_back({c.next_rise_, c.cycles_, c.level_, c.started_});
    }
  for (const Cell* c : cells_)
    for (const CellState& st : c->state) {
      s.state_.insert(s.state_.end(), st.words->begin(), st.words->end());
      if (st.grows) s.records_.push_back(st.words->size());
    }
  return s;
}

void Simulator::restore(const Snapshot& s) {
  if (!elaborated_) throw std::logic_error("a restore before elaboration");
  if (s.netlist_ != netlist_id())
    throw std::invalid_argument("cannot restore a snapshot of another netlist (other signals, blocks or constants)");
  if (!tracers_.empty()) throw std::logic_error("cannot restore a snapshot while a tracer is attached");

  // Whatever was under way is dropped: nothing runnable, pending or queued.
  for (std::size_t i = 0; i < n_runnable_; ++i) runnable_[i]->queued = false;
  n_runnable_ = 0;
  for (std::size_t i = 0; i < updates_.n; ++i) updates_.items[i]->queued_ = false;
  updates_.n = 0;
  std::fill(static_.pending.begin(), static_.pending.end(), 0);
  std::fill(static_.group.begin(), static_.group.end(), 0);
  static_.any = 0;

  // (In place: every reader's input and every call's frame points into words_.)
  std::copy(s.words_.begin(), s.words_.end(), words_.begin());
  for (const Snapshot::Pending& q : s.queued_) {
    Signal* sig = signals_[q.signal];
    sig->next_ = q.next;
    sig->queued_ = true;
    updates_.push(sig);
  }
  for (std::size_t i = 0; i < compiled_.hosted.size(); ++i) compiled_.hosted[i]->next_ = s.hosted_[i];
  compiled_.hosted_dirty = s.hosted_dirty_;
  compiled_.seen_stale = true;

  now_ = s.now_;
  seq_ = s.seq_;
  deltas_ = s.deltas_;
  direct_edges_ = s.direct_edges_;
  events_.clear();
  for (const Snapshot::Event& e : s.events_) events_.push_back({e.time, e.seq, &processes_[e.process]});
  std::size_t k = 0;
  for (Process& p : processes_)
    if (p.clock != nullptr) {
      Clock& c = *p.clock;
      const Snapshot::ClockState& cs = s.clocks_[k++];
      c.next_rise_ = cs.next_rise;
      c.cycles_ = cs.cycles;
      c.level_ = cs.level;
      c.started_ = cs.started;
    }

  // A fixed array is copied over in place (calls and compiled code hold its
  // data pointer); a record takes its saved length.
  const std::uint64_t* from = s.state_.data();
  std::size_t rec = 0;
  for (Cell* c : cells_)
    for (CellState& st : c->state) {
      const std::size_t n = st.grows ? s.records_[rec++] : st.words->size();
      if (st.grows) st.words->assign(from, from + n);
      else std::copy(from, from + n, st.words->begin());
      from += n;
    }
}

} // namespace hwsim
