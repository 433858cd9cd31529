// Strict IEEE 1364-2001 section 18 VCD reader; see vcd_reader.hpp for the rules.
#include "tests/support/vcd_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace hwsim::testing {

namespace {

struct Token {
  std::string text;
  std::size_t line;
};

[[noreturn]] void fail(std::size_t line, const std::string& message) {
  throw std::runtime_error("line " + std::to_string(line) + ": " + message);
}

std::vector<Token> tokenize(const std::string& text, std::size_t& last_line) {
  std::vector<Token> tokens;
  std::size_t line = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else {
      const std::size_t start = i;
      while (i < n && text[i] != '\n' && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' && text[i] != '\f' &&
             text[i] != '\v') {
        ++i;
      }
      tokens.push_back({text.substr(start, i - start), line});
    }
  }
  // A final newline does not start a line of its own.
  last_line = (n > 0 && text[n - 1] == '\n' && line > 1) ? line - 1 : line;
  return tokens;
}

bool is_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::optional<std::uint64_t> parse_u64(const std::string& s) {
  if (!is_digits(s)) return std::nullopt;
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_index(const std::string& s) {
  std::string digits = s;
  bool negative = false;
  if (!digits.empty() && digits[0] == '-') {
    negative = true;
    digits.erase(0, 1);
  }
  const auto v = parse_u64(digits);
  if (!v || *v > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())) return std::nullopt;
  return negative ? -static_cast<std::int64_t>(*v) : static_cast<std::int64_t>(*v);
}

bool is_printable_id(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u >= 33 && u <= 126;
  });
}

// decimal real: [+-]? (digits (. digits?)? | . digits) ([eE] [+-]? digits)?
bool is_real_number(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  auto digits = [&] {
    const std::size_t start = i;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i;
    return i - start;
  };
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < n && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == n;
}

const std::set<std::string>& var_types() {
  static const std::set<std::string> types = {"event",   "integer", "parameter", "real",   "reg",   "supply0",
                                              "supply1", "time",    "tri",       "triand", "trior", "trireg",
                                              "tri0",    "tri1",    "wand",      "wire",   "wor"};
  return types;
}

const std::set<std::string>& scope_types() {
  static const std::set<std::string> types = {"module", "task", "function", "begin", "fork"};
  return types;
}

std::string lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

class Parser {
public:
  Parser(std::vector<Token> tokens, std::size_t last_line) : tokens_(std::move(tokens)), last_line_(last_line) {}

  VcdFile run() {
    declarations();
    simulation();
    return std::move(file_);
  }

private:
  std::vector<Token> tokens_;
  std::size_t last_line_;
  std::size_t pos_ = 0;
  VcdFile file_;

  // declaration state
  std::vector<std::string> scopes_;
  bool have_timescale_ = false;
  bool have_date_ = false;
  bool have_version_ = false;
  std::map<std::string, std::size_t> var_by_id_; // id -> index into file_.vars
  std::set<std::string> paths_;

  // simulation state
  std::optional<std::uint64_t> time_;
  bool dumpvars_done_ = false;

  bool at_end() const { return pos_ >= tokens_.size(); }
  const Token& peek() const { return tokens_[pos_]; }
  std::size_t line_here() const { return at_end() ? last_line_ : peek().line; }

  const Token& next(const std::string& what) {
    if (at_end()) fail(last_line_, "unexpected end of file: expected " + what);
    return tokens_[pos_++];
  }

  // Collects tokens up to (not including) the next `$end`; consumes `$end`.
  std::vector<Token> until_end(const Token& command) {
    std::vector<Token> body;
    while (true) {
      if (at_end()) fail(command.line, command.text + " is not closed by $end");
      const Token& t = tokens_[pos_++];
      if (t.text == "$end") return body;
      body.push_back(t);
    }
  }

  void expect_end(const Token& command) {
    if (at_end()) fail(command.line, command.text + " is not closed by $end");
    const Token& t = tokens_[pos_++];
    if (t.text != "$end") fail(t.line, "expected $end to close " + command.text + ", found '" + t.text + "'");
  }

