#include "cellbreak/dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <tuple>

#include "cellbreak/dem/local_problem_dump.hpp"
#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::dem {

using meshes::Vec2;

namespace {

Vec2 rotate(double c, double s, Vec2 r) {
  return {c * r.x - s * r.y, s * r.x + c * r.y};
}

bool key_less(int a0, int b0, int fa0, int fb0, int a1, int b1, int fa1, int fb1) {
  return std::tie(a0, b0, fa0, fb0) < std::tie(a1, b1, fa1, fb1);
}

}  // namespace

Simulation::Simulation(const meshes::Sample& sample, const SimulationSettings& settings)
    : sample_(sample), settings_(settings) {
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
}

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
  auto it = std::lower_bound(pair_bonds_.begin(), pair_bonds_.end(), std::make_pair(i, j),
                             [](const PairBond& p, const std::pair<int, int>& k) {
                               return std::tie(p.i, p.j) < std::tie(k.first, k.second);
                             });
  for (; it != pair_bonds_.end() && it->i == i && it->j == j; ++it) {
    if (!bond_broken(it->bond)) return true;
  }
  return false;
}

int Simulation::broken_bond_count() const {
  int n = 0;
  for (std::size_t b = 0; b < sample_.bonds.size(); ++b) n += bond_broken(static_cast<int>(b));
  return n;
}

void Simulation::build_records() {
  const double h = settings_.time_step;
  const meshes::Material& mat = sample_.material;
  records_.clear();
  // Bond points, in the sample's bond order.
  for (std::size_t b = 0; b < sample_.bonds.size(); ++b) {
    if (bond_broken(static_cast<int>(b))) continue;
    const meshes::Bond& bond = sample_.bonds[b];
    const int i = bond.cell_i, j = bond.cell_j;
    const double ci = std::cos(am_[i]), si = std::sin(am_[i]);
    const double cj = std::cos(am_[j]), sj = std::sin(am_[j]);
    for (int end = 0; end < 2; ++end) {
      const BondPointState& p = points_[2 * b + end];
      const Vec2 pi = to_world(xm_[i], ym_[i], ci, si, p.local_i);
      const Vec2 pj = to_world(xm_[j], ym_[j], cj, sj, p.local_j);
      const Vec2 n = rotate(ci, si, p.normal_i);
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
        k.law = point_law(settings_.law);
        k.cap_n = mat.cn * p.half_length * h;
        k.cap_t = mat.ct * p.half_length * h;
        k.mu = settings_.law == BondLaw::kMohrBrittle ? mat.ct / mat.cn : 0.0;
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
      prepare_interaction(k, bodies_, xm_, ym_);
      records_.push_back(k);
    }
  }
  // Detected contacts.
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
      in, [this](int i, int j) { return pair_has_live_bond(i, j); }, contacts_);
  for (const ContactPoint& c : contacts_) {
    Interaction k;
    k.a = c.a;
    k.b = c.b;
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
      auto it =
          std::lower_bound(warm_.begin(), warm_.end(), c, [](const Warm& w, const ContactPoint& q) {
            return key_less(w.a, w.b, w.fa, w.fb, q.a, q.b, q.feature_a, q.feature_b);
          });
      if (it != warm_.end() && it->a == c.a && it->b == c.b && it->fa == c.feature_a &&
          it->fb == c.feature_b) {
        k.r_n = warm_scale_ * it->r_n;
        k.r_t = warm_scale_ * it->r_t;
      }
    }
    prepare_interaction(k, bodies_, xm_, ym_);
    records_.push_back(k);
  }
}

