// libFuzzer's entry point for one target of targets.hpp: CMake builds it
// once a target, HWSIM_FUZZ_BODY naming that target's body.
#include "targets.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#ifndef HWSIM_FUZZ_BODY
#error "HWSIM_FUZZ_BODY names the target's body in hwsim::fuzz (tests/fuzz/CMakeLists.txt)"
#endif

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("HWSIM_FUZZ_SEEDS")) hwsim::fuzz::set_seeds_dir(dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hwsim::fuzz::HWSIM_FUZZ_BODY({reinterpret_cast<const char*>(data), size});
  return 0;
}
