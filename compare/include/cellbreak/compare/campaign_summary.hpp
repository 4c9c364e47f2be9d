// The typed summary of a campaign, in the order it is built: the loaded runs (one per
// job, with its per-run analysis), the per-eta curves against theta (mean and spread per
// method, theta_c, Weibull, Hiramatsu), the cross-method metrics, the verdicts and the
// paper's observations beside ours. campaign_analysis.hpp builds it from the campaign
// directory; summary_json.hpp serialises it once (summary.json); the report writer reads
// the structs. Nothing in it depends on paths outside the campaign or on timings.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cellbreak/compare/campaign_file.hpp"
#include "cellbreak/compare/campaign_layout.hpp"
#include "cellbreak/compare/critical_angle.hpp"
#include "cellbreak/compare/reproduction_table.hpp"
#include "cellbreak/compare/rigid_limit.hpp"
#include "cellbreak/compare/run_analysis.hpp"
#include "cellbreak/compare/weibull_bootstrap.hpp"
#include "cellbreak/compare/weibull_fit.hpp"
#include "cellbreak/meshes/result.hpp"

namespace cellbreak::compare {

inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

struct Stats {
  double mean = kMissing;
  double std = kMissing;  // sample standard deviation (0 for one value)
  int n = 0;
};

// Over the finite values only.
Stats stats_of(const std::vector<double>& values);

// A run's limit loads (docs/limit.md): of the platen contacts it recorded at Fc, and of its
// sample's initial contacts.
struct RunLimit {
  // "optimal", "unbounded" or "infeasible"; otherwise why there is none ("no platen contacts",
  // "not computed", the limit's error).
  std::string status = "not computed";
  double sigma_yy_over_cn = kMissing;  // F_limit / (Cn d), when optimal
  int contacts = 0;
  std::string initial_status = "not computed";
  double initial_sigma_yy_over_cn = kMissing;
  int initial_contacts = 0;
  double fc_over_limit = kMissing;  // the run's Fc over its own limit load (runs with a failure)
  double fc_over_initial_limit = kMissing;
  // A run without a failure: its largest load (a lower bound) over the initial-contact limit
  // load, which says whether it stopped while a mechanism flowed at that limit.
  double lower_bound_over_initial_limit = kMissing;
  // Bonds the run broke up to its Fc (broke_at_load <= Fc): the limit is exact only for a run
  // that breaks none first, since a broken bond's friction can carry more than the caps
  // (docs/limit.md, "Broken bonds").
  int bonds_broken_before_fc = 0;
};

// One job of the campaign as found on disk.
struct LoadedRun {
  Job job;
  std::string label;  // "eta_2/config_0/theta_30/dem"
  bool ok = false;    // finished and its result.json analysed
  std::string error;  // why not ok
  RunAnalysis analysis;
  std::string criterion;    // peak.criterion: "split", "equilibrium-lost" or "none"
  std::string stop_reason;  // why the run stopped (result.json's stop_reason)
  int failure_step = -1;    // step at which failure was detected, -1 when none
  int fc_step = -1;         // step of the Fc state (peak.step), for the force-curve marker
  // The DEM's equilibrium tolerance (solver_settings.equilibrium_tolerance); -1: none (FEM).
  double equilibrium_tolerance = -1;
  double diameter = 0;    // m, for F / (Cn d)
  std::string pvd;        // relative to the campaign directory, "" if none
  std::string curve_csv;  // likewise
  // Bond states at the onset of failure (result.json's bonds), for the crack patterns.
  std::vector<meshes::BondStateKind> bond_states;
  RunLimit limit;
  // The DEM: sigma_c/Cn at the first loss of equilibrium (result.json
  // solver_statistics.first_loss); missing for the FEM and a result without it.
  double first_loss_sigma_c_over_cn = kMissing;
};

// One loading angle of one (eta, method) curve: the spread over configurations of every
// per-run quantity (runs with a failure only) and the axial means of the directions.
struct ThetaPoint {
  double theta_deg = 0;
  int runs_without_failure = 0;  // counted, not averaged: a lower bound only
  // FEM runs with a failure whose integration error is over their bound: counted, not averaged.
  int runs_unconverged = 0;
  Stats sigma_yy_over_cn, sigma_c_over_cn, z_star;
  Stats a_c, a_l, a_fn, a_ft, anisotropy_term;
  Stats sigma_th_yy_over_cn, sigma_exact_yy_over_cn, fragmentation_energy_over_gc_b;
  Stats mean_f_n, mean_branch_length;
  double theta_c_deg = kMissing, theta_l_deg = kMissing;  // deg, in [0, 180)
  double theta_fn_deg = kMissing, theta_ft_deg = kMissing;
};

// The per-run scalars a ThetaPoint aggregates: one list for aggregation and output.
struct PointQuantity {
  const char* key;  // summary.json key, as in run_analysis_to_json
  Stats ThetaPoint::*stats;
  double (*of)(const RunAnalysis&);
};
struct PointDirection {
  const char* key;
  double ThetaPoint::*mean_deg;
  double (*of_deg)(const RunAnalysis&);
};
const std::vector<PointQuantity>& point_quantities();
const std::vector<PointDirection>& point_directions();

struct WeibullSummary {
  int n = 0;                                // strengths > 0 used
  std::optional<WeibullFit> least_squares;  // absent below 2 strengths
  std::optional<WeibullFit> maximum_likelihood;
  // 95 % bootstrap intervals over configurations of both m (NaN: not estimable).
  WeibullModulusIntervals intervals{{kMissing, kMissing}, {kMissing, kMissing}, 0};
  std::vector<double> sorted_strengths;  // sigma_yy/Cn
  std::vector<double> survival;          // Ps of each sorted strength
};

struct MethodCurve {
  std::string method;
  // In the campaign's theta order; the FEM's over its own angles (fem_subset).
  std::vector<ThetaPoint> curve;
  // The point at theta, nullptr when the curve has none.
  const ThetaPoint* at(double theta_deg) const;
  int runs_without_failure = 0;
  int runs_unconverged = 0;  // over their integration bound (ThetaPoint)
  CriticalAngleEstimate theta_c;
  WeibullSummary weibull;
  Stats hiramatsu_sigma_c_over_cn;
  // strengths_by_configuration[c][k]: configuration c at curve[k] (NaN: none), for the
  // bootstraps over configurations.
  std::vector<std::vector<double>> strengths_by_configuration;
};

struct EtaCurves {
  double eta = 1;
  std::vector<MethodCurve> methods;  // the campaign's method order
  // nullptr when the campaign does not run `method` at this eta (fem_subset).
  const MethodCurve* find(const std::string& method) const;
};

// The FEM at one E/Cn of the sweep, at one (eta, theta): runs with a failure only.
struct SweepPoint {
  double young_over_cn = 0;
  double eta = 1;
  double theta_deg = 0;
  Stats sigma_yy_over_cn;
  Stats dem_sigma_yy_over_cn;    // the DEM over the same configurations (the ratio's divisor)
  int runs_without_failure = 0;  // criterion none: a lower bound, counted, not averaged
  int missing = 0;               // jobs not finished or not analysed
  double ratio = kMissing;       // mean sigma_yy over the DEM's (add_cross_method_metrics)
  int runs_unconverged = 0;      // over their integration bound: counted, not averaged
};

// One path-spread variant of one method at one (eta, theta): its strength over the default
// run's on the same sample, over the configurations where both have a strength (a failure,
// within the integration bound).
struct PathVariantSpread {
  std::string name;
  Stats ratio;                      // sigma_yy variant / default
  double max_deviation = kMissing;  // the largest |ratio - 1| over those configurations
  int missing = 0;                  // the variant or its default run not finished
  int without_strength = 0;         // either one without a strength (no failure, unconverged)
};

// A method's solver-path spread at one (eta, theta): the largest deviation of its variants.
struct PathSpreadPoint {
  double eta = 1;
  double theta_deg = 0;
  std::string method;  // "dem", or "fem" (the rigid-grain FEM)
  std::vector<PathVariantSpread> variants;
  double spread = kMissing;  // max of the variants' finite max_deviation
};

struct StrengthRatio {
  double eta = 1;
  double theta_deg = 0;
  double ratio = kMissing;  // mean FEM / mean DEM sigma_yy
};

// The headline: the FEM/DEM strength ratio of one (eta, theta) as E/Cn -> infinity.
struct StrengthRatioLimit {
  double eta = 1;
  double theta_deg = 0;
  RigidLimit fit;  // over the sweep points with a finite ratio
  // "rigid grains" (fem_rigid: the ratio of the rigid-grain FEM, the fit as information),
  // "limit", "one E/Cn" or "no E/Cn point" (see judged_*)
  std::string basis;
  double judged = kMissing;  // the value the verdict is on: fit.limit, else the ratio left
  double judged_young_over_cn = kMissing;  // with basis "one E/Cn" (0: the sample's E)
  // The verdict's tolerance: the campaign's, or the two methods' path spreads at this
  // (eta, theta) added when their sum is larger (tolerance_basis "path spread").
  double tolerance = kMissing;
  std::string tolerance_basis = "campaign";
};

// The limit-load referee at one (eta, theta) (docs/limit.md, limit_referee.hpp): Fc / F_limit of
// each method's primary runs over configurations, with its own contacts and with the initial
// ones; the runs above their limit load by more than the method's measured tolerance; the
// method whose mean is farther from 1.
struct LimitRefereePoint {
  double eta = 1;
  double theta_deg = 0;
  std::map<std::string, Stats> fc_over_limit;  // by method
  std::map<std::string, Stats> fc_over_initial_limit;
  std::map<std::string, int> above;  // runs above their own limit beyond the tolerance
  // Of those, the runs that broke bonds before their Fc: above a limit that does not apply to
  // them, listed apart and not counted against the method.
  std::map<std::string, int> above_after_rupture;
  std::string farther;  // "dem", "fem", or "" when a method has no ratio
};

// What a run can test of a strength's causes (strength_causes.hpp), per eta and method.
struct StrengthCauses {
  double eta = 1;
  std::string method;  // "dem" or "fem" (rigid grains when the campaign runs them)
  int runs = 0;        // refereed runs with a strength
  Stats sigma_c_over_cn;
  // The DEM only: the first loss of equilibrium (the run without the hold) of the same runs.
  Stats first_loss_sigma_c_over_cn;
  // Those of the runs with an initial-contact limit load: r^2 of sigma_c against it, and the
  // least-squares Weibull moduli (the paper's fit) of sigma_c, sigma_c / F_limit and F_limit.
  int runs_with_limit = 0;
  double r_squared = kMissing;
  double weibull_m = kMissing;
  double weibull_m_over_limit = kMissing;
  double weibull_m_limit = kMissing;
  double weibull_m_first_loss = kMissing;  // of every run's first loss (the DEM)
};

// One sample of the headline per sample (sample_headline.hpp).
struct SampleRatio {
  RunKey run;
  bool judged = false;      // both methods have a strength
  double ratio = kMissing;  // FEM (rigid grains) / DEM sigma_yy
  double tolerance = 0;     // the headline's at (eta, theta)
  bool passed = false;
  // Fc / F_limit of the run's own platen contacts (a run with a failure, judged or not).
  double dem_over_limit = kMissing;
  double fem_over_limit = kMissing;
  std::string farther;  // of a judged sample: "dem", "fem", or "" without both limits
  // The FEM's sigma_c (its strength, or the largest load of a run without failure: a lower
  // bound) over the DEM's at its first loss of equilibrium: both methods' first mechanism.
  double first_loss_ratio = kMissing;
  bool fem_lower_bound = false;  // the FEM run has no failure
  double fem_lower_bound_over_initial_limit = kMissing;
};

struct SampleHeadline {
  int samples = 0;  // where both methods ran
  int judged = 0;   // both with a strength
  int passed = 0;
  std::vector<SampleRatio> points;
};

struct ThetaCDifference {
  double eta = 1;
  double dem = kMissing, fem = kMissing, difference = kMissing;  // deg
};

struct Verdict {
  std::string check;
  std::string where;
  double value = kMissing;
  double target = 0;
  double tolerance = 0;
  bool passed = false;
  // Decides the campaign's verdict (its exit status); false: a check beside it, reported.
  bool in_verdict = true;
};

// The only way a verdict is made: passed when value is finite and within tolerance.
Verdict verdict(const std::string& check, const std::string& where, double value, double target,
                double tolerance);

struct Observation {
  std::string observation;
  std::string method;
  std::string paper;
  double ours = kMissing;
  std::string ours_where;
};

struct CampaignSummary {
  CampaignSpec spec;
  std::vector<LoadedRun> runs;  // every job, in job order
  int failed = 0;               // jobs not ok
  std::vector<EtaCurves> per_eta;
  std::map<std::string, WeibullSummary> pooled_weibull;  // per method
  std::vector<SweepPoint> fem_sweep;
  // With fem_rigid: per (eta, theta) the rigid-grain FEM (young_over_cn 0) and the DEM over
  // the configurations of the first E/Cn.
  std::vector<SweepPoint> fem_rigid;
  std::vector<StrengthRatio> strength_ratio;             // both methods only; information
  std::vector<StrengthRatioLimit> strength_ratio_limit;  // likewise; the headline verdict
  std::vector<ThetaCDifference> theta_c_difference;      // likewise
  std::vector<LimitRefereePoint> limit_referee;          // every (eta, theta) with a limit
  std::vector<PathSpreadPoint> path_spread;     // with path_spread: per (eta, theta) and method
  std::vector<StrengthCauses> strength_causes;  // per eta and method
  SampleHeadline sample_headline;               // with fem_rigid
  std::vector<Verdict> verdicts;
  bool all_passed = false;  // every check, those beside the verdict too
  // The headline: every verdict on strength_ratio_limit passed (false when there is none).
  bool headline_passed = false;
  // The campaign's verdict (exit status): the headline and the run checks ("every run
  // finished", "every run failed within its budget"), every verdict with in_verdict.
  bool verdict_passed = false;
  std::vector<Observation> observations;
  std::vector<ReproductionRow> reproduction;  // one row per paper observation, both methods
};

}  // namespace cellbreak::compare
