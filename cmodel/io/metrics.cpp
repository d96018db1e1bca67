#include "io/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace famc {

namespace {

void check_comparable(const AnimatedMesh& original, const AnimatedMesh& decoded) {
  if (original.frames.empty()) throw std::invalid_argument("metrics: mesh has no frames");
  if (original.num_vertices == 0) throw std::invalid_argument("metrics: mesh has no vertices");
  if (original.num_vertices != decoded.num_vertices ||
      original.frames.size() != decoded.frames.size()) {
    throw std::invalid_argument("metrics: shapes differ: " + std::to_string(original.num_vertices) +
                                " vertices x " + std::to_string(original.frames.size()) +
                                " frames vs " + std::to_string(decoded.num_vertices) + " x " +
                                std::to_string(decoded.frames.size()));
  }
  for (std::size_t f = 0; f < original.frames.size(); ++f) {
    if (original.frames[f].size() != original.num_vertices ||
        decoded.frames[f].size() != original.num_vertices) {
      throw std::invalid_argument("metrics: frame " + std::to_string(f) +
                                  " does not hold num_vertices positions");
    }
  }
}

// Calls visit(original coordinate, decoded coordinate) for every coordinate of every frame.
template <typename Visit>
void for_each_coordinate_pair(const AnimatedMesh& original, const AnimatedMesh& decoded,
                              Visit visit) {
  for (std::size_t f = 0; f < original.frames.size(); ++f) {
    for (std::size_t v = 0; v < original.num_vertices; ++v) {
      for (std::size_t axis = 0; axis < 3; ++axis) {
        visit(original.frames[f][v][axis], decoded.frames[f][v][axis]);
      }
    }
  }
}

double squared_error_sum(const AnimatedMesh& original, const AnimatedMesh& decoded) {
  double sum = 0.0;
  for_each_coordinate_pair(original, decoded,
                           [&sum](double a, double b) { sum += (a - b) * (a - b); });
  return sum;
}

}  // namespace

double kg_error_percent(const AnimatedMesh& original, const AnimatedMesh& decoded) {
  check_comparable(original, decoded);
  const double error = squared_error_sum(original, decoded);

  // Two passes per frame (centroid, then deviations) instead of sum(x^2) - n * mean^2, which
  // cancels catastrophically for meshes far from the origin.
  double spread = 0.0;
  for (const std::vector<Position>& frame : original.frames) {
    Position centroid = {0.0, 0.0, 0.0};
    for (const Position& position : frame) {
      for (std::size_t axis = 0; axis < 3; ++axis) centroid[axis] += position[axis];
    }
    for (double& mean : centroid) mean /= static_cast<double>(frame.size());
    for (const Position& position : frame) {
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const double deviation = position[axis] - centroid[axis];
        spread += deviation * deviation;
      }
    }
  }

  if (error == 0.0) return 0.0;
  if (spread == 0.0) return std::numeric_limits<double>::infinity();
  return 100.0 * std::sqrt(error / spread);
}

double rmse(const AnimatedMesh& original, const AnimatedMesh& decoded) {
  check_comparable(original, decoded);
  const double count = 3.0 * static_cast<double>(original.num_vertices) *
                       static_cast<double>(original.frames.size());
  return std::sqrt(squared_error_sum(original, decoded) / count);
}

double max_abs_error(const AnimatedMesh& original, const AnimatedMesh& decoded) {
  check_comparable(original, decoded);
  double largest = 0.0;
  for_each_coordinate_pair(original, decoded, [&largest](double a, double b) {
    largest = std::max(largest, std::fabs(a - b));
  });
  return largest;
}

double bits_per_vertex_per_frame(uint64_t bits, uint32_t vertices, uint32_t frames) {
  if (vertices == 0 || frames == 0) {
    throw std::invalid_argument("bits_per_vertex_per_frame: vertices and frames must be positive");
  }
  return static_cast<double>(bits) / (static_cast<double>(vertices) * static_cast<double>(frames));
}

}  // namespace famc
