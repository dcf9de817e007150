// The candidate directions D of concepts §3: the six axis directions, the
// axes and normals of the liaisons' joints and fits, the model's extra directions and
// the directions of split overrides, each with its opposite, without repeats.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/model/Product.hpp"

namespace asmplan {

struct DirectionSet {
  std::vector<Eigen::Vector3d> vectors;  // unit
  std::vector<std::string> names;        // "+x", "-z", or "(0.707,0.707,0)"
  std::vector<int> opposite;             // index of -d

  int size() const { return static_cast<int>(vectors.size()); }
  // Index of the direction equal to v within 1e-9, or -1.
  int find(const Eigen::Vector3d& v) const;
  // Adds v (normalised; not zero) and -v, unless v is there already.
  void add(Eigen::Vector3d v);
};

DirectionSet candidateDirections(const Product& p);

}  // namespace asmplan
