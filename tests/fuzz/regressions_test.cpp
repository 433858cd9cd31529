// The fuzz targets' inputs replayed in the suite: every kept regression
// (tests/fuzz/regressions: what fuzzing the readers found, and what the
// harness has found since), every seed and every shipped scene and
// microprogram goes through its target as libFuzzer runs it, so a finding
// that comes back fails here without a fuzzing run.
#include "tests/fuzz/targets.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using hwsim::testing::slurp;

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> v;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

const fs::path kFuzz = HWSIM_FUZZ_DIR;

template <class Target> std::size_t replay(const char* name, Target target, const std::vector<fs::path>& extra = {}) {
  hwsim::fuzz::set_seeds_dir((kFuzz / "seeds").string());
  std::vector<fs::path> inputs = files_in(kFuzz / "regressions" / name);
  for (const auto& p : files_in(kFuzz / "seeds" / name)) inputs.push_back(p);
  inputs.insert(inputs.end(), extra.begin(), extra.end());
  for (const auto& p : inputs) {
    CAPTURE(p.string());
    CHECK_NOTHROW(target(slurp(p)));
  }
  return inputs.size();
}

} // namespace

TEST_CASE("every kept fuzz input of the scene reader, and every shipped scene, passes its target") {
  const auto shipped = files_in(fs::path(HWSIM_SOURCE_DIR) / "scenes");
  std::vector<fs::path> scenes;
  for (const auto& p : shipped)
    if (p.extension() == ".toml") scenes.push_back(p);
  CHECK(replay("scene", hwsim::fuzz::scene, scenes) >= 15);
}

TEST_CASE("every kept fuzz input of the OBJ reader passes its target") { CHECK(replay("obj", hwsim::fuzz::obj) >= 15); }

TEST_CASE("every kept fuzz input of the assembler, and every shipped microprogram, passes its target") {
  for (const auto& p : files_in(fs::path(HWSIM_SOURCE_DIR) / "microcode"))
    if (p.extension() == ".uc") {
      CAPTURE(p.string());
      CHECK_NOTHROW(hwsim::fuzz::microprogram(p.stem().string() + "\n" + slurp(p)));
    }
  CHECK(replay("microprogram", hwsim::fuzz::microprogram) >= 3);
}

TEST_CASE("every kept fuzz input of the --in and --param parsers passes its target") {
  CHECK(replay("values", hwsim::fuzz::values) >= 9);
}

TEST_CASE("every kept fuzz input of the step session passes its target") {
  CHECK(replay("step", hwsim::fuzz::step_session) >= 6);
}
