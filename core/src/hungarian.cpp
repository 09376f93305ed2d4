// Rectangular assignment by successive shortest augmenting paths with dual potentials.
//
// Invariant: for row potentials u and column potentials v, every reduced cost
// c(i,j) - u(i) - v(j) is >= 0 and is 0 on every assigned pair. Adding one row at a time, a
// Dijkstra search over the columns (on reduced costs) finds the cheapest alternating path from
// the new row to a free column; shifting the potentials by the search distances keeps the
// invariant, and flipping the path grows the assignment by one. After all rows are added the
// invariant certifies optimality (complementary slackness of the assignment LP).
#include "hungarian.h"

#include <algorithm>
#include <limits>

namespace primseg {
namespace detail {
namespace {

// rows <= cols. Returns the column of each row.
std::vector<int> assignRowsToColumns(const std::vector<double>& cost, size_t rows, size_t cols) {
  const double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<double> rowPotential(rows, 0.0);
  std::vector<double> colPotential(cols, 0.0);
  std::vector<int> ownerOfColumn(cols, kUnassigned);

  std::vector<double> distance(cols);        // tentative search distance of each column
  std::vector<int> reachedFromColumn(cols);  // previous column on the path (-1: the new row)
  std::vector<char> settled(cols);
  std::vector<size_t> settledColumns;
  settledColumns.reserve(cols);

  for (size_t newRow = 0; newRow < rows; ++newRow) {
    std::fill(distance.begin(), distance.end(), kInfinity);
    std::fill(reachedFromColumn.begin(), reachedFromColumn.end(), kUnassigned);
    std::fill(settled.begin(), settled.end(), 0);
    settledColumns.clear();

    size_t frontierRow = newRow;
    int frontierColumn = kUnassigned;  // column whose owner is frontierRow (none for newRow)
    double pathLength = 0.0;           // distance of frontierColumn (0 for the new row)
    size_t freeColumn = cols;

    while (freeColumn == cols) {
      // Relax the edges out of the frontier row.
      const double* costRow = &cost[frontierRow * cols];
      size_t nearest = cols;
      double nearestDistance = kInfinity;
      for (size_t j = 0; j < cols; ++j) {
        if (settled[j]) continue;
        const double candidate =
            pathLength + costRow[j] - rowPotential[frontierRow] - colPotential[j];
        if (candidate < distance[j]) {
          distance[j] = candidate;
          reachedFromColumn[j] = frontierColumn;
        }
        if (distance[j] < nearestDistance) {
          nearestDistance = distance[j];
          nearest = j;
        }
      }
      if (nearest == cols) {  // only with non-finite costs (a broken precondition): stay total
        nearest =
            static_cast<size_t>(std::find(settled.begin(), settled.end(), 0) - settled.begin());
        nearestDistance = distance[nearest];
      }
      settled[nearest] = 1;
      settledColumns.push_back(nearest);
      if (ownerOfColumn[nearest] == kUnassigned) {
        freeColumn = nearest;
      } else {
        frontierRow = static_cast<size_t>(ownerOfColumn[nearest]);
        frontierColumn = static_cast<int>(nearest);
        pathLength = nearestDistance;
      }
    }

    // Shift potentials so reduced costs stay non-negative and the path becomes tight.
    const double total = distance[freeColumn];
    rowPotential[newRow] += total;
    for (size_t j : settledColumns) {
      if (j == freeColumn) continue;
      const double shift = total - distance[j];
      colPotential[j] -= shift;
      rowPotential[static_cast<size_t>(ownerOfColumn[j])] += shift;
    }

    // Flip the alternating path: every column on it takes the row that reached it.
    int column = static_cast<int>(freeColumn);
    while (column != kUnassigned) {
      const int previous = reachedFromColumn[static_cast<size_t>(column)];
      ownerOfColumn[static_cast<size_t>(column)] =
          previous == kUnassigned ? static_cast<int>(newRow)
                                  : ownerOfColumn[static_cast<size_t>(previous)];
      column = previous;
    }
  }

  std::vector<int> columnOfRow(rows, kUnassigned);
  for (size_t j = 0; j < cols; ++j) {
    if (ownerOfColumn[j] != kUnassigned)
      columnOfRow[static_cast<size_t>(ownerOfColumn[j])] = static_cast<int>(j);
  }
  return columnOfRow;
}

}  // namespace

std::vector<int> solveMinCostAssignment(const std::vector<double>& cost, size_t rows, size_t cols) {
  if (rows == 0 || cols == 0) return std::vector<int>(rows, kUnassigned);
  if (rows <= cols) return assignRowsToColumns(cost, rows, cols);
  std::vector<double> transposed(rows * cols);
  for (size_t i = 0; i < rows; ++i)
    for (size_t j = 0; j < cols; ++j) transposed[j * rows + i] = cost[i * cols + j];
  const std::vector<int> rowOfColumn = assignRowsToColumns(transposed, cols, rows);
  std::vector<int> columnOfRow(rows, kUnassigned);
  for (size_t j = 0; j < cols; ++j)
    columnOfRow[static_cast<size_t>(rowOfColumn[j])] = static_cast<int>(j);
  return columnOfRow;
}

std::vector<int> solveMaxWeightAssignment(const std::vector<double>& weight, size_t rows,
                                          size_t cols) {
  std::vector<double> cost(weight.size());
  std::transform(weight.begin(), weight.end(), cost.begin(), [](double w) { return -w; });
  return solveMinCostAssignment(cost, rows, cols);
}

}  // namespace detail
}  // namespace primseg
