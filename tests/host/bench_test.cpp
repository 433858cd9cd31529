// `hwsim bench` in the suite: hwsim against the hand-written loops of
// tests/peers/handwritten.hpp — integer models written from the schematics'
// sources, not from hwsim's output — on the bench's stimulus, hash for hash;
// and the command itself with hwsim alone (the other peers are built on
// request), its JSON rows and its errors.
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "tests/peers/handwritten.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;
using namespace hwsim;
using namespace hwsim::schematics;
using namespace hwsim::figures;

namespace {

using hwsim::testing::slurp;
using Result = hwsim::testing::Exit;

Result hwsim_cli(const std::string& test, const std::string& args) {
  return hwsim::testing::hwsim_shell(hwsim::testing::test_dir("bench_test", test), args);
}

// A ROM image as gen_roms writes it: `size` words, the past-end rule applied.
std::vector<std::uint64_t> image(const std::vector<std::uint64_t>& words, std::size_t size, bool last) {
  std::vector<std::uint64_t> w(size);
  for (std::size_t a = 0; a < size; ++a) w[a] = a < words.size() ? words[a] : last ? words.back() : 0;
  return w;
}

// hwsim's row of `hwsim bench --json` for one schematic, one thread, untraced.
nlohmann::json hwsim_row(const std::string& id, std::uint64_t clocks, const std::string& scheduling = "levelised") {
  const Result r = hwsim_cli("row_" + id + "_" + scheduling,
                             fmt::format("bench --json --schematic {} --clocks {} --repeats 1 "
                                         "--engines {} --untraced --threads 1",
                                         id, clocks, scheduling == "compiled" ? "hwsim,hwsim-compiled" : "hwsim"));
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& row : j.at("rows"))
    if (row.at("engine") == "hwsim" && row.at("threads") == 1 && row.at("scheduling") == scheduling) return row;
  FAIL("no hwsim row");
  return {};
}

} // namespace

TEST_CASE(
    "hwsim computes fig3_2's frame-buffer writes as the hand-written loop does, over 20 000 clocks, compiled too") {
  // About 150 spans of 2–257 pixels, feet of H before, inside and past the span.
  auto inst = instantiate("fig3_2");
  auto& s = static_cast<Fig3_2Bench&>(*inst.top).dev;
  const auto hw =
      peers::handwritten_fig3_2(20000, image(s.prom.words(), 1 << 14, true), image(s.seq.crom.words(), 16, false));
  for (const char* sched : {"levelised", "compiled"}) {
    CAPTURE(sched);
    const auto row = hwsim_row("fig3_2", 20000, sched);
    CHECK(row.at("clocks") == 20000);
    CHECK(row.at("pixels") == hw.pixels);
    CHECK(row.at("hash") == fmt::format("{:016x}", hw.hash));
    CHECK(row.at("bit_identical") == true);
  }
  // Most clocks write a pixel: m of the m + 2 … m + 5 clocks of a span.
  CHECK(hw.pixels > 18000);
}

TEST_CASE("hwsim computes fig3_6's W and R, G, B as the hand-written loop does, over 20 000 pixels, compiled too") {
  auto inst = instantiate("fig3_6");
  auto& s = static_cast<Fig3_6Bench&>(*inst.top).dev;
  REQUIRE(s.prom != nullptr);
  const auto hw =
      peers::handwritten_fig3_6(20000, image(s.prom->words(), 256, false), image(s.seq.crom.words(), 2, false));
  for (const char* sched : {"levelised", "compiled"}) {
    CAPTURE(sched);
    const auto row = hwsim_row("fig3_6", 20000, sched);
    CHECK(row.at("pixels") == 20000);
    CHECK(row.at("hash") == fmt::format("{:016x}", hw.hash));
  }
}

TEST_CASE("hwsim bench --json: hwsim on two threads and traced gives the same bits as on one") {
  const Result r = hwsim_cli(
      "json", "bench --json --clocks 3000 --repeats 2 --engines hwsim,hwsim-delta,hwsim-compiled --threads 2");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  // fig3_2, fig3_6, fig4_10: 1 thread, 2 threads, the delta schedule, the
  // compiled one, traced under the levelised and the compiled schedule.
  REQUIRE(j.at("rows").size() == 18);
  int delta_rows = 0, compiled_rows = 0;
  for (const auto& row : j.at("rows")) {
    INFO(row.dump());
    CHECK(row.at("engine") == "hwsim");
    if (row.at("scheduling") == "delta") {
      // The same bits under either schedule; its ratio is the levelised one's speed over it.
      ++delta_rows;
      CHECK(row.at("threads") == 1);
      CHECK(row.at("trace") == "off");
      CHECK(row.at("hwsim_ratio").get<double>() > 0);
    } else if (row.at("scheduling") == "compiled") {
      // Its speed over the levelised schedule's (a ratio, not a bound: timing).
      ++compiled_rows;
      CHECK(row.at("threads") == 1);
      CHECK(row.at("speedup").get<double>() > 0);
    } else {
      CHECK(row.at("scheduling") == "levelised");
    }
    CHECK(row.at("bit_identical") == true);
    CHECK(row.at("repeats") == 2);
    CHECK(row.at("clocks_per_s").get<double>() > 0);
    for (const char* k : {"schematic", "threads", "trace", "clocks", "wall_s"}) CHECK(row.contains(k));
    if (row.at("trace") == "all") {
      // A tenth, at least 1000 (fig4_10 runs whole spans: a little more).
      if (row.at("schematic") != "fig4_10") CHECK(row.at("clocks") == 1000);
      CHECK(row.at("clocks").get<std::uint64_t>() >= 1000);
      CHECK(row.at("vcd_bytes").get<std::uint64_t>() > 10000);
    }
    if (row.at("threads") == 2) CHECK(row.contains("scaling"));
  }
  CHECK(delta_rows == 3);
  CHECK(compiled_rows == 6);
}

TEST_CASE("hwsim bench rejects an unknown schematic and a missing trace or peers directory with one line, status 2") {
  struct Bad {
    const char *args, *says;
  };
  for (const Bad b : {Bad{"bench --schematic fig9_9 --clocks 1000", "--schematic fig9_9"},
                      Bad{"bench --trace-dir /nonexistent/dir --clocks 1000", "--trace-dir /nonexistent/dir"},
                      Bad{"bench --peers /nonexistent/peers --clocks 1000", "--peers /nonexistent/peers"}}) {
    INFO(b.args);
    const Result r = hwsim_cli("errors", b.args);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(b.says) != std::string::npos);
  }
}
