// One Contact Dynamics run on a sample: bodies, bond points, detected contacts and the
// Moreau-Jean time stepping (theta-method, velocity-level laws, Moreau's viability).
// Each step is a list of named stages (step() reads as that list): predicted configuration
// q_m = q + (1 - theta) h v, records (bond points, detection, prepare, warm start by key,
// sweep order), free velocities, NLGS, energies and end-of-step law updates, the warm-start
// cache, q = q_m + theta h v. The class holds the invariant that records, bond states and
// bodies describe the same instant.
//
// Energies (each computed on its own, per step, exact for any theta):
//   external work  sum h F_theta . (v_begin + v_end) / 2
//   kinetic        1/2 v' M v at the end of the step
//   bond           sum over live bond points of -r . u_end (the plateau's cap times
//                  opening/sliding rate)
//   friction       same over contacts (broken bond points, detected contacts)
//   impact         sum over all points of -r . (u_begin - u_end) / 2
// and external = delta kinetic + bond + friction + impact holds to round-off.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

#include "cellbreak/dem/bodies.hpp"
#include "cellbreak/dem/bond_law.hpp"
#include "cellbreak/dem/detection.hpp"
#include "cellbreak/dem/interaction.hpp"
#include "cellbreak/dem/nlgs.hpp"
#include "cellbreak/dem/sweep_order.hpp"
#include "cellbreak/dem/sweep_pool.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::dem {

struct SimulationSettings {
  BondLaw law = BondLaw::kPlateau;
  double time_step = 1e-6;  // s
  double theta = 0.5;
  NlgsSettings nlgs;
  double alert_distance = 0.0;  // m; <= 0: 1e-3 of the sample diameter
  double parallel_sine = 1e-2;  // edge-edge when edges differ by less than this
  // Moreau's viability: a contact takes part when its predicted gap is <= this (m); a
  // little above zero so that round-off (gaps of 1e-16 m) never switches a contact off.
  double viability_gap = 0.0;  // <= 0: 1e-3 of the alert distance
  double platen_mass = 0.0;    // kg/m; <= 0: the total mass of the cells
  // Warm start scaled by the ratio of the external loads of this step and the last: in
  // the rigid (pre-yield) regime the impulses are proportional to the load, so the
  // scaled guess is already the solution and NLGS stops after a sweep or two.
  bool scale_warm_start = true;
  bool bottom_platen = true;
  bool top_platen = true;
  // The NLGS sweep is split into this many independent parts (vertical strips of cells,
  // by centroid x) followed by the records that cross strips or touch a platen. The sweep
  // order depends on it (so it is a solver setting, recorded); the thread count does not.
  // 1 (default): the unpartitioned order, bond points in sample order first. More parts
  // change the order, and the mohr-brittle strength with it (docs/dem.md).
  int sweep_parts = 1;
  // Within each part the records are cut into this many runs of the build order, taken in
  // turn (records 0, q, 2q, ... first). It sets the sweep order (recorded, like the parts):
  // 4 lets the processor overlap four independent local solves where a record of the build
  // order waits for the last one's impulse; 1 is the build order. 0: the law's default
  // (sweep_streams_for), 4 for the plateau law, 1 for the mohr-brittle law, whose strength
  // follows the sweep order (docs/dem.md, "NLGS", sweep order).
  int sweep_streams = 0;
  int threads = 1;  // threads sweeping the parts; results do not depend on it
  // What the NLGS does between sweeps (it sets nlgs.acceleration). Unset: the law's default
  // (acceleration_for), the conjugate sweeps for the plateau law and the Anderson mixing for
  // the mohr-brittle law, whose strength follows the solver's path (docs/dem.md, "NLGS").
  std::optional<NlgsAcceleration> acceleration;
};

// The sweep streams a simulation uses: settings.sweep_streams, or the law's default when 0.
int sweep_streams_for(const SimulationSettings& settings);

// The acceleration a simulation uses: settings.acceleration, or the law's default when unset.
NlgsAcceleration acceleration_for(const SimulationSettings& settings);

// A force on a body growing linearly in time: f(t) = f0 + f1 t (fx, fy, moment).
struct ExternalLoad {
  int body = 0;
  double fx0 = 0.0, fy0 = 0.0, m0 = 0.0;
  double fx1 = 0.0, fy1 = 0.0, m1 = 0.0;
};

struct EnergyTotals {
  double external_work = 0.0;
  double kinetic = 0.0;
  double bond = 0.0;
  double friction = 0.0;
  double impact = 0.0;
};

struct StepReport {
  NlgsStats nlgs;
  int broken_points_now = 0;
  double bottom_force = 0.0;  // sum of the platen contact forces, N (compression > 0)
  double top_force = 0.0;
  // Active points whose regime differs from the same point's regime in the last step
  // (a contact that was not there counts as a change).
  int regime_changes = 0;
  // Wall time of the NLGS solve (sweeps, with the warm start applied to the bodies) and of
  // the rest of the step (detection, records, laws, energies), s: for benchmarks only,
  // never written to a result.
  double nlgs_seconds = 0.0;
  double other_seconds = 0.0;
};

// The impulse of a detected contact of the last step, by its key (a, b, fa, fb).
struct WarmImpulse {
  int a, b, fa, fb;
  double r_n, r_t;
  LocalRegime regime;
};

