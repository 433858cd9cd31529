// Fig. 3.2 as a hand-written loop (tests/peers/handwritten.hpp), timed.
#include "tests/peers/handwritten.hpp"

using namespace hwsim::peers;

int main(int argc, char** argv) { return handwritten_main(argc, argv, "fig3_2", 1 << 14, 16, handwritten_fig3_2); }
