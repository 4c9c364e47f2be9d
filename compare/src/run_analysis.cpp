#include "cellbreak/compare/run_analysis.hpp"

#include <cmath>
#include <numbers>

namespace cellbreak::compare {

RunAnalysis analyse_run(const meshes::Result& result, double bin_width_deg) {
  RunAnalysis a;
  a.method = result.method;
  a.eta = result.sample.eta_target;
  a.theta_deg = result.sample.theta_deg;
  a.configuration = result.sample.configuration;
  a.peak_found = result.peak.criterion != meshes::FailureCriterion::kNone;
  a.integration_measured = result.integration.measured;
  a.integration_converged = !result.integration.measured || result.integration.converged;
  a.integration_error = result.integration.error;
  a.integration_bound = result.integration.bound;
  a.sigma_yy_over_cn = result.peak.sigma_yy_over_cn;
  a.sigma_c_over_cn = result.peak.sigma_c_over_cn;
  a.n_cells = result.sample.n_cells;
  a.n_bonds = static_cast<int>(result.bonds.size());

  const std::vector<Branch> cohesive = cohesive_branches(result);
  a.n_cohesive = static_cast<int>(cohesive.size());
  a.coordination = a.n_cells > 0 ? 2.0 * a.n_cohesive / a.n_cells : 0.0;
  const double volume = result.sample.area;
  // Equivalent diameter of the mean cell: pi <d_cl>^2 / 4 = V / N_cl, so that
  // n_c = Z / (2 <V_cl>) = N*_c / V exactly.
  a.mean_cell_diameter =
      a.n_cells > 0 ? std::sqrt(4.0 * volume / (std::numbers::pi * a.n_cells)) : 0.0;
  a.distribution = bin_branches(cohesive, bin_width_deg);
  a.anisotropies = branch_frame_anisotropies(cohesive, a.distribution);
  a.model = micro_stress_model(a.coordination, a.mean_cell_diameter, a.anisotropies);
  const double cn = result.sample.material.cn;
  a.cn = cn;
  a.sigma_th_yy_over_cn = a.model.sigma_yy / cn;
  if (volume > 0) {
    a.sigma_exact_yy_over_cn = granular_stress(cohesive, volume).yy / cn;
    a.sigma_exact_all_yy_over_cn = granular_stress(loaded_branches(result), volume).yy / cn;
  }
  a.fragmentation_energy = result.energies.bond_dissipation;
  const double reference = 2.0 * result.sample.material.gamma * result.sample.total_bond_length;
  a.fragmentation_energy_over_gc_b = reference > 0 ? a.fragmentation_energy / reference : 0.0;
  return a;
}

nlohmann::json run_analysis_to_json(const RunAnalysis& a, bool with_distribution) {
  const auto deg = [](double rad) { return rad * 180.0 / std::numbers::pi; };
  const auto& an = a.anisotropies;
  const auto& m = a.model;
  nlohmann::json j;
  j["method"] = a.method;
  j["eta"] = a.eta;
  j["theta_deg"] = a.theta_deg;
  j["configuration"] = a.configuration;
  j["peak_found"] = a.peak_found;
  j["integration"] = a.integration_measured ? nlohmann::json{{"converged", a.integration_converged},
                                                             {"error", a.integration_error},
                                                             {"bound", a.integration_bound}}
                                            : nlohmann::json();
  j["sigma_yy_over_cn"] = a.sigma_yy_over_cn;
  j["sigma_c_over_cn"] = a.sigma_c_over_cn;
  j["n_cells"] = a.n_cells;
  j["n_bonds"] = a.n_bonds;
  j["n_cohesive_at_peak"] = a.n_cohesive;
  j["z_star"] = a.coordination;
  j["mean_cell_diameter"] = a.mean_cell_diameter;
  j["mean_branch_length"] = an.mean_length;
  j["mean_f_n"] = an.mean_f_n;
  j["a_c"] = an.contacts.a;
  j["theta_c_deg"] = deg(an.contacts.direction);
  j["a_l"] = an.length.a;
  j["theta_l_deg"] = deg(an.length.direction);
  j["a_fn"] = an.normal_force.a;
  j["theta_fn_deg"] = deg(an.normal_force.direction);
  j["a_ft"] = an.tangential_force.a;
  j["theta_ft_deg"] = deg(an.tangential_force.direction);
  j["model"] = {{"prefactor_over_cn", m.prefactor / a.cn},
                {"single_c", m.single_c},
                {"single_l", m.single_l},
                {"single_fn", m.single_fn},
                {"single_ft", m.single_ft},
                {"double_fn_l", m.double_fn_l},
                {"double_fn_c", m.double_fn_c},
                {"double_l_c", m.double_l_c},
                {"anisotropy_term", m.anisotropy_term},
                {"third_order_bound", m.third_order_bound}};
  j["sigma_th_yy_over_cn"] = a.sigma_th_yy_over_cn;
  j["sigma_exact_yy_over_cn"] = a.sigma_exact_yy_over_cn;
  j["sigma_exact_all_yy_over_cn"] = a.sigma_exact_all_yy_over_cn;
  j["fragmentation_energy"] = a.fragmentation_energy;
  j["fragmentation_energy_over_gc_b"] = a.fragmentation_energy_over_gc_b;
  if (!with_distribution) return j;
  // The binned distributions (null in empty bins: JSON has no NaN).
  const auto or_null = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  nlohmann::json d{{"bin_width_deg", deg(a.distribution.bin_width)}};
  for (const auto& bin : a.distribution.bins) {
    d["theta_deg"].push_back(deg(0.5 * (bin.theta_lo + bin.theta_hi)));
    d["count"].push_back(bin.count);
    d["p_c"].push_back(or_null(bin.p_c));
    d["mean_length"].push_back(or_null(bin.mean_length));
    d["mean_f_n"].push_back(or_null(bin.mean_f_n));
    d["mean_f_t"].push_back(or_null(bin.mean_f_t));
  }
  j["distribution"] = d;
  return j;
}

}  // namespace cellbreak::compare
