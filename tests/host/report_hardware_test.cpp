// The report's hardware section (host/report/report_hardware.hpp) from a
// small fixed synthesis data file: its reading (and the errors that name a
// field), the table of cells beside the estimate, how far the estimate was
// off, and the speed-up claims as rates per area. Every expected number is
// worked out here from the file's and the costs' numbers.
#include "host/report/report_hardware.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace hwsim;
using namespace hwsim::host;

namespace {

// Two methods: the conventional normal path, 1000 LUTs and 20 DSPs at 50 MHz,
// a pixel a clock (13 clocks for 9 pixels, 37 for 33); bisection, 720 LUTs
// and 12 DSPs, also a pixel a clock. The bisection's does not fit (9000
// logic cells): its clock is the bound, 60 MHz, the least of its placed
// parts' (BVcos's, below BVNT.N1's 70 on the fallback device; BVN unplaced).
const char* kData = R"({
  "schematic": "fig4_10", "target": "ice40-hx8k",
  "methods": [
    {"normals": "baseline", "specular": "cq2", "span_clocks": {"m9": 13, "m33": 37},
     "synth": {"design": {"luts": 1000, "carries": 300, "flip_flops": 200, "dsps": 20, "ram_bits": 0},
               "fits": true, "reason": "fits", "fmax_mhz": 50.0, "fmax_note": "", "device": "iCE40HX8K",
               "tools": {"yosys": "0.23", "nextpnr-ice40": "0.4"}}},
    {"normals": "bisect", "specular": "cq2", "span_clocks": {"m9": 22, "m33": 46},
     "synth": {"design": {"luts": 720, "carries": 250, "flip_flops": 400, "dsps": 12, "ram_bits": 4096},
               "fits": false, "reason": "I/O pins: 700 needed, 206 available; logic cells: 9000 needed, 7680 available",
               "fmax_mhz": null, "fmax_note": "", "device": "iCE40HX8K",
               "fmax_bound": {"fmax_mhz": 60.0, "bounding_part": "fig4_10.BVcos", "bounding_target": "ice40-hx8k",
                 "parts": [
                   {"path": "fig4_10.BVcos", "module": "cos_gamma", "target": "ice40-hx8k", "fallback": false,
                    "fmax_mhz": 60.0, "luts": 300, "dsps": 0},
                   {"path": "fig4_10.BVNT.N1, fig4_10.BVNT.N2", "module": "interp", "target": "ice40-up5k", "fallback": true,
                    "fmax_mhz": 70.0, "luts": 500, "dsps": 4},
                   {"path": "fig4_10.BVN", "module": "vector_h", "target": null, "fallback": false,
                    "fmax_mhz": null, "luts": 4556, "dsps": 0}]},
               "tools": {"yosys": "0.23", "nextpnr-ice40": "0.4"}}}
  ]
})";