  // ---------------------------------------------------------------- header
  void declarations() {
    while (true) {
      if (at_end()) fail(last_line_, "missing $enddefinitions $end");
      const Token& t = tokens_[pos_++];
      if (t.text == "$enddefinitions") {
        expect_end(t);
        if (!scopes_.empty()) {
          fail(t.line, "$enddefinitions with " + std::to_string(scopes_.size()) + " unclosed $scope (innermost '" +
                           scopes_.back() + "')");
        }
        if (!have_timescale_) fail(t.line, "missing $timescale before $enddefinitions");
        return;
      }
      if (t.text == "$comment") {
        until_end(t);
      } else if (t.text == "$date") {
        if (have_date_) fail(t.line, "second $date");
        have_date_ = true;
        until_end(t);
      } else if (t.text == "$version") {
        if (have_version_) fail(t.line, "second $version");
        have_version_ = true;
        until_end(t);
      } else if (t.text == "$timescale") {
        timescale(t);
      } else if (t.text == "$scope") {
        scope(t);
      } else if (t.text == "$upscope") {
        expect_end(t);
        if (scopes_.empty()) fail(t.line, "$upscope without an open $scope");
        scopes_.pop_back();
      } else if (t.text == "$var") {
        var(t);
      } else if (t.text == "$dumpvars" || t.text == "$dumpall" || t.text == "$dumpon" || t.text == "$dumpoff" ||
                 t.text[0] == '#') {
        fail(t.line, "'" + t.text + "' before $enddefinitions");
      } else if (t.text[0] == '$') {
        fail(t.line, "unknown declaration command '" + t.text + "'");
      } else {
        fail(t.line, "unexpected '" + t.text + "' in the declaration section");
      }
    }
  }

  void timescale(const Token& command) {
    if (have_timescale_) fail(command.line, "second $timescale");
    const auto body = until_end(command);
    std::string joined;
    for (const auto& b : body) joined += b.text;
    if (body.empty() || body.size() > 2) fail(command.line, "$timescale must be 'NUMBER UNIT'");
    std::size_t k = 0;
    while (k < joined.size() && joined[k] >= '0' && joined[k] <= '9') ++k;
    const std::string number = joined.substr(0, k);
    const std::string unit = joined.substr(k);
    if (number != "1" && number != "10" && number != "100") {
      fail(body.front().line, "$timescale number must be 1, 10 or 100, got '" + joined + "'");
    }
    if (unit != "s" && unit != "ms" && unit != "us" && unit != "ns" && unit != "ps" && unit != "fs") {
      fail(body.front().line, "$timescale unit must be s, ms, us, ns, ps or fs, got '" + joined + "'");
    }
    file_.timescale = joined;
    have_timescale_ = true;
  }

  void scope(const Token& command) {
    const auto body = until_end(command);
    if (body.size() != 2) fail(command.line, "$scope must be '$scope TYPE NAME $end'");
    if (scope_types().count(body[0].text) == 0) {
      fail(body[0].line, "unknown scope type '" + body[0].text + "'");
    }
    if (!is_printable_id(body[1].text)) fail(body[1].line, "bad scope name '" + body[1].text + "'");
    scopes_.push_back(body[1].text);
  }

  void var(const Token& command) {
    const auto body = until_end(command);
    if (body.size() < 4 || body.size() > 5) {
      fail(command.line, "$var must be '$var TYPE WIDTH ID NAME [range] $end'");
    }
    VcdVar v;
    v.type = body[0].text;
    if (var_types().count(v.type) == 0) fail(body[0].line, "unknown variable type '" + v.type + "'");

    const auto width = parse_u64(body[1].text);
    if (!width || *width < 1 || *width > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
      fail(body[1].line, "variable width must be a decimal >= 1, got '" + body[1].text + "'");
    }
    v.width = static_cast<int>(*width);

    v.id = body[2].text;
    if (!is_printable_id(v.id)) fail(body[2].line, "identifier code must be printable ASCII 33..126");
    if (var_by_id_.count(v.id) != 0) {
      fail(body[2].line,
           "identifier code '" + v.id + "' declared twice (first for '" + file_.vars[var_by_id_[v.id]].path + "')");
    }

    std::string name = body[3].text;
    std::string range;
    std::size_t range_line = body[3].line;
    if (body.size() == 5) {
      range = body[4].text;
      range_line = body[4].line;
      if (name.find('[') != std::string::npos) fail(body[4].line, "two ranges for '" + name + "'");
      v.reference = name + " " + range;
    } else {
      v.reference = name;
      const auto open = name.find('[');
      if (open != std::string::npos) {
        range = name.substr(open);
        name = name.substr(0, open);
      }
    }
    if (name.empty() || name.find_first_of("[]") != std::string::npos || !is_printable_id(name)) {
      fail(body[3].line, "bad variable name '" + v.reference + "'");
    }
    if (!range.empty()) check_range(range, range_line, v.width);

    std::string path;
    for (const auto& s : scopes_) path += s + ".";
    path += name;
    v.path = path;
    if (!paths_.insert(path).second) fail(body[3].line, "variable '" + path + "' declared twice");

    var_by_id_[v.id] = file_.vars.size();
    file_.vars.push_back(std::move(v));
  }

