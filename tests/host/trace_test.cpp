// The GTKWave save file beside every VCD: zoomed to the whole dump, markers
// at start and done, the reals in place of the words with --vcd-real, and
// the time window in units. Times are Fig. 3.3's: the clock rises at
// 5 ns + 10 ns·(k − 1); start is raised at 0, done rises with clock 4
// (35 ns), and `run` dumps one clock more (to 45 ns).
#include "host/cli/trace.hpp"
#include "tests/support/gtkwave.hpp"
#include "tests/support/hwsim_process.hpp"
#include "tests/support/vcd_reader.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

using hwsim::testing::slurp;

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("trace_test", test); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) v.push_back(l);
  return v;
}

int run(const std::string& args) {
  const std::string cmd = "'" + std::string(HWSIM_BINARY) + "' run " + args + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(rc));
  return WEXITSTATUS(rc);
}

bool has(const std::vector<std::string>& l, const std::string& s) {
  return std::find(l.begin(), l.end(), s) != l.end();
}

} // namespace

TEST_CASE("the .gtkw zoom is GTKWave's Zoom Best Fit: a window W pixels wide holds W · 2^−zoom / 200 time units") {
  // At zoom z GTKWave shows width · 2^−z / 200 time units: each step of −1
  // doubles what the window holds.
  CHECK(hwsim::gtkw_zoom(799, 800) == doctest::Approx(-std::log2(200.0)));
  CHECK(hwsim::gtkw_zoom(1599, 800) - hwsim::gtkw_zoom(799, 800) == doctest::Approx(-1.0));
  const double z = hwsim::gtkw_zoom(45000);
  CHECK(800 * std::exp2(-z) / 200 == doctest::Approx(45001.0));
}

TEST_CASE("a run's .gtkw opens zoomed to the whole dump, the primary marker and marker B at done, A at start") {
  const fs::path dir = out_dir("zoom");
  REQUIRE(run("fig3_3 --in x=0.3 --vcd '" + (dir / "f.vcd").string() + "'") == 0);
  const auto l = lines_of(slurp(dir / "f.gtkw"));
  // The dump runs 0–45000 ps: zoom −log2(45001 · 200 / 800) = −13.457669.
  std::string zoom = "*-13.457669 35000 0 35000";
  for (int i = 2; i < 26; ++i) zoom += " -1";
  CHECK(has(l, "[timestart] 0"));
  CHECK(has(l, zoom));
  CHECK(has(l, "[markername] Astart"));
  CHECK(has(l, "[markername] Bdone"));

  // GTKWave, headless: the window starts at 0 and holds the whole dump with
  // under a tenth to spare; the primary marker is at done.
  const auto view = hwsim::testing::probe_with_gtkwave((dir / "f.vcd").string(), (dir / "f.gtkw").string());
  if (!hwsim::testing::gtkwave_ran(view)) return;
  CHECK(view.max_time == 45000);
  CHECK(view.window_start == 0);
  CHECK(view.window_end >= 45000);
  CHECK(view.window_end <= 49500);
  CHECK(view.marker == 35000);
}

TEST_CASE("a dump's time window, in ps, ns or us, is where the .gtkw opens; markers outside it are left out") {
  const fs::path dir = out_dir("window");
  const std::string a = (dir / "a.vcd").string(), b = (dir / "b.vcd").string(), c = (dir / "c.vcd").string();
  REQUIRE(run("fig3_3 --in x=0.3 --vcd '" + a + "' --vcd-time 10ns:30ns") == 0);
  REQUIRE(run("fig3_3 --in x=0.3 --vcd '" + b + "' --vcd-time 10000:30000") == 0);
  REQUIRE(run("fig3_3 --in x=0.3 --vcd '" + c + "' --vcd-time 0.01us:30000ps") == 0);
  CHECK(slurp(a) == slurp(b));
  CHECK(slurp(a) == slurp(c));
  const auto l = lines_of(slurp(dir / "a.gtkw"));
  // 20000 ps from 10000: −log2(20001 · 200 / 800); neither start (0) nor done (35000) inside.
  std::string zoom = fmt::format("*{:.6f} -1", -std::log2(20001.0 * 200 / 800));
  for (int i = 0; i < 26; ++i) zoom += " -1";
  CHECK(has(l, "[timestart] 10000"));
  CHECK(has(l, zoom));
  CHECK(std::none_of(l.begin(), l.end(), [](const std::string& s) { return s.rfind("[markername]", 0) == 0; }));
}

TEST_CASE("with --vcd-real the .gtkw shows each fixed-point word's real in place of its bits; the VCD keeps both") {
  const fs::path dir = out_dir("reals");
  const std::string vcd = (dir / "r.vcd").string(), plain = (dir / "p.vcd").string();
  REQUIRE(run("fig3_3 --in x=0.3 --vcd '" + vcd + "' --vcd-real") == 0);
  REQUIRE(run("fig3_3 --in x=0.3 --vcd '" + plain + "'") == 0);
  const auto l = lines_of(slurp(dir / "r.gtkw"));
  CHECK(has(l, "fig3_3.PSm.q_real"));
  CHECK_FALSE(has(l, "fig3_3.PSm.q[24:0]"));
  CHECK(std::none_of(l.begin(), l.end(), [](const std::string& s) { return s.rfind("[fpshift_count]", 0) == 0; }));
  // Integer words (CT2, the micro-PC) keep their bits.
  CHECK(has(l, "fig3_3.CT2.q[1:0]"));
  // Without --vcd-real: the words, as decimals with their binary point.
  const auto p = lines_of(slurp(dir / "p.gtkw"));
  CHECK(has(p, "fig3_3.PSm.q[24:0]"));
  CHECK_FALSE(has(p, "fig3_3.PSm.q_real"));
  const auto f = hwsim::testing::read_vcd_file(vcd);
  CHECK(hwsim::testing::find_var(f, "fig3_3.PSm.q") != nullptr);
  CHECK(hwsim::testing::find_var(f, "fig3_3.PSm.q_real") != nullptr);

  const auto view = hwsim::testing::probe_with_gtkwave(vcd, (dir / "r.gtkw").string(), {40000});
  if (!view.ran) return;
  CHECK(std::find(view.shown.begin(), view.shown.end(), "fig3_3.PSm.q_real") != view.shown.end());
  CHECK(std::find(view.shown.begin(), view.shown.end(), "fig3_3.PSm.q[24:0]") == view.shown.end());
}
