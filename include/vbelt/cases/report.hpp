// vbeltcore — human-readable reports of case tables (layout table).
#pragma once

#include <string>

#include "vbelt/cases/static_state.hpp"
#include "vbelt/layout/case.hpp"

namespace vbelt::cases {

/// The layout table of a case at rest: each span's length, each pulley's
/// wrap angle and side, the total length and the solved tensioner angle.
std::string layout_report(const Case& c, const LayoutResult& st);

}  // namespace vbelt::cases
