// Tests of the test-side VCD reader (tests/support/vcd_reader.*) and of the
// headless GTKWave probe (tests/support/gtkwave.*).
#include <doctest/doctest.h>

#include "tests/support/gtkwave.hpp"
#include "tests/support/vcd_reader.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace hwsim::testing;

namespace {

// A small valid VCD. Line numbers matter to the tests below.
const std::vector<std::string> kValid = {
    "$date hand-written $end",                                        // 1
    "$version vcd_reader_test $end",                                  // 2
    "$comment two scopes, a 1-bit and an 8-bit wire and a real $end", // 3
    "$timescale 1ns $end",                                            // 4
    "$scope module top $end",                                         // 5
    "$var wire 1 ! clk $end",                                         // 6
    "$scope module sub $end",                                         // 7
    "$var wire 8 \" data [7:0] $end",                                 // 8
    "$var real 64 # temp $end",                                       // 9
    "$upscope $end",                                                  // 10
    "$upscope $end",                                                  // 11
    "$enddefinitions $end",                                           // 12
    "#0",                                                             // 13
    "$dumpvars",                                                      // 14
    "0!",                                                             // 15
    "b00000011 \"",                                                   // 16
    "r1.25 #",                                                        // 17
    "$end",                                                           // 18
    "#10",                                                            // 19
    "1!",                                                             // 20
    "b00001100 \"",                                                   // 21
    "r2.5 #",                                                         // 22
    "#20",                                                            // 23
    "0!",                                                             // 24
    "b11110000 \"",                                                   // 25
    "#30",                                                            // 26
    "x!",                                                             // 27
    "b1111xz00 \"",                                                   // 28
    "r-3e-2 #",                                                       // 29
};

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

std::string valid_text() { return join(kValid); }

// The valid VCD with line `line` (1-based) replaced by `replacement` (which
// may hold several lines or be empty to delete the line).
std::string with_line(int line, const std::string& replacement) {
  std::vector<std::string> lines;
  for (int i = 0; i < static_cast<int>(kValid.size()); ++i) {
    if (i + 1 == line) {
      if (!replacement.empty()) lines.push_back(replacement);
    } else {
      lines.push_back(kValid[static_cast<std::size_t>(i)]);
    }
  }
  return join(lines);
}

std::string without_line(int line) { return with_line(line, ""); }

// The valid VCD with `extra` inserted before line `line`.
std::string inserted_before(int line, const std::string& extra) {
  return with_line(line, extra + "\n" + kValid[static_cast<std::size_t>(line - 1)]);
}

std::filesystem::path out_dir() {
#ifdef HWSIM_TEST_OUT
  std::filesystem::path dir = std::filesystem::path(HWSIM_TEST_OUT) / "vcd_reader_test";
#else
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "hwsim_vcd_reader_test";
#endif
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& name, const std::string& text) {
  const auto path = out_dir() / name;
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path.string();
}

} // namespace

