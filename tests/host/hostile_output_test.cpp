// Hostile outputs: device nodes and symbolic links an output
// names, interrupts, full disks and failures midway — what hwsim leaves
// behind: a device stays a device, a link stays a link, and a command that
// does not finish leaves the old files or (a render) its whole new set,
// never a temporary, a half-written file or a folder it made.
#include "host/io/cleanup.hpp"
#include "host/io/output.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace hwsim::testing; // the built hwsim as a process, and the files it leaves

namespace {

fs::path out_dir(const std::string& test) { return test_dir("hostile_output", test); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

bool is_char_device(const fs::path& p, unsigned major_no, unsigned minor_no) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISCHR(st.st_mode) && major(st.st_rdev) == major_no &&
         minor(st.st_rdev) == minor_no;
}

// A copy of /dev/null (1, 3) or /dev/full (1, 7) in `dir`, if this process
// may make device nodes (root, outside a user namespace that forbids it).
bool make_device(const fs::path& p, unsigned minor_no) {
  return ::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, minor_no)) == 0;
}

const std::string kScene = "[camera]\nkind = \"screen\"\nwidth = 96\nheight = 64\n"
                           "[[light]]\ndirection = [0.3, 0.4, 1]\n[[material]]\nname = \"m\"\nn = 20\n"
                           "[[object]]\nmesh = \"triangle\"\nvertices = [[5, 5, 0], [90, 10, 0], [40, 60, 0]]\n"
                           "normals = [[0, 0.3, 1], [0.4, 0, 1], [-0.3, -0.3, 1]]\n";

} // namespace

// ---------------------------------------------- 4. devices, FIFOs, links ----

TEST_CASE("a VCD onto a copy of /dev/null leaves it a device node, and onto /dev/full fails with the reason") {
  // Every output was written to a temporary renamed over its target: run as
  // root, `--vcd /dev/null` replaced the system's /dev/null with a file.
  const fs::path dir = out_dir("devices");
  if (!make_device(dir / "null", 3) || !make_device(dir / "full", 7)) {
    MESSAGE("mknod is not permitted here (not root, or a namespace that forbids it): device nodes not tested");
    return;
  }
  Exit x = run_hwsim(dir, {"run", "fig3_3", "--vcd", "null"});
  CAPTURE(x.err);
  CHECK(x.status == 0);
  CHECK(is_char_device(dir / "null", 1, 3));
  CHECK(contains(x.out, "vcd: null\n")); // no GTKWave save file for a device
  x = run_hwsim(dir, {"sweep", "fig3_3", "--samples", "20", "--csv", "null"});
  CHECK(x.status == 0);
  CHECK(is_char_device(dir / "null", 1, 3));
  // A link to the device: the device written through it, the link kept.
  fs::create_symlink("null", dir / "link.vcd");
  CHECK(run_hwsim(dir, {"run", "fig3_3", "--vcd", "link.vcd"}).status == 0);
  CHECK(fs::is_symlink(dir / "link.vcd"));
  CHECK(is_char_device(dir / "null", 1, 3));
  // /dev/full: ENOSPC, said as for any file, status 2; the node stays.
  x = run_hwsim(dir, {"run", "fig3_3", "--vcd", "full"});
  CHECK(x.status == 2);
  CHECK(contains(x.err, "hwsim: --vcd full: write to full failed: No space left on device"));
  CHECK(is_char_device(dir / "full", 1, 7));
  std::string left;
  for (const auto& f : files_below(dir)) left += f + " ";
  CHECK(left == "full link.vcd null ");
}

