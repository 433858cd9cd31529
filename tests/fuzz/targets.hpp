// The fuzz targets' bodies: one input through a reader of hostile text —
// a scene, an OBJ mesh, a microprogram, `--in`/`--param` values — with the
// errors it may report accepted and everything else (a crash, a sanitizer
// report, an exception it does not document, a broken invariant of what it
// returns) a finding. libFuzzer's entry point (fuzz_entry.cpp, built once a target) calls these, and
// the doctest suite replays the kept regression inputs through the same.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace hwsim::fuzz {

/// What a target found wrong with a reader's result: not an input error.
class Broken : public std::logic_error {
public:
  using std::logic_error::logic_error;
};

/// A scene's TOML (OBJ names resolve in `seeds_dir`/obj, where the seeds'
/// meshes are).
void scene(std::string_view text);
/// An OBJ mesh's text.
void obj(std::string_view text);
/// "ID\n" then a microprogram for schematic ID's controls and status (a
/// first line that names no microcoded schematic: fig3_3's).
void microprogram(std::string_view text);
/// Lines "in NAME=VALUE", "param NAME=VALUE", "id SCHEMATIC": the values
/// parsed as the options are, then loaded into the schematic.
void values(std::string_view text);

/// A `step` session's commands, a line each, on Fig. 3.5 (microcoded, a
/// micro-loop, labels). Lines that would write files (`vcd`) or ask for more
/// than a few thousand clocks are left out: the target is the parser and
/// the session's state, not a long simulation.
void step_session(std::string_view text);

/// Where the seeds are (tests/fuzz/seeds): the OBJ files scenes may name.
void set_seeds_dir(std::string dir);

} // namespace hwsim::fuzz
