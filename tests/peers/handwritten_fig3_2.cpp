// Fig. 3.2 as a hand-written loop (tests/peers/handwritten.hpp), timed.
#include "tests/peers/handwritten.hpp"

using namespace hwsim::peers;

int main(int argc, char** argv) {
  const Args a = parse_args(argc, argv);
  if (!a.vcd.empty()) fail("the hand-written loop does not trace");
  const auto prom = load_image(a.roms + "/fig3_2_prom.hex", 1 << 14);
  const auto crom = load_image(a.roms + "/fig3_2_crom.hex", 16);
  const Stopwatch t0;
  const Outcome r = handwritten_fig3_2(a.clocks, prom, crom);
  const double wall = t0.wall(), cpu = t0.cpu();
  report(r.clocks, r.pixels, r.hash, wall, cpu);
  return 0;
}
