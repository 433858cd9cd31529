// Scenes for `hwsim render`: TOML files (format in scenes/FORMAT.md), either
// read from disk or shipped inside the binary by name.
#pragma once

#include "host/render/render_types.hpp"

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hwsim::render {

/// A scene that cannot be read; what() is one line,
/// "FILE:LINE: problem" (or "FILE: problem" when no line applies).
class SceneError : public std::runtime_error {
public:
  SceneError(std::string file, int line, std::string problem);
  std::string file;    ///< the scene file (or OBJ file) at fault
  int line;            ///< 1-based; 0 when the problem has no line
  std::string problem; ///< the message without the location
};

/// A path (contains '/' or ends in ".toml") is read from disk; anything else
/// names a shipped scene. Throws SceneError; an unknown name lists the
/// shipped ones.
Scene load_scene(const std::string& name_or_path);

/// Parses scene text; `file` names it in errors and OBJ paths are relative to
/// its directory.
Scene parse_scene(std::string_view text, const std::string& file);

/// The names of the scenes built into the binary, sorted.
std::vector<std::string> shipped_scenes();

namespace detail {
struct EmbeddedScene {
  const char* name; ///< file stem, e.g. "thesis-triangle"
  const char* text; ///< the TOML source
};
/// Generated from scenes/*.toml by scripts/embed.cmake.
std::span<const EmbeddedScene> embedded_scenes();
} // namespace detail

} // namespace hwsim::render
