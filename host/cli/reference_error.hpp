// The hardware's error against its float reference, element by element, with
// the cases a number would hide said out loud: an element without a finite
// reference (an input outside the domain) has no error, and a relative error
// is taken only where the reference is at least one LSB of the output word —
// below that it measures the word's resolution, not the scheme (a reference
// of 6·10⁻¹⁷ against a word of 2⁻¹⁶ gives 4·10¹⁵). `run`, `sweep`, `summary`
// and the claims all count the same way, through this.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace hwsim::host {

class ReferenceError {
public:
  /// `lsb`: the last place of the output word the elements come from.
  explicit ReferenceError(double lsb) : lsb_(lsb) {}

  /// One element: the hardware's value and the reference's.
  void add(double hw, double ref);
  /// Folds in another tally of the same output (same LSB).
  void merge(const ReferenceError& o);

  /// The largest |hw − ref| over the elements that have one; nullopt if none has.
  std::optional<double> max_abs() const;
  std::optional<double> mean_abs() const;
  /// max_abs in LSBs of the output word.
  std::optional<double> max_lsb() const;
  /// The largest |hw − ref| / |ref| over the elements with |ref| ≥ one LSB.
  std::optional<double> max_rel() const;

  double lsb() const { return lsb_; }
  std::size_t elements() const { return elements_; }
  /// Elements whose reference or hardware value is not a finite number.
  std::size_t no_reference() const { return no_reference_; }
  /// Elements with an absolute error but |ref| < one LSB: no relative error.
  std::size_t rel_skipped() const { return rel_skipped_; }

  /// Why max_abs() is nullopt ("" when it is not).
  std::string abs_reason() const;
  /// Why max_rel() is nullopt ("" when it is not).
  std::string rel_reason() const;

  /// {"abs", "rel", "lsb", "no_reference", "rel_skipped"} and, for each null,
  /// "abs_reason" / "rel_reason" — the object `run --json` gives per output.
  nlohmann::json json() const;

private:
  double lsb_;
  std::size_t elements_ = 0, measured_ = 0, rel_measured_ = 0, no_reference_ = 0, rel_skipped_ = 0;
  double max_abs_ = 0, sum_abs_ = 0, max_rel_ = 0;
};

/// An LSB as text: "2^-16" for a power of two, else "{:g}".
std::string lsb_text(double lsb);
/// A JSON number, or null for nullopt.
nlohmann::json json_or_null(const std::optional<double>& v);
/// `v` formatted by `spec` ("{:.3e}"), or "-" for nullopt.
std::string text_or_dash(const std::optional<double>& v, const char* spec);

} // namespace hwsim::host
