// A frame: what the outputs need of one instant of a run (cell positions and velocities,
// fragments, per-bond state and force, energies). The run keeps the frame of the peak
// (onset of failure) and writes frames to ParaView every k steps.
#pragma once

#include <vector>

#include "cellbreak/dem/bond_law.hpp"
#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/result.hpp"

namespace cellbreak::dem {

struct BondFrame {
  meshes::BondStateKind state = meshes::BondStateKind::kIntact;
  double w = 0.0;               // mean over the two points of w_n + w_t, J/m^2
  meshes::Vec2 force;           // on cell j by cell i, N (meshes/bond_force.hpp)
  double f_n = 0.0;             // force . n (compression > 0), N
  double f_t = 0.0;             // force . t, t = (-n_y, n_x), N
  meshes::Vec2 normal, p0, p1;  // current normal and edge ends (on cell i)
  int broke_step = -1;          // step at which the bond lost its last point
  BreakMode mode = BreakMode::kNone;
};

struct Frame {
  int step = 0;
  double time = 0.0;
  double load = 0.0;          // applied platen force F_theta, N
  double displacement = 0.0;  // platen approach, m
  double bottom_force = 0.0;
  double top_force = 0.0;
  std::vector<double> x, y, angle, vx, vy, omega;  // cells only
  std::vector<int> fragment;  // smallest cell id of the cell's cluster of cohesive bonds
  std::vector<BondFrame> bonds;
  EnergyTotals energies;
  int broken_bonds = 0;
  std::vector<meshes::PlatenContact> platen_contacts;  // active in the step, bottom first
};

// The platen contacts that took part in the last step (Moreau viability), with their forces
// on the cells; bottom platen first, then top, each by cell and vertex (detection's order).
std::vector<meshes::PlatenContact> platen_contacts(const Simulation& simulation);

// `report` is the step just done; `load` and `displacement` as the run defines them;
// `fragment_of_cell` from the run's FragmentFinder at this step.
Frame make_frame(const Simulation& simulation, const StepReport& report, double load,
                 double displacement, const std::vector<int>& fragment_of_cell);

}  // namespace cellbreak::dem
