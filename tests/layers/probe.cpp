// Compiled by the `layers` tests with one layer's include path: PROBE_HEADER
// from the same layer or one below must compile, one from a layer above must
// not be found (tests/CMakeLists.txt).
#include PROBE_HEADER

int main() { return 0; }