// The state of a Simulation between two steps (all a step changes).
struct SimulationSnapshot {
  Bodies bodies;
  std::vector<BondPointState> points;
  std::vector<Interaction> records;
  std::vector<int> part_end;
  std::vector<WarmImpulse> warm;
  EnergyTotals energies;
  double time = 0.0;
  int step = 0;
  double last_load_size = 0.0;
};

class Simulation {
 public:
  Simulation(const meshes::Sample& sample, const SimulationSettings& settings);

  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void add_load(const ExternalLoad& load) { loads_.push_back(load); }
  // Replaces load `index` (in add_load order): a load changed between steps, e.g. a
  // force-controlled platen whose increment varies.
  void set_load(std::size_t index, const ExternalLoad& load) { loads_.at(index) = load; }

  // Everything a step changes, to redo a step (adaptive load increment).
  SimulationSnapshot snapshot() const;
  void restore(const SimulationSnapshot& snapshot);

  // One time step; with `dump`, writes the step's local problem and its solution there.
  StepReport step(std::ostream* dump = nullptr);
  // Bond points that are not sticking (yielding or at a cap) in the last step's solution.
  int bond_points_off_stick() const;

  const Bodies& bodies() const { return bodies_; }
  const std::vector<BondPointState>& bond_points() const { return points_; }
  // The records of the last step, in sweep order.
  const std::vector<Interaction>& interactions() const { return records_; }
  // The ends of the independent parts of the sweep in interactions() (then the tail).
  const std::vector<int>& sweep_part_ends() const { return part_end_; }
  const EnergyTotals& energies() const { return energies_; }
  const SimulationSettings& settings() const { return settings_; }
  const meshes::Sample& sample() const { return sample_; }
  double time() const { return time_; }
  int steps_done() const { return step_; }
  // The load of body `body` at time t (sum of its ExternalLoads).
  void load_at(int body, double t, double& fx, double& fy, double& m) const;
  // Sum over bodies of |F(t)| + |M(t)|: the size of the external load at t.
  double load_size(double t) const;

  bool bond_broken(int bond) const {
    return points_[2 * bond].broken && points_[2 * bond + 1].broken;
  }
  int broken_bond_count() const;
  // Force on cell i by cell j of each bond, summed over the bond points and any detected
  // contact of that pair, N (from the last step's impulses).
  std::vector<meshes::Vec2> bond_forces() const;
  // Current endpoints of bond b's edge on cell i and its current normal.
  void bond_geometry(int bond, meshes::Vec2& p0, meshes::Vec2& p1, meshes::Vec2& normal) const;

 private:
  // The stages of a step, in order.
  void predict_configuration();
  void compute_warm_scale(double t_theta);
  void detect_step_contacts();
  void place_records();
  std::size_t build_bond_records();
  void build_contact_records(std::size_t first);
  void apply_free_velocities(double t_theta);
  NlgsStats solve_records();
  void accumulate_external_work(double t_theta);
  void update_points_and_energies(StepReport& report);
  void cache_contact_impulses();
  void advance_configuration();

  bool pair_has_live_bond(int i, int j) const;
  // Completes record r of the build order and stores it at its place in the sweep order.
  void store_record(Interaction& k, std::size_t r);
  const WarmImpulse* find_warm(const Interaction& k) const;  // last step's, by key

  meshes::Sample sample_;
  SimulationSettings settings_;
  Bodies bodies_;
  std::vector<BondPointState> points_;
  std::vector<ExternalLoad> loads_;
  std::vector<Interaction> records_;
  std::vector<ContactPoint> contacts_;
  DetectionScratch detection_scratch_;
  std::vector<int> slot_;      // sweep slot of each body (cells by centroid x, then platens)
  std::vector<int> part_of_;   // sweep part of each body (sweep_parts for the platens)
  std::vector<int> part_end_;  // of the last step's records
  SweepOrderScratch order_scratch_;
  std::vector<SweepBody> sweep_bodies_;
  int sweep_slots_ = 0;  // the bodies and the empty slots between the sweep's parts
  // The NLGS's storage, kept from one step to the next (nlgs.hpp).
  std::unique_ptr<NlgsWorkspace> nlgs_workspace_;
  std::vector<int> bond_part_;        // sweep part of each bond's records
  std::vector<char> bond_live_;       // per bond: a point not broken (of points_, kept in step)
  std::vector<int> record_part_;      // this step's records in build order: their part
  std::vector<int> record_position_;  // ... and their place in records_
  std::unique_ptr<SweepPool> pool_;
  double last_load_size_ = 0.0;  // load_size at t + theta h of the last step
  // The detected contacts' impulses of the last step, sorted by key (a, b, fa, fb), and this
  // step's, gathered by update_points_and_energies.
  std::vector<WarmImpulse> warm_, next_warm_;
  double warm_scale_ = 1.0;  // factor applied to this step's warm start
  struct PairBond {
    int i, j, bond;
  };
  std::vector<PairBond> pair_bonds_;  // sorted by (i, j, bond)
  std::vector<int> pair_begin_;       // per cell i: where its entries start (a CSR index)
  // scratch, reused every step
  std::vector<double> xm_, ym_, am_, vbx_, vby_, vbw_;
  std::vector<double> cos_m_, sin_m_;  // of am_, once per body and step
  std::vector<meshes::Vec2> world_;
  EnergyTotals energies_;
  double time_ = 0.0;
  int step_ = 0;
};

}  // namespace cellbreak::dem
