// VCD writer: header by walking the hierarchy, then change-only records
// through one buffer flushed at a threshold. The records are written with
// table lookups and plain stores — the text is most of the cost of tracing.
#include "hwsim/trace/vcd.hpp"
#include "hwsim/core/module.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fnmatch.h>
#include <stdexcept>
#include <utility>

namespace hwsim {

namespace {
constexpr std::size_t flush_threshold = 1 << 16;

// The eight characters '0'/'1' of each byte value, most significant first.
struct BitChars {
  char c[256][8];
  constexpr BitChars() : c{} {
    for (int b = 0; b < 256; ++b)
      for (int i = 0; i < 8; ++i) c[b][i] = (b >> (7 - i)) & 1 ? '1' : '0';
  }
};
constexpr BitChars bit_chars{};

// Writes the low `w` bits of `bits` as '0'/'1', most significant first, and
// returns the end; `top` = (w − 1) / 8 is the byte holding bit w − 1 and
// `shift` = 8·(8 − (w − 8·top)) drops the characters of its bits above w − 1.
// It may scribble up to 8 bytes past the end (the buffer has room). Every
// character goes straight to `out` in 8-byte stores, the most significant
// byte's first, each next one overwriting the previous one's spill: nothing
// is stored and loaded back (a load spanning fresh stores stalls the
// pipeline), and no copy is a call.
inline char* write_bits(char* out, std::uint64_t bits, int top, int shift) {
  std::uint64_t c;
  std::memcpy(&c, bit_chars.c[(bits >> (8 * top)) & 0xff], 8);
  c >>= shift; // little-endian: the later characters are the higher bytes
  std::memcpy(out, &c, 8);
  char* p = out + 8 - shift / 8;
  // The bytes below the top one, unrolled.
#define HWSIM_VCD_BYTE(k)                                                                                              \
  std::memcpy(p, bit_chars.c[(bits >> (8 * (k))) & 0xff], 8);                                                          \
  p += 8
  switch (top) {
  case 7: HWSIM_VCD_BYTE(6); [[fallthrough]];
  case 6: HWSIM_VCD_BYTE(5); [[fallthrough]];
  case 5: HWSIM_VCD_BYTE(4); [[fallthrough]];
  case 4: HWSIM_VCD_BYTE(3); [[fallthrough]];
  case 3: HWSIM_VCD_BYTE(2); [[fallthrough]];
  case 2: HWSIM_VCD_BYTE(1); [[fallthrough]];
  case 1: HWSIM_VCD_BYTE(0); [[fallthrough]];
  default: break;
  }
#undef HWSIM_VCD_BYTE
  return p;
}

// `#<t>\n` in decimal, two digits at a time, stored straight to `out` from
// the last digit back (its length counted first).
inline char* write_time(char* out, std::uint64_t t) {
  static constexpr char pairs[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                                  "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                                  "8081828384858687888990919293949596979899";
  static constexpr auto pow10 = [] {
    std::array<std::uint64_t, 20> p{};
    p[0] = 1;
    for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 10;
    return p;
  }();
  // ⌊log10 2^bits⌋ (1233/4096 ≈ log10 2), then one more if t reaches the next power.
  const int guess = (64 - std::countl_zero(t | 1)) * 1233 >> 12;
  const int digits = std::max(1, guess + (t >= pow10[static_cast<std::size_t>(guess)] ? 1 : 0));
  *out = '#';
  char* const e = out + 1 + digits;
  char* b = e;
  while (t >= 100) {
    b -= 2;
    std::memcpy(b, pairs + 2 * (t % 100), 2);
    t /= 100;
  }
  if (t >= 10) {
    b -= 2;
    std::memcpy(b, pairs + 2 * t, 2);
  } else {
    *--b = static_cast<char>('0' + t);
  }
  *e = '\n';
  return e + 1;
}
} // namespace

bool glob_match_any(const std::vector<std::string>& globs, const std::string& path) {
  if (globs.empty()) return true;
  const auto dot = path.find('.');
  const char* below_top = dot == std::string::npos ? nullptr : path.c_str() + dot + 1;
  for (const auto& g : globs)
    if (fnmatch(g.c_str(), path.c_str(), 0) == 0 || (below_top && fnmatch(g.c_str(), below_top, 0) == 0)) return true;
  return false;
}

std::string vcd_identifier(std::size_t n) {
  std::string id;
  do {
    id.push_back(static_cast<char>('!' + n % 94));
    n /= 94;
  } while (n != 0);
  return id;
}

VcdWriter::VcdWriter(Simulator& sim, std::string path, VcdOptions opt)
    : sim_(sim), path_(std::move(path)), opt_(std::move(opt)) {
  tmp_ = path_ + ".tmp";
  owned_ = true;
  start();
}

VcdWriter::VcdWriter(Simulator& sim, std::FILE* file, std::string name, VcdOptions opt)
    : sim_(sim), path_(std::move(name)), opt_(std::move(opt)), file_(file) {
  start();
}

void VcdWriter::start() {
  Simulator& sim = sim_;
  if (!sim.elaborated()) throw std::logic_error("trace after elaboration");
  std::string body;
  for (const Module* top : sim.tops()) declare(*top, body);
  if (vars_.empty()) {
    std::string g;
    for (auto& s : opt_.globs) g += (g.empty() ? "" : ",") + s;
    throw std::runtime_error(fmt::format("no signal matches '{}'", g));
  }
  for (const Var& v : vars_) {
    // Identifiers are base-94 digits: 16 bytes hold one for 94^14 vars.
    Record r{};
    const std::string tail = (v.sig->format().width == 1 ? "" : " ") + v.id + "\n";
    if (tail.size() > sizeof r.tail) throw std::runtime_error("too many VCD vars");
    std::memcpy(r.tail, tail.data(), tail.size());
    r.tail_len = static_cast<std::uint8_t>(tail.size());
    const int w = v.sig->format().width;
    r.scalar = w == 1;
    r.top = static_cast<std::uint8_t>((w - 1) >> 3);
    r.shift = static_cast<std::uint8_t>(8 * (8 - (w - 8 * r.top)));
    r.real = !v.real_id.empty();
    r.word = v.sig->word();
    r.old = v.sig->read();
    records_.push_back(r);
    // Bits, tail and the scribble room of write_bits.
    record_max_ = std::max(record_max_, 1 + 64 + sizeof r.tail + (v.real_id.empty() ? 0 : 40 + v.real_id.size()));
  }
  // The simulator lists the changes of these signals; var_of_ maps them back.
  var_of_.assign(sim.signals().size(), -1);
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    var_of_[vars_[i].sig->index()] = static_cast<std::int32_t>(i);
    sim.mark_traced(*vars_[i].sig);
  }
  changed_.assign((vars_.size() + 63) / 64, 0);
  if (owned_) {
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_) throw std::runtime_error(fmt::format("cannot write {}: {}", path_, std::strerror(errno)));
  }
  grow(flush_threshold + vars_.size() * record_max_ + 64);
  // Deterministic header: no wall-clock date, so golden files stay stable.
  put(fmt::format("$version {} $end\n$timescale 1ps $end\n", opt_.version));
  put(body);
  put("$enddefinitions $end\n");
  if (sim.now() >= opt_.begin_ps && sim.now() <= opt_.end_ps) dump_all(sim.now());
  sim.add_tracer(*this);
}

