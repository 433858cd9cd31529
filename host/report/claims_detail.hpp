// What the claims' files share among themselves (not part of claims.hpp):
// number formatting, the coefficient sets measured in double and in
// hardware, and the claims each file makes for evaluate().
#pragma once

#include "blocks/numerics/approx.hpp"
#include "host/report/claims.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hwsim::claims::detail {

/// A JSON number, or null for a NaN or infinity.
nlohmann::json num(double v);
/// 0.0012 → "0.12 %" ("unbounded" for infinity).
std::string pct(double v);
/// Three significant digits.
std::string sci(double v);

bool meets(const ErrorMax& e, double cabs, double crel);

/// A coefficient set measured in double and, where the schematic takes it, in hardware.
struct SetResult {
  approx::CoeffSet set;
  ErrorMax dbl;
  std::optional<ErrorMax> hw;
  std::string hw_params;
};
SetResult measure_set(const approx::CoeffSet& set, const approx::Func& f, const std::string& schematic,
                      const std::string& in, const std::string& out, int samples);
nlohmann::json set_json(const SetResult& r, const std::string& schematic);
std::string hw_text(const SetResult& r, const std::string& schematic);
/// Weighted minimax polynomial of degree `d` by Lawson's iteration: the
/// smallest max over x of |p − f| / min(cabs, crel·|f|), and the coefficients.
std::pair<std::vector<double>, double> both_claims_fit(const approx::Func& f, double lo, double hi, int d, double cabs,
                                                       double crel);
/// The fitted sets (Remez fits and lattice searches), made once per process.
const std::vector<approx::CoeffSet>& inv_sqrt_sets();
const std::vector<approx::CoeffSet>& h_sets();

// The timed claims (claims_timed.cpp) and C10 (claims_images.cpp).
Claim c3(const std::vector<Ratio>& rs, const SpeedResults& sp);
Claim c4(const Options& o, const std::vector<Ratio>& rs, const SpeedResults& sp);
Claim c6(const std::vector<Ratio>& rs, const SpeedResults& sp);
Claim c7(const std::vector<Ratio>& rs, const SpeedResults& sp);
Claim c10(const Options& o, std::vector<ImageResult>& keep);
Claim c11(const Options& o, const std::vector<Ratio>& rs, const SpeedResults& sp);

} // namespace hwsim::claims::detail