TEST_CASE("a FIFO output is written in place; one with no reader is refused at once, not waited on") {
  const fs::path dir = out_dir("fifo");
  REQUIRE(::mkfifo((dir / "p.vcd").c_str(), 0600) == 0);
  Exit x = run_hwsim(dir, {"run", "fig3_3", "--vcd", "p.vcd"});
  CHECK(x.status == 2);
  CHECK(contains(x.err, "--vcd p.vcd: cannot write p.vcd: a FIFO with no reader"));
  // With a reader: the whole VCD comes through the FIFO.
  std::string got;
  std::thread reader([&] { got = slurp(dir / "p.vcd"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(100)); // (the reader opens it first; else refused, above)
  x = run_hwsim(dir, {"run", "fig3_3", "--vcd", "p.vcd"});
  reader.join();
  CHECK(x.status == 0);
  CHECK(got.rfind("$version hwsim $end\n", 0) == 0);
  CHECK(contains(got, "$enddefinitions $end"));
  CHECK(fs::is_fifo(dir / "p.vcd"));
  CHECK(files_below(dir) == std::vector<std::string>{"p.vcd"});
}

TEST_CASE("a symbolic link names where an output goes: its target is written, the link stays a link") {
  const fs::path dir = out_dir("links");
  fs::create_directories(dir / "real");
  fs::create_symlink("real/s.csv", dir / "s.csv"); // dangling: the target is made
  Exit x = run_hwsim(dir, {"sweep", "fig3_3", "--samples", "20", "--csv", "s.csv"});
  CHECK(x.status == 0);
  CHECK(fs::is_symlink(dir / "s.csv"));
  CHECK(fs::is_regular_file(dir / "real" / "s.csv"));
  const std::string first = slurp(dir / "real" / "s.csv");
  CHECK(first.rfind("variant,sample,output,index", 0) == 0);
  // Written again (a second sample count): the target replaced, the link kept.
  x = run_hwsim(dir, {"sweep", "fig3_3", "--samples", "30", "--csv", "s.csv"});
  CHECK(x.status == 0);
  CHECK(fs::is_symlink(dir / "s.csv"));
  CHECK(slurp(dir / "real" / "s.csv").size() > first.size());
  // A chain of links, and one into a folder still to be made.
  fs::create_symlink("s.csv", dir / "again.csv");
  CHECK(run_hwsim(dir, {"sweep", "fig3_3", "--samples", "20", "--csv", "again.csv"}).status == 0);
  CHECK(fs::read_symlink(dir / "again.csv") == "s.csv");
  CHECK(slurp(dir / "real" / "s.csv") == first);
  fs::create_symlink("new/deeper/w.vcd", dir / "w.vcd");
  CHECK(run_hwsim(dir, {"run", "fig3_3", "--vcd", "w.vcd"}).status == 0);
  CHECK(fs::is_regular_file(dir / "new" / "deeper" / "w.vcd"));
  CHECK(fs::is_symlink(dir / "w.vcd"));
  CHECK_FALSE(has_temporary(dir));
}

// ---------------------------------------------------- 6. interrupted runs ----

TEST_CASE("a signal removes the temporaries and ends the process as the signal would; a commit holds it") {
  namespace io = hwsim::host::io;
  const fs::path dir = out_dir("signals");
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    CAPTURE(sig);
    struct sigaction now {};
    ::sigaction(sig, nullptr, &now);
    if (!(now.sa_flags & SA_SIGINFO) && now.sa_handler == SIG_IGN) { // (a background job's SIGINT)
      MESSAGE("this process ignores signal " << sig << ", and so does hwsim under it: not tested");
      continue;
    }
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      std::signal(sig, SIG_DFL); // as hwsim starts: not the test runner's handler
      {
        io::OutputFile f("", (dir / "a.txt").string());
        f.write("half");
        std::raise(sig); // the default would leave a.txt.tmp-… behind
      }
      std::_Exit(0);
    }
    int st = 0;
    REQUIRE(::waitpid(pid, &st, 0) == pid);
    CHECK(WIFSIGNALED(st));
    CHECK(WTERMSIG(st) == sig);
    CHECK(files_below(dir).empty());
  }
  // During a commit the signal waits: the new file is in place before the
  // process ends of it.
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::signal(SIGTERM, SIG_DFL);
    io::OutputFile f("", (dir / "b.txt").string());
    f.write("whole");
    {
      const io::HoldSignals hold;
      std::raise(SIGTERM);
      io::commit(f);
      spit(dir / "marker", "the commit ran on");
    }
    std::_Exit(0); // not reached: the held signal ends it
  }
  int st = 0;
  REQUIRE(::waitpid(pid, &st, 0) == pid);
  CHECK(WIFSIGNALED(st));
  CHECK(slurp(dir / "b.txt") == "whole");
  CHECK(fs::exists(dir / "marker"));
  CHECK_FALSE(has_temporary(dir));
}

