#include "vbelt/layout/case.hpp"

namespace vbelt::cases {

const char* to_string(TensionMeaning m) {
  switch (m) {
    case TensionMeaning::SlackSpan: return "slack_span";
    case TensionMeaning::Installed: return "installed";
    case TensionMeaning::HubForce: return "hub_force";
    case TensionMeaning::AtRest: return "at_rest";
  }
  return "?";
}

}  // namespace vbelt::cases