TEST_CASE("the VCD reader accepts a valid hand-written VCD and reports its vars, paths and values") {
  const VcdFile f = parse_vcd(valid_text());

  CHECK(f.timescale == "1ns");
  REQUIRE(f.vars.size() == 3);
  CHECK(f.vars[0].type == "wire");
  CHECK(f.vars[0].width == 1);
  CHECK(f.vars[0].id == "!");
  CHECK(f.vars[0].path == "top.clk");
  CHECK(f.vars[0].reference == "clk");
  CHECK(f.vars[1].type == "wire");
  CHECK(f.vars[1].width == 8);
  CHECK(f.vars[1].id == "\"");
  CHECK(f.vars[1].path == "top.sub.data");
  CHECK(f.vars[1].reference == "data [7:0]");
  CHECK(f.vars[2].type == "real");
  CHECK(f.vars[2].width == 64);
  CHECK(f.vars[2].id == "#");
  CHECK(f.vars[2].path == "top.sub.temp");
  CHECK(f.vars[2].reference == "temp");

  CHECK(f.initial.size() == 3);
  CHECK(f.initial.at("!") == "0");
  CHECK(f.initial.at("\"") == "00000011");
  CHECK(f.initial.at("#") == "r1.25");

  REQUIRE(f.changes.size() == 8);
  CHECK(f.changes[0].time == 10);
  CHECK(f.changes[0].id == "!");
  CHECK(f.changes[0].value == "1");
  CHECK(f.changes[7].time == 30);
  CHECK(f.changes[7].value == "r-3e-2");
  CHECK(f.end_time == 30);

  CHECK(value_at(f, "top.clk", 0) == "0");
  CHECK(value_at(f, "top.clk", 9) == "0");
  CHECK(value_at(f, "top.clk", 10) == "1");
  CHECK(value_at(f, "top.clk", 19) == "1");
  CHECK(value_at(f, "top.clk", 20) == "0");
  CHECK(value_at(f, "top.clk", 30) == "x");
  CHECK(value_at(f, "top.sub.data", 0) == "00000011");
  CHECK(value_at(f, "top.sub.data", 15) == "00001100");
  CHECK(value_at(f, "top.sub.data", 25) == "11110000");
  CHECK(value_at(f, "top.sub.data", 1000) == "1111xz00");
  CHECK(value_at(f, "top.sub.temp", 0) == "r1.25");
  CHECK(value_at(f, "top.sub.temp", 29) == "r2.5");
  CHECK(value_at(f, "top.sub.temp", 30) == "r-3e-2");
  CHECK_THROWS_AS(value_at(f, "top.sub.nothing", 0), std::runtime_error);
  CHECK_THROWS_AS(value_at(f, "top.sub.data[7:0]", 0), std::runtime_error);

  REQUIRE(find_var(f, "top.sub.data") != nullptr);
  CHECK(find_var(f, "top.sub.data")->width == 8);
  CHECK(find_var(f, "data") == nullptr);
  CHECK(timescale_fs(f.timescale) == 1000000);
}

TEST_CASE("the VCD reader reads a VCD file from disk and names the path when it cannot") {
  const std::string path = write_file("valid.vcd", valid_text());
  const VcdFile f = read_vcd_file(path);
  CHECK(f.vars.size() == 3);
  CHECK(f.end_time == 30);
  CHECK_THROWS_WITH_AS(read_vcd_file(path + ".missing"), doctest::Contains("valid.vcd.missing"), std::runtime_error);
  const std::string bad = write_file("bad.vcd", without_line(4));
  CHECK_THROWS_WITH_AS(read_vcd_file(bad), doctest::Contains("bad.vcd: line 11: missing $timescale"),
                       std::runtime_error);
}