VcdWriter::~VcdWriter() {
  sim_.remove_tracer(*this);
  if (!closed_ && owned_ && file_) {
    std::fclose(file_);
    std::remove(tmp_.c_str());
  }
}

void VcdWriter::write_out() {
  if (write_error_ == 0 && len_ != 0 && std::fwrite(buf_.get(), 1, len_, file_) != len_)
    write_error_ = errno != 0 ? errno : EIO;
  len_ = 0;
}

void VcdWriter::grow(std::size_t need) {
  if (need <= cap_) return;
  const std::size_t cap = std::max(need, cap_ * 2);
  auto b = std::make_unique<char[]>(cap);
  if (len_) std::memcpy(b.get(), buf_.get(), len_);
  buf_ = std::move(b);
  cap_ = cap;
}

void VcdWriter::declare(const Module& m, std::string& out) {
  std::string inner;
  for (const Signal* s : m.signals()) {
    if (!glob_match_any(opt_.globs, s->path())) continue;
    Var v{s, vcd_identifier(codes_++), {}};
    const int w = s->format().width;
    if (w == 1) inner += fmt::format("$var wire 1 {} {} $end\n", v.id, s->name());
    else inner += fmt::format("$var wire {} {} {} [{}:0] $end\n", w, v.id, s->name(), w - 1);
    if (opt_.reals && s->format().frac != 0) {
      v.real_id = vcd_identifier(codes_++);
      inner += fmt::format("$var real 64 {} {}_real $end\n", v.real_id, s->name());
    }
    vars_.push_back(std::move(v));
  }
  for (const Module* c : m.children()) declare(*c, inner);
  if (inner.empty()) return; // no selected signal below: no scope
  out += fmt::format("$scope module {} $end\n", m.name());
  out += inner;
  out += "$upscope $end\n";
}

// `b<bits> <id>` for a vector, `<bit><id>` for a scalar, at `p` (with room:
// record_max_); returns the end.
template <class Record> inline char* write_record(char* p, const Record& r, std::uint64_t bits) {
  if (r.scalar) {
    *p++ = bits & 1 ? '1' : '0';
  } else {
    *p++ = 'b';
    p = write_bits(p, bits, r.top, r.shift);
  }
  std::memcpy(p, r.tail, sizeof r.tail);
  return p + r.tail_len;
}

void VcdWriter::emit(std::size_t i, std::uint64_t bits) {
  len_ = static_cast<std::size_t>(write_record(buf_.get() + len_, records_[i], bits) - buf_.get());
  if (records_[i].real) emit_real(i, bits);
}

