// The interaction records of a step, chunk by chunk: where each goes in the sweep order
// (place_records); each built in its place (build_records); the sweep bodies and the warm
// start (start_sweep_bodies); after the solve, the velocities back and the laws' end-of-step
// updates (finish_records). Each part of the sweep is handled by the thread that sweeps it,
// so that its records and bodies stay in that core's cache for the whole step, then the
// tail on the calling thread. The results do not depend on the thread count: a record is
// built from the configuration alone, a part's records touch only its own bodies, and the
// step's sums (energies, platen forces) add the records' terms in record order on one
// thread (docs/dem.md, "Speed").
#include <algorithm>
#include <cstdint>

#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/dem/sweep_chunks.hpp"
#include "cellbreak/dem/sweep_order.hpp"
#include "cellbreak/meshes/geometry.hpp"

namespace cellbreak::dem {

using meshes::Vec2;

namespace {

// RecordEnd::flags
constexpr std::uint8_t kEndActive = 1, kEndContact = 2, kEndBottom = 4, kEndTop = 8;

}  // namespace

void Simulation::run_on_parts(const std::function<void(int)>& part_job) {
  pool_->run([this, &part_job](int t) {
    const int parts = settings_.sweep_parts, threads = pool_->threads();
    for (int j = t; j < parts; j += threads) part_job(job_part(j, parts));
  });
}

std::size_t Simulation::chunk_begin(int c) const {
  return c == 0 ? 0 : static_cast<std::size_t>(part_end_[c - 1]);
}

std::size_t Simulation::chunk_end(int c) const {
  return c < settings_.sweep_parts ? static_cast<std::size_t>(part_end_[c]) : records_.size();
}

int Simulation::slot_begin(int c) const {
  return c == 0 ? 0 : part_slot_end_[c - 1];
}

int Simulation::slot_end(int c) const {
  return c < settings_.sweep_parts ? part_slot_end_[c] : bodies_.size();
}

void Simulation::place_records() {
  // Bond points first (two per bond with a live point, in bond order), then the contacts.
  record_part_.clear();
  live_bonds_.clear();
  for (std::size_t b = 0; b < sample_.bonds.size(); ++b) {
    if (!bond_live_[b]) continue;
    live_bonds_.push_back(static_cast<int>(b));
    record_part_.push_back(bond_part_[b]);
    record_part_.push_back(bond_part_[b]);
  }
  for (const ContactPoint& c : contacts_) {
    record_part_.push_back(record_part(part_of_[c.a], part_of_[c.b], settings_.sweep_parts));
  }
  place_for_sweep(record_part_, settings_.sweep_parts, settings_.sweep_streams, record_position_,
                  part_end_, order_scratch_);
  record_source_.resize(record_position_.size());
  for (std::size_t r = 0; r < record_position_.size(); ++r) {
    record_source_[record_position_[r]] = static_cast<int>(r);
  }
  records_.resize(record_part_.size());
}

Interaction Simulation::bond_record(int bond, int end) const {
  const double h = settings_.time_step;
  const meshes::Material& mat = sample_.material;
  const meshes::Bond& b = sample_.bonds[bond];
  const int i = b.cell_i, j = b.cell_j;
  const double ci = cos_m_[i], si = sin_m_[i];
  const double cj = cos_m_[j], sj = sin_m_[j];
  const BondPointState& p = points_[2 * bond + end];
  const Vec2 pi = to_world(xm_[i], ym_[i], ci, si, p.local_i);
  const Vec2 pj = to_world(xm_[j], ym_[j], cj, sj, p.local_j);
  const Vec2 n = rotate_to_world(ci, si, p.normal_i);
  Interaction k;
  k.a = i;
  k.b = j;
  k.bond_point = 2 * bond + end;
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
  return k;
}

Interaction Simulation::contact_record(const ContactPoint& c) const {
  const meshes::Material& mat = sample_.material;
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
  return k;
}

void Simulation::build_chunk(int c) {
  const std::size_t bond_records = 2 * live_bonds_.size();
  for (std::size_t q = chunk_begin(c); q < chunk_end(c); ++q) {
    const std::size_t r = static_cast<std::size_t>(record_source_[q]);
    Interaction k = r < bond_records ? bond_record(live_bonds_[r / 2], static_cast<int>(r % 2))
                                     : contact_record(contacts_[r - bond_records]);
    k.sa = slot_[k.a];
    k.sb = slot_[k.b];
    k.part = record_part(part_of_[k.a], part_of_[k.b], settings_.sweep_parts);
    prepare_interaction(k, bodies_, xm_, ym_);
    relative_velocity(k, bodies_, k.ub_n, k.ub_t);  // the velocities at the step's start
    records_[q] = k;
  }
}

void Simulation::build_records() {
  run_on_parts([this](int c) { build_chunk(c); });
  build_chunk(settings_.sweep_parts);
}

void Simulation::start_sweep_chunk(int c) {
  for (int s = slot_begin(c); s < slot_end(c); ++s) {
    const int i = body_of_slot_[s];
    sweep_bodies_[s] = {bodies_.vx[i],         bodies_.vy[i],         bodies_.omega[i],
                        bodies_.inv_mass_x[i], bodies_.inv_mass_y[i], bodies_.inv_inertia[i]};
  }
  // A part's records touch its own bodies only; the tail's come after every part's, as in
  // one pass over the records in sweep order.
  for (std::size_t q = chunk_begin(c); q < chunk_end(c); ++q) {
    const Interaction& k = records_[q];
    if (k.active && (k.r_n != 0.0 || k.r_t != 0.0)) apply_impulse(k, k.r_n, k.r_t, sweep_bodies_);
  }
}

void Simulation::start_sweep_bodies() {
  sweep_bodies_.resize(static_cast<std::size_t>(bodies_.size()));
  run_on_parts([this](int c) { start_sweep_chunk(c); });
  start_sweep_chunk(settings_.sweep_parts);
}

void Simulation::finish_chunk(int c) {
  for (int s = slot_begin(c); s < slot_end(c); ++s) {
    const int i = body_of_slot_[s];
    bodies_.vx[i] = sweep_bodies_[s].vx;
    bodies_.vy[i] = sweep_bodies_[s].vy;
    bodies_.omega[i] = sweep_bodies_[s].omega;
  }
  const double h = settings_.time_step;
  ChunkTally& tally = chunk_tally_[c];
  tally.regime_changes = tally.broken_points = 0;
  tally.warm.clear();
  // The last step's contact impulses stay readable until the end, for the regime count.
  for (std::size_t q = chunk_begin(c); q < chunk_end(c); ++q) {
    const Interaction& k = records_[q];
    RecordEnd& e = record_end_[q];
    e.flags = 0;
    if (!k.active) {
      if (k.bond_point >= 0) points_[k.bond_point].r_n = points_[k.bond_point].r_t = 0.0;
      continue;
    }
    double ue_n, ue_t;
    relative_velocity(k, bodies_, ue_n, ue_t);
    e.flags = kEndActive;
    e.work = k.r_n * ue_n + k.r_t * ue_t;
    e.impact = -0.5 * (k.r_n * (k.ub_n - ue_n) + k.r_t * (k.ub_t - ue_t));
    e.force = k.r_n / h;
    if (k.a == bodies_.bottom_platen()) e.flags |= kEndBottom;
    if (k.b == bodies_.top_platen()) e.flags |= kEndTop;
    if (k.bond_point >= 0) {
      BondPointState& p = points_[k.bond_point];
      tally.regime_changes += p.regime != k.regime;
      p.regime = k.regime;
    } else {
      const WarmImpulse* w = find_warm(k);
      tally.regime_changes += w == nullptr || w->regime != k.regime;
      tally.warm.push_back({k.a, k.b, k.feature_a, k.feature_b, k.r_n, k.r_t, k.regime});
    }
    if (k.law == PointLaw::kContact) {
      e.flags |= kEndContact;
      if (k.bond_point >= 0) {
        points_[k.bond_point].r_n = k.r_n;
        points_[k.bond_point].r_t = k.r_t;
      }
      continue;
    }
    // Both points of a bond are in one chunk: bond_broken reads this thread's states only.
    if (end_of_step_update(settings_.law, sample_.material, k, ue_n, ue_t, step_,
                           points_[k.bond_point])) {
      ++tally.broken_points;
      bond_live_[k.bond_point / 2] = !bond_broken(k.bond_point / 2);
    }
  }
}

void Simulation::finish_records(StepReport& report) {
  record_end_.resize(records_.size());
  chunk_tally_.resize(static_cast<std::size_t>(settings_.sweep_parts) + 1);
  run_on_parts([this](int c) { finish_chunk(c); });
  finish_chunk(settings_.sweep_parts);
  for (const RecordEnd& e : record_end_) {
    if ((e.flags & kEndActive) == 0) continue;
    energies_.impact += e.impact;
    if ((e.flags & kEndBottom) != 0) report.bottom_force += e.force;
    if ((e.flags & kEndTop) != 0) report.top_force += e.force;
    if ((e.flags & kEndContact) != 0) {
      energies_.friction += -e.work;
    } else {
      energies_.bond += -e.work;
    }
  }
  next_warm_.clear();
  for (const ChunkTally& t : chunk_tally_) {
    report.regime_changes += t.regime_changes;
    report.broken_points_now += t.broken_points;
    next_warm_.insert(next_warm_.end(), t.warm.begin(), t.warm.end());
  }
}

}  // namespace cellbreak::dem
