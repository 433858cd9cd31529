// Bounds on a scene's TOML checked before toml++ sees it: its parser
// recurses once per level of a dotted key, a table header or a nested
// array or inline table, so 31,000 levels on one line overflow the stack. A
// scan of the text (strings and comments skipped) finds the deepest of each.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace hwsim::render {

/// The deepest a key (`a.b.c`, `[a.b.c]`) or a nesting of arrays and inline
/// tables may go; the scene format needs 2.
inline constexpr int kTomlMaxDepth = 32;

struct TomlLimit {
  int line = 0;        ///< 1-based
  std::string problem; ///< names the limit
};

/// The first place `text` nests deeper than kTomlMaxDepth, if any.
std::optional<TomlLimit> toml_too_deep(std::string_view text);

} // namespace hwsim::render
