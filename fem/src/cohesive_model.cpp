// The deal.II model of the load path: triangulation with duplicated grain vertices, face
// pairs matched geometrically, interface and platen terms, Newton-Raphson, the linear solves
// (the direct one in root_direct_solver.cpp), stress evaluation and the .vtu writer. dim = 2.
#include "cohesive_model.hpp"

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/petsc_precondition.h>
#include <deal.II/lac/petsc_solver.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "root_direct_solver.hpp"

namespace cellbreak::fem {

using namespace dealii;

// ---------------------------------------------------------------------------------------
// MPI session

struct MpiSession::Impl {
  int argc = 1;
  char name[16] = "cellbreak";
  char* argv_storage[2] = {name, nullptr};
  char** argv = argv_storage;
  // One thread: the machines are shared and MPI gives the parallelism.
  Utilities::MPI::MPI_InitFinalize mpi{argc, argv, 1};
};

MpiSession::MpiSession() : impl_(std::make_unique<Impl>()) {}
MpiSession::~MpiSession() = default;
int MpiSession::rank() const {
  return static_cast<int>(Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
}
int MpiSession::size() const {
  return static_cast<int>(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD));
}

// ---------------------------------------------------------------------------------------

namespace {

using CellIterator = DoFHandler<2>::active_cell_iterator;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Assembly grid: every local contribution is rounded to a multiple of a power of two
// (2^-44 of its scale), so that sums of such numbers are exact in double precision and
// therefore independent of the order in which the ranks add them; the rounding is far below
// the Newton tolerance (see validate()).
double grid_quantum(double scale) {
  return std::ldexp(1.0, std::ilogb(scale) - 44);
}
double on_grid(double value, double quantum) {
  return std::nearbyint(value / quantum) * quantum;
}
void round_to_grid(Vector<double>& v, double quantum) {
  for (auto& x : v) x = on_grid(x, quantum);
}
void round_to_grid(FullMatrix<double>& m, double quantum) {
  for (auto& x : m) x = on_grid(x, quantum);
}

// Two boundary faces of different grains on the same segment: side 0 is the lower grain
// (cell_i of the bond), whose outward normal is the bond normal.
struct FacePair {
  CellIterator cell0;
  CellIterator cell1;
  unsigned int face0 = 0;
  unsigned int face1 = 0;
  int bond = -1;
  std::vector<unsigned int> match;  // side-0 point q -> side-1 point match[q]
};

struct OuterFace {
  CellIterator cell;
  unsigned int face = 0;
  int platen = 0;  // +1 faces the top platen, -1 the bottom one
};

struct PlatenPoint {
  double slip = 0.0;                            // friction reference position of u_x
  double pressure = 0.0;                        // normal force per unit length (compression > 0)
  double shear = 0.0;                           // f_x on the body per unit length
  ContactRegime regime = ContactRegime::kOpen;  // kOpen: not touching the platen
};

SymmetricTensor<4, 2> plane_stress_tensor(double young, double poisson) {
  const double lambda = young * poisson / (1.0 - poisson * poisson);
  const double mu = young / (2.0 * (1.0 + poisson));
  SymmetricTensor<4, 2> c;
  for (unsigned int i = 0; i < 2; ++i)
    for (unsigned int j = 0; j < 2; ++j)
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int l = 0; l < 2; ++l)
          c[i][j][k][l] = (i == j && k == l ? lambda : 0.0) + (i == k && j == l ? mu : 0.0) +
                          (i == l && j == k ? mu : 0.0);
  return c;
}

// sigma_xx, sigma_yy, sigma_xy and von Mises (plane stress) from displacement gradients.
class StressPostprocessor : public DataPostprocessor<2> {
 public:
  explicit StressPostprocessor(const SymmetricTensor<4, 2>& c) : c_(c) {}
  void evaluate_vector_field(const DataPostprocessorInputs::Vector<2>& inputs,
                             std::vector<Vector<double>>& computed) const override {
    for (unsigned int q = 0; q < inputs.solution_gradients.size(); ++q) {
      SymmetricTensor<2, 2> strain;
      const auto& g = inputs.solution_gradients[q];
      strain[0][0] = g[0][0];
      strain[1][1] = g[1][1];
      strain[0][1] = 0.5 * (g[0][1] + g[1][0]);
      const SymmetricTensor<2, 2> s = c_ * strain;
      computed[q][0] = s[0][0];
      computed[q][1] = s[1][1];
      computed[q][2] = s[0][1];
      computed[q][3] = std::sqrt(s[0][0] * s[0][0] - s[0][0] * s[1][1] + s[1][1] * s[1][1] +
                                 3.0 * s[0][1] * s[0][1]);
    }
  }
  std::vector<std::string> get_names() const override {
    return {"stress_xx", "stress_yy", "stress_xy", "von_mises"};
  }
  std::vector<DataComponentInterpretation::DataComponentInterpretation>
  get_data_component_interpretation() const override {
    return std::vector<DataComponentInterpretation::DataComponentInterpretation>(
        4, DataComponentInterpretation::component_is_scalar);
  }
  UpdateFlags get_needed_update_flags() const override { return update_gradients; }

 private:
  SymmetricTensor<4, 2> c_;
};

}  // namespace

// ---------------------------------------------------------------------------------------

struct CohesiveModel::Impl {
  explicit Impl(const ModelSetup& setup);

  void build_triangulation(const ModelSetup& setup);
  void find_face_pairs(const std::vector<meshes::Bond>& bonds);
  void setup_system();
  void compute_bulk_matrices();
  void assemble(bool with_matrix);
  void solve_linear(const Vector<double>& rhs_full, Vector<double>& solution_full);
  void gather(const PETScWrappers::MPI::Vector& v, Vector<double>& full);
  void apply_edge_values();
  void rebuild_matrix();
  NewtonReport newton(bool lateral, double expansion);
  double residual_norm() const;
  bool residual_ok(double norm) const {
    return std::isfinite(norm) && norm <= parameters.newton_tolerance * force_scale;
  }

  MPI_Comm comm = MPI_COMM_WORLD;
  FemParameters parameters;
  meshes::Material material;
  InterfaceLaw law;
  double penalty = 0.0;      // K = alpha E / dcl (interfaces and platens)
  double strength = 1.0;     // Pa, for the force scale
  double force_scale = 1.0;  // N: Newton converges when |residual| <= tolerance * force_scale
  double grounding = 0.0;    // tiny diagonal added to the tangent only (floating fragments)
  SymmetricTensor<4, 2> elasticity;

