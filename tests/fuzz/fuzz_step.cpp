// libFuzzer's entry point for the step session target (targets.hpp).
#include "targets.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hwsim::fuzz::step_session({reinterpret_cast<const char*>(data), size});
  return 0;
}
