// What the benches of the specular-model devices of chapter 3 share (Figs.
// 3.6, 3.7 and the models beside them: exact cos^n, Lyon's, Schlick's): one
// port table (cos γ, n, ks·I_light for R, G, B in; W and the R, G, B specular
// intensities out), the float references, and the lobe measurements `hwsim
// sweep` and `hwsim models` print.
#pragma once

#include "blocks/benches/bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch3/specular_model.hpp"

#include <functional>
#include <string>
#include <vector>

namespace hwsim::schematics {

namespace specular {

/// The exponents every lobe analysis reports (n = 10, 50, 100, 200).
inline constexpr unsigned analysis_n[] = {10, 50, 100, 200};

/// The exact Phong lobe max(0, c)^n (c^0 = 1).
double phong(double c, double n);
/// The exact half-maximum angle: cos^n γ = 1/2, γ = acos(2^(−1/n)).
double exact_half_max(double n);

/// One run of a specular schematic (any with inputs cos_gamma, n, ks and an
/// output w): cos γ = c, exponent n, ks = 1, 1, 1.
struct Point {
  double gamma = 0;  ///< radians
  double c_word = 0; ///< cos γ as the input word holds it
  double w = 0;      ///< the hardware's W
  std::uint64_t clocks = 0;
};
Point run_at(Bench& s, unsigned n, double gamma);

/// A dense sweep γ_i = i·(π/2)/(points − 1), i = 0 … points − 1, through the
/// simulated hardware, and what it shows about the lobe.
struct Lobe {
  std::vector<Point> points;
  double peak_err = 0;     ///< max |W_hw − cos^n γ|
  double peak_at = 0;      ///< γ of the peak (radians)
  double support_end = 0;  ///< largest grid γ with W_hw > 0 (radians)
  double half_max = 0;     ///< γ where W_hw falls through 1/2, linearly interpolated (NaN if never)
  double energy_ratio = 0; ///< ∫ W_hw sin γ dγ over [0, π/2] (trapezoid) ÷ 1/(n+1)
  std::uint64_t max_clocks = 0;
};
Lobe sweep_lobe(Bench& s, unsigned n, std::size_t points);

/// The same quantities of a formula in double on the same grid.
struct FormulaLobe {
  double half_max = 0, energy_ratio = 0;
};
FormulaLobe formula_lobe(const std::function<double(double)>& w, unsigned n, std::size_t points);

} // namespace specular

class SpecularBench : public Bench, protected ReadsParams {
public:
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  /// reference=phong (default): w = max(0, cos γ)^n, the exact Phong lobe,
  /// spec = ks·w. reference=model: the model's own formula in double at the
  /// input words (cos γ and ks as loaded), so the difference is the
  /// datapath's own rounding.
  Values reference(const Values& in) const override;
  /// Registers by name (RG1, RG2, RG3, …), whatever the construction order.
  std::vector<const Signal*> registers() const override;
  /// n whole numbers over its domain (or --param n=LO:HI); half a grid in γ
  /// (uniform over 0°–90°, finer near cos γ = 1 than a grid in cos γ) on a
  /// ladder of exponents, half random; ks = 1 on the grid, random otherwise.
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  /// The lobe against cos^n γ for n = 10, 50, 100, 200 (peak error and where,
  /// clamp angle, support, half-maximum angle against the exact one, energy
  /// ratio, the datapath's own rounding), the signed error at multiples of the
  /// exact half-maximum angle, and the peak error against the word width.
  /// Every number comes from runs of the simulated hardware; `model()` in
  /// double gives the model's columns.
  std::vector<Table> sweep_analysis(std::size_t samples) override;

  /// The model's formula in double: W for cos γ = c and exponent n.
  virtual double model(double c, double n) const = 0;
  /// cos γ below which the model is clamped to zero; −1 if it never is.
  virtual double clamp_cos(double n) const {
    (void)n;
    return -1;
  }

  const figures::SpecularModel& model_device() const { return *dev_; }
  int frac_bits() const { return dev_->frac_bits(); }
  int n_bits() const { return dev_->n_bits(); }
  unsigned n_max() const { return dev_->n_max(); }
  const Signal& w_word() const { return dev_->w_word(); }

  /// frac_bits (default 16, 6…28) and n_bits (8…10): the words of every model.
  static int frac_param(ParamReader& r) { return r.whole("frac_bits", 16, 6, 28); }
  static int n_bits_param(ParamReader& r) { return r.whole("n_bits", 8, 8, 10); }
  /// The one-clock load program (microcode/specular_load.uc, or --microcode).
  static microcode::Program load_program(ParamReader& r);
  /// Writes n and ks (and cos γ, which only the model alone reads) into the
  /// device's pins; InputError naming the port.
  static void load_words(figures::SpecularModel& dev, double cos_gamma, double n, const std::vector<double>& ks);

protected:
  /// Reads parameter `reference`; keeps r's Params to rebuild the bench at other widths.
  explicit SpecularBench(ParamReader& r);
  /// Attaches the bench to `dev` once `r` has read every parameter.
  void attach(figures::SpecularModel& dev, const ParamReader& r);
  /// What `w` is in this scheme (for the port table).
  virtual std::string w_meaning() const = 0;

private:
  Params params_;
  std::string ref_;
  figures::SpecularModel* dev_ = nullptr;
};

} // namespace hwsim::schematics