  parallel::shared::Triangulation<2> triangulation;
  FESystem<2> fe;
  MappingQ<2> mapping{1};
  DoFHandler<2> dof_handler;
  QGauss<2> cell_quadrature;
  QGaussLobatto<1> face_quadrature;
  IndexSet owned;
  IndexSet ghosts;
  AffineConstraints<double> constraints;

  std::vector<FacePair> pairs;
  std::vector<OuterFace> outer;
  std::vector<double> pair_weight;                // JxW per pair point, reference configuration
  std::vector<double> outer_weight;               // JxW per outer-face point
  std::vector<FullMatrix<double>> bulk_matrices;  // by active cell index

  PETScWrappers::MPI::SparseMatrix matrix;
  PETScWrappers::MPI::Vector residual;
  PETScWrappers::MPI::Vector residual_lambda;
  Vector<double> residual_full;  // replicated on every rank, deal.II numbering
  Vector<double> residual_lambda_full;
  PETScWrappers::MPI::Vector ghosted;             // gather(): owned + all others as ghosts
  std::vector<types::global_dof_index> all_dofs;  // 0 .. n_dofs - 1
  double force_quantum = 1.0;                     // assembly grid of the residuals (N)
  double stiffness_quantum = 1.0;                 // assembly grid of the tangent (N/m)

  // Partition-independent dof order (residual norm) and the rank-0 direct solver that uses
  // it, so that N ranks repeat the serial run bit for bit.
  std::vector<types::global_dof_index> dof_order;
  std::unique_ptr<RootDirectSolver> direct;                   // --solver mumps
  std::unique_ptr<PETScWrappers::PreconditionBoomerAMG> amg;  // --solver cg-amg

  // Loading.
  bool platens = true;
  double friction = 0.4;
  double top0 = 0.0;
  double bottom0 = 0.0;
  types::global_dof_index left_dof = 0;
  types::global_dof_index right_dof = 0;
  std::vector<types::global_dof_index> fixed_dofs;
  std::vector<std::pair<types::global_dof_index, unsigned int>> driven_dofs;
  meshes::Vec2 direction;

  // State: current iterate / trial, and committed.
  Vector<double> u;
  Vector<double> u_committed;
  double lambda = 0.0;
  double lambda_committed = 0.0;
  double control_weight = 0.0;  // control: lateral expansion + control_weight * lambda
  std::vector<InterfacePointState> committed;
  std::vector<InterfacePointState> committed_previous;  // IMPL-EX: the step before
  bool implex = true;
  // CG needs a symmetric positive tangent: with --solver cg-amg the sliding friction's coupling
  // of the tangential force to the normal jump (non-symmetric) is left out of the Newton
  // matrix; the residual is unchanged, so converged states are too.
  bool symmetric_tangent = false;
  double step_size = 0.0;       // this step's pseudo-time increment
  double last_step_size = 0.0;  // the last committed step's
  std::vector<InterfaceResponse> trial;
  std::vector<PlatenPoint> platen_committed;
  std::vector<PlatenPoint> platen_previous;  // IMPL-EX: the step before
  std::vector<PlatenPoint> platen_trial;
  double top_force = 0.0;
  double bottom_force = 0.0;
  double viscous = 0.0;
  double platen_friction = 0.0;
  SolverStatistics statistics;
};

CohesiveModel::Impl::Impl(const ModelSetup& setup)
    : parameters(setup.parameters),
      material(setup.material),
      triangulation(MPI_COMM_WORLD),
      fe(FE_Q<2>(static_cast<unsigned int>(setup.parameters.degree)), 2),
      cell_quadrature(static_cast<unsigned int>(setup.parameters.degree) + 1),
      face_quadrature(static_cast<unsigned int>(setup.parameters.degree) + 1) {
  penalty = parameters.alpha * material.young / setup.cell_size;
  stiffness_quantum = grid_quantum(parameters.alpha * material.young);  // K dcl
  law.cn = material.cn;
  law.ct = material.ct;
  law.gc = 2.0 * material.gamma;
  law.mu = material.mu;
  law.stiffness = penalty;
  law.drop_fraction = parameters.drop_fraction;
  law.viscosity = parameters.viscosity;
  implex = parameters.integration == "implex";
  symmetric_tangent = parameters.solver == "cg-amg";
  elasticity = plane_stress_tensor(material.young, material.poisson);
  grounding = 1e-9 * material.young;
  build_triangulation(setup);
  dof_handler.reinit(triangulation);
  dof_handler.distribute_dofs(fe);
  DoFRenumbering::subdomain_wise(dof_handler);
  find_face_pairs(setup.bonds);
  setup_system();
  compute_bulk_matrices();
}

void CohesiveModel::Impl::build_triangulation(const ModelSetup& setup) {
  const auto& mesh = setup.mesh;
  std::vector<Point<2>> vertices;
  vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) vertices.emplace_back(v.x, v.y);
  std::vector<CellData<2>> cells(mesh.quads.size());
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    const auto& quad = mesh.quads[q];  // counter-clockwise -> deal.II lexicographic
    cells[q].vertices = {static_cast<unsigned int>(quad[0]), static_cast<unsigned int>(quad[1]),
                         static_cast<unsigned int>(quad[3]), static_cast<unsigned int>(quad[2])};
    cells[q].material_id = static_cast<types::material_id>(mesh.quad_cell[q]);
  }
  SubCellData subcell_data;
  if (setup.single_grain) {
    std::vector<unsigned int> considered;
    GridTools::delete_duplicated_vertices(vertices, cells, subcell_data, considered);
    GridTools::delete_unused_vertices(vertices, cells, subcell_data);
  }
  GridTools::consistently_order_cells(cells);
  triangulation.create_triangulation(vertices, cells, subcell_data);
}

