// The scan: where a key is read (a line's start, a table header, after `{`
// or `,` in an inline table) its dots count levels; where a value is read,
// `[` and `{` open levels. Strings and comments are skipped whole. Text that
// is not TOML is left for the parser to reject.
#include "host/render/toml_limits.hpp"

#include <fmt/format.h>

#include <vector>

namespace hwsim::render {

namespace {

// Skips the string opening at t[i] (a quote), counting its newlines;
// returns the index after it (a basic or literal string ends at its line's
// end if unterminated: the parser rejects it there).
std::size_t skip_string(std::string_view t, std::size_t i, int& line) {
  const char q = t[i];
  const bool basic = q == '"';
  const std::string_view triple = basic ? R"(""")" : R"(''')";
  if (t.substr(i, 3) == triple) {
    for (std::size_t j = i + 3; j < t.size(); ++j) {
      if (t[j] == '\n') ++line;
      else if (basic && t[j] == '\\') {
        if (j + 1 < t.size() && t[j + 1] == '\n') ++line;
        ++j;
      } else if (t[j] == q && t.substr(j, 3) == triple) {
        j += 3;
        for (int extra = 0; extra < 2 && j < t.size() && t[j] == q; ++extra) ++j; // """"" ends with quotes
        return j;
      }
    }
    return t.size();
  }
  for (std::size_t j = i + 1; j < t.size(); ++j) {
    if (t[j] == '\n') return j;
    if (basic && t[j] == '\\') ++j;
    else if (t[j] == q) return j + 1;
  }
  return t.size();
}

} // namespace

std::optional<TomlLimit> toml_too_deep(std::string_view t) {
  int line = 1;
  std::vector<char> open; // '[' and '{' of the values being read
  bool key = true;        // reading a key (or a table header's)
  bool header = false;    // in a [table] or [[table]] header
  int parts = 1;          // the key's levels so far
  const auto too_deep = [&](const char* what) {
    return TomlLimit{line, fmt::format("{} deeper than {} levels, the limit (a scene needs 2)", what, kTomlMaxDepth)};
  };
  for (std::size_t i = 0; i < t.size();) {
    const char c = t[i];
    if (c == '\n') {
      ++line;
      ++i;
      if (open.empty()) key = true, header = false, parts = 1;
      continue;
    }
    if (c == '#') {
      while (i < t.size() && t[i] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      i = skip_string(t, i, line);
      continue;
    }
    ++i;
    if (key) {
      if (c == '.') {
        if (++parts > kTomlMaxDepth) return too_deep("a key nests");
      } else if (c == '=' && !header) {
        key = false;
      } else if (c == '[' && open.empty()) {
        header = true;
      } else if (c == ']' && header) {
        key = false; // the rest of the line holds nothing more to count
      } else if (c == '}' && !open.empty() && open.back() == '{') {
        open.pop_back(); // an empty inline table
        key = false;
      }
      continue;
    }
    if (c == '[' || c == '{') {
      open.push_back(c);
      if (open.size() > static_cast<std::size_t>(kTomlMaxDepth)) return too_deep("arrays and inline tables nest");
      if (c == '{') key = true, parts = 1;
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    } else if (c == ',' && !open.empty() && open.back() == '{') {
      key = true, parts = 1;
    }
  }
  return std::nullopt;
}

} // namespace hwsim::render
