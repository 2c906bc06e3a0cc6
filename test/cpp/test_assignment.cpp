// Tests of the rectangular assignment solver: hand-enumerated optima, brute force over all
// injective maps on small random matrices, error reporting and degenerate shapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>

#include "dynamic_gap/assignment.hpp"
#include "dynamic_gap/errors.hpp"
// Last: its malloc replacements must follow the C library's declarations (Eigen's mm_malloc.h).
#include "allocation_counter.hpp"

using namespace dynamic_gap;

namespace {

Eigen::MatrixXd mat(long rows, long cols, std::initializer_list<double> values) {
  Eigen::MatrixXd m(rows, cols);
  auto it = values.begin();
  for (long i = 0; i < rows; ++i)
    for (long j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}

/// Checks that `a` is a valid matching of `cost` (min(rows, cols) distinct pairs, both
/// index maps consistent, total equal to the sum of the chosen entries).
void expect_valid(const Eigen::MatrixXd& cost, const Assignment& a) {
  ASSERT_EQ(a.row_to_col.size(), static_cast<std::size_t>(cost.rows()));
  ASSERT_EQ(a.col_to_row.size(), static_cast<std::size_t>(cost.cols()));
  long pairs = 0;
  double sum = 0.0;
  for (long i = 0; i < cost.rows(); ++i) {
    const long j = a.row_to_col[i];
    if (j < 0) continue;
    ASSERT_LT(j, cost.cols());
    EXPECT_EQ(a.col_to_row[j], i);
    sum += cost(i, j);
    ++pairs;
  }
  long back = 0;
  for (long j = 0; j < cost.cols(); ++j) {
    const long i = a.col_to_row[j];
    if (i < 0) continue;
    ASSERT_LT(i, cost.rows());
    EXPECT_EQ(a.row_to_col[i], j);
    ++back;
  }
  EXPECT_EQ(pairs, std::min(cost.rows(), cost.cols()));
  EXPECT_EQ(back, pairs);
  EXPECT_NEAR(a.total_cost, sum, 1e-9 * (1.0 + std::abs(sum)));
}

/// Minimum over every injective map of the smaller side into the larger one.
double brute_force(const Eigen::MatrixXd& cost) {
  const bool t = cost.rows() > cost.cols();
  const Eigen::MatrixXd c = t ? Eigen::MatrixXd(cost.transpose()) : cost;
  const long n = c.rows(), m = c.cols();
  std::vector<long> cols(m);
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {  // every permutation of the columns; its first n entries are one injective map
    double s = 0.0;
    for (long i = 0; i < n; ++i) s += c(i, cols[i]);
    best = std::min(best, s);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

}  // namespace

TEST(Assignment, HandEnumerated3x3) {
  // Six permutations: (0,1,2)=6 (0,2,1)=11 (1,0,2)=5 (1,2,0)=9 (2,0,1)=7 (2,1,0)=6.
  const Eigen::MatrixXd c = mat(3, 3, {4, 1, 3, 2, 0, 5, 3, 2, 2});
  const Assignment a = solve_assignment(c);
  expect_valid(c, a);
  EXPECT_EQ(a.row_to_col, (std::vector<long>{1, 0, 2}));
  EXPECT_EQ(a.col_to_row, (std::vector<long>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(a.total_cost, 5.0);
}

TEST(Assignment, GreedyIsNotOptimal) {
  // Greedy on the smallest entry takes (0,0)=1 and is then forced to (1,1)=100: 101.
  // The optimum is (0,1)+(1,0) = 2 + 3 = 5.
  const Eigen::MatrixXd c = mat(2, 2, {1, 2, 3, 100});
  const Assignment a = solve_assignment(c);
  EXPECT_EQ(a.row_to_col, (std::vector<long>{1, 0}));
  EXPECT_DOUBLE_EQ(a.total_cost, 5.0);
}

TEST(Assignment, WideAndTallRectangles) {
  // 2x3: pairs (0,0)(1,1)=5 (0,0)(1,2)=7 (0,1)(1,0)=4 (0,1)(1,2)=8 (0,2)(1,0)=5 (0,2)(1,1)=7.
  const Eigen::MatrixXd wide = mat(2, 3, {1, 2, 3, 2, 4, 6});
  const Assignment a = solve_assignment(wide);
  expect_valid(wide, a);
  EXPECT_EQ(a.row_to_col, (std::vector<long>{1, 0}));
  EXPECT_EQ(a.col_to_row, (std::vector<long>{1, 0, -1}));
  EXPECT_DOUBLE_EQ(a.total_cost, 4.0);
  // Its transpose has the same optimum with the roles of rows and columns swapped.
  const Eigen::MatrixXd tall = wide.transpose();
  const Assignment b = solve_assignment(tall);
  expect_valid(tall, b);
  EXPECT_EQ(b.row_to_col, (std::vector<long>{1, 0, -1}));
  EXPECT_EQ(b.col_to_row, (std::vector<long>{1, 0}));
  EXPECT_DOUBLE_EQ(b.total_cost, 4.0);
}

TEST(Assignment, SingleRowAndColumnPickTheMinimum) {
  const Eigen::MatrixXd row = mat(1, 4, {3, -2, 7, -1});
  const Assignment a = solve_assignment(row);
  EXPECT_EQ(a.row_to_col, (std::vector<long>{1}));
  EXPECT_EQ(a.col_to_row, (std::vector<long>{-1, 0, -1, -1}));
  EXPECT_DOUBLE_EQ(a.total_cost, -2.0);
  const Assignment b = solve_assignment(row.transpose());
  EXPECT_EQ(b.row_to_col, (std::vector<long>{-1, 0, -1, -1}));
  EXPECT_DOUBLE_EQ(b.total_cost, -2.0);
}

TEST(Assignment, NegativeCosts) {
  // (0,0)+(1,1) = -3, (0,1)+(1,0) = -8.
  const Eigen::MatrixXd c = mat(2, 2, {-1, -5, -3, -2});
  const Assignment a = solve_assignment(c);
  EXPECT_EQ(a.row_to_col, (std::vector<long>{1, 0}));
  EXPECT_DOUBLE_EQ(a.total_cost, -8.0);
}

TEST(Assignment, MatchesBruteForceOnRandomSmallMatrices) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> side(1, 6);
  std::uniform_real_distribution<double> real(-10.0, 10.0);
  std::uniform_int_distribution<int> small(0, 3);  // many ties
  for (int trial = 0; trial < 600; ++trial) {
    const long r = side(rng), c = side(rng);
    Eigen::MatrixXd cost(r, c);
    const bool ties = trial % 3 == 0;
    for (long i = 0; i < r; ++i)
      for (long j = 0; j < c; ++j) cost(i, j) = ties ? small(rng) : real(rng);
    const Assignment a = solve_assignment(cost);
    SCOPED_TRACE("trial " + std::to_string(trial) + " shape " + std::to_string(r) + "x" +
                 std::to_string(c));
    expect_valid(cost, a);
    const double best = brute_force(cost);
    EXPECT_NEAR(a.total_cost, best, 1e-9 * (1.0 + std::abs(best)));
  }
}

TEST(Assignment, LargeMagnitudeOffsetsDoNotChangeTheMatching) {
  // Adding a constant to every entry of a square matrix adds n*k to every assignment,
  // so the optimal matching is the same.
  const Eigen::MatrixXd c = mat(3, 3, {4, 1, 3, 2, 0, 5, 3, 2, 2});
  const Eigen::MatrixXd shifted = c.array() + 1e6;
  const Assignment a = solve_assignment(shifted);
  EXPECT_EQ(a.row_to_col, (std::vector<long>{1, 0, 2}));
  EXPECT_NEAR(a.total_cost, 3e6 + 5.0, 1e-6);
}

TEST(Assignment, NonFiniteEntryIsNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf}) {
    Eigen::MatrixXd c = Eigen::MatrixXd::Ones(3, 4);
    c(1, 2) = bad;
    try {
      solve_assignment(c);
      FAIL() << "expected InvalidInput for " << bad;
    } catch (const InvalidInput& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("cost(1, 2)"), std::string::npos) << msg;
      EXPECT_NE(msg.find("finite"), std::string::npos) << msg;
    }
  }
}

TEST(Assignment, EmptyMatrices) {
  for (auto [r, c] : {std::pair<long, long>{0, 0}, {0, 3}, {3, 0}}) {
    const Assignment a = solve_assignment(Eigen::MatrixXd(r, c));
    EXPECT_EQ(a.row_to_col, std::vector<long>(r, -1));
    EXPECT_EQ(a.col_to_row, std::vector<long>(c, -1));
    EXPECT_EQ(a.total_cost, 0.0);
  }
}

// The workspace overload, one workspace and result reused over shapes that grow, shrink and
// turn (tall matrices are read transposed in place): the value function's result each time,
// and no allocation once the buffers have held the largest shape.
TEST(Assignment, ReusedWorkspaceGivesTheValueResultWithoutAllocating) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> side(1, 7);
  std::uniform_real_distribution<double> real(0.0, 10.0);
  AssignmentWorkspace workspace;
  Assignment reused;
  std::vector<double> buffer(7 * 7);
  for (int trial = 0; trial < 300; ++trial) {
    const long r = side(rng), c = side(rng);
    const bool ties = trial % 4 == 0;
    for (long k = 0; k < r * c; ++k) buffer[k] = ties ? std::floor(real(rng) / 4) : real(rng);
    const Eigen::Map<const Eigen::MatrixXd> cost(buffer.data(), r, c);
    const Assignment fresh = solve_assignment(Eigen::MatrixXd(cost));
    solve_assignment(cost, workspace, reused);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_EQ(reused.row_to_col, fresh.row_to_col);
    EXPECT_EQ(reused.col_to_row, fresh.col_to_row);
    EXPECT_EQ(reused.total_cost, fresh.total_cost);
  }
  if (!dynamic_gap::testing::kAllocationCounterAvailable) {
    GTEST_SKIP() << "AddressSanitizer owns malloc";
  }
  solve_assignment(Eigen::Map<const Eigen::MatrixXd>(buffer.data(), 7, 7), workspace, reused);
  for (auto [r, c] : {std::pair<long, long>{7, 7}, {7, 3}, {2, 7}}) {
    const Eigen::Map<const Eigen::MatrixXd> cost(buffer.data(), r, c);
    dynamic_gap::testing::CountedAllocations counted;
    solve_assignment(cost, workspace, reused);
    EXPECT_EQ(counted.count(), 0) << r << "x" << c;
  }
}
