// The report's sections of numbers: the claims table with how each was
// measured, the CPU timings, the hardware cost per method, the prior art.
#pragma once

#include "host/report/claims.hpp"
#include "host/report/report_doc.hpp"

#include <string>
#include <vector>

namespace hwsim::host::report {

void claims_section(Doc& d, const claims::Evaluation& ev);
void speed_section(Doc& d, const claims::SpeedResults& sp);
void cost_section(Doc& d, const std::vector<claims::MethodCost>& costs);
void prior_art_section(Doc& d, const claims::Evaluation& ev);

} // namespace hwsim::host::report
