#include "linear_program.hpp"

#include <coin/ClpConfig.h>
#include <coin/ClpSimplex.hpp>
#include <coin/ClpSolve.hpp>
#include <coin/CoinPackedMatrix.hpp>

#include <cmath>
#include <stdexcept>

namespace cellbreak::limit {

int LinearProgram::add_column(double lower, double upper, double objective) {
  col_lower_.push_back(lower);
  col_upper_.push_back(upper);
  objective_.push_back(objective);
  compressed_ = false;
  return columns() - 1;
}

int LinearProgram::add_row(double lower, double upper) {
  row_lower_.push_back(lower);
  row_upper_.push_back(upper);
  return rows() - 1;
}

void LinearProgram::add_entry(int row, int column, double value) {
  if (row < 0 || row >= rows() || column < 0 || column >= columns()) {
    throw std::logic_error("LinearProgram: entry outside the matrix");
  }
  if (value == 0.0) return;
  entries_.push_back({row, column, value});
  compressed_ = false;
}

void LinearProgram::shift_row_bounds(int row, double delta) {
  row_lower_.at(static_cast<std::size_t>(row)) += delta;
  row_upper_.at(static_cast<std::size_t>(row)) += delta;
}

void LinearProgram::compress() const {
  if (compressed_) return;
  start_.assign(static_cast<std::size_t>(columns()) + 1, 0);
  for (const Entry& e : entries_) ++start_[static_cast<std::size_t>(e.column) + 1];
  for (std::size_t j = 0; j < static_cast<std::size_t>(columns()); ++j) start_[j + 1] += start_[j];
  index_.resize(entries_.size());
  values_.resize(entries_.size());
  std::vector<int> next(start_.begin(), start_.end() - 1);
  for (const Entry& e : entries_) {
    const auto k = static_cast<std::size_t>(next[static_cast<std::size_t>(e.column)]++);
    index_[k] = e.row;
    values_[k] = e.value;
  }
  compressed_ = true;
}

const std::vector<int>& LinearProgram::column_start() const {
  compress();
  return start_;
}

const std::vector<int>& LinearProgram::row_index() const {
  compress();
  return index_;
}

const std::vector<double>& LinearProgram::values() const {
  compress();
  return values_;
}

namespace {

// CLP's infinity for bounds.
std::vector<double> clp_bounds(const std::vector<double>& bounds) {
  std::vector<double> out(bounds);
  for (double& b : out) {
    if (std::isinf(b)) b = b > 0 ? COIN_DBL_MAX : -COIN_DBL_MAX;
  }
  return out;
}

// The LP loaded into a CLP model (maximisation).
void load_model(const LinearProgram& lp, ClpSimplex& model) {
  std::vector<int> lengths(static_cast<std::size_t>(lp.columns()));
  for (int j = 0; j < lp.columns(); ++j) {
    lengths[static_cast<std::size_t>(j)] = lp.column_start()[static_cast<std::size_t>(j) + 1] -
                                           lp.column_start()[static_cast<std::size_t>(j)];
  }
  const CoinPackedMatrix matrix(true, lp.rows(), lp.columns(), lp.nonzeros(), lp.values().data(),
                                lp.row_index().data(), lp.column_start().data(), lengths.data());
  const std::vector<double> col_lower = clp_bounds(lp.column_lower());
  const std::vector<double> col_upper = clp_bounds(lp.column_upper());
  const std::vector<double> row_lower = clp_bounds(lp.row_lower());
  const std::vector<double> row_upper = clp_bounds(lp.row_upper());

  model.setLogLevel(0);
  // Feasibility to 1e-9 of Cn d (CLP's default is 1e-7): the limit loads of two solver paths
  // then agree to about 1e-9 instead of 1e-7.
  model.setPrimalTolerance(1e-9);
  model.setDualTolerance(1e-9);
  model.loadProblem(matrix, col_lower.data(), col_upper.data(), lp.objective().data(),
                    row_lower.data(), row_upper.data());
  model.setOptimizationDirection(-1.0);  // maximise
}

}  // namespace

void write_mps(const LinearProgram& lp, const std::string& path) {
  ClpSimplex model;
  load_model(lp, model);
  // Readers of MPS do not agree on a maximisation marker: minimise -c.x.
  std::vector<double> minus(lp.objective());
  for (double& c : minus) c = -c;
  model.chgObjCoefficients(minus.data());
  model.setOptimizationDirection(1.0);
  if (model.writeMps(path.c_str(), 1, 2) != 0) {
    throw std::runtime_error(path + ": cannot write the MPS file");
  }
}

namespace {

LpStatus status_of(const ClpSimplex& model) {
  if (model.isProvenOptimal()) return LpStatus::kOptimal;
  if (model.isProvenDualInfeasible()) return LpStatus::kUnbounded;
  if (model.isProvenPrimalInfeasible()) return LpStatus::kInfeasible;
  return LpStatus::kFailed;
}

}  // namespace

LpSolution solve_linear_program(const LinearProgram& lp, LpAlgorithm algorithm) {
  LpSolution out;
  ClpSimplex barrier, simplex;
  const ClpSimplex* solved = &barrier;
  if (algorithm == LpAlgorithm::kBarrier) {
    // Interior point with presolve, without crossover: on the disks CLP's crossover pivots for
    // far longer than the interior point converges (N0 = 6 400: 66 iterations, then thousands
    // of pivots), and the interior solution's objective and duals are exact to the
    // complementarity gap (1e-9 of Cn d): docs/limit.md, "Solver".
    load_model(lp, barrier);
    ClpSolve options;
    options.setSolveType(ClpSolve::useBarrierNoCross);
    options.setPresolveType(ClpSolve::presolveOn);
    barrier.initialSolve(options);
    out.iterations = barrier.numberIterations();
    out.status = barrier.isProvenOptimal() ? LpStatus::kOptimal : LpStatus::kFailed;
  }
  // The dual simplex from the all-slack basis (the static problem is dual feasible at once): the
  // reference path, and the one that decides when the interior point did not converge.
  if (algorithm == LpAlgorithm::kDualSimplex || out.status == LpStatus::kFailed) {
    load_model(lp, simplex);
    simplex.dual();
    out.iterations += simplex.numberIterations();
    out.status = status_of(simplex);
    if (simplex.status() == 2) out.status = LpStatus::kUnbounded;
    solved = &simplex;
  }
  if (out.status == LpStatus::kFailed) {
    out.message = "CLP stopped with status " + std::to_string(solved->status()) + "." +
                  std::to_string(solved->secondaryStatus());
  }
  if (out.status == LpStatus::kOptimal) {
    out.objective = solved->objectiveValue();
    const double* x = solved->getColSolution();
    out.primal.assign(x, x + lp.columns());
    const double* y = solved->getRowPrice();
    out.row_duals.assign(y, y + lp.rows());
  }
  return out;
}

std::string linear_program_solver_name() {
  return std::string("coin-or clp ") + CLP_VERSION;
}

}  // namespace cellbreak::limit
