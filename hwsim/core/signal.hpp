// Signals (one word per bus, current and next value) and input ports, the two
// kinds of net endpoint a block sees. Writing is two-phase as in SystemC:
// write() sets the next value and queues the signal once; the scheduler's
// update phase commits it.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hwsim {

class Module;
class Simulator;
struct Process;
class Signal;
class In;
namespace compiled {
class Lanes;
}

namespace detail {
/// The signals written this delta; sized at registration to hold every
/// signal once, so pushing never allocates. Beside it, the tracers' list of
/// committed changes (Simulator::traced_changes), so that a traced signal
/// lists its change through the pointer it holds, without the simulator.
struct UpdateList {
  std::vector<Signal*> items;
  std::size_t n = 0;
  void push(Signal* s) { items[n++] = s; }
  std::vector<Signal*> traced; // room for every signal once
  std::size_t n_traced = 0;
  std::uint64_t sample = 0; // the tracers' samples so far: a signal listed for this one has listed_ == sample
  bool tracing = false;     // a tracer is attached
};

/// A statically scheduled reader's pending flags: its own, and its group's
/// (eight consecutive processes of the static order). Plain byte stores: no
/// read-modify-write for the next mark or the pass to wait on.
struct Wake {
  std::uint8_t* mark;
  std::uint8_t* group;
};
#ifndef NDEBUG
/// Debug builds check each clocked process against what it declared
/// (Process::reads): the scheduler names the process it runs, and every read
/// of a signal and every write while a process that declared its reads runs
/// is checked — a read it did not declare, or of an output after writing
/// it, throws std::logic_error naming both.
struct ReadAudit {
  const Process* proc = nullptr;      // the process running, if it declared its reads
  std::vector<const Signal*> written; // what it has written in this run
};
inline thread_local ReadAudit read_audit;
void audit_read(const Signal& s);
inline void audit_write(const Signal& s) {
  if (read_audit.proc != nullptr) read_audit.written.push_back(&s);
}
#define HWSIM_AUDIT_READ(sig)                                                                                          \
  do {                                                                                                                 \
    if (::hwsim::detail::read_audit.proc != nullptr) ::hwsim::detail::audit_read(sig);                                 \
  } while (0)
#define HWSIM_AUDIT_WRITE(sig) ::hwsim::detail::audit_write(sig)
#else
#define HWSIM_AUDIT_READ(sig) ((void)0)
#define HWSIM_AUDIT_WRITE(sig) ((void)0)
#endif
} // namespace detail

/// A net holding one fixed-point word. Owned by the module that declares it
/// (usually the block whose output it is); its path is owner path + "." + name.
class Signal {
public:
  Signal(Module& owner, std::string name, Format format, std::uint64_t init = 0);
  Signal(const Signal&) = delete;
  Signal& operator=(const Signal&) = delete;

  /// Current (committed) bits.
  std::uint64_t read() const {
    HWSIM_AUDIT_READ(*this);
    return *cur_;
  }
  /// Current value as a sign-extended raw integer (value = raw · 2^−frac).
  i128 raw() const {
    HWSIM_AUDIT_READ(*this);
    // The word is masked, so an unsigned word needs nothing and a signed one
    // a shift pair.
    return signed_ ? (i128)((std::int64_t)(*cur_ << sext_) >> sext_) : (i128)*cur_;
  }
  /// The same in 64 bits, for a word narrower than 64 bits or signed.
  std::int64_t raw64() const {
    HWSIM_AUDIT_READ(*this);
    return signed_ ? (std::int64_t)(*cur_ << sext_) >> sext_ : (std::int64_t)*cur_;
  }
  bool bit() const {
    HWSIM_AUDIT_READ(*this);
    return *cur_ & 1;
  }
  /// Where the word lives: fixed from elaboration on (tracers read it there).
  const std::uint64_t* word() const { return cur_; }
  /// Schedules `bits` as the next value; committed in the update phase. (A
  /// signal whose driver is scheduled statically commits at once: its
  /// readers all run after its driver.)
  // (Always inlined: every process's last step, and a call here costs more
  // than the write; the compiler's own choice varies with the caller.)
  [[gnu::always_inline]] void write(std::uint64_t bits) {
    HWSIM_AUDIT_WRITE(*this);
    bits &= mask_;
    if (direct_) {
      if (bits != *cur_) commit_now(bits);
      return;
    }
    // An input of a compiled netlist (hosted) waits in next_ for the next
    // commit, which takes every such input at once, and raises the
    // simulator's flag; any other signal sets a scratch byte instead, and
    // queues. (So a hosted input's write is straight-line code.)
    next_ = bits;
    *hosted_dirty_ = 1;
    if (!hosted_) enlist(bits);
  }
  /// write() for a signal that commits in the update phase (its driver is
  /// neither statically scheduled nor committed at its edge, and it is no
  /// hosted input): what a call whose outputs are all such writes runs
  /// (detail::call_thunk), without the tests for the other cases.
  [[gnu::always_inline]] void write_queued(std::uint64_t bits) {
    HWSIM_AUDIT_WRITE(*this);
    queue(bits & mask_);
  }
  /// write() for a signal that commits as written (direct): what a call
  /// whose outputs are all direct writes (detail::call_thunk), without the
  /// tests for the other cases.
  [[gnu::always_inline]] void write_direct(std::uint64_t bits) {
    HWSIM_AUDIT_WRITE(*this);
    bits &= mask_;
    if (bits != *cur_) commit_now(bits);
  }
  /// Writes a raw integer, keeping the low `width` bits (the caller has
  /// already applied the block's overflow rule).
  void write_raw(i128 raw) { write(format_.bits_of(raw)); }

