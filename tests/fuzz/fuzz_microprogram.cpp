// libFuzzer's entry point for the microprogram target (targets.hpp).
#include "targets.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("HWSIM_FUZZ_SEEDS")) hwsim::fuzz::set_seeds_dir(dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hwsim::fuzz::microprogram({reinterpret_cast<const char*>(data), size});
  return 0;
}
