// vbeltcore — our results next to the seed paper's (Tables V, VI, VIII and
// the extreme case's steady temperature of Fig. 17).
#pragma once

#include <string>
#include <vector>

#include "vbelt/cases/pipeline.hpp"
#include "vbelt/layout/case.hpp"

namespace vbelt::cases {

/// Text report: per case (matched by numeric id), each pulley's external loss,
/// the internal loss, P̄_f, P̄_h and h_b, ours next to the paper's with the
/// difference; then the extreme case's steady temperature next to the
/// paper's. `reference_file` is data/paper_reference.yaml or alike.
std::string compare_report(const std::string& reference_file, const CaseTable& table,
                           const std::vector<CaseRecord>& results);

}  // namespace vbelt::cases