  const Format& format() const { return format_; }
  const std::string& name() const { return name_; }
  Module& owner() const { return *owner_; }
  std::string path() const;
  double to_double() const { return format_.to_double(*cur_); }

  /// Marks the signal as driven from outside the netlist (a testbench or
  /// host input), which counts as its one driver.
  void set_external() { external_ = true; }
  bool external() const { return external_; }
  /// Position in the simulator's signal list (registration order).
  std::uint32_t index() const { return index_; }

private:
  friend class Simulator;
  friend class In;
  friend struct Process;
  friend class compiled::Lanes;

  // Two-phase write: queue the signal once per delta, only if it would
  // change (or was already queued with another value this delta).
  [[gnu::always_inline]] void queue(std::uint64_t bits) {
    next_ = bits;
    enlist(bits);
  }
  // Its second half, with next_ already `bits`: on the update list once.
  [[gnu::always_inline]] void enlist(std::uint64_t bits) {
    if (!queued_ && bits != *cur_) {
      queued_ = true;
      updates_->push(this);
    }
  }
  // A direct write that changed the word: its statically scheduled readers
  // become pending; tracing and the other readers go out of line.
  [[gnu::always_inline]] void commit_now(std::uint64_t bits) {
    const std::uint64_t old = *cur_;
    *cur_ = bits; // (next_ is read only for a queued or hosted signal, never this)
    for (const detail::Wake *w = wake_, *end = wake_ + n_wake_; w != end; ++w) *w->mark = *w->group = 1;
    *any_wake_ = 1;
    if (slow_ != 0) committed_slow(old);
  }
  static constexpr std::uint8_t kListOnly = 1, kCall = 2; // slow_
  void committed_slow(std::uint64_t old);

  // What reads, writes and the update phase touch comes first. The current
  // word lives in the simulator's contiguous array of every signal's word
  // once elaborated (before, in own_), so the readers' inputs point there
  // and reading touches neither this object nor its module.
  std::uint64_t* cur_;
  std::uint64_t next_;
  std::uint64_t mask_;
  detail::UpdateList* updates_;
  std::uint64_t listed_ = ~std::uint64_t{0}; // the tracers' sample it was listed for (UpdateList::sample)
  bool queued_ = false;                      // already on the update list this delta
  bool direct_ = false;                      // driven by a statically scheduled process: writes commit at once
  bool hosted_ = false;                      // an input of a compiled netlist: next_ holds its next word, never queued
  std::uint8_t slow_ = 0;                    // direct, and kListOnly: traced; kCall: read by a delta-scheduled process
  bool traced_ = false;                      // a tracer watches it
  bool signed_ = false;                      // format_.is_signed
  std::uint8_t sext_ = 0; // 64 − width for a signed word narrower than 64: the sign-extending shift
  bool external_ = false;
  Format format_;
  // Sensitivity, flattened at elaboration into the simulator's arrays.
  Process** on_change_ = nullptr;
  std::uint32_t n_on_change_ = 0;
  Process** on_rise_ = nullptr;
  std::uint32_t n_on_rise_ = 0;
  // Statically scheduled readers: their pending flags in the simulator.
  const detail::Wake* wake_ = nullptr;
  std::uint32_t n_wake_ = 0;
  // The simulator's "some process of the static order is pending" flag (a
  // scratch byte for a signal with no static reader): set with each change,
  // a plain store again, so a pass with nothing pending is one test.
  std::uint8_t* any_wake_ = nullptr;
  std::uint8_t* hosted_dirty_; // a hosted input: the simulator's "a hosted input was written" flag; else a scratch byte
  std::uint32_t index_ = 0;
  std::uint64_t own_; // the word before elaboration
  Module* owner_;
  std::string name_;
};

/// Marker for an input port that takes any format (a register, a multiplexer:
/// blocks whose format follows what they are wired to).
struct AnyFormat {};

/// An input port: a named pin bound by the parent to some signal. Reading an
/// unbound port is impossible after elaboration, which rejects it.
class In {
public:
  In(Module& owner, std::string name, Format expect);
  In(Module& owner, std::string name, AnyFormat);
  In(const In&) = delete;
  In& operator=(const In&) = delete;

  void bind(const Signal& s) {
    sig_ = &s;
    word_ = s.cur_;
    signed_ = s.signed_;
    sext_ = s.sext_;
  }
  In& operator()(const Signal& s) {
    bind(s);
    return *this;
  }

  // Straight from the word, as the bound signal would read it.
  std::uint64_t read() const {
    HWSIM_AUDIT_READ(*sig_);
    return *word_;
  }
  i128 raw() const {
    HWSIM_AUDIT_READ(*sig_);
    return signed_ ? (i128)((std::int64_t)(*word_ << sext_) >> sext_) : (i128)*word_;
  }
  std::int64_t raw64() const {
    HWSIM_AUDIT_READ(*sig_);
    return signed_ ? (std::int64_t)(*word_ << sext_) >> sext_ : (std::int64_t)*word_;
  }
  bool bit() const {
    HWSIM_AUDIT_READ(*sig_);
    return *word_ & 1;
  }
  bool bound() const { return sig_ != nullptr; }
  const Signal& signal() const { return *sig_; }
  /// Format of the bound signal (the expected one before binding).
  Format format() const { return sig_ ? sig_->format() : expect_; }
  const std::string& name() const { return name_; }
  Module& owner() const { return *owner_; }
  std::string path() const;
  bool any_format() const { return any_; }
  Format expected() const { return expect_; }

private:
  friend class Simulator;
  const std::uint64_t* word_ = nullptr; // the bound signal's word
  bool signed_ = false;
  std::uint8_t sext_ = 0;
  const Signal* sig_ = nullptr;
  Module* owner_;
  std::string name_;
  Format expect_{};
  bool any_ = false;
};

} // namespace hwsim