TEST_CASE("the VCD reader accepts the optional forms the standard allows") {
  // No $date/$version/$comment, "10 ps" with a space, a range attached to the
  // name, a reversed range, a bit-select on a 1-bit var, upper-case X and B,
  // and $dumpoff/$dumpon/$dumpall blocks.
  const std::string text = join({
      "$timescale 10 ps $end",
      "$scope module m $end",
      "$var reg 4 a v[3:0] $end",
      "$var wire 4 b w [0:3] $end",
      "$var wire 1 c s [2] $end",
      "$var integer 32 d n $end",
      "$upscope $end",
      "$enddefinitions $end",
      "#0",
      "$dumpvars",
      "B0000 a",
      "b0000 b",
      "X c",
      "b00000000000000000000000000000000 d",
      "$end",
      "$comment a comment in the simulation section $end",
      "#5",
      "$dumpoff",
      "bxxxx a",
      "bxxxx b",
      "xc",
      "bxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx d",
      "$end",
      "#7",
      "$dumpon",
      "b0001 a",
      "b0010 b",
      "1c",
      "b00000000000000000000000000000011 d",
      "$end",
      "#9",
      "$dumpall",
      "b0001 a",
      "b0010 b",
      "1c",
      "b00000000000000000000000000000011 d",
      "$end",
  });
  // "X c" above is a scalar change with a space: not allowed (the id follows
  // the value directly).
  CHECK_THROWS_WITH_AS(parse_vcd(text), doctest::Contains("line 13: scalar value change 'X' has no identifier"),
                       std::runtime_error);

  std::string fixed = text;
  fixed.replace(fixed.find("X c"), 3, "Xc");
  const VcdFile f = parse_vcd(fixed);
  CHECK(f.timescale == "10ps");
  CHECK(timescale_fs(f.timescale) == 10000);
  REQUIRE(f.vars.size() == 4);
  CHECK(f.vars[0].path == "m.v");
  CHECK(f.vars[0].reference == "v[3:0]");
  CHECK(f.vars[1].path == "m.w");
  CHECK(f.vars[2].path == "m.s");
  CHECK(f.initial.at("a") == "0000");
  CHECK(f.initial.at("c") == "x");
  CHECK(value_at(f, "m.s", 6) == "x");
  CHECK(value_at(f, "m.v", 8) == "0001");
  CHECK(f.end_time == 9);
}

