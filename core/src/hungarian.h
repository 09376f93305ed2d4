// Optimal one-to-one assignment on a rectangular cost matrix (the Hungarian method in its
// shortest-augmenting-path form with dual potentials, after Jonker & Volgenant). Used by the
// evaluation to match ground-truth segments to predicted clusters maximising the total IoU.
#pragma once

#include <cstddef>
#include <vector>

namespace primseg {
namespace detail {

constexpr int kUnassigned = -1;

/// Minimise the total cost of a one-to-one assignment between the rows and the columns of the
/// row-major `rows x cols` matrix `cost` (all entries finite). When rows <= cols every row gets a
/// distinct column; otherwise every column gets a distinct row and the remaining rows stay
/// kUnassigned. Returns the column of each row. O(min^2 * max) time, O(rows * cols) memory.
std::vector<int> solveMinCostAssignment(const std::vector<double>& cost, size_t rows, size_t cols);

/// Same, maximising the total of `weight` (e.g. IoU).
std::vector<int> solveMaxWeightAssignment(const std::vector<double>& weight, size_t rows,
                                          size_t cols);

}  // namespace detail
}  // namespace primseg
