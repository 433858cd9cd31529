#include "hwsim/compiled/emit.hpp"
#include "hwsim/core/signal.hpp"

#include <fmt/format.h>

namespace hwsim {

namespace {
std::string raw_of(std::uint32_t index, const Format& f) {
  // As Signal::raw64: a signed word narrower than 64 bits by a shift pair.
  if (f.is_signed && f.width < 64) return fmt::format("sx(w[{}], {})", index, 64 - f.width);
  return fmt::format("(i64)w[{}]", index);
}
} // namespace

std::string Emitter::word(const In& in) const { return word(in.signal()); }
std::string Emitter::word(const Signal& s) const { return fmt::format("w[{}]", s.index()); }
std::string Emitter::raw(const In& in) const { return raw(in.signal()); }
std::string Emitter::raw(const Signal& s) const { return raw_of(s.index(), s.format()); }
std::string Emitter::bit(const In& in) const { return bit(in.signal()); }
std::string Emitter::bit(const Signal& s) const { return fmt::format("(w[{}] & 1)", s.index()); }

std::string Emitter::u64(std::uint64_t v) { return fmt::format("0x{:x}ull", v); }
std::string Emitter::i64(std::int64_t v) {
  // INT64_MIN has no literal of its own.
  if (v == INT64_MIN) return "(-0x7fffffffffffffffll - 1)";
  return v < 0 ? fmt::format("(-0x{:x}ll)", -static_cast<std::uint64_t>(v)) : fmt::format("0x{:x}ll", v);
}

std::string Emitter::requantize(const Requantizer& r, const std::string& v) {
  // Requantizer::operator(), its constants as literals (the prelude's rq()).
  return fmt::format("rq({}, {}, {}, {}, {}, {}, {}, {}, {})", v, r.left_, r.right_, i64(r.bias_), i64(r.odd_),
                     r.saturate_ ? 1 : 0, i64(r.lo_), i64(r.hi_), u64(r.mask_));
}

std::string Emitter::raw128(const In& in) const {
  const Format& f = in.signal().format();
  const std::uint32_t i = in.signal().index();
  if (!f.is_signed) return fmt::format("(i128)w[{}]", i);
  return f.width < 64 ? fmt::format("(i128)sx(w[{}], {})", i, 64 - f.width) : fmt::format("(i128)(i64)w[{}]", i);
}

std::string Emitter::requantize_wide(const Requantizer& r, const std::string& v, int magnitude_bits) {
  // requantize128's path for a value that stays inside 126 bits: a
  // fraction widened by k bits, or s < 126 bits dropped; then wrap or
  // saturate into a word of at most 64 bits.
  const int s = r.from_frac_ - r.to_.frac;
  if (r.o_ == Overflow::error || r.to_.width > 64 || (s < 0 && magnitude_bits - s >= 126) || s >= 126) {
    decline("a requantisation outside 128-bit arithmetic");
    return "0";
  }
  const auto lit = [](i128 x) {
    return x < 0 ? fmt::format("((i128){})", i64(static_cast<std::int64_t>(x)))
                 : fmt::format("((i128){})", u64(static_cast<std::uint64_t>(x)));
  };
  const int q = r.q_ == Quant::truncate ? 0 : r.q_ == Quant::round_half_up ? 1 : 2;
  return fmt::format("rqw({}, {}, {}, {}, {}, {}, {}, {})", v, s < 0 ? -s : 0, s > 0 ? s : 0, q,
                     r.o_ == Overflow::saturate ? 1 : 0, lit(r.to_.raw_min()), lit(static_cast<i128>(r.to_.raw_max())),
                     u64(r.to_.mask()));
}

std::string Emitter::saturate(const std::string& v, std::int64_t lo, std::int64_t hi, std::uint64_t mask) {
  return fmt::format("sat({}, {}, {}, {})", v, i64(lo), i64(hi), u64(mask));
}

void Emitter::write(const Signal& s, const std::string& expr) {
  line(fmt::format("w[{}] = ({}) & {};", s.index(), expr, u64(s.format().mask())));
}

void Emitter::line(const std::string& code) {
  // Indented by the braces the lines so far left open.
  if (!code.empty() && code.front() == '}' && depth_ > 0) --depth_;
  code_ += std::string(2 * (depth_ + 2), ' ') + code + "\n";
  if (!code.empty() && code.back() == '{') ++depth_;
}

std::string Emitter::pointer(const void* p, const std::string& type) {
  std::size_t k = 0;
  while (k < pointers_.size() && pointers_[k] != p) ++k;
  if (k == pointers_.size()) pointers_.push_back(p);
  return fmt::format("static_cast<{}>(ctx[{}])", type, k);
}

std::string Emitter::local() { return fmt::format("v{}", locals_++); }

void Emitter::decline(std::string why) {
  if (declined_.empty()) declined_ = label_ + ": " + why;
}

void Emitter::begin(std::string label) {
  label_ = std::move(label);
  depth_ = 0;
  code_ += "  { // " + label_ + "\n";
}

void Emitter::end() { code_ += "  }\n"; }

} // namespace hwsim
