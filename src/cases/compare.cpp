#include "vbelt/cases/compare.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "vbelt/core/units.hpp"
#include "vbelt/losses/paper_reference.hpp"

namespace vbelt::cases {

namespace {
std::string line(const char* label, double ours, double paper) {
  char buf[160];
  const double diff = ours - paper;
  const double rel = paper != 0.0 ? 100.0 * diff / paper : std::nan("");
  std::snprintf(buf, sizeof buf, "    %-22s %12.2f %12.2f %12.2f %9.1f %%\n", label, ours, paper, diff, rel);
  return buf;
}
}  // namespace

std::string compare_report(const std::string& reference_file, const CaseTable& table,
                           const std::vector<CaseRecord>& results) {
  const auto ref = losses::load_paper_reference(reference_file);
  std::ostringstream out;
  out << "Comparison with the paper (" << reference_file << ")\n";
  out << "    quantity                       ours        paper   difference  relative\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const CaseRecord& r = results[k];
    char* end = nullptr;
    const long id = std::strtol(r.id.c_str(), &end, 10);
    if (end == r.id.c_str() || *end != '\0') continue;
    const losses::PaperCase* pc = nullptr;
    for (const auto& c : ref.cases)
      if (c.id == id) pc = &c;
    if (!pc) continue;
    out << "  case " << r.id << (r.ok ? "" : "  (failed: " + r.error + ")") << "\n";
    if (!r.ok) continue;
    for (std::size_t i = 0; i < pc->losses.pulley_names.size(); ++i) {
      const std::string& name = pc->losses.pulley_names[i];
      for (std::size_t j = 0; j < r.losses.pulley_names.size(); ++j)
        if (r.losses.pulley_names[j] == name)
          out << line(("P_ext " + name + " [W]").c_str(), r.losses.external[j], pc->losses.external[i]);
    }
    out << line("P_ext total [W]", r.losses.external_total(), pc->losses.external_total());
    out << line("P_int [W]", r.losses.internal, pc->losses.internal);
    for (const auto& row : ref.table_viii)
      if (row.id == id) {
        out << line("Pf_bar [W/m^2]", r.loads.Pf_bar, row.flank_flux);
        out << line("Ph_bar [W/m^3]", r.loads.Ph_bar, row.volumetric_source);
        out << line("h_b [W/(m^2 K)]", r.loads.h_b, row.heat_transfer_coeff);
      }
  }
  // The extreme case (Fig. 17): steady temperature about 65.4 °C.
  if (ref.extreme_steady_temperature) {
    const double paper_T = units::to_celsius(*ref.extreme_steady_temperature);
    for (const auto& r : results)
      if (r.id == "extreme") {
        out << "  extreme case (" << r.inputs.speed_rpm() << " rpm)\n";
        if (r.ok)
          out << line("T_steady [degC]", units::to_celsius(r.thermal.T_steady_sensor), paper_T);
        else
          out << "    failed: " << r.error << "\n";
      }
  }
  (void)table;
  return out.str();
}

}  // namespace vbelt::cases
