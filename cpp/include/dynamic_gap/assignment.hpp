/// @file assignment.hpp
/// @brief Rectangular linear assignment (minimum total cost), solved exactly.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace dynamic_gap {

/// @brief A minimum-cost matching of rows to columns; min(rows, cols) pairs.
struct Assignment {
  std::vector<long> row_to_col;  ///< column of each row, -1 for an unmatched row
  std::vector<long> col_to_row;  ///< row of each column, -1 for an unmatched column
  double total_cost = 0.0;
};

/// @brief The solver's scratch buffers, kept by a caller that solves every cycle so that a
///        solve of no larger a matrix than before allocates nothing. Contents are internal.
struct AssignmentWorkspace {
  std::vector<double> u, v, slack;
  std::vector<long> owner, parent, match;
  std::vector<char> done;
};

/// @brief Solves the rectangular assignment problem by successive shortest augmenting paths
///        with dual potentials (the Hungarian method in its O(n^2 m) form, n = min side).
/// @throws InvalidInput when an entry is not finite (the message names the entry).
Assignment solve_assignment(const Eigen::MatrixXd& cost);

/// @brief The same solve into a caller-owned result and workspace (both reused across calls:
///        no allocation once they have held a matrix as large). `cost` may map any buffer.
/// @throws InvalidInput as above.
void solve_assignment(const Eigen::Ref<const Eigen::MatrixXd>& cost, AssignmentWorkspace& workspace,
                      Assignment& result);

}  // namespace dynamic_gap
