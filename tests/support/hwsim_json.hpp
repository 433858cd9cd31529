// The built hwsim's --json output, for the tests that read it.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hwsim::testing {

/// Runs `hwsim ARGS` through the shell in `dir` (hwsim_shell) and returns
/// its standard output parsed as JSON. The calling test requires it to exit
/// 0 and print JSON; its standard error is captured for the report.
nlohmann::json hwsim_json(const std::filesystem::path& dir, const std::string& args);

} // namespace hwsim::testing
