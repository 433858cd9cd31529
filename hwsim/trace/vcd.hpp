// Value change dump (IEEE 1364-2001 §18) as an observer of the simulator:
// models hold no tracing code. After elaboration the writer walks the module
// tree (one $scope per module), gives each selected net an integer code and
// an old-value slot, and at each settled time step emits only the changes,
// through one buffer. Given a path, it writes to a temporary file renamed on
// close(), so an interrupted run leaves no broken file under the requested
// name; given an open stream, the caller decides where it goes and when it
// is committed. A write that fails stops the dump and is reported, with its
// reason, by close() rather than in the middle of a simulation step.
#pragma once

#include "hwsim/core/simulator.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hwsim {

struct VcdOptions {
  /// Hierarchical globs on full paths (`fig3_3.*`, `*.q`); empty = all.
  std::vector<std::string> globs;
  /// Dump only changes with begin_ps ≤ t ≤ end_ps (values at begin_ps are
  /// dumped as the initial $dumpvars).
  std::uint64_t begin_ps = 0;
  std::uint64_t end_ps = UINT64_MAX;
  /// Also dump each fixed-point word with fraction bits as a `real` var
  /// `<name>_real` beside its bits, so viewers can show decimals.
  bool reals = false;
  /// Text of the `$version` section.
  std::string version = "hwsim";
};

/// True if `path` matches any of `globs` (`*` any run of characters,
/// `?` one character), whole or below its top ("RG*.q" matches
/// "fig3_2.RG1.q", as "fig3_2.RG*.q" does); an empty list matches everything.
bool glob_match_any(const std::vector<std::string>& globs, const std::string& path);

class VcdWriter final : public Tracer {
public:
  /// Opens `<path>.tmp`, writes the header and, at the current time if it is
  /// inside the window, `#t` then `$dumpvars` with every initial value.
  /// Throws std::runtime_error if no signal matches or the file cannot be opened.
  VcdWriter(Simulator& sim, std::string path, VcdOptions opt = {});
  /// The same, written to `file`, which the caller owns, opens and closes;
  /// `name` names it in messages.
  VcdWriter(Simulator& sim, std::FILE* file, std::string name, VcdOptions opt = {});
  ~VcdWriter() override; ///< without close(): removes the temporary file (of a path)
  VcdWriter(const VcdWriter&) = delete;
  VcdWriter& operator=(const VcdWriter&) = delete;

  void sample(std::uint64_t time_ps) override;
  /// Writes a final timestamp at the current time, flushes and renames the
  /// temporary file to the requested path (a stream: flushes it). Throws
  /// std::runtime_error, "write to NAME failed: REASON", if a write failed.
  void close();

  struct Var {
    const Signal* sig;
    std::string id;
    std::string real_id; // empty unless dumped as real too
  };
  const std::vector<Var>& vars() const { return vars_; }
  const std::string& path() const { return path_; }

private:
  void start();
  void write_out(); // the buffer to the file; a failure is kept for close()
  void declare(const Module& m, std::string& out);
  void emit(std::size_t i, std::uint64_t bits);
  void emit_real(std::size_t i, std::uint64_t bits);
  void emit_time(std::uint64_t t);
  void dump_all(std::uint64_t t);
  void flush_if_full();
  /// Room for `n` more characters in the buffer (it grows only for the
  /// header and the first samples, never in steady state).
  char* room(std::size_t n) {
    if (len_ + n > cap_) grow(len_ + n);
    return buf_.get() + len_;
  }
  void grow(std::size_t need);
  void put(std::string_view s) {
    std::memcpy(room(s.size()), s.data(), s.size());
    len_ += s.size();
  }

  Simulator& sim_;
  std::string path_, tmp_;
  VcdOptions opt_;
  std::FILE* file_ = nullptr;
  bool owned_ = false;  // opened (and renamed) by the writer itself
  int write_error_ = 0; // errno of the first failed write; no more are tried
  // One buffer, written through a pointer, flushed past a threshold.
  std::unique_ptr<char[]> buf_;
  std::size_t len_ = 0, cap_ = 0;
  std::size_t record_max_ = 0; // the longest record a sample can write for one var
  std::vector<Var> vars_;
  // Per var, what the hot loop reads, side by side: the signal's word, the
  // value last written, and the text after the bits (" <id>\n" or "<id>\n",
  // padded to 16 bytes so it is copied whole).
  struct Record {
    const std::uint64_t* word;
    std::uint64_t old;
    char tail[16];
    std::uint8_t tail_len;
    bool scalar;        // width 1: no 'b', no space
    std::uint8_t top;   // (width − 1) / 8: the byte holding the top bit
    std::uint8_t shift; // 8·(8 − (width − 8·top)): its characters above the top bit, in bits
    bool real;          // also dumped as a real
  };
  std::vector<Record> records_;
  std::vector<std::int32_t> var_of_;   // by signal index: its var, or −1
  std::vector<std::uint64_t> changed_; // this sample's candidate vars, a bit each (emptied as visited)
  std::size_t codes_ = 0;              // identifier codes handed out, in declaration order
  std::uint64_t last_time_ = 0;
  bool started_ = false;  // initial $dumpvars written
  bool any_time_ = false; // a #t written
  bool closed_ = false;
};

/// Identifier code for var number `n`: base-94 over printable ASCII '!'…'~'.
std::string vcd_identifier(std::size_t n);

} // namespace hwsim