void CohesiveModel::Impl::find_face_pairs(const std::vector<meshes::Bond>& bonds) {
  struct BoundaryFace {
    CellIterator cell;
    unsigned int face;
    Point<2> a;
    Point<2> b;
    Point<2> middle;
  };
  std::vector<BoundaryFace> faces;
  double extent = 0.0;
  for (const auto& cell : dof_handler.active_cell_iterators())
    for (const unsigned int f : cell->face_indices())
      if (cell->face(f)->at_boundary()) {
        const Point<2> a = cell->face(f)->vertex(0);
        const Point<2> b = cell->face(f)->vertex(1);
        faces.push_back({cell, f, a, b, 0.5 * (a + b)});
        extent = std::max({extent, std::abs(a[0]), std::abs(a[1])});
      }
  // Matched geometrically: same end points (either order) within a tolerance far below
  // any edge length and far above round-off.
  const double tolerance = 1e-9 * std::max(extent, 1e-300);
  std::vector<std::size_t> order(faces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return faces[i].middle[0] < faces[j].middle[0] ||
           (faces[i].middle[0] == faces[j].middle[0] && faces[i].middle[1] < faces[j].middle[1]);
  });
  std::map<std::pair<int, int>, int> bond_of;
  for (std::size_t b = 0; b < bonds.size(); ++b)
    bond_of[{std::min(bonds[b].cell_i, bonds[b].cell_j),
             std::max(bonds[b].cell_i, bonds[b].cell_j)}] = static_cast<int>(b);
  std::vector<bool> used(faces.size(), false);
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const std::size_t i = order[oi];
    if (used[i]) continue;
    for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
      const std::size_t j = order[oj];
      if (faces[j].middle[0] - faces[i].middle[0] > tolerance) break;
      if (used[j] || faces[i].middle.distance(faces[j].middle) > tolerance) continue;
      const bool same = faces[i].a.distance(faces[j].a) <= tolerance &&
                        faces[i].b.distance(faces[j].b) <= tolerance;
      const bool reversed = faces[i].a.distance(faces[j].b) <= tolerance &&
                            faces[i].b.distance(faces[j].a) <= tolerance;
      if (!same && !reversed) continue;
      const int gi = static_cast<int>(faces[i].cell->material_id());
      const int gj = static_cast<int>(faces[j].cell->material_id());
      if (gi == gj) throw std::logic_error("fem: two faces of one grain coincide");
      const auto found = bond_of.find({std::min(gi, gj), std::max(gi, gj)});
      if (found == bond_of.end())
        throw InputError("sample: bonds: cells " + std::to_string(std::min(gi, gj)) + " and " +
                         std::to_string(std::max(gi, gj)) + " share an edge but have no bond");
      const auto& lo = gi < gj ? faces[i] : faces[j];
      const auto& hi = gi < gj ? faces[j] : faces[i];
      pairs.push_back({lo.cell, hi.cell, lo.face, hi.face, found->second, {}});
      used[i] = used[j] = true;
      break;
    }
  }
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (!used[i]) outer.push_back({faces[i].cell, faces[i].face, faces[i].middle[1] >= 0 ? 1 : -1});

  // Quadrature points of the two sides matched by coordinates (a reversed pair lists side
  // 1's points in the opposite order).
  FEFaceValues<2> side0(mapping, fe, face_quadrature, update_quadrature_points | update_JxW_values);
  FEFaceValues<2> side1(mapping, fe, face_quadrature, update_quadrature_points);
  const unsigned int nq = face_quadrature.size();
  for (auto& pair : pairs) {
    side0.reinit(pair.cell0, pair.face0);
    side1.reinit(pair.cell1, pair.face1);
    pair.match.resize(nq);
    for (unsigned int q = 0; q < nq; ++q) {
      unsigned int best = 0;
      double best_distance = std::numeric_limits<double>::max();
      for (unsigned int r = 0; r < nq; ++r) {
        const double d = side0.quadrature_point(q).distance(side1.quadrature_point(r));
        if (d < best_distance) {
          best_distance = d;
          best = r;
        }
      }
      if (best_distance > tolerance)
        throw std::logic_error("fem: interface quadrature points do not coincide");
      pair.match[q] = best;
      pair_weight.push_back(side0.JxW(q));
    }
  }
  FEFaceValues<2> boundary(mapping, fe, face_quadrature, update_JxW_values);
  for (const auto& face : outer) {
    boundary.reinit(face.cell, face.face);
    for (unsigned int q = 0; q < nq; ++q) outer_weight.push_back(boundary.JxW(q));
  }
  committed.assign(pairs.size() * nq, InterfacePointState{});
  committed_previous = committed;
  trial.assign(pairs.size() * nq, InterfaceResponse{});
  platen_committed.assign(outer.size() * nq, PlatenPoint{});
  platen_trial = platen_committed;
  platen_previous = platen_committed;

  // Platen positions and the horizontal diameter's end points from the outer boundary.
  top0 = -std::numeric_limits<double>::max();
  bottom0 = std::numeric_limits<double>::max();
  double xmin = std::numeric_limits<double>::max();
  double xmax = -std::numeric_limits<double>::max();
  for (const auto& face : outer)
    for (unsigned int v = 0; v < 2; ++v) {
      const unsigned int cv = GeometryInfo<2>::face_to_cell_vertices(face.face, v);
      const Point<2> p = face.cell->vertex(cv);
      top0 = std::max(top0, p[1]);
      bottom0 = std::min(bottom0, p[1]);
      if (p[0] < xmin) {
        xmin = p[0];
        left_dof = face.cell->vertex_dof_index(cv, 0);
      }
      if (p[0] > xmax) {
        xmax = p[0];
        right_dof = face.cell->vertex_dof_index(cv, 0);
      }
    }
}

void CohesiveModel::Impl::setup_system() {
  owned = dof_handler.locally_owned_dofs();
  ghosts = complete_index_set(dof_handler.n_dofs());
  ghosts.subtract_set(owned);
  constraints.clear();
  constraints.close();
  u.reinit(dof_handler.n_dofs());
  u_committed.reinit(dof_handler.n_dofs());
  residual.reinit(owned, comm);
  residual_lambda.reinit(owned, comm);
  residual_full.reinit(dof_handler.n_dofs());
  residual_lambda_full.reinit(dof_handler.n_dofs());
  ghosted.reinit(owned, ghosts, comm);
  all_dofs.resize(dof_handler.n_dofs());
  for (std::size_t i = 0; i < all_dofs.size(); ++i) all_dofs[i] = i;
  dof_order = partition_independent_order(dof_handler);
  if (parameters.solver == "mumps") direct = std::make_unique<RootDirectSolver>(dof_order, comm);
}

