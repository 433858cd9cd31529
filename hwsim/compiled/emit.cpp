#include "hwsim/compiled/emit.hpp"
#include "hwsim/compiled/compiled.hpp"
#include "hwsim/core/cell.hpp"
#include "hwsim/core/module.hpp"
#include "hwsim/core/signal.hpp"

#include <sstream>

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

void Emitter::call(const CellCall& c) {
  const std::string& k = constant(*c.cell);
  std::string in;
  for (const Wire& w : c.in) in += (in.empty() ? "" : ", ") + word(w.signal());
  line(c.in.empty() ? "const u64* const i = nullptr;" : fmt::format("const u64 i[{}] = {{{}}};", c.in.size(), in));
  line(c.out.empty() ? "u64* const o = nullptr;" : fmt::format("u64 o[{}];", c.out.size()));
  const std::string state = c.state_index < 0 ? "" : pointer(c.state, c.state_type) + ", ";
  line(fmt::format("{}.{}({}i, o);", k, c.fn, state));
  for (std::size_t m = 0; m < c.out.size(); ++m) write(*c.out[m], fmt::format("o[{}]", m));
}

const std::string& Emitter::constant(const Cell& c) {
  for (const auto& [cell, name] : constants_)
    if (cell == &c) return name;
  include(c.header, c.sources);
  const std::string name = fmt::format("k{}", constants_.size());
  std::string args;
  for (const CellField& f : c.fields) args += (args.empty() ? "" : ", ") + literal(f, name);
  constants_code_ += fmt::format("static constexpr hwsim::ops::{} {}{{{}}}; // {}\n", c.kind, name, args, c.module->path());
  return constants_.emplace_back(&c, name).second;
}

std::string Emitter::literal(const CellField& f, const std::string& name) {
  using K = CellField::Kind;
  static const char* const quant[] = {"truncate", "round_half_up", "round_half_even"};
  static const char* const overflow[] = {"wrap", "saturate", "error"};
  const auto int_literal = [](i128 v) {
    if (v >= INT64_MIN && v <= INT64_MAX) return i64(static_cast<std::int64_t>(v));
    return u64(static_cast<std::uint64_t>(v));
  };
  switch (f.kind) {
  case K::integer: return f.is_signed ? int_literal(f.value) : u64(static_cast<std::uint64_t>(f.value));
  case K::boolean: return f.value ? "true" : "false";
  case K::format: return fmt::format("hwsim::Format({}, {}, {})", f.format.width, f.format.frac, f.format.is_signed);
  case K::quant: return fmt::format("hwsim::Quant::{}", quant[static_cast<int>(f.value)]);
  case K::overflow: return fmt::format("hwsim::Overflow::{}", overflow[static_cast<int>(f.value)]);
  case K::words: {
    // A table: an array of its own beside the constant, which points at it.
    std::string items;
    for (std::size_t i = 0; i < f.words.size(); ++i)
      items += (i == 0 ? "" : i % 8 == 0 ? ",\n  " : ", ") + u64(f.words[i]);
    const std::string array = fmt::format("{}_{}", name, f.name);
    constants_code_ += fmt::format("static constexpr u64 {}[] = {{{}}};\n", array, f.words.empty() ? "0" : items);
    return fmt::format("std::span<const u64>({}, {})", array, f.words.size());
  }
  case K::wide_words: {
    std::string items;
    for (std::size_t i = 0; i < f.wide.size(); ++i) {
      const i128 v = f.wide[i];
      const auto hi = static_cast<std::uint64_t>(static_cast<u128>(v) >> 64), lo = static_cast<std::uint64_t>(v);
      items += (i == 0 ? "" : ", ") + (hi == 0 || hi == ~std::uint64_t{0}
                                           ? fmt::format("(hwsim::i128){}", int_literal(v))
                                           : fmt::format("(hwsim::i128)(((hwsim::u128){} << 64) | {})", u64(hi), u64(lo)));
    }
    const std::string array = fmt::format("{}_{}", name, f.name);
    constants_code_ += fmt::format("static constexpr hwsim::i128 {}[] = {{{}}};\n", array, f.wide.empty() ? "0" : items);
    return fmt::format("std::span<const hwsim::i128>({}, {})", array, f.wide.size());
  }
  }
  return "";
}

void Emitter::include(const std::string& path, std::span<const EmbeddedFile> sources) {
  // The header's text, each project header it includes pasted before it
  // (once), as the preprocessor would; its own #include lines kept as comments.
  for (const std::string& p : included_)
    if (p == path) return;
  included_.push_back(path);
  const char* text = nullptr;
  for (auto table : {sources, compiled::kernel_sources()})
    for (const EmbeddedFile& f : table)
      if (text == nullptr && path == f.path) text = f.text;
  if (text == nullptr) return decline(fmt::format("no embedded source of {}", path));
  std::istringstream lines{std::string(text)};
  std::string line, body = fmt::format("// ---- {} (embedded) ----\n", path);
  while (std::getline(lines, line)) {
    if (line.rfind("#include \"", 0) == 0) {
      include(line.substr(10, line.find('"', 10) - 10), sources);
      body += "// " + line + "\n";
    } else if (line != "#pragma once") {
      body += line + "\n";
    }
  }
  headers_ += body;
}

void Emitter::begin(std::string label) {
  label_ = std::move(label);
  depth_ = 0;
  code_ += "  { // " + label_ + "\n";
}

void Emitter::end() { code_ += "  }\n"; }

} // namespace hwsim
