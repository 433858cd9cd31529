#include "hwsim/compiled/compiled.hpp"

#include "hwsim/os/child.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace hwsim::compiled {

namespace fs = std::filesystem;

const char* prelude() {
  // Types only: what the words compute is in the ops' headers that follow.
  return R"(// A netlist compiled by hwsim (Scheduling::compiled): the simulator wrote
// this from its cells' calls; it is built once and kept under its hash.
#include <cstdint>
#include <vector>
typedef std::uint64_t u64;
typedef std::int64_t i64;
)";
}

std::string compiler() {
  if (const char* c = std::getenv("HWSIM_CXX"); c != nullptr && *c != '\0') return c;
  return HWSIM_DEFAULT_CXX;
}

std::string cache_dir() {
  if (const char* d = std::getenv("HWSIM_CACHE_DIR"); d != nullptr && *d != '\0') return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0')
    return (fs::path(x) / "hwsim").string();
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0')
    return (fs::path(h) / ".cache" / "hwsim").string();
  return (fs::temp_directory_path() / "hwsim").string();
}

namespace {

const std::vector<std::string>& flags() {
  // (-funroll-loops: an op's loops over its constant counts — a
  // sequencer's fields, a multiplexer's channels — unrolled, so its words
  // stay in registers.)
  static const std::vector<std::string> f{"-std=c++20", "-O2", "-funroll-loops", "-fPIC", "-shared", "-w"};
  return f;
}

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 0xcbf29ce484222325ull) {
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

// Runs the compiler on `src` into `out`, its messages into `log`; its exit status.
int run_compiler(const std::string& cxx, const std::vector<std::string>& more, const std::string& src,
                 const std::string& out, const std::string& log) {
  os::Spawn s{{cxx}, true, {}, os::Stream::inherit(), os::Stream::file(log), os::Stream::same_as_out()};
  for (const auto& f : flags()) s.argv.push_back(f);
  for (const auto& f : more) s.argv.push_back(f);
  s.argv.insert(s.argv.end(), {"-o", out, src});
  os::Child c(s);
  return c.wait();
}

std::string first_error(const std::string& log, int status) {
  std::ifstream f(log);
  std::string line, first;
  while (std::getline(f, line)) {
    if (first.empty() && !line.empty()) first = line;
    if (line.find("error") != std::string::npos) return line;
  }
  return first.empty() ? fmt::format("exit status {}, no message", status) : first;
}

std::mutex& lock() {
  static std::mutex m;
  return m;
}
std::map<std::uint64_t, Library>& loaded() {
  static std::map<std::uint64_t, Library> m;
  return m;
}

} // namespace

Library load(const std::string& source, const std::vector<std::string>& more) {
  const std::string cxx = compiler();
  std::string key = cxx;
  for (const auto& f : flags()) key += " " + f;
  for (const auto& f : more) key += " " + f;
  const std::uint64_t h = fnv1a(source, fnv1a(key));
  std::lock_guard<std::mutex> guard(lock());
  if (auto it = loaded().find(h); it != loaded().end()) {
    Library l = it->second;
    l.built = false;
    return l;
  }
  const fs::path dir = cache_dir();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("compiled schedule: cannot create the cache {}: {}", dir.string(), ec.message()));
  const std::string stem = fmt::format("netlist-{:016x}", h);
  const fs::path so = dir / (stem + ".so");
  Library lib;
  if (!fs::exists(so)) {
    // Built under names of this process's own, then renamed: another process
    // building the same netlist at once finds either nothing or the whole file.
    const std::string tag = fmt::format("{}.{}", stem, static_cast<long>(getpid()));
    const fs::path src = dir / (tag + ".cpp"), tmp = dir / (tag + ".so"), log = dir / (tag + ".log");
    {
      std::ofstream f(src, std::ios::binary);
      f << source;
      if (!f.flush()) throw std::runtime_error(fmt::format("compiled schedule: cannot write {}", src.string()));
    }
    const int rc = run_compiler(cxx, more, src.string(), tmp.string(), log.string());
    const std::string err = rc == 0 ? "" : rc < 0 ? "could not be run" : first_error(log.string(), rc);
    fs::remove(src, ec);
    fs::remove(log, ec);
    if (rc != 0) {
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("compiled schedule: the C++ compiler {} failed: {}", cxx, err));
    }
    fs::rename(tmp, so, ec);
    if (ec) {
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("compiled schedule: cannot place {}", so.string()));
    }
    lib.built = true;
  }
  void* handle = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    throw std::runtime_error(fmt::format("compiled schedule: cannot load {}: {}", so.string(), dlerror()));
  lib.inputs = reinterpret_cast<InputsFn>(dlsym(handle, "hwsim_inputs"));
  lib.edge = reinterpret_cast<Fn>(dlsym(handle, "hwsim_edge"));
  lib.cycle = reinterpret_cast<InputsFn>(dlsym(handle, "hwsim_cycle"));
  if (lib.inputs == nullptr || lib.edge == nullptr || lib.cycle == nullptr)
    throw std::runtime_error(fmt::format("compiled schedule: {} is not a compiled netlist", so.string()));
  lib.path = so.string();
  Library cached = lib;
  cached.built = false;
  loaded().emplace(h, cached);
  return lib;
}

} // namespace hwsim::compiled