StepReport Simulation::step(std::ostream* dump) {
  const double h = settings_.time_step;
  const double theta = settings_.theta;
  const int nb = bodies_.size();
  StepReport report;

  // Begin-of-step velocities and the predicted configuration q_m.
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
  for (int c = 0; c < bodies_.n_cells; ++c) {
    const double co = std::cos(am_[c]), si = std::sin(am_[c]);
    for (int v = bodies_.vertex_begin[c]; v < bodies_.vertex_begin[c + 1]; ++v) {
      world_[v] = to_world(xm_[c], ym_[c], co, si, bodies_.local[v]);
    }
  }
  warm_scale_ = 1.0;
  if (settings_.scale_warm_start && step_ > 0) {
    const double now = load_size(time_ + theta * h);
    const double before = load_size(time_ - h + theta * h);
    if (now > 0.0 && before > 0.0) warm_scale_ = now / before;
  }
  build_records();
  for (Interaction& k : records_) relative_velocity(k, bodies_, k.ub_n, k.ub_t);

  // Free velocities: v + h M^-1 F_theta.
  const double t_theta = time_ + theta * h;
  for (int i = 0; i < nb; ++i) {
    double fx, fy, m;
    load_at(i, t_theta, fx, fy, m);
    bodies_.vx[i] += h * bodies_.inv_mass_x[i] * fx;
    bodies_.vy[i] += h * bodies_.inv_mass_y[i] * fy;
    bodies_.omega[i] += h * bodies_.inv_inertia[i] * m;
  }
  if (dump != nullptr) write_local_problem(*dump, step_, *this, records_);
  // Warm start: the previous step's impulses.
  for (const Interaction& k : records_) {
    if (k.active && (k.r_n != 0.0 || k.r_t != 0.0)) apply_impulse(k, k.r_n, k.r_t, bodies_);
  }
  report.nlgs = solve_nlgs(records_, bodies_, settings_.nlgs);
  if (dump != nullptr) write_local_solution(*dump, records_, report.nlgs);

  // End of step: energies, law updates, reactions, warm-start cache.
  for (int i = 0; i < nb; ++i) {
    double fx, fy, m;
    load_at(i, t_theta, fx, fy, m);
    energies_.external_work += 0.5 * h *
                               (fx * (vbx_[i] + bodies_.vx[i]) + fy * (vby_[i] + bodies_.vy[i]) +
                                m * (vbw_[i] + bodies_.omega[i]));
  }
  warm_.clear();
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
    if (k.law == PointLaw::kContact) {
      energies_.friction += -end_work;
      if (k.bond_point >= 0) {
        points_[k.bond_point].r_n = k.r_n;
        points_[k.bond_point].r_t = k.r_t;
      } else {
        warm_.push_back({k.a, k.b, 0, 0, k.r_n, k.r_t});
      }
      continue;
    }
    energies_.bond += -end_work;
    if (end_of_step_update(settings_.law, sample_.material, k, ue_n, ue_t, step_,
                           points_[k.bond_point])) {
      ++report.broken_points_now;
    }
  }
  // Keys of the warm-start cache (same order as the detected contacts in records_).
  {
    std::size_t w = 0;
    const std::size_t first_contact = records_.size() - contacts_.size();
    for (std::size_t r = first_contact; r < records_.size(); ++r) {
      if (!records_[r].active) continue;
      const ContactPoint& c = contacts_[r - first_contact];
      warm_[w].a = c.a;
      warm_[w].b = c.b;
      warm_[w].fa = c.feature_a;
      warm_[w].fb = c.feature_b;
      ++w;
    }
    std::sort(warm_.begin(), warm_.end(), [](const Warm& p, const Warm& q) {
      return key_less(p.a, p.b, p.fa, p.fb, q.a, q.b, q.fa, q.fb);
    });
  }
  // q = q_m + theta h v_end
  double kinetic = 0.0;
  for (int i = 0; i < nb; ++i) {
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
  return report;
}

std::vector<Vec2> Simulation::bond_forces() const {
  std::vector<Vec2> f(sample_.bonds.size());
  const double h = settings_.time_step;
  for (const Interaction& k : records_) {
    if (!k.active) continue;
    int bond = -1;
    if (k.bond_point >= 0) {
      bond = k.bond_point / 2;
    } else if (k.a < bodies_.n_cells && k.b < bodies_.n_cells) {
      const int i = std::min(k.a, k.b), j = std::max(k.a, k.b);
      auto it = std::lower_bound(pair_bonds_.begin(), pair_bonds_.end(), std::make_pair(i, j),
                                 [](const PairBond& p, const std::pair<int, int>& q) {
                                   return std::tie(p.i, p.j) < std::tie(q.first, q.second);
                                 });
      if (it == pair_bonds_.end() || it->i != i || it->j != j) continue;
      bond = it->bond;
    } else {
      continue;
    }
    // Impulse on b is r; the force on cell i = sample.cell_i.
    const Vec2 r{(k.r_n * k.nx - k.r_t * k.ny) / h, (k.r_n * k.ny + k.r_t * k.nx) / h};
    const double sign = k.a == sample_.bonds[bond].cell_i ? -1.0 : 1.0;
    f[bond] = f[bond] + sign * r;
  }
  return f;
}

void Simulation::bond_geometry(int bond, Vec2& p0, Vec2& p1, Vec2& normal) const {
  const meshes::Bond& b = sample_.bonds[bond];
  const int i = b.cell_i;
  const double c = std::cos(bodies_.angle[i]), s = std::sin(bodies_.angle[i]);
  p0 = to_world(bodies_.x[i], bodies_.y[i], c, s, points_[2 * bond].local_i);
  p1 = to_world(bodies_.x[i], bodies_.y[i], c, s, points_[2 * bond + 1].local_i);
  normal = rotate(c, s, points_[2 * bond].normal_i);
}

}  // namespace cellbreak::dem
