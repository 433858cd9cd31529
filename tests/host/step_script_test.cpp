// `hwsim step` driven by a script on standard input, through the shell:
// output on stdout, errors and failed expectations on stderr naming their
// line, and exit status 1 when anything failed.
#include "tests/support/hwsim_process.hpp"
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using Result = hwsim::testing::Exit;

Result step(const std::string& test, const std::string& args, const std::string& script) {
  const Result x =
      hwsim::testing::hwsim_shell(hwsim::testing::test_dir("step_script_test", test), "step " + args, script);
  REQUIRE(x.signal == 0);
  return x;
}

} // namespace

TEST_CASE("a step script whose expectations hold exits 0 with nothing on standard error") {
  // Fig. 3.3 at x = 0.3 (README's table): after clock 2 RG = A·x = −0.043198,
  // CT2 = 2; done after clock 4 with PSm = 0x00143f5.
  const Result r = step("holds", "fig3_3 --in x=0.3",
                        "step 2\nexpect CT2.q == 2 && RG.q < 0\nexpect RG.q == -0.0431976318\nrun\n"
                        "expect SEQ.done && PSm.q == 0x00143f5\nexpect PSm.q > 1.2 || CT2.q == 3\n");
  CHECK(r.status == 0);
  CHECK(r.err.empty());
}

TEST_CASE("a step script with a failed expect says which and why on standard error and exits 1") {
  const Result r = step("fails", "fig3_3 --in x=0.3", "step 2\nexpect CT2.q == 3\nrun\nexpect PSm.q > 1.5\nquit\n");
  CHECK(r.status == 1);
  CHECK(r.err == "<stdin>:2: expect failed at clock 2: CT2.q == 3\n"
                 "  CT2.q = 2 (0x2)\n"
                 "<stdin>:4: expect failed at clock 4: PSm.q > 1.5\n"
                 "  PSm.q = 1.26545715 (0x00143f5 s9.16)\n");
  // The session went on after each: the run still ran.
  CHECK(r.out.find("done after clock 4\n") != std::string::npos);
}

TEST_CASE("a step script with a command that fails exits 1; quit ends it early") {
  Result r = step("unknown", "fig3_3", "stpe\nstep\n");
  CHECK(r.status == 1);
  CHECK(r.err == "<stdin>:1: error: unknown command 'stpe' (try help)\n");
  r = step("bad_break", "fig3_3", "break PSm.q >\n");
  CHECK(r.status == 1);
  CHECK(r.err == "<stdin>:1: error: column 8: expected a value after the comparison with PSm.q\n");
  r = step("quit", "fig3_3", "step\nquit\nnonsense\n");
  CHECK(r.status == 0);
  CHECK(r.err.empty());
}
