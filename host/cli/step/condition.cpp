// The condition parser: recursive descent over the text itself (no token
// list), each error naming its column.
#include "host/cli/step/condition.hpp"

#include "host/cli/cli_support.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace hwsim::host::step {

namespace {

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }
bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
// What ends a value: space, an operator or a parenthesis.
bool value_end(char c) {
  return std::isspace(static_cast<unsigned char>(c)) || std::string_view("&|()!<>=").find(c) != std::string_view::npos;
}

} // namespace

bool decimal_raw(std::string_view text, Format f, i128& raw) {
  if (text.empty()) return false;
  // Only what a user writes as a number: digits, one point, an exponent.
  std::size_t i = 0;
  if (text[i] == '+' || text[i] == '-') ++i;
  bool digits = false;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, digits = true;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, digits = true;
  }
  if (!digits) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    const std::size_t e0 = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == e0) return false;
  }
  if (i != text.size()) return false;
  const long double v = std::strtold(std::string(text).c_str(), nullptr);
  if (!std::isfinite(v)) return false;
  // Scaled exactly, then rounded half to even (as Format's from_double).
  const long double x = std::ldexp(v, f.frac);
  long double fl = std::floor(x);
  const long double d = x - fl;
  if (d > 0.5L || (d == 0.5L && std::fmod(fl, 2.0L) != 0)) fl += 1;
  constexpr long double big = 0x1p100L;
  raw = fl > big ? (i128)1 << 100 : fl < -big ? -((i128)1 << 100) : (i128)fl;
  return true;
}

class Condition::Parser {
public:
  Parser(std::string_view text, const Resolve& resolve, Condition& c) : t_(text), resolve_(resolve), c_(c) {}

  int condition() { return chain("||", Op::or_, &Parser::conjunction); }

  void end() {
    skip();
    if (i_ != t_.size()) fail(fmt::format("unexpected '{}'", clip(t_.substr(i_))));
  }

private:
  int conjunction() { return chain("&&", Op::and_, &Parser::unary); }

  // operand (op operand)*, grouped from the left.
  int chain(std::string_view op_text, Op op, int (Parser::*operand)()) {
    int a = (this->*operand)();
    while (take(op_text)) a = node({op, 0, {}, 0, a, (this->*operand)()});
    return a;
  }

  int unary() {
    skip();
    // The parser recurses a level a '!' and a parenthesis, eval() a node:
    // both bounded, so a line of a million '(' is an error, not a stack
    // overflow.
    if (i_ < t_.size() && t_[i_] == '!' && !(i_ + 1 < t_.size() && t_[i_ + 1] == '=')) {
      ++i_;
      if (++depth_ > 64) fail("'!' and parentheses nest deeper than 64 levels, the limit");
      const int a = unary();
      --depth_;
      return node({Op::not_, 0, {}, 0, a, -1});
    }
    if (take("(")) {
      if (++depth_ > 64) fail("'!' and parentheses nest deeper than 64 levels, the limit");
      const int a = condition();
      if (!take(")")) fail("expected ')'");
      --depth_;
      return a;
    }
    return comparison();
  }

  int comparison() {
    skip();
    const std::size_t at = i_;
    if (i_ >= t_.size() || !name_start(t_[i_]))
      fail(i_ >= t_.size() ? "expected a signal name" : "expected a signal name here");
    while (i_ < t_.size() && name_char(t_[i_])) ++i_;
    const std::string name(t_.substr(at, i_ - at));
    NamedSignal sig;
    try {
      sig = resolve_(name);
    } catch (const std::exception& e) {
      throw std::invalid_argument(fmt::format("column {}: {}", at + 1, e.what()));
    }
    if (std::none_of(c_.signals_.begin(), c_.signals_.end(),
                     [&](const NamedSignal& s) { return s.index == sig.index; }))
      c_.signals_.push_back(sig);
    Node n{Op::nonzero, sig.index, sig.format, 0, -1, -1};
    skip();
    static constexpr std::pair<std::string_view, Op> ops[] = {{"==", Op::eq}, {"!=", Op::ne}, {"<=", Op::le},
                                                              {">=", Op::ge}, {"<", Op::lt},  {">", Op::gt}};
    for (const auto& [text, op] : ops)
      if (take(text)) {
        n.op = op;
        n.rhs = value(sig);
        return node(n);
      }
    // `changed` (or `changes`) as a word of its own.
    for (std::string_view w : {"changed", "changes"})
      if (t_.substr(i_, w.size()) == w && (i_ + w.size() == t_.size() || !name_char(t_[i_ + w.size()]))) {
        i_ += w.size();
        n.op = Op::changed;
        c_.has_change_ = true;
        return node(n);
      }
    if (i_ < t_.size() && t_[i_] == '=') fail("'=' assigns nothing here: write '==' to compare");
    if (i_ < t_.size() && !value_end(t_[i_]))
      fail(fmt::format("expected a comparison (== != < <= > >=) or 'changed' after '{}'", name));
    return node(n); // a signal alone: ≠ 0
  }

