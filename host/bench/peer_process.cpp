// `hwsim bench`'s peers as child processes: spawned with their output
// captured and timed from outside, their result line parsed.
#include "host/bench/bench_rows.hpp"

#include "hwsim/os/child.hpp"

#include <chrono>
#include <map>
#include <sstream>

namespace hwsim::host::bench {

Spawned spawn(const std::vector<std::string>& argv) {
  Spawned r;
  const auto w0 = std::chrono::steady_clock::now();
  os::Child c({argv, false, {}, os::Stream::inherit(), os::Stream::pipe(), os::Stream::pipe()});
  if (!c.started()) {
    r.err = c.error();
    return r;
  }
  // The outputs are a line or two: read stdout to its end, then stderr.
  r.out = c.read_all(c.from_out());
  r.err = c.read_all(c.from_err());
  rusage ru{};
  r.status = c.wait(&ru);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return r;
}

/// The result line: clocks=N pixels=P hash=H [wall_s=T cpu_s=C].
std::optional<Run> parse_result(const std::string& out) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("clocks=", 0) != 0) continue;
    std::map<std::string, std::string> kv;
    std::istringstream words(line);
    for (std::string w; words >> w;)
      if (auto eq = w.find('='); eq != std::string::npos) kv[w.substr(0, eq)] = w.substr(eq + 1);
    try {
      Run r;
      r.clocks = std::stoull(kv.at("clocks"));
      r.pixels = std::stoull(kv.at("pixels"));
      r.hash = std::stoull(kv.at("hash"), nullptr, 16);
      if (kv.count("wall_s")) r.wall_s = std::stod(kv["wall_s"]);
      if (kv.count("cpu_s")) r.cpu_s = std::stod(kv["cpu_s"]);
      return r;
    } catch (...) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::string first_line(const std::string& s) {
  std::string l = s.substr(0, s.find('\n'));
  return l.empty() ? "no output" : l;
}

} // namespace hwsim::host::bench
