// A linear program in the neutral form the limit load is built in (private to limit/):
// maximise c.x subject to row_lower <= A x <= row_upper and col_lower <= x <= col_upper, A
// stored by columns. solve_linear_program() hands it to the Debian LP solver (COIN-OR CLP) and
// returns the primal solution, the row duals and the solver's status.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "cellbreak/limit/limit_load.hpp"  // LpAlgorithm

namespace cellbreak::limit {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

class LinearProgram {
 public:
  // A new column (variable) with its bounds and objective coefficient; returns its index.
  int add_column(double lower, double upper, double objective);
  // A new row; returns its index.
  int add_row(double lower, double upper);
  // A[row, column] = value (each pair once).
  void add_entry(int row, int column, double value);
  // Adds `delta` to both bounds of a row (a constant moved to the right-hand side).
  void shift_row_bounds(int row, double delta);

  int rows() const { return static_cast<int>(row_lower_.size()); }
  int columns() const { return static_cast<int>(col_lower_.size()); }
  int nonzeros() const { return static_cast<int>(entries_.size()); }

  // Column-major storage, built from the entries on first use after the last change: column j's
  // entries are [start[j], start[j + 1]) in the order they were added.
  const std::vector<int>& column_start() const;
  const std::vector<int>& row_index() const;
  const std::vector<double>& values() const;
  const std::vector<double>& column_lower() const { return col_lower_; }
  const std::vector<double>& column_upper() const { return col_upper_; }
  const std::vector<double>& objective() const { return objective_; }
  const std::vector<double>& row_lower() const { return row_lower_; }
  const std::vector<double>& row_upper() const { return row_upper_; }

 private:
  struct Entry {
    int row, column;
    double value;
  };
  void compress() const;

  std::vector<Entry> entries_;
  mutable bool compressed_ = false;
  mutable std::vector<int> start_;
  mutable std::vector<int> index_;
  mutable std::vector<double> values_;
  std::vector<double> col_lower_, col_upper_, objective_;
  std::vector<double> row_lower_, row_upper_;
};

enum class LpStatus { kOptimal, kUnbounded, kInfeasible, kFailed };

struct LpSolution {
  LpStatus status = LpStatus::kFailed;
  double objective = 0.0;
  std::vector<double> primal;     // per column
  std::vector<double> row_duals;  // per row: d objective / d row bound (maximisation)
  int iterations = 0;
  std::string message;  // the solver's words when it failed
};

LpSolution solve_linear_program(const LinearProgram& lp, LpAlgorithm algorithm);
// The LP as a free-format MPS file (the objective negated: MPS minimises).
void write_mps(const LinearProgram& lp, const std::string& path);
std::string linear_program_solver_name();

}  // namespace cellbreak::limit
