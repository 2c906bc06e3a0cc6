#include "dynamic_gap/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {
namespace {

/// The cost matrix read with rows <= cols: `cost` itself, or its transpose read in place
/// (a transposed copy was an allocation per solve).
class RowsNotMore {
 public:
  explicit RowsNotMore(const Eigen::Ref<const Eigen::MatrixXd>& cost)
      : cost_(cost), transposed_(cost.rows() > cost.cols()) {}
  bool transposed() const { return transposed_; }
  long rows() const { return transposed_ ? cost_.cols() : cost_.rows(); }
  long cols() const { return transposed_ ? cost_.rows() : cost_.cols(); }
  double operator()(long i, long j) const { return transposed_ ? cost_(j, i) : cost_(i, j); }

 private:
  const Eigen::Ref<const Eigen::MatrixXd>& cost_;
  bool transposed_;
};

/// Rows <= cols. Potentials u (rows) and v (cols) keep every reduced cost c - u - v >= 0;
/// each row is added by growing a shortest-path tree over columns on reduced costs until a
/// free column is reached, then the path is flipped. Index 0 is a virtual column. On return
/// owner[j] (j >= 1) is the 1-based row on column j, or 0.
void match_rows(const RowsNotMore& c, AssignmentWorkspace& w) {
  const long n = c.rows(), m = c.cols();
  const double inf = std::numeric_limits<double>::infinity();
  w.u.assign(n + 1, 0.0);
  w.v.assign(m + 1, 0.0);
  w.slack.resize(m + 1);
  w.owner.assign(m + 1, 0);
  w.parent.assign(m + 1, 0);
  w.done.resize(m + 1);
  std::vector<double>&u = w.u, &v = w.v, &slack = w.slack;
  std::vector<long>&owner = w.owner, &parent = w.parent;
  std::vector<char>& done = w.done;
  for (long row = 1; row <= n; ++row) {
    owner[0] = row;
    long col = 0;
    std::fill(slack.begin(), slack.end(), inf);
    std::fill(done.begin(), done.end(), 0);
    do {
      done[col] = 1;
      const long r = owner[col];
      double delta = inf;
      long next = 0;
      for (long j = 1; j <= m; ++j) {
        if (done[j]) continue;
        const double reduced = c(r - 1, j - 1) - u[r] - v[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          parent[j] = col;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          next = j;
        }
      }
      for (long j = 0; j <= m; ++j) {
        if (done[j]) {
          u[owner[j]] += delta;
          v[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      col = next;
    } while (owner[col] != 0);
    while (col != 0) {  // flip the augmenting path back to the virtual column
      const long prev = parent[col];
      owner[col] = owner[prev];
      col = prev;
    }
  }
}

}  // namespace

Assignment solve_assignment(const Eigen::MatrixXd& cost) {
  AssignmentWorkspace workspace;
  Assignment a;
  solve_assignment(cost, workspace, a);
  return a;
}

void solve_assignment(const Eigen::Ref<const Eigen::MatrixXd>& cost, AssignmentWorkspace& workspace,
                      Assignment& a) {
  for (long i = 0; i < cost.rows(); ++i) {
    for (long j = 0; j < cost.cols(); ++j) {
      if (!std::isfinite(cost(i, j))) {
        std::ostringstream field;
        field << "cost(" << i << ", " << j << ")";
        require_input(false, field.str(), "finite", cost(i, j));
      }
    }
  }
  a.row_to_col.assign(cost.rows(), -1);
  a.col_to_row.assign(cost.cols(), -1);
  a.total_cost = 0.0;
  if (cost.rows() == 0 || cost.cols() == 0) return;
  const RowsNotMore c(cost);
  match_rows(c, workspace);
  std::vector<long>& match = workspace.match;  // column of each row of c
  match.assign(c.rows(), -1);
  for (long j = 1; j <= c.cols(); ++j) {
    if (workspace.owner[j] != 0) match[workspace.owner[j] - 1] = j - 1;
  }
  // Summed in the order of the smaller side's index, as before (same total bit for bit).
  for (long k = 0; k < c.rows(); ++k) {
    if (match[k] < 0) continue;
    const long row = c.transposed() ? match[k] : k;
    const long col = c.transposed() ? k : match[k];
    a.row_to_col[row] = col;
    a.col_to_row[col] = row;
    a.total_cost += cost(row, col);
  }
}

}  // namespace dynamic_gap
