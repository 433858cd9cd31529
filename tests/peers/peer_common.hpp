// What every C++ peer executable shares: its command line
// (--clocks N --roms DIR [--vcd FILE]), the ROM images gen_roms wrote, and
// the one result line `hwsim bench` parses:
//   clocks=N pixels=P hash=HHHHHHHHHHHHHHHH wall_s=T cpu_s=C
// The times are the clock loop's alone, as hwsim's are: wall clock, and the
// CPU time of the process (what a loaded machine leaves least noisy).
#pragma once

#include "host/bench/workload.hpp"

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

namespace hwsim::peers {

struct Args {
  std::uint64_t clocks = 1000;
  std::string roms = ".";
  std::string vcd; ///< empty: no tracing
};

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "peer: %s\n", what.c_str());
  std::exit(2);
}

inline Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) fail("option " + k + " needs a value");
    const std::string v = argv[++i];
    if (k == "--clocks") {
      char* end = nullptr;
      a.clocks = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || a.clocks == 0) fail("--clocks: '" + v + "' is not a positive whole number");
    } else if (k == "--roms") {
      a.roms = v;
    } else if (k == "--vcd") {
      a.vcd = v;
    } else {
      fail("unknown option " + k + " (options: --clocks N --roms DIR --vcd FILE)");
    }
  }
  return a;
}

/// One hex word a line; exactly `size` lines.
inline std::vector<std::uint64_t> load_image(const std::string& path, std::size_t size) {
  std::ifstream in(path);
  if (!in) fail("cannot read " + path);
  std::vector<std::uint64_t> w;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    char* end = nullptr;
    w.push_back(std::strtoull(line.c_str(), &end, 16));
    if (*end != '\0') fail(path + ":" + std::to_string(w.size()) + ": '" + line + "' is not a hex word");
  }
  if (w.size() != size) fail(path + ": " + std::to_string(w.size()) + " words, expected " + std::to_string(size));
  return w;
}

/// Wall-clock and CPU time since construction.
class Stopwatch {
public:
  Stopwatch() : wall0_(std::chrono::steady_clock::now()), cpu0_(cpu_now()) {}
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count(); }
  double cpu() const { return cpu_now() - cpu0_; }

private:
  static double cpu_now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_;
};

inline void report(std::uint64_t clocks, std::uint64_t pixels, std::uint64_t hash, double wall, double cpu) {
  std::printf("clocks=%" PRIu64 " pixels=%" PRIu64 " hash=%016" PRIx64 " wall_s=%.6f cpu_s=%.6f\n", clocks, pixels,
              hash, wall, cpu);
}

// Fixed-point helpers, spelled out as the hardware does them.

/// Sign-extends the low `w` bits.
inline std::int64_t sext(std::uint64_t x, int w) {
  const std::uint64_t m = std::uint64_t{1} << (w - 1);
  x &= (m << 1) - 1;
  return static_cast<std::int64_t>(x ^ m) - static_cast<std::int64_t>(m);
}
/// Drops `s` fraction bits, rounding to nearest, ties to even.
inline std::int64_t round_half_even(std::int64_t p, int s) {
  const std::int64_t q = p >> s; // floor
  const std::int64_t rem = p - (q * (std::int64_t{1} << s));
  const std::int64_t half = std::int64_t{1} << (s - 1);
  return rem > half || (rem == half && (q & 1)) ? q + 1 : q;
}
inline std::int64_t clamp(std::int64_t v, std::int64_t lo, std::int64_t hi) { return v < lo ? lo : v > hi ? hi : v; }

} // namespace hwsim::peers