void VcdWriter::emit_real(std::size_t i, std::uint64_t bits) {
  const Var& v = vars_[i];
  put(fmt::format("r{} {}\n", v.sig->format().to_double(bits), v.real_id));
}

void VcdWriter::emit_time(std::uint64_t t) {
  if (any_time_ && t == last_time_) return;
  char* p = room(48);
  len_ = static_cast<std::size_t>(write_time(p, t) - buf_.get());
  last_time_ = t;
  any_time_ = true;
}

void VcdWriter::dump_all(std::uint64_t t) {
  // `#t` before `$dumpvars`: GTKWave's converters drop initial values otherwise.
  emit_time(t);
  put("$dumpvars\n");
  room(vars_.size() * record_max_);
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    records_[i].old = *records_[i].word;
    emit(i, records_[i].old);
  }
  put("$end\n");
  started_ = true;
  flush_if_full();
}

void VcdWriter::sample(std::uint64_t t) {
  if (closed_ || write_error_ != 0 || t > opt_.end_ps) return;
  // Only the vars whose signals committed a change since the last sample can
  // differ from their old values: those, as bits of a set visited in
  // declaration order, so the text is the same as comparing every var.
  std::uint64_t* const changed = changed_.data();
  const std::size_t words = changed_.size();
  if (words == 1) {
    // Up to 64 vars: the set in a register, not read back from memory
    // after every change.
    std::uint64_t set = 0;
    for (const Signal* s : sim_.traced_changes()) {
      const std::int32_t v = var_of_[s->index()];
      if (v >= 0) set |= std::uint64_t{1} << v;
    }
    changed[0] = set;
  } else {
    for (const Signal* s : sim_.traced_changes()) {
      const std::int32_t v = var_of_[s->index()];
      if (v >= 0) changed[v >> 6] |= std::uint64_t{1} << (v & 63);
    }
  }
  if (t < opt_.begin_ps) {
    // Before the window: track the values, so it opens with those at begin_ps.
    for (std::size_t k = 0; k < words; ++k)
      for (std::uint64_t w = std::exchange(changed[k], 0); w != 0; w &= w - 1) {
        const std::size_t i = k * 64 + static_cast<std::size_t>(std::countr_zero(w));
        records_[i].old = *records_[i].word;
      }
    return;
  }
  if (!started_) {
    if (t == opt_.begin_ps) {
      dump_all(t);
      return;
    }
    // The window opened between two steps: the values held since the last
    // step before it are the initial ones; this step's are changes.
    emit_time(opt_.begin_ps);
    put("$dumpvars\n");
    room(vars_.size() * record_max_);
    for (std::size_t i = 0; i < vars_.size(); ++i) emit(i, records_[i].old);
    put("$end\n");
    started_ = true;
  }
  // The hot loop keeps the buffer's end and the arrays in locals: every
  // character stored may alias any member.
  char* p = room(48 + vars_.size() * record_max_); // the flush below keeps this within the buffer
  Record* const records = records_.data();
  bool stamped = false;
  for (std::size_t k = 0; k < words; ++k)
    for (std::uint64_t w = std::exchange(changed[k], 0); w != 0; w &= w - 1) {
      const std::size_t i = k * 64 + static_cast<std::size_t>(std::countr_zero(w));
      Record& r = records[i];
      const std::uint64_t now = *r.word;
      if (now == r.old) continue;
      if (!stamped) {
        stamped = true;
        if (!any_time_ || t != last_time_) {
          p = write_time(p, t);
          last_time_ = t;
          any_time_ = true;
        }
      }
      r.old = now;
      p = write_record(p, r, now);
      if (r.real) {
        len_ = static_cast<std::size_t>(p - buf_.get());
        emit_real(i, now);
        p = buf_.get() + len_;
      }
    }
  len_ = static_cast<std::size_t>(p - buf_.get());
  flush_if_full();
}

void VcdWriter::flush_if_full() {
  if (len_ >= flush_threshold) write_out();
}

void VcdWriter::close() {
  if (closed_) return;
  const std::uint64_t t = sim_.now() < opt_.end_ps ? sim_.now() : opt_.end_ps;
  if (write_error_ == 0) {
    if (started_ && t > last_time_) emit_time(t);
    if (!started_) dump_all(t < opt_.begin_ps ? opt_.begin_ps : t);
  }
  write_out();
  errno = 0;
  if (write_error_ == 0 && (std::fflush(file_) != 0 || std::ferror(file_))) write_error_ = errno != 0 ? errno : EIO;
  errno = 0;
  if (owned_ && std::fclose(file_) != 0 && write_error_ == 0) write_error_ = errno != 0 ? errno : EIO;
  file_ = nullptr;
  closed_ = true;
  sim_.remove_tracer(*this);
  if (write_error_ != 0) {
    if (owned_) std::remove(tmp_.c_str());
    throw std::runtime_error(fmt::format("write to {} failed: {}", path_, std::strerror(write_error_)));
  }
  if (!owned_) return;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", tmp_, path_, std::strerror(errno)));
  }
}

} // namespace hwsim
