#include "host/cli/reference_error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::host {

void ReferenceError::add(double hw, double ref) {
  ++elements_;
  if (!std::isfinite(hw) || !std::isfinite(ref)) {
    ++no_reference_;
    return;
  }
  const double a = std::fabs(hw - ref);
  ++measured_;
  sum_abs_ += a;
  max_abs_ = std::max(max_abs_, a);
  if (std::fabs(ref) < lsb_) {
    ++rel_skipped_;
    return;
  }
  ++rel_measured_;
  max_rel_ = std::max(max_rel_, a / std::fabs(ref));
}

void ReferenceError::merge(const ReferenceError& o) {
  elements_ += o.elements_;
  measured_ += o.measured_;
  rel_measured_ += o.rel_measured_;
  no_reference_ += o.no_reference_;
  rel_skipped_ += o.rel_skipped_;
  sum_abs_ += o.sum_abs_;
  max_abs_ = std::max(max_abs_, o.max_abs_);
  max_rel_ = std::max(max_rel_, o.max_rel_);
}

std::optional<double> ReferenceError::max_abs() const {
  return measured_ ? std::optional<double>(max_abs_) : std::nullopt;
}

std::optional<double> ReferenceError::mean_abs() const {
  return measured_ ? std::optional<double>(sum_abs_ / static_cast<double>(measured_)) : std::nullopt;
}

std::optional<double> ReferenceError::max_lsb() const {
  return measured_ ? std::optional<double>(max_abs_ / lsb_) : std::nullopt;
}

std::optional<double> ReferenceError::max_rel() const {
  return rel_measured_ ? std::optional<double>(max_rel_) : std::nullopt;
}

std::string ReferenceError::abs_reason() const {
  if (measured_) return "";
  if (elements_ == 0) return "no elements";
  return "no finite reference: the inputs are outside the domain the reference is defined on";
}

std::string ReferenceError::rel_reason() const {
  if (rel_measured_) return "";
  if (!measured_) return abs_reason();
  return fmt::format("the reference is below one output LSB ({}) at every element", lsb_text(lsb_));
}

nlohmann::json ReferenceError::json() const {
  // clang-format off
  nlohmann::json j{{"abs", json_or_null(max_abs())},
                   {"rel", json_or_null(max_rel())},
                   {"lsb", json_or_null(max_lsb())},
                   {"no_reference", no_reference_},
                   {"rel_skipped", rel_skipped_}};
  // clang-format on
  if (!measured_) j["abs_reason"] = abs_reason();
  if (!rel_measured_) j["rel_reason"] = rel_reason();
  return j;
}

std::string lsb_text(double lsb) {
  int e = 0;
  if (lsb > 0 && std::frexp(lsb, &e) == 0.5) return fmt::format("2^{}", e - 1);
  return fmt::format("{:g}", lsb);
}

nlohmann::json json_or_null(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string text_or_dash(const std::optional<double>& v, const char* spec) {
  return v && std::isfinite(*v) ? fmt::format(fmt::runtime(spec), *v) : "-";
}

} // namespace hwsim::host
