// Consumer of the installed library: reads a drive file, solves the tensioner
// so the loop closes on the belt stretched by 120 N, and checks the closure
// and the halving rule of the life model (L(T_ref + 10 K) = L_ref / 2).
// Usage: consumer <drive.yaml>; exit 0 when every check holds.
#include <cmath>
#include <cstdio>

#include <vbelt/vbelt.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer <drive.yaml>\n");
    return 2;
  }
  try {
    const auto drive = vbelt::io::load_drive(argv[1]);
    const double target = vbelt::layout::stretched_length(drive.belt, 120.0);
    const auto sol = vbelt::layout::solve_tensioner(drive, target);
    const double closure = std::abs(sol.layout.length() - target);
    vbelt::life::LifeOptions lo;
    const double half = vbelt::life::life_factor(lo.reference_temperature + lo.halving_interval, lo);
    std::printf("%s: loop %.6f m (closure %.2e m), life factor at T_ref + 10 K = %.6f\n",
                vbelt::version_string().c_str(), sol.layout.length(), closure, half);
    const bool ok = closure < 1e-9 && std::abs(half - 0.5) < 1e-12 && *vbelt::version() != '\0';
    return ok ? 0 : 1;
  } catch (const vbelt::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