TEST_CASE("the VCD reader rejects every violation and names the line") {
  // The valid VCD broken one way, and what the error must contain.
  const std::pair<std::string, const char*> cases[] = {
      // Header.
      {without_line(4), "line 11: missing $timescale"},
      {with_line(4, "$timescale 2ns $end"), "line 4: $timescale number must be 1, 10 or 100"},
      {with_line(4, "$timescale 1 xs $end"), "line 4: $timescale unit must be"},
      {inserted_before(5, "$timescale 1ps $end"), "line 5: second $timescale"},
      {with_line(4, "$timescale 1ns"), "line 4: $timescale must be"},
      {inserted_before(2, "$date again $end"), "line 2: second $date"},
      {inserted_before(5, "$bogus $end"), "line 5: unknown declaration command '$bogus'"},

      // Scopes.
      {without_line(11), "line 11: $enddefinitions with 1 unclosed $scope"},
      {inserted_before(12, "$upscope $end"), "line 12: $upscope without an open $scope"},
      {with_line(5, "$scope modul top $end"), "line 5: unknown scope type"},
      {with_line(5, "$scope module $end"), "line 5: $scope must be"},

      // Variables.
      {with_line(6, "$var wyre 1 ! clk $end"), "line 6: unknown variable type 'wyre'"},
      {with_line(6, "$var wire 0 ! clk $end"), "line 6: variable width"},
      {with_line(6, "$var wire -1 ! clk $end"), "line 6: variable width"},
      {with_line(6, "$var wire 1 \x7f clk $end"), "line 6: identifier code must be printable ASCII"},
      {with_line(9, "$var real 64 ! temp $end"), "line 9: identifier code '!' declared twice"},
      {with_line(9, "$var real 64 # data $end"), "line 9: variable 'top.sub.data' declared twice"},
      {with_line(8, "$var wire 8 \" data [3:0] $end"), "line 8: range '[3:0]' has 4 bits but width is 8"},
      {with_line(8, "$var wire 8 \" data[8:0] $end"), "line 8: range '[8:0]' has 9 bits but width is 8"},
      {with_line(8, "$var wire 8 \" data [3] $end"), "line 8: bit-select '[3]' on a variable of width 8"},
      {with_line(8, "$var wire 8 \" data [7-0] $end"), "line 8: bad range"},
      {with_line(6, "$var wire 1 ! $end"), "line 6: $var must be"},
      {join({"$timescale 1ns $end", "$scope module top $end", "$var wire 1 ! clk"}),
       "line 3: $var is not closed by $end"},

      // $enddefinitions.
      {without_line(12), "line 12: '#0' before $enddefinitions"},
      {join({"$timescale 1ns $end", "$scope module top $end"}), "line 2: missing $enddefinitions"},

      // Times.
      {with_line(23, "#10"), "line 23: simulation time #10 is not after #10"},
      {with_line(23, "#5"), "line 23: simulation time #5 is not after #10"},
      {with_line(23, "#2x"), "line 23: bad simulation time '#2x'"},
      {with_line(23, "#99999999999999999999"), "line 23: bad simulation time"},

      // $dumpvars.
      {without_line(13), "line 13: $dumpvars before #0"},
      {with_line(13, "#5"), "line 14: $dumpvars at #5, expected #0"},
      {without_line(17), "line 17: $dumpvars does not initialise: top.sub.temp"},
      {inserted_before(18, "1!"), "line 18: $dumpvars sets 'top.clk' twice"},
      {inserted_before(20, "$dumpvars 1! b00000000 \" r0 # $end"), "line 20: second $dumpvars"},
      {join({kValid.begin(), kValid.begin() + 13}), "line 13: no $dumpvars section"},
      {join({kValid.begin(), kValid.begin() + 17}), "line 14: $dumpvars is not closed by $end"},
      {inserted_before(14, "1!"), "line 14: value change '1!' before $dumpvars"},

      // Value changes.
      {inserted_before(13, "1!"), "line 13: value change '1!' before any #time"},
      {with_line(20, "1%"), "line 20: unknown identifier code '%'"},
      {with_line(21, "b00001100 %"), "line 21: unknown identifier code '%'"},
      {with_line(20, "1\""), "line 20: scalar value change for 'top.sub.data' of width 8"},
      {with_line(20, "b1 !"), "line 20: vector value change for 1-bit variable 'top.clk'"},
      {with_line(21, "b1100 \""), "line 21: vector value change for 'top.sub.data' has 4 bits, declared width is 8"},
      {with_line(21, "b000001100 \""), "line 21: vector value change for 'top.sub.data' has 9 bits"},
      {with_line(21, "b0000110u \""), "line 21: bad bits"},
      {with_line(21, "b00001100"), "line 21: vector value change 'b00001100' has no identifier code"},
      {with_line(21, "r12 \""), "line 21: real value change for non-real variable 'top.sub.data'"},
      {with_line(22, "1#"), "line 22: scalar value change for real variable 'top.sub.temp'"},
      {with_line(22, "b0 #"), "line 22: vector value change for real variable 'top.sub.temp'"},
      {with_line(22, "r2.5x #"), "line 22: bad real number in 'r2.5x'"},
      {with_line(22, "rnan #"), "line 22: bad real number"},
      {with_line(20, "2!"), "line 20: invalid value change '2!'"},
      {with_line(20, "1"), "line 20: scalar value change '1' has no identifier"},

      // Stray commands in the simulation section.
      {inserted_before(20, "$end"), "line 20: '$end' not allowed in the simulation section"},
      {inserted_before(20, "$var wire 1 % late $end"), "line 20: '$var' not allowed in the simulation section"},
      {inserted_before(20, "$dumpoff #5 $end"), "line 20: '#5' inside $dumpoff"},
      {inserted_before(14, "$dumpall 0! $end"), "line 14: $dumpall before $dumpvars"},
  };
  for (const auto& [vcd, error] : cases) {
    CAPTURE(error);
    CHECK_THROWS_WITH_AS(parse_vcd(vcd), doctest::Contains(error), std::runtime_error);
  }
}

