#include "hwsim/compiled/emit.hpp"
#include "hwsim/compiled/compiled.hpp"
#include "hwsim/core/cell.hpp"
#include "hwsim/core/module.hpp"
#include "hwsim/core/process.hpp"
#include "hwsim/core/signal.hpp"

#include <sstream>

#include <fmt/format.h>

namespace hwsim {

namespace {
std::string u64(std::uint64_t v) { return fmt::format("0x{:x}ull", v); }
std::string i64(std::int64_t v) {
  // INT64_MIN has no literal of its own.
  if (v == INT64_MIN) return "(-0x7fffffffffffffffll - 1)";
  return v < 0 ? fmt::format("(-0x{:x}ll)", -static_cast<std::uint64_t>(v)) : fmt::format("0x{:x}ll", v);
}
} // namespace

std::string Emitter::word(const Signal& s) const {
  if (lanes_ > 0)
    return fmt::format("w[{} + l]", static_cast<std::size_t>(s.index()) * static_cast<std::size_t>(lanes_));
  return fmt::format("w[{}]", s.index());
}

void Emitter::write(const Signal& s, const std::string& expr) {
  line(fmt::format("{} = ({}) & {};", word(s), expr, u64(s.format().mask())));
}

void Emitter::line(const std::string& code) { code_ += "    " + code + "\n"; }

std::string Emitter::pointer(const void* p, const std::string& type) {
  std::size_t k = 0;
  while (k < pointers_.size() && pointers_[k] != p) ++k;
  if (k == pointers_.size()) pointers_.push_back(p);
  return fmt::format("static_cast<{}>(ctx[{}])", type, k);
}

void Emitter::decline(std::string why) {
  if (declined_.empty()) declined_ = label_ + ": " + why;
}

void Emitter::call(const CellCall& c) {
  const std::string& k = constant(*c.cell);
  if (lanes_ > 0) {
    // One loop over the lanes, the same call in each (no lane reads
    // another's words: the iterations are independent).
    line("#pragma GCC ivdep");
    line(fmt::format("for (int l = 0; l < {}; ++l) {{", lanes_));
    if (!guard_.empty()) line("  " + guard_);
  }
  std::string in;
  for (const Wire& w : c.in) in += (in.empty() ? "" : ", ") + word(w.signal());
  line(c.in.empty() ? "const u64* const i = nullptr;" : fmt::format("const u64 i[{}] = {{{}}};", c.in.size(), in));
  line(c.out.empty() ? "u64* const o = nullptr;" : fmt::format("u64 o[{}];", c.out.size()));
  std::string state = c.state_index < 0 ? "" : pointer(c.state, c.state_type);
  if (!state.empty() && lanes_ > 0) {
    // Lane l's copy: the l-th record, or the words after l arrays' of them.
    const CellState& cs = c.cell->state[static_cast<std::size_t>(c.state_index)];
    state = fmt::format("({} + l * {})", state, cs.grows ? std::size_t{1} : cs.words->size());
  }
  if (!state.empty()) state += ", ";
  // (An op that held wrote nothing: its outputs keep their words.)
  const std::string call = fmt::format("{}.{}({}i, o)", k, c.fn, state);
  line(c.holds ? "if (" + call + ") {" : call + ";");
  for (std::size_t m = 0; m < c.out.size(); ++m) write(*c.out[m], fmt::format("o[{}]", m));
  if (c.holds) line("}");
  if (lanes_ > 0) line("}");
}

const std::string& Emitter::constant(const Cell& c) {
  for (const auto& [cell, name] : constants_)
    if (cell == &c) return name;
  include(c.header, c.sources);
  const std::string name = fmt::format("k{}", constants_.size());
  std::string args;
  for (const CellField& f : c.fields) args += (args.empty() ? "" : ", ") + literal(f, name);
  constants_code_ +=
      fmt::format("static constexpr hwsim::ops::{} {}{{{}}}; // {}\n", c.kind, name, args, c.module->path());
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
      items +=
          (i == 0 ? "" : ", ") + (hi == 0 || hi == ~std::uint64_t{0}
                                      ? fmt::format("(hwsim::i128){}", int_literal(v))
                                      : fmt::format("(hwsim::i128)(((hwsim::u128){} << 64) | {})", u64(hi), u64(lo)));
    }
    const std::string array = fmt::format("{}_{}", name, f.name);
    constants_code_ +=
        fmt::format("static constexpr hwsim::i128 {}[] = {{{}}};\n", array, f.wide.empty() ? "0" : items);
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

std::string Emitter::process(const Process& p) {
  const std::size_t from = code_.size();
  label_ = process_label(p);
  code_ += "  { // " + label_ + "\n";
  call(*p.call);
  code_ += "  }\n";
  return code_.substr(from);
}

} // namespace hwsim
