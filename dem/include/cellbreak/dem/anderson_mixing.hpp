// Anderson mixing (Walker & Ni's "type II" Anderson acceleration) of a fixed-point
// iteration x <- G(x): from the last `depth` pairs of iterates x_k and images g_k = G(x_k),
// the next iterate is g_k - dG gamma, where gamma minimises |f_k - dF gamma| over the
// differences dF, dG of the residuals f = g - x and of the images. The NLGS uses it on the
// impulses of a step whose sweeps have stalled: Gauss-Seidel on rigid cells glued at two
// points per bond contracts by 0.9998 per sweep there (docs/dem.md, "NLGS", the accelerations), and
// a few past sweeps span the slow directions. The small least-squares problem is solved
// through its normal equations (depth <= 16, in a fixed order: deterministic). Holds its
// history; reset() forgets it (a restart after a sweep that made the residual grow).
//
// A mix is three phases so that the vector may be cut into chunks worked on by different
// threads: accumulate() on every chunk (the residual, the new history column and that
// chunk's share of the dot products, in one pass), solve() once (the chunks' shares added in
// chunk order, so the result depends on the chunking and not on which thread did what), and
// correct() on every chunk. mix() is the three on one chunk, the whole vector.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace cellbreak::dem {

class AndersonMixer {
 public:
  // `chunks`: how many pieces accumulate() is called on per mix (>= 1).
  AndersonMixer(int depth, std::size_t size, int chunks = 1);
  // The mixer of a new (depth, size, chunks), with no history; keeps the storage it has, so
  // that a mixer reused from step to step allocates only when the vector grows.
  void reshape(int depth, std::size_t size, int chunks = 1);

  // `x`: the iterate the last sweep started from; `g`: where it ended (G(x)). On return g
  // holds the next iterate (unchanged when there is no history yet or the least-squares
  // problem is singular). Returns whether g was changed. Only on a mixer of one chunk.
  bool mix(std::span<const double> x, std::span<double> g);

  // Phase 1 on [begin, end) of chunk `chunk`: chunks must tile the vector, each in its own
  // call; calls for different chunks may run concurrently.
  void accumulate(int chunk, std::size_t begin, std::size_t end, std::span<const double> x,
                  std::span<const double> g);
  // Phase 2, after accumulate() on every chunk: whether a correction follows.
  bool solve();
  // Phase 3 on [begin, end), after solve() returned true; concurrent calls on disjoint ranges.
  void correct(std::size_t begin, std::size_t end, std::span<double> g) const;

  void reset();

 private:
  // One chunk's share of the new Gram row and of dF^T f, on its own cache lines.
  struct alignas(64) Partial {
    double gram[16];
    double b[16];
  };

  // accumulate()'s pass over [begin, end) once there is a history, m columns.
  void accumulate_columns(int m, std::size_t begin, std::size_t end, std::span<const double> x,
                          std::span<const double> g, double* gram, double* b);

  int depth_ = 1;
  std::size_t size_ = 0;
  int count_ = 0;  // differences stored (<= depth_)
  int next_ = 0;   // ring slot of the next difference
  bool have_previous_ = false;
  std::vector<double> previous_f_, previous_g_;
  std::vector<double> df_, dg_;  // depth_ columns of size_, ring order
  std::vector<double> gram_;     // depth_ x depth_: dF_i . dF_j
  std::vector<Partial> partial_;
  std::vector<double> a_, b_, c_;  // the normal equations' scratch
  int used_ = 0;                   // columns in the last solve (c_'s length)
};

}  // namespace cellbreak::dem
