#include "cellbreak/dem/local_problem_dump.hpp"

#include <fmt/format.h>

#include "cellbreak/dem/simulation.hpp"

namespace cellbreak::dem {

namespace {

const char* law_name(PointLaw law) {
  switch (law) {
    case PointLaw::kPlateauBond:
      return "plateau_bond";
    case PointLaw::kMohrBond:
      return "mohr_bond";
    case PointLaw::kContact:
      break;
  }
  return "coulomb_contact";
}

const char* regime_name(LocalRegime regime) {
  switch (regime) {
    case LocalRegime::kStick:
      return "stick";
    case LocalRegime::kOpening:
      return "opening";
    case LocalRegime::kSliding:
      return "sliding";
    case LocalRegime::kOpeningSliding:
      return "opening_sliding";
  }
  return "stick";
}

}  // namespace

void write_local_problem(std::ostream& out, int step, const Simulation& sim,
                         std::span<const Interaction> records) {
  const Bodies& b = sim.bodies();
  out << "# cellbreak-dem-local-problem 1\n";
  out << fmt::format("step {} time {:.17g} time_step {:.17g} theta {:.17g} law {}\n", step,
                     sim.time(), sim.settings().time_step, sim.settings().theta,
                     to_string(sim.settings().law));
  out << "# u = u_free + W r with W = H M^-1 H^T; row n of H for point k: +(n_x, n_y, kb_n) on\n"
         "# body b, -(n_x, n_y, ka_n) on body a; row t likewise with t = (-n_y, n_x).\n"
         "# Impulses r (N s per m of thickness) act on b (minus on a); r_n > 0 compression.\n";
  out << fmt::format("bodies {}\n", b.size());
  out << "# index inv_mass_x inv_mass_y inv_inertia vfree_x vfree_y omega_free\n";
  for (int i = 0; i < b.size(); ++i) {
    out << fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i, b.inv_mass_x[i],
                       b.inv_mass_y[i], b.inv_inertia[i], b.vx[i], b.vy[i], b.omega[i]);
  }
  out << fmt::format("points {}\n", records.size());
  out << "# index a b law active n_x n_y ka_n ka_t kb_n kb_t W_nn W_nt W_tt ufree_n ufree_t mu "
         "cap_n cap_t gap warm_r_n warm_r_t\n";
  for (std::size_t k = 0; k < records.size(); ++k) {
    const Interaction& r = records[k];
    double u_n, u_t;
    relative_velocity(r, b, u_n, u_t);
    out << fmt::format(
        "{} {} {} {} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} "
        "{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
        k, r.a, r.b, law_name(r.law), r.active ? 1 : 0, r.nx, r.ny, r.ka_n, r.ka_t, r.kb_n, r.kb_t,
        r.w.w00, r.w.w01, r.w.w11, u_n, u_t, r.mu, r.cap_n, r.cap_t, r.gap, r.r_n, r.r_t);
  }
}

void write_local_solution(std::ostream& out, std::span<const Interaction> records,
                          const NlgsStats& stats) {
  out << fmt::format("solution {} iterations {} residual {:.17g} converged {}\n", records.size(),
                     stats.iterations, stats.residual, stats.converged ? 1 : 0);
  out << "# index r_n r_t regime\n";
  for (std::size_t k = 0; k < records.size(); ++k) {
    out << fmt::format("{} {:.17g} {:.17g} {}\n", k, records[k].r_n, records[k].r_t,
                       regime_name(records[k].regime));
  }
}

}  // namespace cellbreak::dem
