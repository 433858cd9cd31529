// The report's plots of errors: each approximation against its input (the
// formulas in double and the schematics at 16 fraction bits), the specular
// models against cos^n γ, and every scheme's error against the fraction bits.
#pragma once

#include "host/report/plot.hpp"

#include <string>
#include <utility>
#include <vector>

namespace hwsim::host::report {

/// |p − 1/sqrt(2 + z)| on [√2, 2]: printed and fitted sets (`n` points), fig2_5 (`hw_n`).
plot::Plot inv_sqrt_plot(int n, int hw_n);
/// |p − h(r)| on [0, 1]: printed and fitted sets, the h schematic.
plot::Plot h_plot(int n, int hw_n);
/// |p − arccos x| on [0, 1]: Table 3.1 as printed and fitted, fig3_3.
plot::Plot arccos_plot(int n, int hw_n);
/// The specular models against cos^n γ at exponent `n`.
plot::Plot specular_plot(double n, int points);
/// max over γ of |W − cos^n γ| for a model of claims::specular_model.
double lobe_peak_error(const std::string& model, double n);
/// Every scheme swept at each of `fracs` fraction bits; `notes` gets what
/// could not be measured.
plot::Plot frac_bits_plot(std::size_t samples, const std::vector<int>& fracs, std::vector<std::string>& notes);

} // namespace hwsim::host::report
