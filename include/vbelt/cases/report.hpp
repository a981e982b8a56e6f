// vbeltcore — human-readable reports of case tables (layout table).
#pragma once

#include <string>

#include "vbelt/cases/static_state.hpp"
#include "vbelt/layout/case.hpp"

namespace vbelt::cases {

/// The layout table of a case at rest: each span's length, each pulley's
/// wrap angle and side, the total length and the solved tensioner angle.
/// Its first line gives the span tension at rest of the belt-chain model
/// (st.chain_rest_tension, else dynamics::rest_state solved here with
/// `options`, default the case's dynamics settings), whatever the case's
/// tension meaning, and the case's tension value with its meaning.
std::string layout_report(const Case& c, const LayoutResult& st);
std::string layout_report(const Case& c, const LayoutResult& st, const dynamics::DynamicsOptions& options);

}  // namespace vbelt::cases