  static void check_range(const std::string& range, std::size_t line, int width) {
    if (range.size() < 3 || range.front() != '[' || range.back() != ']') {
      fail(line, "bad range '" + range + "' (expected [msb:lsb] or [index])");
    }
    const std::string inner = range.substr(1, range.size() - 2);
    const auto colon = inner.find(':');
    if (colon == std::string::npos) {
      if (!parse_index(inner)) fail(line, "bad range '" + range + "'");
      if (width != 1) {
        fail(line, "bit-select '" + range + "' on a variable of width " + std::to_string(width));
      }
      return;
    }
    const auto msb = parse_index(inner.substr(0, colon));
    const auto lsb = parse_index(inner.substr(colon + 1));
    if (!msb || !lsb) fail(line, "bad range '" + range + "'");
    const std::int64_t span = (*msb >= *lsb ? *msb - *lsb : *lsb - *msb) + 1;
    if (span != width) {
      fail(line, "range '" + range + "' has " + std::to_string(span) + " bits but width is " + std::to_string(width));
    }
  }

  // ------------------------------------------------------------ simulation
  void simulation() {
    bool any_time = false;
    while (!at_end()) {
      const Token& t = tokens_[pos_++];
      if (t.text[0] == '#') {
        const auto v = parse_u64(t.text.substr(1));
        if (!v) fail(t.line, "bad simulation time '" + t.text + "'");
        if (time_ && *v <= *time_) {
          fail(t.line, "simulation time #" + std::to_string(*v) + " is not after #" + std::to_string(*time_));
        }
        time_ = *v;
        file_.end_time = *v;
        any_time = true;
      } else if (t.text == "$dumpvars") {
        dumpvars(t);
      } else if (t.text == "$dumpoff" || t.text == "$dumpon" || t.text == "$dumpall") {
        if (!dumpvars_done_) fail(t.line, t.text + " before $dumpvars");
        block(t);
      } else if (t.text == "$comment") {
        until_end(t);
      } else if (t.text[0] == '$') {
        fail(t.line, "'" + t.text + "' not allowed in the simulation section");
      } else {
        if (!time_) fail(t.line, "value change '" + t.text + "' before any #time");
        if (!dumpvars_done_) fail(t.line, "value change '" + t.text + "' before $dumpvars");
        const auto change = value_change(t);
        file_.changes.push_back(change);
      }
    }
    if (!any_time) fail(last_line_, "no #time in the simulation section");
    if (!dumpvars_done_) fail(last_line_, "no $dumpvars section");
  }

  void dumpvars(const Token& command) {
    if (dumpvars_done_) fail(command.line, "second $dumpvars");
    if (!time_) fail(command.line, "$dumpvars before #0");
    if (*time_ != 0) fail(command.line, "$dumpvars at #" + std::to_string(*time_) + ", expected #0");
    while (true) {
      if (at_end()) fail(command.line, "$dumpvars is not closed by $end");
      const Token& t = tokens_[pos_++];
      if (t.text == "$end") break;
      if (t.text[0] == '#' || t.text[0] == '$') fail(t.line, "'" + t.text + "' inside $dumpvars");
      const auto change = value_change(t);
      if (!file_.initial.emplace(change.id, change.value).second) {
        fail(t.line, "$dumpvars sets '" + path_of(change.id) + "' twice");
      }
    }
    if (file_.initial.size() != file_.vars.size()) {
      std::string missing;
      for (const auto& v : file_.vars) {
        if (file_.initial.count(v.id) == 0) {
          if (!missing.empty()) missing += ", ";
          missing += v.path;
        }
      }
      fail(tokens_[pos_ - 1].line, "$dumpvars does not initialise: " + missing);
    }
    dumpvars_done_ = true;
  }

  void block(const Token& command) {
    while (true) {
      if (at_end()) fail(command.line, command.text + " is not closed by $end");
      const Token& t = tokens_[pos_++];
      if (t.text == "$end") return;
      if (t.text[0] == '#' || t.text[0] == '$') fail(t.line, "'" + t.text + "' inside " + command.text);
      file_.changes.push_back(value_change(t));
    }
  }

  std::string path_of(const std::string& id) const {
    const auto it = var_by_id_.find(id);
    return it == var_by_id_.end() ? id : file_.vars[it->second].path;
  }

  const VcdVar& lookup(const std::string& id, std::size_t line) const {
    const auto it = var_by_id_.find(id);
    if (it == var_by_id_.end()) fail(line, "unknown identifier code '" + id + "'");
    return file_.vars[it->second];
  }

