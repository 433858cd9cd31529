#include "tests/support/hwsim_json.hpp"

#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>

namespace hwsim::testing {

nlohmann::json hwsim_json(const std::filesystem::path& dir, const std::string& args) {
  const Exit r = hwsim_shell(dir, args);
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));
  return j;
}

} // namespace hwsim::testing
