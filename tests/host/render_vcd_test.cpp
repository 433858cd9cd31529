// The render's VCD has a host scope that says which pixel of the image each
// clock shades: at every clock the frame buffer takes a pixel (BVIK.GE2's
// strobe), host.y and host.x name it and host.pixel is y·width + x. Every
// pixel of the traced window is taken at some such clock with the colour
// (BVIK.Q8's R, G, B) the image has there. (Outside the window a traced
// span may lie behind another triangle, so its pixels need not be the
// image's.)
#include "host/image/image.hpp"
#include "tests/support/vcd_reader.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <sys/wait.h>
#include <utility>

namespace fs = std::filesystem;

TEST_CASE("the render's VCD host scope names the image pixel the frame buffer takes at each clock") {
  const fs::path dir = fs::path(HWSIM_TEST_OUT) / "render_vcd_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int width = 96, height = 64;
  const std::string cmd = "cd '" + dir.string() + "' && '" + HWSIM_BINARY +
                          "' render spheres --width 96 --height 64 --threads 1 --out a.png --report r.json --vcd w.vcd "
                          "--vcd-signals 'BVIK.*' >/dev/null 2>err.txt";
  const int rc = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(rc));
  REQUIRE(WEXITSTATUS(rc) == 0);
  const hwsim::render::Image img = hwsim::render::read_image(dir / "a.png");
  REQUIRE(img.width == width);
  REQUIRE(img.height == height);

  // The globs chose BVIK's signals; the host scope comes with them.
  const auto f = hwsim::testing::read_vcd_file((dir / "w.vcd").string());
  for (const char* v : {"host.y", "host.x0", "host.i0", "host.x", "host.i", "host.pixel"})
    CHECK_MESSAGE(hwsim::testing::find_var(f, v) != nullptr, v);
  const auto word = [&](const std::string& path, std::uint64_t t) {
    return std::stoull(hwsim::testing::value_at(f, path, t), nullptr, 2);
  };
  // Every rising edge (5 ns + 10 ns·k) with the strobe up just before it.
  std::uint64_t last = 0;
  for (const auto& c : f.changes) last = std::max(last, c.time);
  std::map<std::pair<int, int>, std::set<std::array<std::uint64_t, 3>>> taken; // (y, x) → colours
  std::size_t strobes = 0;
  for (std::uint64_t t = 5000; t <= last; t += 10000) {
    if (word("fig4_10.BVIK.GE2.y", t - 1) != 1) continue;
    ++strobes;
    const int y = static_cast<int>(word("host.y", t - 1)), x = static_cast<int>(word("host.x", t - 1));
    CAPTURE(t);
    REQUIRE(x < width);
    REQUIRE(y < height);
    CHECK(word("host.pixel", t - 1) == static_cast<std::uint64_t>(y * width + x));
    CHECK(word("host.x", t - 1) == word("host.x0", t - 1) + word("host.i", t - 1) - word("host.i0", t - 1));
    taken[{y, x}].insert(
        {word("fig4_10.BVIK.Q8.x.p", t - 1), word("fig4_10.BVIK.Q8.y.p", t - 1), word("fig4_10.BVIK.Q8.z.p", t - 1)});
  }
  CHECK(strobes > 10);
  std::ifstream rj(dir / "r.json");
  const auto win = nlohmann::json::parse(rj)["vcd_window"];
  for (int y = win["y0"].get<int>(); y <= win["y1"].get<int>(); ++y)
    for (int x = win["x0"].get<int>(); x <= win["x1"].get<int>(); ++x) {
      CAPTURE(x);
      CAPTURE(y);
      const auto& px = img.at(x, y);
      REQUIRE(taken.count({y, x}) == 1);
      CHECK(taken.at({y, x}).count({px.r, px.g, px.b}) == 1);
    }
}

TEST_CASE("the render's traced pass in a lane writes the VCD one instance writes, byte for byte") {
  // With --vcd-lane, rendered in lanes (the default), the traced pass runs in
  // one lane of its own, shown to the traced instance's tracers; --lanes 1
  // --scheduling levelised traces on that one instance itself. The two VCDs must be the
  // same file, over the default window, a window of its own and with reals.
  const fs::path dir = fs::path(HWSIM_TEST_OUT) / "render_vcd_lane_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const std::string extra : {"", " --vcd-window 30,20,41,23", " --vcd-real --threads 2"}) {
    CAPTURE(extra);
    std::string vcd[2], text[2];
    for (int k = 0; k < 2; ++k) {
      const std::string cmd = "cd '" + dir.string() + "' && '" + HWSIM_BINARY +
                              "' render spheres --width 96 --height 64 --out a.png --vcd w" + std::to_string(k) +
                              ".vcd" + extra + (k == 1 ? " --lanes 1 --scheduling levelised" : " --vcd-lane") +
                              " >out.txt 2>err.txt";
      const int rc = std::system(cmd.c_str());
      REQUIRE(WIFEXITED(rc));
      REQUIRE(WEXITSTATUS(rc) == 0);
      vcd[k] = slurp(dir / ("w" + std::to_string(k) + ".vcd"));
      text[k] = slurp(dir / "out.txt");
    }
    CHECK(text[0].find("the traced pass in one lane of its own") != std::string::npos);
    CHECK(text[1].find("the traced pass in one lane") == std::string::npos);
    CHECK(vcd[0].size() > 10000);
    CHECK(vcd[0].find("$scope module host $end") != std::string::npos);
    CHECK(vcd[0] == vcd[1]);
  }
}
