#include "cellbreak/dem/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <stdexcept>
#include <tuple>

#include "cellbreak/dem/local_problem_dump.hpp"
#include "cellbreak/dem/sweep_order.hpp"
#include "cellbreak/meshes/geometry.hpp"
#include "nlgs_workspace.hpp"
#include "sweep_layout.hpp"

namespace cellbreak::dem {

using meshes::Vec2;

namespace {

bool key_less(int a0, int b0, int fa0, int fb0, int a1, int b1, int fa1, int fb1) {
  return std::tie(a0, b0, fa0, fb0) < std::tie(a1, b1, fa1, fb1);
}

}  // namespace

int sweep_streams_for(const SimulationSettings& settings) {
  if (settings.sweep_streams != 0) return settings.sweep_streams;
  return settings.law == BondLaw::kMohrBrittle ? 1 : 4;
}

NlgsAcceleration acceleration_for(const SimulationSettings& settings) {
  if (settings.acceleration) return *settings.acceleration;
  return settings.law == BondLaw::kMohrBrittle ? NlgsAcceleration::kAnderson
                                               : NlgsAcceleration::kConjugate;
}

Simulation::Simulation(const meshes::Sample& sample, const SimulationSettings& settings)
    : sample_(sample), settings_(settings) {
  settings_.sweep_streams = sweep_streams_for(settings_);
  settings_.nlgs.acceleration = acceleration_for(settings_);
  if (settings_.sweep_parts < 1 || settings_.sweep_parts > 64 || settings_.sweep_streams < 1 ||
      settings_.sweep_streams > 64 || settings_.threads < 1 || settings_.threads > 64) {
    throw std::invalid_argument(
        "Simulation: sweep_parts, sweep_streams and threads must lie in [1, 64]");
  }
  bodies_ = make_bodies(sample_, 1.0);
  const double platen_mass =
      settings_.platen_mass > 0.0 ? settings_.platen_mass : cells_mass(bodies_);
  settings_.platen_mass = platen_mass;
  bodies_.mass_y[bodies_.top_platen()] = platen_mass;
  bodies_.inv_mass_y[bodies_.top_platen()] = 1.0 / platen_mass;
  if (settings_.alert_distance <= 0.0) settings_.alert_distance = 1e-3 * sample_.diameter;
  if (settings_.viability_gap <= 0.0) settings_.viability_gap = 1e-3 * settings_.alert_distance;

  points_.resize(2 * sample_.bonds.size());
  for (std::size_t b = 0; b < sample_.bonds.size(); ++b) {
    const meshes::Bond& bond = sample_.bonds[b];
    for (int end = 0; end < 2; ++end) {
      BondPointState& p = points_[2 * b + end];
      const Vec2 v = sample_.vertices[end == 0 ? bond.v0 : bond.v1];
      p.local_i = v - Vec2{bodies_.x[bond.cell_i], bodies_.y[bond.cell_i]};
      p.local_j = v - Vec2{bodies_.x[bond.cell_j], bodies_.y[bond.cell_j]};
      p.normal_i = bond.normal;
      p.half_length = 0.5 * bond.length;
    }
    pair_bonds_.push_back({bond.cell_i, bond.cell_j, static_cast<int>(b)});
  }
  std::sort(pair_bonds_.begin(), pair_bonds_.end(), [](const PairBond& p, const PairBond& q) {
    return std::tie(p.i, p.j, p.bond) < std::tie(q.i, q.j, q.bond);
  });
  // The bonds of cell i are pair_bonds_[pair_begin_[i], pair_begin_[i + 1]): a lookup scans a
  // cell's few bonds, where a binary search over all of them grew with log N and missed the
  // cache (docs/dem.md, "Detection").
  pair_begin_.assign(static_cast<std::size_t>(bodies_.size()) + 1, 0);
  for (const PairBond& p : pair_bonds_) ++pair_begin_[p.i + 1];
  for (std::size_t k = 1; k < pair_begin_.size(); ++k) pair_begin_[k] += pair_begin_[k - 1];

  // Sweep slots: cells by centroid x (ties by index), then the platens; strips of equal
  // cell counts are the independent parts of the sweep, the platens belong to none
  // (sweep_layout.hpp: a page of empty slots after each part's).
  const int n = bodies_.n_cells;
  std::vector<int> by_x(n);
  for (int c = 0; c < n; ++c) by_x[c] = c;
  std::sort(by_x.begin(), by_x.end(),
            [this](int p, int q) { return std::tie(bodies_.x[p], p) < std::tie(bodies_.x[q], q); });
  const int parts = settings_.sweep_parts;
  part_of_.resize(bodies_.size());
  for (int rank = 0; rank < n; ++rank) {
    part_of_[by_x[rank]] = static_cast<int>(static_cast<std::int64_t>(rank) * parts / n);
  }
  for (int i = n; i < bodies_.size(); ++i) {
    by_x.push_back(i);
    part_of_[i] = parts;
  }
  SweepLayout layout = lay_out_sweep_bodies(by_x, part_of_, parts);
  slot_ = std::move(layout.slot);
  sweep_slots_ = layout.slots;
  bond_part_.resize(sample_.bonds.size());
  for (std::size_t b = 0; b < sample_.bonds.size(); ++b) {
    const meshes::Bond& bond = sample_.bonds[b];
    bond_part_[b] = record_part(part_of_[bond.cell_i], part_of_[bond.cell_j], parts);
  }
  bond_live_.assign(sample_.bonds.size(), 1);
  pool_ = std::make_unique<SweepPool>(settings_.threads);
  nlgs_workspace_ = std::make_unique<NlgsWorkspace>();
}

Simulation::~Simulation() = default;

void Simulation::load_at(int body, double t, double& fx, double& fy, double& m) const {
  fx = fy = m = 0.0;
  for (const ExternalLoad& l : loads_) {
    if (l.body != body) continue;
    fx += l.fx0 + l.fx1 * t;
    fy += l.fy0 + l.fy1 * t;
    m += l.m0 + l.m1 * t;
  }
}

double Simulation::load_size(double t) const {
  double size = 0.0;
  for (int i = 0; i < bodies_.size(); ++i) {
    double fx, fy, m;
    load_at(i, t, fx, fy, m);
    size += std::hypot(fx, fy) + std::abs(m);
  }
  return size;
}

bool Simulation::pair_has_live_bond(int i, int j) const {
  if (i < 0 || i + 1 >= static_cast<int>(pair_begin_.size())) return false;
  for (int k = pair_begin_[i]; k < pair_begin_[i + 1]; ++k) {
    const PairBond& p = pair_bonds_[k];
    if (p.j == j && bond_live_[p.bond]) return true;
  }
  return false;
}

void Simulation::store_record(Interaction& k, std::size_t r) {
  k.sa = slot_[k.a];
  k.sb = slot_[k.b];
  k.part = record_part(part_of_[k.a], part_of_[k.b], settings_.sweep_parts);
  prepare_interaction(k, bodies_, xm_, ym_);
  relative_velocity(k, bodies_, k.ub_n, k.ub_t);  // the velocities at the step's start
  records_[record_position_[r]] = k;
}

std::size_t Simulation::build_bond_records() {
  const double h = settings_.time_step;
  const meshes::Material& mat = sample_.material;
  // Bond points, in the sample's bond order.
  std::size_t r = 0;
  for (std::size_t b = 0; b < sample_.bonds.size(); ++b) {
    if (!bond_live_[b]) continue;
    const meshes::Bond& bond = sample_.bonds[b];
    const int i = bond.cell_i, j = bond.cell_j;
    const double ci = cos_m_[i], si = sin_m_[i];
    const double cj = cos_m_[j], sj = sin_m_[j];
    for (int end = 0; end < 2; ++end) {
      const BondPointState& p = points_[2 * b + end];
      const Vec2 pi = to_world(xm_[i], ym_[i], ci, si, p.local_i);
      const Vec2 pj = to_world(xm_[j], ym_[j], cj, sj, p.local_j);
      const Vec2 n = rotate_to_world(ci, si, p.normal_i);
      Interaction k;
      k.a = i;
      k.b = j;
      k.bond_point = static_cast<int>(2 * b + end);
      k.nx = n.x;
      k.ny = n.y;
      k.px = 0.5 * (pi.x + pj.x);
      k.py = 0.5 * (pi.y + pj.y);
      k.gap = meshes::dot(pj - pi, n);
      if (!p.broken) {
        set_live_point_law(settings_.law, mat, p.half_length, h, k);
        k.r_n = warm_scale_ * p.r_n;
        k.r_t = warm_scale_ * p.r_t;
      } else {
        k.law = PointLaw::kContact;
        k.mu = mat.mu;
        k.active = k.gap <= settings_.viability_gap;
        if (k.active) {
          k.r_n = warm_scale_ * p.r_n;
          k.r_t = warm_scale_ * p.r_t;
        }
      }
      store_record(k, r++);
    }
  }
  return r;
}

void Simulation::detect_step_contacts() {
  DetectionInput in;
  in.vertices = world_;
  in.vertex_begin = bodies_.vertex_begin;
  in.n_cells = bodies_.n_cells;
  in.bottom_body = bodies_.bottom_platen();
  in.top_body = bodies_.top_platen();
  in.bottom_y = ym_[bodies_.bottom_platen()];
  in.top_y = ym_[bodies_.top_platen()];
  in.bottom_platen = settings_.bottom_platen;
  in.top_platen = settings_.top_platen;
  in.alert = settings_.alert_distance;
  in.parallel_sine = settings_.parallel_sine;
  detect_contacts(
      in, [this](int i, int j) { return pair_has_live_bond(i, j); }, contacts_,
      &detection_scratch_);
}

void Simulation::place_records() {
  // Bond points first (two per bond with a live point, in bond order), then the contacts.
  record_part_.clear();
  for (std::size_t b = 0; b < sample_.bonds.size(); ++b) {
    if (!bond_live_[b]) continue;
    record_part_.push_back(bond_part_[b]);
    record_part_.push_back(bond_part_[b]);
  }
  for (const ContactPoint& c : contacts_) {
    record_part_.push_back(record_part(part_of_[c.a], part_of_[c.b], settings_.sweep_parts));
  }
  place_for_sweep(record_part_, settings_.sweep_parts, settings_.sweep_streams, record_position_,
                  part_end_, order_scratch_);
  records_.resize(record_part_.size());
}

void Simulation::build_contact_records(std::size_t first) {
  const meshes::Material& mat = sample_.material;
  std::size_t r = first;
  for (const ContactPoint& c : contacts_) {
    Interaction k;
    k.a = c.a;
    k.b = c.b;
    k.feature_a = c.feature_a;
    k.feature_b = c.feature_b;
    k.law = PointLaw::kContact;
    const bool platen = c.a >= bodies_.n_cells || c.b >= bodies_.n_cells;
    k.mu = platen ? sample_.loading.platen_friction : mat.mu;
    k.nx = c.normal.x;
    k.ny = c.normal.y;
    k.px = c.point.x;
    k.py = c.point.y;
    k.gap = c.gap;
    k.active = c.gap <= settings_.viability_gap;
    if (k.active) {
      const WarmImpulse* w = find_warm(k);
      if (w != nullptr) {
        k.r_n = warm_scale_ * w->r_n;
        k.r_t = warm_scale_ * w->r_t;
      }
    }
    store_record(k, r++);
  }
}

const WarmImpulse* Simulation::find_warm(const Interaction& k) const {
  auto it = std::lower_bound(
      warm_.begin(), warm_.end(), k, [](const WarmImpulse& w, const Interaction& q) {
        return key_less(w.a, w.b, w.fa, w.fb, q.a, q.b, q.feature_a, q.feature_b);
      });
  if (it != warm_.end() && it->a == k.a && it->b == k.b && it->fa == k.feature_a &&
      it->fb == k.feature_b) {
    return &*it;
  }
  return nullptr;
}

void Simulation::predict_configuration() {
  const double h = settings_.time_step;
  const double theta = settings_.theta;
  const int nb = bodies_.size();
  vbx_ = bodies_.vx;
  vby_ = bodies_.vy;
  vbw_ = bodies_.omega;
  xm_.resize(nb);
  ym_.resize(nb);
  am_.resize(nb);
  for (int i = 0; i < nb; ++i) {
    xm_[i] = bodies_.x[i] + (1.0 - theta) * h * vbx_[i];
    ym_[i] = bodies_.y[i] + (1.0 - theta) * h * vby_[i];
    am_[i] = bodies_.angle[i] + (1.0 - theta) * h * vbw_[i];
  }
  world_.resize(bodies_.local.size());
  cos_m_.resize(nb);
  sin_m_.resize(nb);
  for (int i = 0; i < nb; ++i) {
    cos_m_[i] = std::cos(am_[i]);
    sin_m_[i] = std::sin(am_[i]);
  }
  for (int c = 0; c < bodies_.n_cells; ++c) {
    const double co = cos_m_[c], si = sin_m_[c];
    for (int v = bodies_.vertex_begin[c]; v < bodies_.vertex_begin[c + 1]; ++v) {
      world_[v] = to_world(xm_[c], ym_[c], co, si, bodies_.local[v]);
    }
  }
}

void Simulation::compute_warm_scale(double t_theta) {
  warm_scale_ = 1.0;
  if (settings_.scale_warm_start && step_ > 0) {
    const double now = load_size(t_theta);
    if (now > 0.0 && last_load_size_ > 0.0) warm_scale_ = now / last_load_size_;
  }
}

void Simulation::apply_free_velocities(double t_theta) {
  const double h = settings_.time_step;
  for (int i = 0; i < bodies_.size(); ++i) {
    double fx, fy, m;
    load_at(i, t_theta, fx, fy, m);
    bodies_.vx[i] += h * bodies_.inv_mass_x[i] * fx;
    bodies_.vy[i] += h * bodies_.inv_mass_y[i] * fy;
    bodies_.omega[i] += h * bodies_.inv_inertia[i] * m;
  }
}

NlgsStats Simulation::solve_records() {
  // The sweep bodies in slot order, the warm start applied to them, NLGS, and back.
  const int nb = bodies_.size();
  sweep_bodies_.resize(sweep_slots_);  // the empty slots stay zero: no record touches them
  for (int i = 0; i < nb; ++i) {
    sweep_bodies_[slot_[i]] = {bodies_.vx[i],         bodies_.vy[i],
                               bodies_.omega[i],      bodies_.inv_mass_x[i],
                               bodies_.inv_mass_y[i], bodies_.inv_inertia[i]};
  }
  for (const Interaction& k : records_) {
    if (k.active && (k.r_n != 0.0 || k.r_t != 0.0)) apply_impulse(k, k.r_n, k.r_t, sweep_bodies_);
  }
  const NlgsStats stats =
      solve_nlgs(records_, sweep_bodies_, part_end_, settings_.nlgs,
                 pool_->threads() > 1 ? pool_.get() : nullptr, nlgs_workspace_.get());
  for (int i = 0; i < nb; ++i) {
    const SweepBody& s = sweep_bodies_[slot_[i]];
    bodies_.vx[i] = s.vx;
    bodies_.vy[i] = s.vy;
    bodies_.omega[i] = s.omega;
  }
  return stats;
}

void Simulation::accumulate_external_work(double t_theta) {
  const double h = settings_.time_step;
  for (int i = 0; i < bodies_.size(); ++i) {
    double fx, fy, m;
    load_at(i, t_theta, fx, fy, m);
    energies_.external_work += 0.5 * h *
                               (fx * (vbx_[i] + bodies_.vx[i]) + fy * (vby_[i] + bodies_.vy[i]) +
                                m * (vbw_[i] + bodies_.omega[i]));
  }
}

void Simulation::update_points_and_energies(StepReport& report) {
  const double h = settings_.time_step;
  // The contacts' impulses are gathered in the same pass (the records are read once: at
  // N0 = 6 400 they are 9 MB, past the L2 cache); the last step's stay readable until the
  // end, for the regime count.
  next_warm_.clear();
  for (const Interaction& k : records_) {
    if (!k.active) {
      if (k.bond_point >= 0) points_[k.bond_point].r_n = points_[k.bond_point].r_t = 0.0;
      continue;
    }
    double ue_n, ue_t;
    relative_velocity(k, bodies_, ue_n, ue_t);
    const double end_work = k.r_n * ue_n + k.r_t * ue_t;
    energies_.impact += -0.5 * (k.r_n * (k.ub_n - ue_n) + k.r_t * (k.ub_t - ue_t));
    if (k.a == bodies_.bottom_platen()) report.bottom_force += k.r_n / h;
    if (k.b == bodies_.top_platen()) report.top_force += k.r_n / h;
    if (k.bond_point >= 0) {
      BondPointState& p = points_[k.bond_point];
      report.regime_changes += p.regime != k.regime;
      p.regime = k.regime;
    } else {
      const WarmImpulse* w = find_warm(k);
      report.regime_changes += w == nullptr || w->regime != k.regime;
      next_warm_.push_back({k.a, k.b, k.feature_a, k.feature_b, k.r_n, k.r_t, k.regime});
    }
    if (k.law == PointLaw::kContact) {
      energies_.friction += -end_work;
      if (k.bond_point >= 0) {
        points_[k.bond_point].r_n = k.r_n;
        points_[k.bond_point].r_t = k.r_t;
      }
      continue;
    }
    energies_.bond += -end_work;
    if (end_of_step_update(settings_.law, sample_.material, k, ue_n, ue_t, step_,
                           points_[k.bond_point])) {
      ++report.broken_points_now;
      bond_live_[k.bond_point / 2] = !bond_broken(k.bond_point / 2);
    }
  }
}

void Simulation::cache_contact_impulses() {
  // Each record carries its own key: no pairing by position with the detector's output.
  std::swap(warm_, next_warm_);
  std::sort(warm_.begin(), warm_.end(), [](const WarmImpulse& p, const WarmImpulse& q) {
    return key_less(p.a, p.b, p.fa, p.fb, q.a, q.b, q.fa, q.fb);
  });
}

void Simulation::advance_configuration() {
  const double h = settings_.time_step;
  const double theta = settings_.theta;
  double kinetic = 0.0;
  for (int i = 0; i < bodies_.size(); ++i) {
    bodies_.x[i] = xm_[i] + theta * h * bodies_.vx[i];
    bodies_.y[i] = ym_[i] + theta * h * bodies_.vy[i];
    bodies_.angle[i] = am_[i] + theta * h * bodies_.omega[i];
    kinetic += 0.5 * (bodies_.mass_x[i] * bodies_.vx[i] * bodies_.vx[i] +
                      bodies_.mass_y[i] * bodies_.vy[i] * bodies_.vy[i] +
                      bodies_.inertia[i] * bodies_.omega[i] * bodies_.omega[i]);
  }
  energies_.kinetic = kinetic;
  time_ += h;
  ++step_;
}

StepReport Simulation::step(std::ostream* dump) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const double t_theta = time_ + settings_.theta * settings_.time_step;
  StepReport report;
  predict_configuration();
  compute_warm_scale(t_theta);
  detect_step_contacts();
  place_records();
  build_contact_records(build_bond_records());
  apply_free_velocities(t_theta);
  if (dump != nullptr) write_local_problem(*dump, step_, *this, records_);
  const auto nlgs_start = Clock::now();
  report.nlgs = solve_records();
  report.nlgs_seconds = std::chrono::duration<double>(Clock::now() - nlgs_start).count();
  if (dump != nullptr) write_local_solution(*dump, records_, report.nlgs);
  accumulate_external_work(t_theta);
  update_points_and_energies(report);
  cache_contact_impulses();
  last_load_size_ = load_size(t_theta);
  advance_configuration();
  report.other_seconds =
      std::chrono::duration<double>(Clock::now() - start).count() - report.nlgs_seconds;
  return report;
}

SimulationSnapshot Simulation::snapshot() const {
  return {bodies_, points_, records_, part_end_, warm_, energies_, time_, step_, last_load_size_};
}

void Simulation::restore(const SimulationSnapshot& s) {
  bodies_ = s.bodies;
  points_ = s.points;
  for (std::size_t b = 0; b < bond_live_.size(); ++b) {
    bond_live_[b] = !bond_broken(static_cast<int>(b));
  }
  records_ = s.records;
  part_end_ = s.part_end;
  warm_ = s.warm;
  energies_ = s.energies;
  time_ = s.time;
  step_ = s.step;
  last_load_size_ = s.last_load_size;
}

}  // namespace cellbreak::dem