TEST_CASE("GTKWave loads the hand-written VCD and lists exactly its declared vars") {
  const std::string vcd = write_file("gtkwave_valid.vcd", valid_text());
  const VcdFile f = read_vcd_file(vcd);

  const auto start = std::chrono::steady_clock::now();
  const GtkwaveView view = probe_with_gtkwave(vcd);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start).count();
  if (!gtkwave_ran(view)) return;
  MESSAGE("GTKWave probe took " << ms << " ms");

  // GTKWave shows vectors with their range and sorts by name.
  CHECK(view.facs == std::vector<std::string>{"top.clk", "top.sub.data[7:0]", "top.sub.temp"});
  CHECK(view.fac_types == std::vector<std::string>{"wire", "wire", "real"});

  CHECK(gtkwave_base_names(view.facs) == var_paths(f));

  CHECK(view.min_time == 0);
  CHECK(view.max_time == f.end_time);
  CHECK(view.time_dimension == "n");
  CHECK(view.traces.empty());
  CHECK(view.shown.empty());
}

TEST_CASE("GTKWave applies a save file's groups and hex, decimal, signed and fixed-point formats") {
  const std::string vcd = write_file("gtkwave_formats.vcd", valid_text());
  // Flag values are hexadecimal TR_* bits; see tests/support/GTKW_NOTES.md.
  const std::string gtkw = write_file("gtkwave_formats.gtkw", join({
                                                                  "[dumpfile] \"" + vcd + "\"",
                                                                  "[timestart] 0",
                                                                  "[size] 1200 600",
                                                                  "@800200",
                                                                  "-Inputs",
                                                                  "@28",
                                                                  "top.clk",
                                                                  "@22",
                                                                  "top.sub.data[7:0]",
                                                                  "@24",
                                                                  "top.sub.data[7:0]",
                                                                  "@424",
                                                                  "top.sub.data[7:0]",
                                                                  "@40000424",
                                                                  "[fpshift_count] 4",
                                                                  "top.sub.data[7:0]",
                                                                  "@1000200",
                                                                  "-Inputs",
                                                                  "@24",
                                                                  "top.sub.temp",
                                                                  "top.sub.no_such_signal",
                                                              }));
  const GtkwaveView view = probe_with_gtkwave(vcd, gtkw, {10, 20});
  if (!gtkwave_ran(view)) return;
  // Unknown names in a save file are dropped silently: compare `shown`.
  CHECK(view.shown == std::vector<std::string>{"top.clk", "top.sub.data[7:0]", "top.sub.data[7:0]", "top.sub.data[7:0]",
                                               "top.sub.data[7:0]", "top.sub.temp"});
  REQUIRE(view.traces.size() == 8);
  CHECK(view.traces[0].flags == 0x800200);
  CHECK(view.traces[0].name == "Inputs");
  CHECK(view.traces[1].flags == 0x28);
  CHECK(view.traces[2].flags == 0x22);
  CHECK(view.traces[5].flags == 0x40000424);
  CHECK(view.traces[6].flags == 0x1000200);

  REQUIRE(view.values.count(10) == 1);
  REQUIRE(view.values.count(20) == 1);
  const auto& at10 = view.values.at(10);
  const auto& at20 = view.values.at(20);
  REQUIRE(at10.size() == 8);
  REQUIRE(at20.size() == 8);
  CHECK(at10[0] == "");
  CHECK(at10[1] == "1");
  CHECK(at10[2] == "0C");
  CHECK(at10[3] == "12");
  CHECK(at10[4] == "12");
  CHECK(at10[5] == "0.75"); // 12 / 2^4
  CHECK(at10[7] == "2.5");
  CHECK(at20[1] == "0");
  CHECK(at20[2] == "F0");
  CHECK(at20[3] == "240");
  CHECK(at20[4] == "-16");
  CHECK(at20[5] == "-1"); // -16 / 2^4
}

TEST_CASE("GTKWave facility names normalise to VCD paths") {
  CHECK(gtkwave_base_name("top.sub.data[7:0]") == "top.sub.data");
  CHECK(gtkwave_base_name("top.one[0]") == "top.one");
  CHECK(gtkwave_base_name("top.clk") == "top.clk");
  CHECK(gtkwave_base_names({"b.x[3:0]", "a.y"}) == std::vector<std::string>{"a.y", "b.x"});
}
