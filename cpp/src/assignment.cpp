#include "dynamic_gap/assignment.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "dynamic_gap/errors.hpp"

namespace dynamic_gap {
namespace {

/// Rows <= cols. Potentials u (rows) and v (cols) keep every reduced cost c - u - v >= 0;
/// each row is added by growing a shortest-path tree over columns on reduced costs until a
/// free column is reached, then the path is flipped. Index 0 is a virtual column.
std::vector<long> match_rows(const Eigen::MatrixXd& c) {
  const long n = c.rows(), m = c.cols();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), slack(m + 1);
  std::vector<long> owner(m + 1, 0), parent(m + 1, 0);  // owner[j]: row (1-based) on column j
  std::vector<char> done(m + 1);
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
  std::vector<long> row_to_col(n, -1);
  for (long j = 1; j <= m; ++j) {
    if (owner[j] != 0) row_to_col[owner[j] - 1] = j - 1;
  }
  return row_to_col;
}

}  // namespace

Assignment solve_assignment(const Eigen::MatrixXd& cost) {
  for (long i = 0; i < cost.rows(); ++i) {
    for (long j = 0; j < cost.cols(); ++j) {
      if (!std::isfinite(cost(i, j))) {
        std::ostringstream field;
        field << "cost(" << i << ", " << j << ")";
        require_input(false, field.str(), "finite", cost(i, j));
      }
    }
  }
  Assignment a;
  a.row_to_col.assign(cost.rows(), -1);
  a.col_to_row.assign(cost.cols(), -1);
  if (cost.rows() == 0 || cost.cols() == 0) return a;
  const bool transpose = cost.rows() > cost.cols();
  const std::vector<long> match = transpose ? match_rows(cost.transpose()) : match_rows(cost);
  for (std::size_t k = 0; k < match.size(); ++k) {
    if (match[k] < 0) continue;
    const long row = transpose ? match[k] : static_cast<long>(k);
    const long col = transpose ? static_cast<long>(k) : match[k];
    a.row_to_col[row] = col;
    a.col_to_row[col] = row;
    a.total_cost += cost(row, col);
  }
  return a;
}

}  // namespace dynamic_gap