void CohesiveModel::Impl::compute_bulk_matrices() {
  FEValues<2> values(mapping, fe, cell_quadrature, update_gradients | update_JxW_values);
  const FEValuesExtractors::Vector displacement(0);
  const unsigned int n = fe.n_dofs_per_cell();
  bulk_matrices.assign(triangulation.n_active_cells(), FullMatrix<double>(n, n));
  std::vector<SymmetricTensor<2, 2>> strain(n);
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    values.reinit(cell);
    auto& k = bulk_matrices[cell->active_cell_index()];
    for (unsigned int q = 0; q < cell_quadrature.size(); ++q) {
      for (unsigned int i = 0; i < n; ++i)
        strain[i] = values[displacement].symmetric_gradient(i, q);
      for (unsigned int i = 0; i < n; ++i) {
        const SymmetricTensor<2, 2> stress = elasticity * strain[i];
        for (unsigned int j = 0; j < n; ++j) k(i, j) += (stress * strain[j]) * values.JxW(q);
      }
    }
    round_to_grid(k, stiffness_quantum);
  }
}

// Sparsity: every cell's block plus, for each face pair, the coupling of its two cells (which
// deal.II does not know about: for it both faces are boundary faces).
void CohesiveModel::Impl::rebuild_matrix() {
  auto& m = *this;
  DynamicSparsityPattern pattern(m.dof_handler.n_dofs());
  const unsigned int n = m.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(n);
  std::vector<types::global_dof_index> both(2 * n);
  for (const auto& cell : m.dof_handler.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    m.constraints.add_entries_local_to_global(dofs, pattern, false);
  }
  for (const auto& pair : m.pairs) {
    pair.cell0->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), both.begin());
    pair.cell1->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), both.begin() + n);
    m.constraints.add_entries_local_to_global(both, pattern, false);
  }
  m.amg.reset();
  m.matrix.reinit(m.owned, m.owned, pattern, m.comm);
  if (m.direct) m.direct->reinit(pattern);
}

void CohesiveModel::Impl::apply_edge_values() {
  for (const auto d : fixed_dofs) u[d] = 0.0;
  for (const auto& [d, component] : driven_dofs)
    u[d] = lambda * (component == 0 ? direction.x : direction.y);
}

