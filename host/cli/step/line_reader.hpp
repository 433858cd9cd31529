// Where a step session's commands come from: a terminal, through libedit
// (BSD-licensed: a prompt, history on the arrow keys, emacs-style editing,
// tab completion), or a pipe or file, a line at a time with no prompt.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace hwsim::host::step {

enum class Read { line, interrupted, end };

class LineReader {
public:
  virtual ~LineReader() = default;
  /// The next line into `line` (no newline). `interrupted`: a Ctrl-C at the
  /// prompt dropped what was typed; `end`: no more input.
  virtual Read read(const std::string& prompt, std::string& line) = 0;
};

/// What may complete the word at the cursor: given the line up to the word
/// and the word itself, every candidate (whole words; the reader keeps
/// those the word begins).
using Complete = std::function<std::vector<std::string>(const std::string& before, const std::string& word)>;

/// Lines from `in`, no prompt, no editing.
std::unique_ptr<LineReader> stream_reader(std::istream& in);
/// Standard input as a terminal, through libedit.
std::unique_ptr<LineReader> terminal_reader(Complete complete);

/// The longest prefix every string of `v` shares.
std::string common_prefix(const std::vector<std::string>& v);

} // namespace hwsim::host::step
