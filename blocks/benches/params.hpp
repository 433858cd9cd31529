// The one reader of `--param NAME=VALUE`: a bench asks for each parameter
// by name with its default and its range or choices, and gets a typed value
// or an InputError in one wording ("NAME must be …, not 'VALUE'"); finish()
// then rejects a name nobody asked for, listing the ones there are. The
// microcode override is read here too, so every bench assembles its program
// the same way.
#pragma once

#include "blocks/benches/ports.hpp"
#include "microcode/assembler.hpp"

#include <map>
#include <string>
#include <vector>

namespace hwsim::schematics {

/// Assembles the built-in microprogram `id` (microcode/<id>.uc) against the
/// control word it declares: a block's own program, which --microcode does
/// not replace.
microcode::Program builtin_program(const std::string& id);

class ParamReader {
public:
  /// `id` names the bench in messages.
  ParamReader(const Params& p, std::string id);

  /// The parameters this reader reads (a block's: none of the user's).
  const Params& given() const { return given_; }

  /// A whole number in [lo, hi].
  int whole(const std::string& name, int dflt, int lo, int hi);
  /// A real number in [lo, hi].
  double real(const std::string& name, double dflt, double lo, double hi);
  /// One of `choices`; the first is the default.
  std::string choice(const std::string& name, const std::vector<std::string>& choices);
  /// One of `choices`, `dflt` when not given.
  std::string choice(const std::string& name, const std::vector<std::string>& choices, const std::string& dflt);
  /// The raw text, or `dflt` when not given (a bench that parses it itself,
  /// naming the parameter in its own error).
  std::string text(const std::string& name, const std::string& dflt);

  /// The parameters "PREFIX.NAME" (fig4_10's bvnt.d=0.005) as the parameters
  /// of a block of this bench, over `base` (the values the bench fixes);
  /// they count as read here, and the block's reader checks them.
  ParamReader block(const std::string& prefix, std::map<std::string, std::string> base);

  /// Assembles the built-in microprogram `id` (microcode/<id>.uc), or the
  /// user's --microcode for the bench itself (not for its blocks) against
  /// the control word the built-in one declares.
  microcode::Program program(const std::string& id);

  /// InputError if a parameter was given that nothing read.
  void finish() const;
  /// Each parameter read, with the value in force as text (whole numbers as
  /// std::to_string, reals as fmt's shortest "{}"): what describe and the
  /// reports print.
  const std::map<std::string, std::string>& in_force() const { return in_force_; }

private:
  ParamReader(std::map<std::string, std::string> values, std::string id, std::string prefix);
  const std::string* given(const std::string& name);
  /// whole() and real(): `parse` is std::stoi or std::stod, `kind` what the
  /// error says the value must be ("a whole number").
  template <class T, class Parse> T number(const std::string& name, T dflt, T lo, T hi, Parse parse, const char* kind);
  int keep(const std::string& name, int v);
  double keep(const std::string& name, double v);
  std::string keep(const std::string& name, const std::string& v);

  Params given_; // the user's, --microcode's text and file among them (a block's reader: none)
  std::map<std::string, std::string> values_;
  std::string id_;     // the bench, for messages
  std::string prefix_; // "bvnt." for a block's reader: how the user wrote the names
  std::vector<std::string> known_;
  std::map<std::string, std::string> in_force_;
};

} // namespace hwsim::schematics
