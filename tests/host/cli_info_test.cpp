// `hwsim --version` and `hwsim scenes`, run through the shell.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string out;
};

Result hwsim(const std::string& args) {
  const std::string cmd = "'" + std::string(HWSIM_BINARY) + "' " + args + " 2>/dev/null </dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  Result r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int rc = ::pclose(p);
  REQUIRE(WIFEXITED(rc));
  r.status = WEXITSTATUS(rc);
  return r;
}

} // namespace

TEST_CASE("hwsim --version names the version, the commit it was built from and the compiler, on one line") {
  const Result r = hwsim("--version");
  CHECK(r.status == 0);
  CAPTURE(r.out);
  // A 12-digit commit (with "+changes" for a tree with uncommitted edits),
  // or "unknown" outside a git checkout; then the compiler and build type.
  CHECK(std::regex_match(
      r.out, std::regex(R"(hwsim \d+\.\d+ \(commit ([0-9a-f]{12}(\+changes)?|unknown), \S+ [0-9.]+, \w+\)\n)")));
}

TEST_CASE("hwsim scenes lists every shipped scene with the description its file gives") {
  const Result r = hwsim("scenes --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out)["scenes"];
  std::map<std::string, std::string> listed;
  for (const auto& s : j) listed[s["name"].get<std::string>()] = s["description"].get<std::string>();
  // Each scenes/*.toml, by its stem, with its `description = "…"` line.
  std::size_t files = 0;
  const std::regex line(R"re(^description\s*=\s*"(.*)"\s*$)re");
  for (const auto& e : fs::directory_iterator(fs::path(HWSIM_SOURCE_DIR) / "scenes")) {
    if (e.path().extension() != ".toml") continue;
    ++files;
    const std::string stem = e.path().stem().string();
    CAPTURE(stem);
    REQUIRE(listed.count(stem) == 1);
    std::ifstream in(e.path());
    std::string description;
    std::smatch m;
    for (std::string l; std::getline(in, l);)
      if (std::regex_match(l, m, line)) description = m[1];
    CHECK(listed[stem] == description);
  }
  CHECK(listed.size() == files);
  // The text form: a header, then a line a scene, each starting with its name.
  const Result t = hwsim("scenes");
  REQUIRE(t.status == 0);
  std::istringstream s(t.out);
  std::string header;
  std::getline(s, header);
  CHECK(header.rfind("name ", 0) == 0);
  std::size_t rows = 0;
  for (std::string l; std::getline(s, l);) {
    CHECK(listed.count(l.substr(0, l.find(' '))) == 1);
    ++rows;
  }
  CHECK(rows == files);
}
