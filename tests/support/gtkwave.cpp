// Headless GTKWave probe; see gtkwave.hpp.
#include "tests/support/gtkwave.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace hwsim::testing {

namespace {

std::string probe_script_path() {
#ifdef HWSIM_SOURCE_DIR
  return std::string(HWSIM_SOURCE_DIR) + "/tests/support/gtkwave_probe.tcl";
#else
  // Fallback: the script sits next to this source file.
  return (std::filesystem::path(__FILE__).parent_path() / "gtkwave_probe.tcl").string();
#endif
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  out += "'";
  return out;
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  if (in) ss << in.rdbuf();
  return ss.str();
}

std::mt19937_64& rng() {
  static std::mt19937_64 engine{std::random_device{}()};
  return engine;
}

template <typename T> T to_number(const std::string& s, const std::string& line) {
  T v{};
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || p != s.data() + s.size()) {
    throw std::runtime_error("gtkwave probe: cannot parse number in line '" + line + "'");
  }
  return v;
}

// Splits "A B rest..." into A, B and the rest (which may be empty or contain spaces).
void split_two(const std::string& s, std::string& a, std::string& b, std::string& rest) {
  const auto sp1 = s.find(' ');
  a = s.substr(0, sp1);
  if (sp1 == std::string::npos) {
    b.clear();
    rest.clear();
    return;
  }
  const auto sp2 = s.find(' ', sp1 + 1);
  b = s.substr(sp1 + 1, sp2 == std::string::npos ? std::string::npos : sp2 - sp1 - 1);
  rest = sp2 == std::string::npos ? std::string() : s.substr(sp2 + 1);
}

bool starts_with(const std::string& s, const std::string& prefix, std::string& rest) {
  if (s.compare(0, prefix.size(), prefix) != 0) return false;
  rest = s.substr(prefix.size());
  return true;
}

void parse_output(const std::string& out, GtkwaveView& view) {
  std::istringstream in(out);
  std::string line;
  std::string rest;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (starts_with(line, "FAC: ", rest)) {
      view.facs.push_back(rest);
    } else if (starts_with(line, "FACTYPE: ", rest)) {
      const auto sp = rest.find(' ');
      view.fac_types.push_back(rest.substr(0, sp));
    } else if (starts_with(line, "DUMPFILE: ", rest)) {
      view.dump_file = rest;
    } else if (starts_with(line, "SAVEFILE: ", rest)) {
      view.save_file = rest;
    } else if (starts_with(line, "MINTIME: ", rest)) {
      view.min_time = to_number<std::uint64_t>(rest, line);
    } else if (starts_with(line, "MAXTIME: ", rest)) {
      view.max_time = to_number<std::uint64_t>(rest, line);
    } else if (starts_with(line, "TIMEDIM: ", rest)) {
      view.time_dimension = rest;
    } else if (starts_with(line, "MARKER: ", rest)) {
      view.marker = to_number<std::int64_t>(rest, line);
    } else if (starts_with(line, "WINDOW: ", rest)) {
      const auto sp = rest.find(' ');
      view.window_start = to_number<std::int64_t>(rest.substr(0, sp), line);
      view.window_end = to_number<std::int64_t>(sp == std::string::npos ? "" : rest.substr(sp + 1), line);
    } else if (starts_with(line, "TRACE: ", rest)) {
      std::string index, flags, name;
      split_two(rest, index, flags, name);
      view.traces.push_back({to_number<std::size_t>(index, line), to_number<std::uint64_t>(flags, line), name});
    } else if (starts_with(line, "SHOWN: ", rest)) {
      view.shown.push_back(rest);
    } else if (starts_with(line, "VALUE: ", rest)) {
      std::string time, index, value;
      split_two(rest, time, index, value);
      auto& row = view.values[to_number<std::uint64_t>(time, line)];
      const auto i = to_number<std::size_t>(index, line);
      if (row.size() <= i) row.resize(i + 1);
      row[i] = value;
    } else if (starts_with(line, "PROBE_ERROR: ", rest)) {
      throw std::runtime_error("gtkwave probe: Tcl error: " + rest + "\n" + out);
    }
  }
}

} // namespace