void CohesiveModel::Impl::assemble(bool with_matrix) {
  const auto start = Clock::now();
  const unsigned int n = fe.n_dofs_per_cell();
  const unsigned int nq = face_quadrature.size();
  std::vector<types::global_dof_index> dofs(n);
  std::vector<types::global_dof_index> both(2 * n);
  Vector<double> cell_u(n);
  Vector<double> cell_r(n);
  FullMatrix<double> pair_k(2 * n, 2 * n);
  Vector<double> pair_r(2 * n);
  Vector<double> face_r(n);
  Vector<double> face_rl(n);
  FullMatrix<double> face_k(n, n);
  force_quantum = grid_quantum(force_scale);
  if (with_matrix) {
    matrix = 0.0;
    if (direct) direct->tangent_changed();
    amg.reset();
  }
  residual = 0.0;
  residual_lambda = 0.0;
  const double ratio = last_step_size > 0.0 ? step_size / last_step_size : 0.0;
  const bool friction_implex = implex && ratio > 0.0;

  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < n; ++i) cell_u[i] = u[dofs[i]];
    const auto& k = bulk_matrices[cell->active_cell_index()];
    k.vmult(cell_r, cell_u);
    round_to_grid(cell_r, force_quantum);
    if (with_matrix)
      constraints.distribute_local_to_global(k, cell_r, dofs, matrix, residual);
    else
      constraints.distribute_local_to_global(cell_r, dofs, residual);
  }

  // Interfaces: every rank evaluates every point (the state stays replicated and identical),
  // and assembles the pairs whose side-0 cell it owns.
  FEFaceValues<2> side0(mapping, fe, face_quadrature,
                        update_values | update_normal_vectors | update_JxW_values);
  FEFaceValues<2> side1(mapping, fe, face_quadrature, update_values);
  std::vector<Vector<double>> values0(nq, Vector<double>(2));
  std::vector<Vector<double>> values1(nq, Vector<double>(2));
  std::vector<std::array<double, 2>> shape(2 * n);  // jump contribution B_i (x, y)
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto& pair = pairs[p];
    side0.reinit(pair.cell0, pair.face0);
    side1.reinit(pair.cell1, pair.face1);
    side0.get_function_values(u, values0);
    side1.get_function_values(u, values1);
    const bool mine = pair.cell0->is_locally_owned();
    if (mine) {
      pair_k = 0.0;
      pair_r = 0.0;
    }
    for (unsigned int q = 0; q < nq; ++q) {
      const unsigned int r = pair.match[q];
      const Tensor<1, 2> normal = side0.normal_vector(q);
      const double nx = normal[0], ny = normal[1];
      const double tx = -ny, ty = nx;
      const double jx = values1[r][0] - values0[q][0];
      const double jy = values1[r][1] - values0[q][1];
      const std::size_t k = p * nq + q;
      const double jump_n = jx * nx + jy * ny;
      const double jump_t = jx * tx + jy * ty;
      if (implex) {
        trial[k] = evaluate_interface_point_implex(law, committed[k], committed_previous[k], ratio,
                                                   jump_n, jump_t);
      } else {
        trial[k] = evaluate_interface_point(law, committed[k], jump_n, jump_t);
      }
      if (!mine) continue;
      const auto& response = trial[k];
      const double traction[2] = {response.sigma * nx + response.tau * tx,
                                  response.sigma * ny + response.tau * ty};
      const double e[2][2] = {{nx, ny}, {tx, ty}};  // local frame rows: n, t
      auto tangent = response.tangent;
      if (symmetric_tangent) tangent[0][1] = tangent[1][0] = 0.0;  // see symmetric_tangent
      double d[2][2] = {};
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
          for (int c = 0; c < 2; ++c)
            for (int dd = 0; dd < 2; ++dd) d[c][dd] += tangent[a][b] * e[a][c] * e[b][dd];
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int c = 0; c < 2; ++c) {
          shape[i][c] = -side0.shape_value_component(i, q, c);
          shape[n + i][c] = side1.shape_value_component(i, r, c);
        }
      const double jxw = side0.JxW(q);
      for (unsigned int i = 0; i < 2 * n; ++i) {
        pair_r[i] += (shape[i][0] * traction[0] + shape[i][1] * traction[1]) * jxw;
        if (!with_matrix) continue;
        for (unsigned int j = 0; j < 2 * n; ++j) {
          double v = 0.0;
          for (int c = 0; c < 2; ++c)
            for (int dd = 0; dd < 2; ++dd) v += shape[i][c] * d[c][dd] * shape[j][dd];
          pair_k(i, j) += v * jxw;
        }
      }
    }
    if (!mine) continue;
    round_to_grid(pair_r, force_quantum);
    if (with_matrix) round_to_grid(pair_k, stiffness_quantum);
    pair.cell0->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), both.begin());
    pair.cell1->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), both.begin() + n);
    if (with_matrix)
      constraints.distribute_local_to_global(pair_k, pair_r, both, matrix, residual);
    else
      constraints.distribute_local_to_global(pair_r, both, residual);
  }

  // Platens: penalty contact with Coulomb friction against the outer boundary.
  top_force = 0.0;
  bottom_force = 0.0;
  if (platens) {
    FEFaceValues<2> boundary(mapping, fe, face_quadrature,
                             update_values | update_quadrature_points | update_JxW_values);
    std::vector<Vector<double>> values(nq, Vector<double>(2));
    const double top = top0 - lambda;
    for (std::size_t f = 0; f < outer.size(); ++f) {
      const auto& face = outer[f];
      boundary.reinit(face.cell, face.face);
      boundary.get_function_values(u, values);
      const bool mine = face.cell->is_locally_owned();
      bool any = false;
      face_r = 0.0;
      face_rl = 0.0;
      face_k = 0.0;
      for (unsigned int q = 0; q < nq; ++q) {
        const std::size_t k = f * nq + q;
        const Point<2> x = boundary.quadrature_point(q);
        const double y = x[1] + values[q][1];
        const double gap = face.platen > 0 ? top - y : y - bottom0;
        PlatenPoint& point = platen_trial[k];
        point = platen_committed[k];
        // IMPL-EX friction (not for the probe step or a restored state: ratio 0): the shear
        // is linear in u_x with the stick stiffness K about the slip extrapolated from the
        // two last converged steps, or zero if the point was off the platen; what is
        // committed is the implicit update below (slip, pressure, regime).
        const ContactRegime was = platen_committed[k].regime;  // used if friction_implex
        if (gap > 0.0) {
          point.slip = values[q][0];
          point.pressure = 0.0;
          point.shear = 0.0;
          point.regime = ContactRegime::kOpen;
          if (!friction_implex || was == ContactRegime::kOpen) continue;
        }
        any = true;
        const double s = static_cast<double>(face.platen);  // dp/du_y = s K (top: +, bottom: -)
        double dfx_dux = 0.0, dfx_duy = 0.0, dfx_dl = 0.0;
        if (gap <= 0.0) {
          point.pressure = -penalty * gap;
          const double shear_trial = penalty * (values[q][0] - point.slip);
          const bool stick = std::abs(shear_trial) <= friction * point.pressure;
          if (stick) {
            point.shear = -shear_trial;
            point.regime = ContactRegime::kStick;
            dfx_dux = -penalty;
          } else {
            const double sign = shear_trial > 0.0 ? 1.0 : -1.0;
            point.shear = -friction * point.pressure * sign;
            point.slip = values[q][0] - friction * point.pressure * sign / penalty;
            point.regime = ContactRegime::kSliding;
            if (!symmetric_tangent) dfx_duy = -friction * sign * s * penalty;
            dfx_dl = face.platen > 0 ? -friction * sign * penalty : 0.0;
          }
        }
        if (friction_implex) {
          const PlatenPoint& c = platen_committed[k];
          dfx_dux = dfx_duy = dfx_dl = 0.0;
          point.shear = 0.0;
          if (was != ContactRegime::kOpen) {
            const auto& before = platen_previous[k];
            const double drift =
                was == ContactRegime::kSliding && before.regime != ContactRegime::kOpen
                    ? ratio * (c.slip - before.slip)
                    : 0.0;
            point.shear = -penalty * (values[q][0] - c.slip - drift);
            dfx_dux = -penalty;
          }
        }
        const double fy = -s * point.pressure;
        const double dfy_duy = gap <= 0.0 ? -penalty : 0.0;
        const double dfy_dl = gap <= 0.0 && face.platen > 0 ? -penalty : 0.0;
        const double jxw = outer_weight[k];
        (face.platen > 0 ? top_force : bottom_force) += point.pressure * jxw;
        if (!mine) continue;
        for (unsigned int i = 0; i < n; ++i) {
          const double nix = boundary.shape_value_component(i, q, 0);
          const double niy = boundary.shape_value_component(i, q, 1);
          face_r[i] -= (nix * point.shear + niy * fy) * jxw;
          face_rl[i] -= (nix * dfx_dl + niy * dfy_dl) * jxw;
          if (!with_matrix) continue;
          for (unsigned int j = 0; j < n; ++j) {
            const double njx = boundary.shape_value_component(j, q, 0);
            const double njy = boundary.shape_value_component(j, q, 1);
            face_k(i, j) -= (nix * (dfx_dux * njx + dfx_duy * njy) + niy * dfy_duy * njy) * jxw;
          }
        }
      }
      if (!mine || !any) continue;
      round_to_grid(face_r, force_quantum);
      round_to_grid(face_rl, stiffness_quantum);  // N per m of platen displacement
      if (with_matrix) round_to_grid(face_k, stiffness_quantum);
      face.cell->get_dof_indices(dofs);
      if (with_matrix)
        constraints.distribute_local_to_global(face_k, face_r, dofs, matrix, residual);
      else
        constraints.distribute_local_to_global(face_r, dofs, residual);
      constraints.distribute_local_to_global(face_rl, dofs, residual_lambda);
    }
  }
  if (with_matrix) {
    const double diagonal = on_grid(grounding, stiffness_quantum);
    for (const auto i : owned) matrix.add(i, i, diagonal);
    matrix.compress(VectorOperation::add);
  }
  residual.compress(VectorOperation::add);
  residual_lambda.compress(VectorOperation::add);
  gather(residual, residual_full);
  gather(residual_lambda, residual_lambda_full);
  statistics.assembly_seconds += seconds_since(start);
}

// Every entry on every rank (three times per Newton iteration: the ghosted buffer and its
// scatter are made once).
void CohesiveModel::Impl::gather(const PETScWrappers::MPI::Vector& v, Vector<double>& full) {
  ghosted = v;
  ghosted.update_ghost_values();
  full.reinit(dof_handler.n_dofs());
  ghosted.extract_subvector_to(all_dofs.begin(), all_dofs.end(), full.begin());
}

// In the partition-independent order, so that every rank count takes the same decisions.
double CohesiveModel::Impl::residual_norm() const {
  double sum = 0.0;
  for (const auto d : dof_order) sum += residual_full[d] * residual_full[d];
  return std::sqrt(sum);
}

