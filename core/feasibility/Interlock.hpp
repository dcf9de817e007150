// Pairs of parts that no plan can separate: each blocks the other along
// every candidate direction, so the step that would take them apart never
// exists, whatever the other parts do. Either the meshes interpenetrate
// (an overlap: core/feasibility/Interference.hpp says what it is), or they are
// interlocked without touching too deep: a collar behind a hole too small
// for it, a screw whose straight way out ends in a wall. Found from the
// blocking relation, and described with the farthest straight move that
// the smaller part makes before it meets the other.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/feasibility/DirectionalBlocking.hpp"
#include "core/feasibility/Directions.hpp"
#include "core/model/Product.hpp"

namespace asmplan {

// The pairs (a < b) that block each other along every direction and that
// no allowing split override separates; the overlapping pairs included.
std::vector<std::pair<int, int>> inseparablePairs(const Product& p, const DirectionalBlocking& blocking);
// The same without the overlapping pairs: the interlocked ones, blocked every
// way while their meshes do not cross (meaningful over the planner's own
// candidate directions).
std::vector<std::pair<int, int>> interlockedPairs(const Product& p, const DirectionalBlocking& blocking);

// The farthest straight move of one part of an interlocked pair away from
// the other, along the axis directions and the pair's joint axis.
struct InterlockMove {
  int moving = -1, other = -1;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double travel = 0;  // how far it goes before it meets `other` (the meshes as they are)
  Eigen::Vector3d where = Eigen::Vector3d::Zero();  // a point of the first contact
};
InterlockMove farthestMove(const Product& p, int a, int b);

// One clause per pair, with the line of product.json that accepts it:
// "overlap": "ignore" for an overlap, "leaves" for an interlock.
std::string inseparableAdvice(const Product& p, int a, int b, const DirectionalBlocking& blocking);

// The entry of product.json's top-level "leaves" that declares a way out
// the straight test cannot see, for two parts without a liaison:
// {"part": P, "from": Q, "along": [x, y, z]}.
std::string wayOutLine(const std::string& part, const std::string& from, const Eigen::Vector3d& along);

// Why the product has no plan when some pairs are inseparable (at most
// four described in full), or "" when there are none.
std::string inseparableReason(const Product& p, const DirectionalBlocking& blocking,
                              const std::vector<std::pair<int, int>>& pairs, unsigned threads = machineThreads());

}  // namespace asmplan