  i128 value(const NamedSignal& sig) {
    skip();
    const std::size_t at = i_;
    while (i_ < t_.size() && !value_end(t_[i_])) ++i_;
    // A sign may stand before the number (a lone '-' would be "< -").
    const std::string_view v = t_.substr(at, i_ - at);
    if (v.empty()) fail(fmt::format("expected a value after the comparison with {}", sig.name), at);
    const Format f = sig.format;
    if (v.size() > 2 && v[0] == '0' && (v[1] == 'x' || v[1] == 'X' || v[1] == 'b' || v[1] == 'B')) {
      const int base = (v[1] == 'x' || v[1] == 'X') ? 16 : 2;
      std::uint64_t bits = 0;
      const auto [p, ec] = std::from_chars(v.data() + 2, v.data() + v.size(), bits, base);
      if (ec != std::errc() || p != v.data() + v.size())
        fail(fmt::format("'{}' is not {} bits", v, base == 16 ? "hexadecimal" : "binary"), at);
      if ((bits & ~f.mask()) != 0) fail(fmt::format("{} does not fit {}'s {} bits", v, sig.name, f.width), at);
      return f.raw(bits);
    }
    i128 raw = 0;
    if (decimal_raw(v, f, raw)) return raw;
    if (sig.labels) {
      const auto it = sig.labels->find(std::string(v));
      if (it != sig.labels->end()) return it->second;
      std::string names;
      for (const auto& [l, pc] : *sig.labels) names += (names.empty() ? "" : ", ") + l;
      fail(fmt::format("no label '{}' in {} (labels: {})", v, sig.labels_file, names.empty() ? "none" : names), at);
    }
    fail(fmt::format("'{}' is not a number, 0x or 0b bits", v), at);
    return 0;
  }

  int node(const Node& n) {
    if (c_.nodes_.size() >= 256) fail("more than 256 comparisons and operators, the limit of a condition");
    c_.nodes_.push_back(n);
    return static_cast<int>(c_.nodes_.size() - 1);
  }

  void skip() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }

  bool take(std::string_view s) {
    skip();
    if (t_.substr(i_, s.size()) != s) return false;
    i_ += s.size();
    return true;
  }

  [[noreturn]] void fail(const std::string& msg) { fail(msg, i_); }
  [[noreturn]] void fail(const std::string& msg, std::size_t at) {
    throw std::invalid_argument(fmt::format("column {}: {}", at + 1, msg));
  }

  std::string_view t_;
  std::size_t i_ = 0;
  int depth_ = 0; // '!' and parentheses open
  const Resolve& resolve_;
  Condition& c_;
};

Condition Condition::parse(std::string_view text, const Resolve& resolve) {
  Condition c;
  const auto b = text.find_first_not_of(" \t");
  const auto e = text.find_last_not_of(" \t");
  c.text_ = b == std::string_view::npos ? "" : std::string(text.substr(b, e - b + 1));
  if (c.text_.empty()) throw std::invalid_argument("expected a condition, e.g. PSm.q>1 or SEQ.uPC==3 && CT2.q!=0");
  Parser p(c.text_, resolve, c);
  c.root_ = p.condition();
  p.end();
  return c;
}

bool Condition::eval(std::span<Signal* const> now, std::span<const std::uint64_t> before) const {
  return eval(root_, now, before);
}

bool Condition::eval(int i, std::span<Signal* const> now, std::span<const std::uint64_t> before) const {
  const Node& n = nodes_[static_cast<std::size_t>(i)];
  switch (n.op) {
  case Op::and_: return eval(n.a, now, before) && eval(n.b, now, before);
  case Op::or_: return eval(n.a, now, before) || eval(n.b, now, before);
  case Op::not_: return !eval(n.a, now, before);
  default: break;
  }
  const std::uint64_t word = now[n.sig]->read();
  const i128 x = n.format.raw(word);
  switch (n.op) {
  case Op::eq: return x == n.rhs;
  case Op::ne: return x != n.rhs;
  case Op::lt: return x < n.rhs;
  case Op::le: return x <= n.rhs;
  case Op::gt: return x > n.rhs;
  case Op::ge: return x >= n.rhs;
  case Op::changed: return word != before[n.sig];
  case Op::nonzero: return word != 0;
  default: return false;
  }
}

} // namespace hwsim::host::step
