// The AND/OR graph of a product's assembly plans (concepts §2): nodes are
// subassemblies, hyperarcs split a node into k children by one feasible
// operation. Stored as flat arrays with offsets; built once, then read-only.
//
// Node order: by size, largest first (node 0 is the whole product), and in
// product order within a size. So every child has a larger id than its parent
// and a reverse sweep over the ids is a bottom-up order.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/support/LargeArray.hpp"
#include "core/model/PartSet.hpp"

namespace asmplan {

inline constexpr std::uint16_t kNoDirection = 0xFFFF;

class AndOrGraph {
 public:
  // Descriptive data copied from the product.
  std::string productName;
  std::vector<std::string> partNames;
  std::vector<std::string> operationNames;
  std::vector<Eigen::Vector3d> directions;
  std::vector<std::string> directionNames;

  int partCount() const { return static_cast<int>(partNames.size()); }
  int wordsPerSet() const { return words_; }
  std::size_t nodeCount() const { return dof_.size(); }
  std::size_t hyperarcCount() const { return weight_.size(); }

  PartSet nodeParts(std::size_t n) const;
  // "cap+stick": the node's part names in product order.
  std::string nodeName(std::size_t n) const;
  int nodeSize(std::size_t n) const;
  int nodeDof(std::size_t n) const { return dof_[n]; }
  // -1 when s is not a node.
  long long findNode(const PartSet& s) const;

  // Hyperarcs leaving node n: ids [first, last).
  std::uint32_t firstArc(std::size_t n) const { return arcBegin_[n]; }
  std::uint32_t lastArc(std::size_t n) const { return arcBegin_[n + 1]; }
  std::uint32_t arcParent(std::size_t h) const;
  std::span<const std::uint32_t> arcChildren(std::size_t h) const {
    if (childBegin_.empty()) return {children_.data() + 2 * h, 2};  // binary graph
    return {children_.data() + childBegin_[h], childBegin_[h + 1] - childBegin_[h]};
  }
  int arcWeight(std::size_t h) const { return weight_[h]; }
  int arcOperation(std::size_t h) const { return operation_[h]; }
  // The child that moves away from the others, as an index into arcChildren(h).
  int arcMovingChild(std::size_t h) const { return moving_[h] & ~kMovesTogether; }
  // Whether the moving child is one part of a group of interchangeable parts
  // (Product::interchangeable) that leave together along the hyperarc's
  // direction: the group is put in place by one operation, and its parts
  // are the hyperarc's single-part children of that group.
  bool arcMovesTogether(std::size_t h) const { return (moving_[h] & kMovesTogether) != 0; }
  // Flag in the stored moving index (children indices stay below it).
  static constexpr int kMovesTogether = 0x80;
  // Index into directions, or kNoDirection when the split is feasible without
  // a geometric direction (synthetic families, overrides without direction).
  std::uint16_t arcDirection(std::size_t h) const { return direction_[h]; }
  int maxArity() const;

  // Bytes held by the node and hyperarc arrays.
  std::size_t memoryBytes() const;

  // The arrays themselves, read-only, for views that copy nothing (the
  // Python module's NumPy arrays): wordsPerSet() words of part bits a node;
  // each node's first hyperarc (nodeCount() + 1 of them); each hyperarc's
  // children, two a hyperarc when childBegins() is empty (a binary graph),
  // else from childBegins()[h] to childBegins()[h + 1]; and per hyperarc
  // its weight, direction and operation.
  std::span<const std::uint64_t> nodeMasks() const { return masks_; }
  std::span<const std::int16_t> nodeDofs() const { return dof_; }
  std::span<const std::uint32_t> arcBegins() const { return arcBegin_; }
  std::span<const std::uint32_t> childBegins() const { return {childBegin_.data(), childBegin_.size()}; }
  std::span<const std::uint32_t> children() const { return {children_.data(), children_.size()}; }
  std::span<const std::int32_t> arcWeights() const { return {weight_.data(), weight_.size()}; }
  std::span<const std::uint16_t> arcDirections() const { return {direction_.data(), direction_.size()}; }
  std::span<const std::uint8_t> arcOperations() const { return {operation_.data(), operation_.size()}; }

 private:
  friend class AndOrGraphAssembler;
  int words_ = 1;
  std::vector<std::uint64_t> masks_;     // words_ per node
  std::vector<std::int16_t> dof_;
  std::vector<std::uint32_t> arcBegin_;  // nodes + 1
  LargeArray<std::uint32_t> childBegin_;  // hyperarcs + 1; empty when every hyperarc is binary
  LargeArray<std::uint32_t> children_;
  LargeArray<std::int32_t> weight_;
  LargeArray<std::uint16_t> direction_;
  LargeArray<std::uint8_t> operation_;
  LargeArray<std::uint8_t> moving_;
};

}  // namespace asmplan