bool gtkwave_available() {
  static const bool available =
      std::system("command -v gtkwave >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1 && "
                  "command -v Xvfb >/dev/null 2>&1 && command -v xauth >/dev/null 2>&1") == 0;
  return available;
}

GtkwaveView probe_with_gtkwave(const std::string& vcd_path, const std::string& gtkw_path,
                               const std::vector<std::uint64_t>& marker_times) {
  GtkwaveView view;
  if (!gtkwave_available()) return view;
  view.ran = true;
  if (!std::filesystem::exists(vcd_path)) throw std::runtime_error("gtkwave probe: no file '" + vcd_path + "'");
  if (!gtkw_path.empty() && !std::filesystem::exists(gtkw_path)) {
    throw std::runtime_error("gtkwave probe: no file '" + gtkw_path + "'");
  }

  static std::atomic<unsigned> counter{0};
  const auto tmp = std::filesystem::temp_directory_path();
  std::string times;
  for (const auto t : marker_times) {
    if (!times.empty()) times += ' ';
    times += std::to_string(t);
  }

  std::string last_out, last_err;
  constexpr int attempts = 3;
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    const std::string stem = "hwsim_gtkwave_" + std::to_string(rng()()) + "_" + std::to_string(counter++);
    const auto out_path = tmp / (stem + ".out");
    const auto err_path = tmp / (stem + ".err");
    // A random starting display number keeps parallel tests from racing for :99.
    const unsigned server = 100 + static_cast<unsigned>(rng()() % 5000);

    std::string cmd = "HWSIM_GTKWAVE_TIMES=" + shell_quote(times) + " timeout -k 5 90 xvfb-run -a -n " +
                      std::to_string(server) + " timeout -k 5 60 gtkwave -f " + shell_quote(vcd_path);
    if (!gtkw_path.empty()) cmd += " -a " + shell_quote(gtkw_path);
    cmd += " -S " + shell_quote(probe_script_path());
    cmd += " </dev/null >" + shell_quote(out_path.string()) + " 2>" + shell_quote(err_path.string());

    const int status = std::system(cmd.c_str());
    last_out = read_all(out_path);
    last_err = read_all(err_path);
    std::error_code ec;
    std::filesystem::remove(out_path, ec);
    std::filesystem::remove(err_path, ec);

    if (last_out.find("PROBE_END") != std::string::npos) {
      view.raw_output = last_out;
      parse_output(last_out, view);
      return view;
    }
    last_err += "\n(exit status " + std::to_string(status) + ", attempt " + std::to_string(attempt) + ")";
    // GTKWave refusing the file will not change on a retry.
    if (last_err.find("Could not initialize") != std::string::npos ||
        last_err.find("Error opening") != std::string::npos) {
      break;
    }
  }
  throw std::runtime_error("gtkwave probe did not complete for '" + vcd_path + "'" +
                           (gtkw_path.empty() ? "" : " with '" + gtkw_path + "'") + "\n--- stdout:\n" + last_out +
                           "\n--- stderr:\n" + last_err);
}

std::string gtkwave_base_name(const std::string& fac) {
  if (!fac.empty() && fac.back() == ']') {
    const auto open = fac.rfind('[');
    if (open != std::string::npos && open > 0) return fac.substr(0, open);
  }
  return fac;
}

std::vector<std::string> gtkwave_base_names(const std::vector<std::string>& facs) {
  std::vector<std::string> names;
  names.reserve(facs.size());
  for (const auto& f : facs) names.push_back(gtkwave_base_name(f));
  std::sort(names.begin(), names.end());
  return names;
}

bool gtkwave_ran(const GtkwaveView& view) {
  if (!view.ran) MESSAGE("gtkwave or xvfb-run is not installed; GTKWave check skipped");
  return view.ran;
}

} // namespace hwsim::testing