void CohesiveModel::Impl::solve_linear(const Vector<double>& rhs_full,
                                       Vector<double>& solution_full) {
  const auto start = Clock::now();
  if (parameters.solver == "cg-amg") {
    PETScWrappers::MPI::Vector rhs(owned, comm);
    for (const auto i : owned) rhs(i) = rhs_full[i];
    rhs.compress(VectorOperation::insert);
    PETScWrappers::MPI::Vector x(owned, comm);
    // Relative to the first residual in PETSc's (preconditioned) norm: an absolute tolerance
    // in force units would be compared with the preconditioned residual, which is a
    // displacement. Newton absorbs the inexact solve.
    ReductionControl control(5000, 1e-300, 1e-8);
    PETScWrappers::SolverCG cg(control, comm);
    if (!amg) {  // one hierarchy per assembled tangent (the bordering solve reuses it)
      PETScWrappers::PreconditionBoomerAMG::AdditionalData data;
      data.symmetric_operator = true;
      amg = std::make_unique<PETScWrappers::PreconditionBoomerAMG>(matrix, data);
    }
    try {
      cg.solve(matrix, x, rhs, *amg);
    } catch (const SolverControl::NoConvergence& e) {
      // deal.II's message spans a screen; the CLI reports input and solver errors in one line.
      throw std::runtime_error("fem: CG + BoomerAMG did not converge in " +
                               std::to_string(e.last_step) + " iterations (residual " +
                               std::to_string(e.last_residual) + "); use --solver mumps");
    }
    statistics.linear_iterations += control.last_step();
    gather(x, solution_full);
  } else {
    direct->solve(matrix, constraints, material.young, rhs_full, solution_full);
  }
  ++statistics.linear_solves;
  constraints.set_zero(solution_full);
  statistics.solve_seconds += seconds_since(start);
}

// ---------------------------------------------------------------------------------------

CohesiveModel::CohesiveModel(const ModelSetup& setup) : impl_(std::make_unique<Impl>(setup)) {
  impl_->strength = setup.force_strength > 0.0 ? setup.force_strength : setup.material.cn;
  impl_->force_scale = impl_->strength * setup.cell_size;
  impl_->rebuild_matrix();
}

CohesiveModel::~CohesiveModel() = default;

void CohesiveModel::use_platens(double friction) {
  auto& m = *impl_;
  m.platens = true;
  m.friction = friction;
  m.fixed_dofs.clear();
  m.driven_dofs.clear();
  m.constraints.clear();
  m.constraints.close();
  m.force_scale = m.strength * (m.top0 - m.bottom0);
  m.rebuild_matrix();
}

void CohesiveModel::use_edges(double y_fixed, double y_driven, meshes::Vec2 direction) {
  auto& m = *impl_;
  m.platens = false;
  m.direction = direction;
  m.fixed_dofs.clear();
  m.driven_dofs.clear();
  m.constraints.clear();
  const double tolerance = 1e-9 * std::max(std::abs(y_fixed), std::abs(y_driven));
  std::vector<types::global_dof_index> face_dofs(m.fe.n_dofs_per_face());
  for (const auto& face : m.outer) {
    const auto f = face.cell->face(face.face);
    const double y0 = f->vertex(0)[1], y1 = f->vertex(1)[1];
    const bool fixed = std::abs(y0 - y_fixed) < tolerance && std::abs(y1 - y_fixed) < tolerance;
    const bool driven = std::abs(y0 - y_driven) < tolerance && std::abs(y1 - y_driven) < tolerance;
    if (!fixed && !driven) continue;
    f->get_dof_indices(face_dofs);
    for (unsigned int i = 0; i < face_dofs.size(); ++i) {
      const auto d = face_dofs[i];
      if (m.constraints.is_constrained(d)) continue;
      m.constraints.add_line(d);
      if (fixed)
        m.fixed_dofs.push_back(d);
      else
        m.driven_dofs.emplace_back(d, m.fe.face_system_to_component_index(i).first);
    }
  }
  m.constraints.close();
  m.rebuild_matrix();
}

void CohesiveModel::set_edge_direction(meshes::Vec2 direction) {
  impl_->direction = direction;
}

void CohesiveModel::set_step_size(double size) {
  impl_->step_size = size;
}

// Newton-Raphson with a backtracking line search: the law's kinks (elastic/plateau/drop,
// contact open/closed, stick/slip) can make full steps cycle between two active sets; a
// step that raises the residual norm is halved (up to four times) before the next solve.
NewtonReport CohesiveModel::solve_displacement(double lambda) {
  auto& m = *impl_;
  m.lambda = lambda;
  if (!m.platens) m.apply_edge_values();
  return m.newton(false, 0.0);
}

NewtonReport CohesiveModel::solve_lateral(double target, double weight) {
  impl_->control_weight = weight;
  return impl_->newton(true, target);
}

double CohesiveModel::control_value(double weight) const {
  return lateral_expansion() + weight * impl_->lambda;
}

NewtonReport CohesiveModel::Impl::newton(bool lateral, double expansion) {
  NewtonReport report;
  Vector<double> step;
  Vector<double> b;
  double step_lambda = 0.0;
  double previous = std::numeric_limits<double>::max();
  double fraction = 1.0;
  int halvings = 0;
  int solves = 0;
  for (int it = 0; it < 4 * parameters.max_newton; ++it) {
    assemble(true);
    report.residual = residual_norm();
    report.iterations = solves;
    if (!std::isfinite(report.residual)) return report;
    const double gap =
        lateral ? u[right_dof] - u[left_dof] + control_weight * lambda - expansion : 0.0;
    if (solves > 0 && residual_ok(report.residual) &&
        std::abs(gap) <= 1e-9 * std::abs(expansion) + 1e-300) {
      report.converged = true;
      return report;
    }
    if (solves > 0 && report.residual > previous && halvings < 4) {
      fraction *= 0.5;  // back up half of the last (partial) step
      u.add(-fraction, step);
      lambda -= fraction * step_lambda;
      ++halvings;
      continue;
    }
    if (solves == parameters.max_newton) break;
    previous = report.residual;
    halvings = 0;
    fraction = 1.0;
    Vector<double> rhs(residual_full);
    rhs *= -1.0;
    solve_linear(rhs, step);
    step_lambda = 0.0;
    if (lateral) {
      solve_linear(residual_lambda_full, b);
      const double cb = b[right_dof] - b[left_dof] - control_weight;
      if (cb == 0.0 || !std::isfinite(cb)) return report;
      step_lambda = (step[right_dof] - step[left_dof] + gap) / cb;
      step.add(-step_lambda, b);
    }
    u += step;
    lambda += step_lambda;
    ++solves;
  }
  return report;
}