std::vector<claims::MethodCost> costs() {
  std::vector<claims::MethodCost> c(2);
  c[0].name = "conventional + cq2";
  c[0].subsystem.available = true;
  c[0].subsystem.params = "method=baseline brdf=cq2";
  c[0].subsystem.gates.ge = 100000;
  c[0].subsystem.gates.ge_multipliers = 60000;
  c[1].name = "bisection";
  c[1].subsystem.available = true;
  c[1].subsystem.params = "method=bisect brdf=cq2";
  c[1].subsystem.gates.ge = 76000;
  c[1].subsystem.gates.ge_multipliers = 40000;
  return c;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

TEST_CASE("the synthesis data file reads into methods with their clocks per pixel from the span's slope") {
  const auto s = report::read_synth_data(kData, "data.json");
  REQUIRE(s.methods.size() == 2);
  CHECK(s.device == "iCE40HX8K");
  CHECK(s.yosys == "0.23");
  CHECK(s.methods[0].clocks_per_pixel() == doctest::Approx(1.0)); // (37 − 13) / (33 − 9)
  CHECK(s.methods[1].luts == 720);
  CHECK(s.methods[1].dsps == 12);
  CHECK(s.methods[1].ram_bits == 4096);
  CHECK(!s.methods[1].fits);
  CHECK_FALSE(s.methods[1].fmax_mhz.has_value());
  REQUIRE(s.methods[1].bound_mhz.has_value());
  CHECK(*s.methods[1].bound_mhz == doctest::Approx(60.0));
  CHECK(*s.methods[1].clock_mhz() == doctest::Approx(60.0));
  CHECK(s.methods[1].bounding_part == "fig4_10.BVcos");
  REQUIRE(s.methods[1].parts.size() == 3);
  CHECK(s.methods[1].parts[1].fallback);
  CHECK(s.methods[1].unplaced == std::vector<std::string>{"fig4_10.BVN"});
  CHECK(*s.methods[0].clock_mhz() == doctest::Approx(50.0)); // placed whole: its own Fmax, no bound
  CHECK(s.methods[0].parts.empty());
}

TEST_CASE("a synthesis data file without a field, or not JSON, is refused with the file and the field named") {
  std::string broken = kData;
  broken.replace(broken.find("\"luts\": 720"), 11, "\"lut\": 720");
  CHECK_THROWS_WITH_AS(report::read_synth_data(broken, "data.json"),
                       "data.json: methods[1]: no field synth.design.luts", report::SynthDataError);
  CHECK_THROWS_AS(report::read_synth_data("{", "data.json"), report::SynthDataError);
  std::string negative = kData;
  negative.replace(negative.find("\"carries\": 300"), 14, "\"carries\": -3");
  CHECK_THROWS_WITH_AS(report::read_synth_data(negative, "x.json"),
                       "x.json: methods[0]: synth.design.carries is not a count", report::SynthDataError);
}

TEST_CASE("the hardware section shows cells, Fmax and rate beside the estimate, its error, and the claims per area") {
  report::Doc d;
  report::hardware_section(d, report::read_synth_data(kData, "data.json"), costs());
  const std::string md = d.finish().second;
  CAPTURE(md);
  // Cells, the fit without the pins, Fmax, rate (60 MHz / 1 clock), the
  // estimate (76 kGE) and LUT4 per kGE (720 / 76 = 9.47).
  CHECK(has(
      md, "| bisect + cq2 | 720 | 250 | 400 | 12 | 4096 | no: logic cells: 9000 needed, 7680 available | not placed | "
          "≤ 60.0 | BVcos (ice40-hx8k) | 1.00 | ≤ 60 | 76.0 | 9.5 |"));
  CHECK(has(md, "| conventional + cq2 | 1000 | 300 | 200 | 20 | 0 | fits | 50.0 | — | — | 1.00 | 50 | 100.0 | 10.0 |"));
  // The parts: each with its device (the fallback marked), the unplaced one named "neither".
  CHECK(has(md, "| BVcos | cos_gamma | ice40-hx8k | 300 | 0 | 60.0 | bisect + cq2 |"));
  // A module two parts share is placed once and names both, each shortened.
  CHECK(has(md, "| BVNT.N1, BVNT.N2 | interp | ice40-up5k (fallback) | 500 | 4 | 70.0 | bisect + cq2 |"));
  CHECK(has(md, "| BVN | vector_h | neither | 4556 | 0 | — | bisect + cq2 |"));
  CHECK(has(md, "upper bound"));
  // Multipliers: the estimate's 40/60 = 0.67 against the DSPs' 12/20 = 0.60,
  // off by 0.667/0.6 − 1 = +11 %; the rest 36/40 = 0.90 against the LUTs'
  // 720/1000 = 0.72, off by +25 %.
  CHECK(has(md, "| bisect + cq2 | conventional + cq2 | 0.67× | 0.60× | +11 % | 0.90× | 0.72× | +25 % |"));
  // Rate 60/50 = 1.20×; per LUT 1.2/0.72 = 1.67×, LUTs per rate 0.72/1.2 =
  // 0.60×; per DSP 1.2/0.6 = 2.00×, DSPs per rate 0.50×; at their Fmax.
  CHECK(has(md, ": 2.4× faster | 1.20× | 1.67× | 0.60× | 2.00× | 0.50× | at one's Fmax, the other's bound |"));
}