  VcdChange value_change(const Token& t) {
    VcdChange c;
    c.time = time_.value_or(0);
    const char kind = t.text[0];
    switch (kind) {
    case '0':
    case '1':
    case 'x':
    case 'X':
    case 'z':
    case 'Z': {
      c.id = t.text.substr(1);
      if (c.id.empty()) fail(t.line, "scalar value change '" + t.text + "' has no identifier code");
      const VcdVar& v = lookup(c.id, t.line);
      if (v.type == "real") fail(t.line, "scalar value change for real variable '" + v.path + "'");
      if (v.width != 1) {
        fail(t.line, "scalar value change for '" + v.path + "' of width " + std::to_string(v.width) + " (use b<bits>)");
      }
      c.value = lower(std::string(1, kind));
      return c;
    }
    case 'b':
    case 'B': {
      const std::string bits = lower(t.text.substr(1));
      if (bits.empty()) fail(t.line, "vector value change '" + t.text + "' has no bits");
      if (bits.find_first_not_of("01xz") != std::string::npos) {
        fail(t.line, "bad bits in vector value change '" + t.text + "'");
      }
      const Token& idt = next("identifier code after '" + t.text + "'");
      if (idt.line != t.line) fail(t.line, "vector value change '" + t.text + "' has no identifier code");
      const VcdVar& v = lookup(idt.text, idt.line);
      if (v.type == "real") fail(t.line, "vector value change for real variable '" + v.path + "'");
      if (v.width == 1) {
        fail(t.line, "vector value change for 1-bit variable '" + v.path + "' (use 0id/1id/xid/zid)");
      }
      if (static_cast<int>(bits.size()) != v.width) {
        fail(t.line, "vector value change for '" + v.path + "' has " + std::to_string(bits.size()) +
                         " bits, declared width is " + std::to_string(v.width));
      }
      c.id = idt.text;
      c.value = bits;
      return c;
    }
    case 'r':
    case 'R': {
      const std::string number = t.text.substr(1);
      if (!is_real_number(number)) fail(t.line, "bad real number in '" + t.text + "'");
      const Token& idt = next("identifier code after '" + t.text + "'");
      if (idt.line != t.line) fail(t.line, "real value change '" + t.text + "' has no identifier code");
      const VcdVar& v = lookup(idt.text, idt.line);
      if (v.type != "real") {
        fail(t.line, "real value change for non-real variable '" + v.path + "' (" + v.type + ")");
      }
      c.id = idt.text;
      c.value = "r" + number;
      return c;
    }
    default: fail(t.line, "invalid value change '" + t.text + "'");
    }
  }
};

} // namespace

VcdFile parse_vcd(const std::string& text) {
  std::size_t last_line = 1;
  auto tokens = tokenize(text, last_line);
  return Parser(std::move(tokens), last_line).run();
}

VcdFile read_vcd_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open VCD file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read VCD file '" + path + "'");
  try {
    return parse_vcd(ss.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::vector<std::string> var_paths(const VcdFile& file) {
  std::vector<std::string> v;
  for (const auto& var : file.vars) v.push_back(var.path);
  std::sort(v.begin(), v.end());
  return v;
}

const VcdVar* find_var(const VcdFile& file, const std::string& path) {
  for (const auto& v : file.vars) {
    if (v.path == path) return &v;
  }
  return nullptr;
}

std::string value_at(const VcdFile& file, const std::string& path, std::uint64_t t) {
  const VcdVar* v = find_var(file, path);
  if (v == nullptr) throw std::runtime_error("value_at: unknown variable '" + path + "'");
  const auto init = file.initial.find(v->id);
  if (init == file.initial.end()) throw std::runtime_error("value_at: '" + path + "' has no $dumpvars value");
  const std::string* value = &init->second;
  for (const auto& c : file.changes) {
    if (c.time > t) break;
    if (c.id == v->id) value = &c.value;
  }
  return *value;
}

std::uint64_t timescale_fs(const std::string& timescale) {
  // clang-format off
    static const std::array<std::pair<const char*, std::uint64_t>, 6> units = {{{"fs", 1ULL},
                                                                                {"ps", 1000ULL},
                                                                                {"ns", 1000000ULL},
                                                                                {"us", 1000000000ULL},
                                                                                {"ms", 1000000000000ULL},
                                                                                {"s", 1000000000000000ULL}}};
  // clang-format on
  for (const char* number : {"1", "10", "100"}) {
    for (const auto& [unit, fs] : units) {
      if (timescale == std::string(number) + unit) return std::stoull(number) * fs;
    }
  }
  throw std::runtime_error("timescale_fs: bad timescale '" + timescale + "'");
}

} // namespace hwsim::testing
