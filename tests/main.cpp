// The test binary's main: doctest's, with the compiled schedule's cache in
// the build's test output (HWSIM_CACHE_DIR, unless the caller set one), so
// the suite leaves nothing in the user's ~/.cache and every run of a clean
// build compiles its netlists afresh.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  setenv("HWSIM_CACHE_DIR", (std::string(HWSIM_TEST_OUT) + "/compiled-cache").c_str(), 0);
  return doctest::Context(argc, argv).run();
}
