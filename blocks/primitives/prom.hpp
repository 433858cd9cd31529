// PROM in the thesis figures: a read-only table addressed by an unsigned
// word. Contents come from a function of the address's value, quantised to
// the data format (the rule is a parameter and part of the documentation); an
// address past the last word reads as zero or as the last word (a choice).
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/prom.hpp"
#include "hwsim/core/module.hpp"

#include <functional>
#include <stdexcept>
#include <vector>

namespace hwsim::blocks {

enum class PastEnd : std::uint8_t { zero, last_word };

class Prom final : public Module {
public:
  /// Explicit contents, one stored word per address.
  Prom(Module& parent, std::string name, Format faddr, Format fdata, std::vector<std::uint64_t> words,
       PastEnd past_end = PastEnd::zero)
      : Module(parent, std::move(name)), addr(*this, "addr", faddr), data(*this, "data", fdata),
        words_(std::move(words)), op_{faddr, fdata, words_, past_end == PastEnd::last_word} {
    if (faddr.is_signed) throw std::invalid_argument("a PROM address is unsigned");
    if (words_.empty()) throw std::invalid_argument("a PROM needs at least one word");
    if (faddr.width < 63 && words_.size() > (std::size_t{1} << faddr.width))
      throw std::invalid_argument("PROM has more words than its address reaches");
    for (auto& w : words_) w &= fdata.mask();
    cell(op_, op_sources());
    combinational<&ops::Prom::eval>("eval", {addr}, {data});
  }

  /// Word i = quantise(f(value of address i)) in `fdata` with `quant`, values
  /// outside the data format saturated. `words` = 0 means 2^width words.
  static std::vector<std::uint64_t> tabulate(Format faddr, Format fdata, const std::function<double(double)>& f,
                                             Quant quant = Quant::round_half_even, std::size_t words = 0) {
    if (words == 0) words = std::size_t{1} << faddr.width;
    std::vector<std::uint64_t> out(words);
    for (std::size_t i = 0; i < words; ++i)
      out[i] = from_double(f(faddr.to_double(i)), fdata, quant, Overflow::saturate).bits;
    return out;
  }

  In addr;     // address
  Signal data; // word at addr

  const std::vector<std::uint64_t>& words() const { return words_; }
  std::size_t bits() const { return words_.size() * data.format().width; }

private:
  std::vector<std::uint64_t> words_;
  ops::Prom op_; // (its table is words_)
};

} // namespace hwsim::blocks