void CohesiveModel::commit() {
  auto& m = *impl_;
  m.u_committed = m.u;
  m.lambda_committed = m.lambda;
  m.committed_previous = m.committed;
  m.last_step_size = m.step_size;
  for (std::size_t k = 0; k < m.trial.size(); ++k) {
    m.committed[k] = m.trial[k].state;
    m.viscous += m.trial[k].viscous_work * m.pair_weight[k];
  }
  // Platen friction of the step, backward Euler: the sliding shear mu p times the move of
  // the slip reference (zero when the point sticks; p = 0 when it is open).
  for (std::size_t k = 0; k < m.platen_trial.size(); ++k)
    m.platen_friction += m.friction * m.platen_trial[k].pressure *
                         std::abs(m.platen_trial[k].slip - m.platen_committed[k].slip) *
                         m.outer_weight[k];
  m.platen_previous = m.platen_committed;
  m.platen_committed = m.platen_trial;
}

void CohesiveModel::revert() {
  auto& m = *impl_;
  m.u = m.u_committed;
  m.lambda = m.lambda_committed;
  m.assemble(false);
}

double CohesiveModel::lambda() const {
  return impl_->lambda;
}
double CohesiveModel::lateral_expansion() const {
  return impl_->u[impl_->right_dof] - impl_->u[impl_->left_dof];
}
std::array<double, 2> CohesiveModel::platen_forces() const {
  return {impl_->top_force, impl_->bottom_force};
}
double CohesiveModel::viscous_dissipation() const {
  return impl_->viscous;
}
double CohesiveModel::platen_friction() const {
  return impl_->platen_friction;
}
double CohesiveModel::interface_stiffness() const {
  return impl_->penalty;
}
int CohesiveModel::n_dofs() const {
  return static_cast<int>(impl_->dof_handler.n_dofs());
}
bool CohesiveModel::is_root() const {
  return Utilities::MPI::this_mpi_process(impl_->comm) == 0;
}
int CohesiveModel::n_ranks() const {
  return static_cast<int>(Utilities::MPI::n_mpi_processes(impl_->comm));
}
const SolverStatistics& CohesiveModel::statistics() const {
  return impl_->statistics;
}

InterfaceTotals CohesiveModel::interface_totals() const {
  const auto& m = *impl_;
  InterfaceTotals totals;
  const unsigned int nq = m.face_quadrature.size();
  std::map<int, std::pair<int, int>> per_bond;  // bond -> (broken points, yielding points)
  std::map<int, int> points_per_bond;
  for (std::size_t p = 0; p < m.pairs.size(); ++p)
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t k = p * nq + q;
      const auto& r = m.trial[k];
      const double w = m.pair_weight[k];
      totals.sigma_mean += r.sigma * w;
      totals.tau_mean += r.tau * w;
      totals.jump_n_mean += r.state.jump_n * w;
      totals.jump_t_mean += r.state.jump_t * w;
      totals.dissipated += r.state.w * w;
      totals.friction += r.state.friction * w;
      totals.elastic += 0.5 * (r.sigma * r.sigma + r.tau * r.tau) / m.penalty * w;
      totals.max_penetration = std::max(totals.max_penetration, -r.state.jump_n);
      totals.length += w;
      ++totals.points;
      auto& counts = per_bond[m.pairs[p].bond];
      ++points_per_bond[m.pairs[p].bond];
      if (r.state.broken) {
        ++totals.broken_points;
        ++counts.first;
      } else if (r.state.w > 0.0) {
        ++counts.second;
      }
    }
  if (totals.length > 0.0) {
    totals.sigma_mean /= totals.length;
    totals.tau_mean /= totals.length;
    totals.jump_n_mean /= totals.length;
    totals.jump_t_mean /= totals.length;
  }
  for (const auto& [bond, counts] : per_bond) {
    if (counts.first == points_per_bond[bond])
      ++totals.broken_bonds;
    else if (counts.first + counts.second > 0)
      ++totals.yielding_bonds;
  }
  return totals;
}

double CohesiveModel::bulk_elastic_energy() const {
  const auto& m = *impl_;
  const unsigned int n = m.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(n);
  Vector<double> cell_u(n);
  double energy = 0.0;
  for (const auto& cell : m.dof_handler.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < n; ++i) cell_u[i] = m.u[dofs[i]];
    energy += 0.5 * m.bulk_matrices[cell->active_cell_index()].matrix_norm_square(cell_u);
  }
  return energy;
}

std::vector<meshes::BondResult> CohesiveModel::bond_results(std::size_t n_bonds) const {
  const auto& m = *impl_;
  std::vector<meshes::BondResult> bonds(n_bonds);
  std::vector<int> broken(n_bonds, 0), points(n_bonds, 0), yielding(n_bonds, 0);
  std::vector<double> length(n_bonds, 0.0);
  const unsigned int nq = m.face_quadrature.size();
  FEFaceValues<2> side0(m.mapping, m.fe, m.face_quadrature, update_normal_vectors);
  for (std::size_t p = 0; p < m.pairs.size(); ++p) {
    const auto& pair = m.pairs[p];
    side0.reinit(pair.cell0, pair.face0);
    auto& bond = bonds[static_cast<std::size_t>(pair.bond)];
    const auto b = static_cast<std::size_t>(pair.bond);
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t k = p * nq + q;
      const auto& r = m.trial[k];
      const Tensor<1, 2> normal = side0.normal_vector(q);
      const double w = m.pair_weight[k];
      bond.force.x += (r.sigma * normal[0] - r.tau * normal[1]) * w;
      bond.force.y += (r.sigma * normal[1] + r.tau * normal[0]) * w;
      bond.w += r.state.w * w;
      length[b] += w;
      ++points[b];
      if (r.state.broken)
        ++broken[b];
      else if (r.state.w > 0.0)
        ++yielding[b];
    }
  }
  for (std::size_t b = 0; b < n_bonds; ++b) {
    if (length[b] > 0.0) bonds[b].w /= length[b];
    bonds[b].state = points[b] > 0 && broken[b] == points[b] ? meshes::BondStateKind::kBroken
                     : broken[b] + yielding[b] > 0           ? meshes::BondStateKind::kYielding
                                                             : meshes::BondStateKind::kIntact;
  }
  return bonds;
}