TEST_CASE("a render interrupted at random points leaves the old outputs or the whole new set, and no temporary") {
  // An interrupt during the writes could leave new images beside an old
  // report; now every output waits in a temporary until all are written,
  // and the renames are one commit a signal cannot split. The old set and
  // the new differ in every output but the reference (--brdf).
  const fs::path dir = out_dir("interrupted");
  const std::vector<std::string> outs{"o.png", "r.png", "d.png", "r.json", "w.vcd", "w.gtkw"};
  const auto args = [&](const char* brdf) {
    return std::vector<std::string>{"render", "spheres",   "--width",  "384",    "--height", "128",   "--brdf",
                                    brdf,     "--threads", "2",        "--out",  "o.png",    "--ref", "r.png",
                                    "--diff", "d.png",     "--report", "r.json", "--vcd",    "w.vcd"};
  };
  // The old set and the new, each rendered once whole.
  std::map<std::string, std::string> old_set, new_set;
  for (auto* set : {&old_set, &new_set}) {
    const fs::path d = dir / (set == &old_set ? "old" : "new");
    fs::create_directories(d);
    const auto t0 = std::chrono::steady_clock::now();
    REQUIRE(run_hwsim(d, args(set == &old_set ? "blinn" : "cq2")).status == 0);
    (void)t0;
    for (const auto& f : outs) (*set)[f] = slurp(d / f);
  }
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(run_hwsim(dir / "new", args("cq2")).status == 0);
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Which set a file's bytes belong to (the report by its brdf, times aside;
  // the save file by the folder it names).
  const auto kind = [&](const fs::path& d, const std::string& f) -> int {
    const std::string bytes = slurp(d / f);
    const bool is_old = bytes == old_set[f];
    bool is_new = f == "r.json"   ? nlohmann::json::parse(bytes).value("brdf", "") == "cq2"
                  : f == "w.gtkw" ? contains(bytes, (d / "w.vcd").string())
                                  : bytes == new_set[f];
    return (is_old ? 1 : 0) | (is_new ? 2 : 0); // 3: the same in both (the reference)
  };
  const char* tries_env = std::getenv("HWSIM_INTERRUPT_TRIES");
  const int tries = tries_env ? std::atoi(tries_env) : 8;
  std::mt19937 rng(27);
  std::uniform_real_distribution<double> when(0, 1.3 * whole);
  int olds = 0, news = 0;
  for (int k = 0; k < tries; ++k) {
    const fs::path d = dir / ("try" + std::to_string(k));
    fs::create_directories(d);
    for (const auto& [f, bytes] : old_set) spit(d / f, bytes);
    const int sig = std::array{SIGINT, SIGTERM, SIGHUP}[static_cast<std::size_t>(k % 3)];
    const double delay = when(rng);
    CAPTURE(k);
    CAPTURE(delay);
    const pid_t pid = hwsim::testing::start_hwsim(d, args("cq2"));
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, sig);
    const Exit x = hwsim::testing::wait_hwsim(pid, d);
    CHECK((x.status == 0 || x.signal == sig));
    CHECK(files_below(d) == std::vector<std::string>{"d.png", "o.png", "r.json", "r.png", "w.gtkw", "w.vcd"});
    int all = 3;
    for (const auto& f : outs) all &= kind(d, f);
    CHECK(all != 0); // every file of one set
    olds += all == 1;
    news += all == 2;
    fs::remove_all(d);
  }
  MESSAGE(tries << " interrupted renders: " << olds << " left the old set, " << news << " the new (a render takes "
                << whole << " s)");
}

TEST_CASE("an interrupted sweep leaves no CSV and no temporary of it") {
  // (An interrupted step left 300 MB of .vcd.tmp.)
  const fs::path dir = out_dir("sweep_interrupted");
  const pid_t pid = hwsim::testing::start_hwsim(dir, {"sweep", "fig3_3", "--samples", "2000000", "--csv", "s.csv"});
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(pid, SIGINT);
  const Exit x = hwsim::testing::wait_hwsim(pid, dir);
  CHECK(x.signal == SIGINT);
  CHECK(files_below(dir).empty());
}

