// Fig. 3.6 as a hand-written loop (tests/peers/handwritten.hpp), timed.
#include "tests/peers/handwritten.hpp"

using namespace hwsim::peers;

int main(int argc, char** argv) { return handwritten_main(argc, argv, "fig3_6", 256, 2, handwritten_fig3_6); }