std::vector<meshes::InterfaceSegment> CohesiveModel::interface_segments() const {
  const auto& m = *impl_;
  std::vector<meshes::InterfaceSegment> segments;
  const unsigned int nq = m.face_quadrature.size();
  for (std::size_t p = 0; p < m.pairs.size(); ++p) {
    const auto& pair = m.pairs[p];
    meshes::InterfaceSegment s;
    Point<2> ends[2];
    for (unsigned int v = 0; v < 2; ++v) {
      const unsigned int cv = GeometryInfo<2>::face_to_cell_vertices(pair.face0, v);
      ends[v] = pair.cell0->vertex(cv);
      ends[v][0] += m.u[pair.cell0->vertex_dof_index(cv, 0)];
      ends[v][1] += m.u[pair.cell0->vertex_dof_index(cv, 1)];
    }
    s.p0 = {ends[0][0], ends[0][1]};
    s.p1 = {ends[1][0], ends[1][1]};
    s.bond = pair.bond;
    double length = 0.0, w = 0.0, sigma = 0.0, tau = 0.0;
    int broken = 0;
    for (unsigned int q = 0; q < nq; ++q) {
      const std::size_t k = p * nq + q;
      const auto& r = m.trial[k];
      const double jxw = m.pair_weight[k];
      length += jxw;
      w += r.state.w * jxw;
      sigma += r.sigma * jxw;
      tau += r.tau * jxw;
      broken += r.state.broken ? 1 : 0;
    }
    s.state = broken == static_cast<int>(nq) ? 2 : (broken > 0 || w > 0.0 ? 1 : 0);
    s.w_over_gc = w / length / m.law.gc;
    s.f_n = -sigma / length;
    s.f_t = tau / length;
    segments.push_back(s);
  }
  return segments;
}

std::vector<std::array<double, 3>> CohesiveModel::stress_at(
    const std::vector<meshes::Vec2>& points) const {
  const auto& m = *impl_;
  std::vector<std::array<double, 3>> stresses;
  const FEValuesExtractors::Vector displacement(0);
  for (const auto& target : points) {
    const Point<2> p(target.x, target.y);
    std::array<double, 3> sum{};
    int found = 0;
    for (const auto& cell : m.dof_handler.active_cell_iterators()) {
      auto box = cell->bounding_box();
      box.extend(1e-9 * box.side_length(0));
      if (!box.point_inside(p)) continue;
      Point<2> unit;
      try {
        unit = m.mapping.transform_real_to_unit_cell(cell, p);
      } catch (const std::exception&) {
        continue;
      }
      if (!GeometryInfo<2>::is_inside_unit_cell(unit, 1e-10)) continue;
      const Quadrature<2> quadrature(GeometryInfo<2>::project_to_unit_cell(unit));
      FEValues<2> values(m.mapping, m.fe, quadrature, update_gradients);
      values.reinit(cell);
      std::vector<Tensor<2, 2>> gradient(1);
      values[displacement].get_function_gradients(m.u, gradient);
      SymmetricTensor<2, 2> strain;
      strain[0][0] = gradient[0][0][0];
      strain[1][1] = gradient[0][1][1];
      strain[0][1] = 0.5 * (gradient[0][0][1] + gradient[0][1][0]);
      const SymmetricTensor<2, 2> s = m.elasticity * strain;
      sum[0] += s[0][0];
      sum[1] += s[1][1];
      sum[2] += s[0][1];
      ++found;
    }
    if (found == 0) throw std::invalid_argument("fem: stress point outside the mesh");
    for (auto& v : sum) v /= found;
    stresses.push_back(sum);
  }
  return stresses;
}

void CohesiveModel::write_solution_vtu(const std::filesystem::path& path) const {
  const auto& m = *impl_;
  DataOut<2> data_out;  // collective on a parallel triangulation: every rank builds it
  data_out.set_cell_selection(
      [](const Triangulation<2>& t) { return Triangulation<2>::cell_iterator(t.begin_active()); },
      [](const Triangulation<2>&, const Triangulation<2>::cell_iterator& cell) {
        Triangulation<2>::active_cell_iterator next(cell);
        ++next;
        return Triangulation<2>::cell_iterator(next);
      });
  data_out.attach_dof_handler(m.dof_handler);
  const std::vector<std::string> names(2, "displacement");
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      2, DataComponentInterpretation::component_is_part_of_vector);
  data_out.add_data_vector(m.u, names, DataOut<2>::type_dof_data, kinds);
  const StressPostprocessor stress(m.elasticity);
  data_out.add_data_vector(m.u, stress);
  Vector<float> grain(m.triangulation.n_active_cells());
  for (const auto& cell : m.triangulation.active_cell_iterators())
    grain[cell->active_cell_index()] = static_cast<float>(cell->material_id());
  data_out.add_data_vector(grain, "grain_id", DataOut<2>::type_cell_data);
  data_out.build_patches(m.mapping, static_cast<unsigned int>(m.parameters.degree));
  if (is_root()) write_file_atomically(path, [&](std::ostream& out) { data_out.write_vtu(out); });
}

ModelSnapshot CohesiveModel::snapshot() const {
  const auto& m = *impl_;
  ModelSnapshot s;
  s.u.assign(m.u_committed.begin(), m.u_committed.end());
  s.lambda = m.lambda_committed;
  s.interface = m.committed;
  s.interface_previous = m.committed_previous;
  s.step_size = m.last_step_size;
  for (const auto& p : m.platen_committed) s.platen_slip.push_back(p.slip);
  s.viscous = m.viscous;
  s.platen_friction = m.platen_friction;
  return s;
}

void CohesiveModel::restore(const ModelSnapshot& s) {
  auto& m = *impl_;
  std::copy(s.u.begin(), s.u.end(), m.u_committed.begin());
  m.lambda_committed = s.lambda;
  m.committed = s.interface;
  m.committed_previous = s.interface_previous;
  m.last_step_size = s.step_size;
  // No extrapolation for the restored state itself: its interface tractions are then the
  // implicit ones, K (jump - p), consistent with the restored plastic openings.
  m.step_size = 0.0;
  for (std::size_t k = 0; k < m.platen_committed.size(); ++k)
    m.platen_committed[k].slip = s.platen_slip[k];
  m.viscous = s.viscous;
  m.platen_friction = s.platen_friction;
  revert();
}

}  // namespace cellbreak::fem
