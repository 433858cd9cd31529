// The one table of Fig. 4.10's methods (the normal path's generators and
// the angular method) and specular models: their names on the command line
// and the devices that build them, whose figure ids label their instances
// (BVNT.baseline_norm, BVBRDF.fig3_6, …).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace hwsim::figures {

enum class Method : std::uint8_t { baseline, bisect, quadratic, fwd_diff, angular };
enum class Brdf : std::uint8_t { phong, blinn, cq2, cq7, lyon4, lyon8, schlick };

struct MethodName {
  Method method;
  const char* name;   ///< --method, method=…
  const char* device; ///< the device's figure id (BVNT's generator, or BVcos's Fig. 3.2 for angular)
};
struct BrdfName {
  Brdf brdf;
  const char* name;   ///< --brdf, brdf=…
  const char* device; ///< BVBRDF's model's figure id
};

inline constexpr std::array<MethodName, 5> kMethods{{
    {Method::baseline, "baseline", "baseline_norm"},
    {Method::bisect, "bisect", "fig2_7"},
    {Method::quadratic, "quadratic", "fig2_9a"},
    {Method::fwd_diff, "fwd-diff", "fig2_10"},
    {Method::angular, "angular", "fig3_2"},
}};
inline constexpr std::array<BrdfName, 7> kBrdfs{{
    {Brdf::phong, "phong", "cosn"},
    {Brdf::blinn, "blinn", "cosn"},
    {Brdf::cq2, "cq2", "fig3_6"},
    {Brdf::cq7, "cq7", "fig3_7"},
    {Brdf::lyon4, "lyon4", "lyon4"},
    {Brdf::lyon8, "lyon8", "lyon8"},
    {Brdf::schlick, "schlick", "schlick"},
}};

constexpr const MethodName& method_of(Method m) { return kMethods[static_cast<std::size_t>(m)]; }
constexpr const BrdfName& brdf_of(Brdf b) { return kBrdfs[static_cast<std::size_t>(b)]; }
inline std::optional<Method> method_named(std::string_view s) {
  for (const auto& m : kMethods)
    if (s == m.name) return m.method;
  return std::nullopt;
}
inline std::optional<Brdf> brdf_named(std::string_view s) {
  for (const auto& b : kBrdfs)
    if (s == b.name) return b.brdf;
  return std::nullopt;
}

/// The models computed in several clocks a pixel (phong, blinn: cos^n).
constexpr bool multi_cycle(Brdf b) { return b == Brdf::phong || b == Brdf::blinn; }

} // namespace hwsim::figures