TEST_CASE("an interrupted step session leaves no VCD and no temporary of it") {
  // An interrupted step left 300 MB of .vcd.tmp. The session traces, then
  // waits for its next command (its standard input a FIFO kept open).
  const fs::path dir = out_dir("step_interrupted");
  const fs::path fifo = dir / "commands";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const pid_t pid = hwsim::testing::start_hwsim(dir, {"step", "fig3_5"}, fifo);
  {
    std::ofstream commands(fifo); // opens once the session opens its end
    commands << "vcd w.vcd\nstep 5\n" << std::flush;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    for (int k = 0; k < 50 && !has_temporary(dir); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    CHECK(has_temporary(dir)); // tracing, into its temporary
    ::kill(pid, SIGTERM);
    const Exit x = hwsim::testing::wait_hwsim(pid, dir);
    CHECK(x.signal == SIGTERM);
  }
  fs::remove(fifo);
  CHECK(files_below(dir).empty());
}

// ------------------------------------------------- 7. partial outputs ----

TEST_CASE("a render whose --ref cannot be written keeps none of the outputs it wrote, and the old ones") {
  // --ref on a full disk: exit 2, and the --out and --diff written before
  // it were kept. /dev/full is written in place (a device), so the render
  // fails at its write: ENOSPC, as on a full disk.
  const fs::path dir = out_dir("full_ref");
  spit(dir / "s.toml", kScene);
  spit(dir / "o.png", "old image");
  fs::create_symlink("/dev/full", dir / "r.png");
  const Exit x = run_hwsim(dir, {"render", "s.toml", "--out", "o.png", "--diff", "d.png", "--report", "r.json", "--vcd",
                                 "w.vcd", "--ref", "r.png"});
  CHECK(x.status == 2);
  CHECK(contains(x.err, "hwsim: --ref r.png: cannot write r.png: No space left on device"));
  std::string left;
  for (const auto& f : files_below(dir)) left += f + " ";
  CHECK(left == "o.png r.png s.toml ");
  CHECK(slurp(dir / "o.png") == "old image");
  // Two outputs onto one file: refused before the render.
  const Exit same = run_hwsim(dir, {"render", "s.toml", "--out", "o.png", "--diff", "./o.png"});
  CHECK(same.status == 2);
  CHECK(contains(same.err, "hwsim: --diff ./o.png: the same file as --out o.png"));
  CHECK(slurp(dir / "o.png") == "old image");
}

TEST_CASE("a failed run leaves no folder it would have made, and an output path is checked before the run") {
  const fs::path dir = out_dir("failed_run");
  // A microprogram that never reaches done: a run-time failure, after the
  // VCD was opened; the folders of --vcd new/x.vcd were left behind.
  spit(dir / "loop.uc", "start: PSm.load goto start\ndone\n");
  Exit x = run_hwsim(dir, {"run", "fig3_3", "--microcode", "loop.uc", "--vcd", "new/deeper/x.vcd"});
  CHECK(x.status != 0);
  CHECK(files_below(dir) == std::vector<std::string>{"loop.uc"});
  // A name ending in / names a folder: refused before the run, nothing printed.
  x = run_hwsim(dir, {"run", "fig3_3", "--vcd", "sub/"});
  CHECK(x.status == 2);
  CHECK(x.out.empty());
  CHECK(contains(x.err, "--vcd sub/: names a folder (it ends in /)"));
  for (const char* csv : {"sub/", "loop.uc/x.csv", "/proc/hwsim-hostile/x.csv"}) {
    CAPTURE(csv);
    x = run_hwsim(dir, {"sweep", "fig3_3", "--samples", "20", "--csv", csv});
    CHECK(x.status == 2);
    CHECK(x.out.empty());
  }
  CHECK(contains(run_hwsim(dir, {"sweep", "fig3_3", "--csv", "loop.uc/x.csv"}).err, "loop.uc is not a folder"));
  CHECK(files_below(dir) == std::vector<std::string>{"loop.uc"});
  // A VCD write that fails: status 2 with the reason, as for an image.
  x = run_hwsim(dir, {"run", "fig3_3", "--vcd", "/dev/full"});
  CHECK(x.status == 2);
  CHECK(contains(x.err, "No space left on device"));
}
