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

/// @brief Solves the rectangular assignment problem by successive shortest augmenting paths
///        with dual potentials (the Hungarian method in its O(n^2 m) form, n = min side).
/// @throws InvalidInput when an entry is not finite (the message names the entry).
Assignment solve_assignment(const Eigen::MatrixXd& cost);

}  // namespace dynamic_gap
