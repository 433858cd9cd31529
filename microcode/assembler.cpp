// Two-pass assembler: labels first, then every token checked against the
// schematic's controls and status signals; all mistakes are collected.
#include "microcode/assembler.hpp"
#include "hwsim/core/embedded.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <span>
#include <sstream>
#include <stdexcept>

namespace hwsim::microcode {

namespace {

int bits_for(std::size_t values) {
  int w = 0;
  while ((std::size_t{1} << w) < values) ++w;
  return w;
}

std::vector<std::string> split_ws(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
    if (j > i) out.emplace_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool valid_label(const std::string& l) {
  if (l.empty()) return false;
  for (char c : l)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return !std::isdigit(static_cast<unsigned char>(l[0]));
}

// A token as a message quotes it: a line of a megabyte makes a line of a
// message, not a megabyte (host/cli's clip() does the same above this layer).
std::string clip(std::string_view t) {
  constexpr std::size_t max = 64;
  std::size_t chars = 0, end = 0;
  for (; end < t.size(); ++end)
    if ((static_cast<unsigned char>(t[end]) & 0xC0) != 0x80 && chars++ == max) break;
  return end == t.size() ? std::string(t) : std::string(t.substr(0, end)) + "…";
}

// A control or status name a declaration may give: letters, digits, '_' and
// '.', not starting with a digit or '.', and not a word of the syntax.
bool valid_name(const std::string& n) {
  if (n.empty() || n == "done" || n == "goto" || n == "if") return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  return !std::isdigit(static_cast<unsigned char>(n[0])) && n[0] != '.';
}

bool parse_number(const std::string& t, std::uint64_t& v) {
  try {
    std::size_t used = 0;
    v = std::stoull(t, &used, 0);
    return used == t.size() && !t.empty() && t[0] != '-';
  } catch (...) {
    return false;
  }
}

} // namespace

int Program::target_bits() const { return std::max(1, bits_for(code.size())); }
int Program::select_bits() const { return std::max(1, bits_for(2 + 2 * status.size())); }
int Program::word_bits() const {
  int w = 0;
  for (auto& f : fields) w += f.width;
  return w + select_bits() + target_bits() + 1;
}

std::uint64_t Program::encode(std::size_t pc) const {
  const Microinstruction& mi = code.at(pc);
  std::uint64_t w = 0;
  int pos = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    w |= mi.values[i] << pos;
    pos += fields[i].width;
  }
  std::uint64_t sel = 0;
  switch (mi.branch) {
  case Branch::next: sel = 0; break;
  case Branch::always: sel = 1; break;
  case Branch::if_set: sel = 2 + 2 * static_cast<std::uint64_t>(mi.status); break;
  case Branch::if_clear: sel = 3 + 2 * static_cast<std::uint64_t>(mi.status); break;
  }
  w |= sel << pos;
  pos += select_bits();
  w |= static_cast<std::uint64_t>(mi.target < 0 ? 0 : mi.target) << pos;
  pos += target_bits();
  w |= static_cast<std::uint64_t>(mi.done) << pos;
  return w;
}

std::string Program::listing() const {
  std::string out =
      fmt::format("microprogram {} — {} instructions, {}-bit control word\n", file, code.size(), word_bits());
  const int hex_digits = (word_bits() + 3) / 4;
  for (std::size_t pc = 0; pc < code.size(); ++pc) {
    const auto& mi = code[pc];
    out += fmt::format("  {:>3}  {:0{}x}  {}\n", pc, encode(pc), hex_digits,
                       (mi.label.empty() ? "" : mi.label + ": ") + mi.text);
  }
  return out;
}

namespace {

/// The control word a device wires, which a program for it must use.
struct ControlWord {
  std::vector<ControlField> fields;
  std::vector<StatusInput> status;
};

// Against the control word `text` declares, or, given `device`, against that
// one (the text's declarations, if any, checked to be the same).
Program assemble_text(std::string_view text, std::string file, const ControlWord* device) {
  Program prog;
  prog.file = std::move(file);
  std::vector<std::string> errors;
  std::size_t more = 0; // mistakes past max_messages, counted
  auto error = [&](int line, std::string msg) {
    if (errors.size() == max_messages) ++more;
    else errors.push_back(fmt::format("{}:{}: {}", prog.file, line, msg));
  };
  const auto fail = [&] {
    std::string msg;
    for (auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
    if (more > 0) {
      msg += fmt::format("\n{}: … and {} more", prog.file, more);
      errors.push_back(fmt::format("{}: … and {} more", prog.file, more));
    }
    throw AssemblyError(msg, errors);
  };
  if (text.size() > max_text_bytes) {
    error(1, fmt::format("the microprogram is larger than {} KiB, the limit", max_text_bytes >> 10));
    fail();
  }

  struct Line {
    int number;
    std::string label;
    std::vector<std::string> tokens;
    std::string text;
  };
  std::vector<Line> lines;

  // The control word the text declares, and the line of each declaration.
  ControlWord declared;
  std::vector<int> field_lines, status_lines;
  int last_declaration = 0;
  bool bad_declaration = false;
  const auto declare = [&](int line, std::string_view s) {
    last_declaration = line;
    const auto fail_here = [&](std::string msg) {
      error(line, std::move(msg));
      bad_declaration = true;
    };
    // The meaning is quoted; a comment may follow it.
    const auto q1 = s.find('"');
    const auto q2 = q1 == std::string_view::npos ? q1 : s.find('"', q1 + 1);
    std::string_view head = s.substr(0, std::min(q1, s.find_first_of("#;")));
    std::string_view tail = q2 == std::string_view::npos ? std::string_view{} : s.substr(q2 + 1);
    tail = tail.substr(0, tail.find_first_of("#;"));
    const auto words = split_ws(head);
    const bool field = words[0] == ".field";
    if (!field && words[0] != ".status") {
      fail_here(fmt::format("unknown declaration '{}' (declarations: .field, .status)", clip(words[0])));
      return;
    }
    if (q2 == std::string_view::npos || !split_ws(tail).empty() || words.size() != (field ? 3u : 2u)) {
      fail_here(field ? "expected '.field NAME WIDTH \"MEANING\"'" : "expected '.status NAME \"MEANING\"'");
      return;
    }
    const std::string& name = words[1];
    const std::string meaning(s.substr(q1 + 1, q2 - q1 - 1));
    if (!valid_name(name)) {
      fail_here(fmt::format("'{}' is not a valid {} name", clip(name), field ? "field" : "status"));
      return;
    }
    if (field) {
      std::uint64_t width = 0;
      if (!parse_number(words[2], width) || width < 1 || width > 64) {
        fail_here(fmt::format("field '{}': width '{}' is not a whole number from 1 to 64", name, clip(words[2])));
        return;
      }
      for (std::size_t k = 0; k < declared.fields.size(); ++k)
        if (declared.fields[k].name == name) {
          fail_here(fmt::format("field '{}' declared twice (first at line {})", name, field_lines[k]));
          return;
        }
      declared.fields.push_back({name, static_cast<int>(width), meaning});
      field_lines.push_back(line);
    } else {
      for (std::size_t k = 0; k < declared.status.size(); ++k)
        if (declared.status[k].name == name) {
          fail_here(fmt::format("status '{}' declared twice (first at line {})", name, status_lines[k]));
          return;
        }
      declared.status.push_back({name, meaning});
      status_lines.push_back(line);
    }
  };

  // Pass 1: take declarations, strip comments, take labels.
  std::istringstream in{std::string(text)};
  std::string raw;
  int number = 0;
  while (std::getline(in, raw)) {
    ++number;
    if (const auto first = raw.find_first_not_of(" \t\r"); first != std::string::npos && raw[first] == '.') {
      declare(number, std::string_view(raw).substr(first));
      continue;
    }
    std::string s = raw;
    const auto c = s.find_first_of("#;");
    if (c != std::string::npos) s.resize(c);
    auto toks = split_ws(s);
    if (toks.empty()) continue;
    Line l{number, {}, {}, {}};
    if (toks[0].back() == ':') {
      l.label = toks[0].substr(0, toks[0].size() - 1);
      toks.erase(toks.begin());
      if (!valid_label(l.label)) error(number, fmt::format("'{}' is not a valid label", clip(l.label)));
      else if (prog.labels.count(l.label)) error(number, fmt::format("label '{}' defined twice", clip(l.label)));
      else prog.labels[l.label] = static_cast<int>(lines.size());
      if (toks.empty()) {
        error(number, fmt::format("label '{}' has no instruction on its line", clip(l.label)));
        continue;
      }
    }
    for (auto& t : toks) l.text += (l.text.empty() ? "" : " ") + t;
    l.tokens = std::move(toks);
    lines.push_back(std::move(l));
    if (lines.size() > max_instructions) {
      error(number, fmt::format("more than {} instructions, the limit of the control PROM", max_instructions));
      fail();
    }
  }
  if (lines.empty()) error(number == 0 ? 1 : number, "the microprogram has no instructions");

  // The first difference between the declared list of `what` and the device's.
  const auto match = [&](const char* what, const char* plural, const auto& mine, const std::vector<int>& at,
                         const auto& wired) {
    std::string names;
    for (auto& w : wired) names += (names.empty() ? "" : ", ") + w.name;
    if (names.empty()) names = "none";
    for (std::size_t i = 0; i < std::max(mine.size(), wired.size()); ++i) {
      if (i == mine.size()) {
        error(last_declaration,
              fmt::format("the device's {} '{}' is not declared (its {}: {})", what, wired[i].name, plural, names));
        return;
      }
      const std::string& name = mine[i].name;
      if (i == wired.size())
        error(at[i],
              fmt::format("{} '{}' is not in the device's control word (its {}: {})", what, clip(name), plural, names));
      else if (name != wired[i].name)
        error(at[i], fmt::format("{} '{}' is not the device's {} {}, '{}' (its {}: {})", what, clip(name), what, i + 1,
                                 wired[i].name, plural, names));
      else if constexpr (requires { mine[i].width; }) {
        if (mine[i].width == wired[i].width) continue;
        error(at[i],
              fmt::format("{} '{}' is {} bits wide in the device, not {}", what, name, wired[i].width, mine[i].width));
      } else {
        continue;
      }
      return;
    }
  };
  if (!device) {
    prog.fields = std::move(declared.fields);
    prog.status = std::move(declared.status);
  } else {
    if (last_declaration > 0 && !bad_declaration) {
      match("field", "fields", declared.fields, field_lines, device->fields);
      match("status", "status signals", declared.status, status_lines, device->status);
    }
    prog.fields = device->fields;
    prog.status = device->status;
  }

  std::string control_names;
  for (auto& f : prog.fields) control_names += (control_names.empty() ? "" : ", ") + f.name;
  if (control_names.empty()) control_names = "none";
  std::string status_names;
  for (auto& s : prog.status) status_names += (status_names.empty() ? "" : ", ") + s.name;
  if (status_names.empty()) status_names = "none";

  // Pass 2: every token.
  for (const Line& l : lines) {
    Microinstruction mi;
    mi.values.assign(prog.fields.size(), 0);
    mi.line = l.number;
    mi.text = l.text;
    mi.label = l.label;
    std::vector<bool> given(prog.fields.size(), false);
    const auto& t = l.tokens;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string& tok = t[i];
      if (tok == "done") {
        if (mi.done) error(l.number, "'done' given twice");
        mi.done = true;
        continue;
      }
      if (tok == "goto" || tok == "if") {
        if (mi.branch != Branch::next) {
          error(l.number, "more than one branch in one instruction");
          break;
        }
        std::string target;
        if (tok == "if") {
          if (i + 3 >= t.size()) {
            error(l.number, "expected 'if [!]STATUS goto LABEL'");
            break;
          }
          std::string cond = t[i + 1];
          const bool negate = !cond.empty() && cond[0] == '!';
          if (negate) cond.erase(0, 1);
          int idx = -1;
          for (std::size_t k = 0; k < prog.status.size(); ++k)
            if (prog.status[k].name == cond) idx = static_cast<int>(k);
          if (idx < 0)
            error(l.number, fmt::format("unknown status '{}' (status signals: {})", clip(cond), status_names));
          if (t[i + 2] != "goto") error(l.number, fmt::format("expected 'goto' after 'if {}'", clip(t[i + 1])));
          mi.branch = negate ? Branch::if_clear : Branch::if_set;
          mi.status = idx;
          target = t[i + 3];
          i += 3;
        } else {
          if (i + 1 >= t.size()) {
            error(l.number, "expected a label after 'goto'");
            break;
          }
          mi.branch = Branch::always;
          target = t[i + 1];
          i += 1;
        }
        auto it = prog.labels.find(target);
        if (it == prog.labels.end()) error(l.number, fmt::format("unknown label '{}'", clip(target)));
        else mi.target = it->second;
        continue;
      }
      // CONTROL or CONTROL=VALUE
      const auto eq = tok.find('=');
      const std::string name = tok.substr(0, eq);
      int idx = -1;
      for (std::size_t k = 0; k < prog.fields.size(); ++k)
        if (prog.fields[k].name == name) idx = static_cast<int>(k);
      if (idx < 0) {
        error(l.number, fmt::format("unknown control '{}' (controls: {})", clip(name), control_names));
        continue;
      }
      const ControlField& f = prog.fields[idx];
      std::uint64_t v = 1;
      if (eq != std::string::npos) {
        if (!parse_number(tok.substr(eq + 1), v)) {
          error(l.number, fmt::format("'{}' is not a number for control '{}'", clip(tok.substr(eq + 1)), name));
          continue;
        }
      } else if (f.width != 1) {
        error(l.number, fmt::format("control '{}' is {} bits wide: give it a value ({}=N)", name, f.width, name));
        continue;
      }
      if (f.width < 64 && v >> f.width) {
        error(l.number, fmt::format("value {} does not fit {}-bit control '{}'", v, f.width, name));
        continue;
      }
      if (given[idx]) error(l.number, fmt::format("control '{}' given twice", name));
      given[idx] = true;
      mi.values[idx] = v;
    }
    if (mi.done && mi.branch != Branch::next) error(l.number, "'done' and a branch in one instruction");
    prog.code.push_back(std::move(mi));
  }

  if (!prog.code.empty()) {
    bool any_done = false;
    for (auto& mi : prog.code) any_done |= mi.done;
    if (!any_done) error(prog.code.back().line, "the microprogram has no 'done' instruction");
    const auto& last = prog.code.back();
    if (!last.done && last.branch != Branch::always)
      error(last.line, "the last instruction neither ends ('done') nor jumps ('goto'): control would fall off the end");
  }
  if (prog.word_bits() > 64 && errors.empty())
    error(1, fmt::format("the control word needs {} bits; at most 64 fit", prog.word_bits()));

  if (!errors.empty()) fail();
  return prog;
}

} // namespace

Program assemble(std::string_view text, std::string file) { return assemble_text(text, std::move(file), nullptr); }

Program assemble(std::string_view text, std::string file, std::vector<ControlField> fields,
                 std::vector<StatusInput> status) {
  const ControlWord device{std::move(fields), std::move(status)};
  return assemble_text(text, std::move(file), &device);
}

namespace detail {
std::span<const EmbeddedFile> embedded_programs(); // microcode/*.uc, by stem (scripts/embed.cmake)
} // namespace detail

std::string_view builtin(std::string_view name) {
  for (const auto& p : detail::embedded_programs())
    if (name == p.path) return p.text;
  throw std::out_of_range("no built-in microprogram '" + std::string(name) + "'");
}

std::vector<std::string> builtin_names() {
  std::vector<std::string> v;
  for (const auto& p : detail::embedded_programs()) v.emplace_back(p.path);
  return v;
}

} // namespace hwsim::microcode
