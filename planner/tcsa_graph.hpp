#pragma once
// The two-cut sub-assembly (TCSA) graph of a target (docs/architecture.md, "Global planner").
//
// Nodes are multisets of polyominoes (by canonical form, with counts) that a workspace may hold
// on the way to the target. The graph is built breadth first from the node {target}: every
// polyomino of a node is cut along every monotone two-cut (planner/two_cuts.hpp), and each cut
// gives the node in which that polyomino is replaced by its two pieces. The edge points from the
// cut node to the uncut one and means "join part P and part Q along this cut": it is an
// *assembly* edge, the way a planner moves through the graph. Different cuts of one polyomino
// that leave the same pieces give parallel edges (a column of three red cubes splits into a cube
// and a column of two in two ways, so two edges join them). A node with k polyominoes is k − 1
// joins from the target along every path; the last node holds the n single cubes (see
// singles_node).
//
// Typical use by the global planner:
//
//   const TcsaGraph graph(target);
//   if (const auto node = graph.find(shapes_of(structures))) {
//     for (const TcsaEdge& edge : graph.assembly_edges(*node)) {
//       const TcsaJoin& join = graph.join(edge);  // join.part_p + join.part_q -> join.joined
//       ... join.face_pairs (north–south first), graph.node(edge.to) ...
//     }
//   }
//
// Node and join identities are indices, stable for the life of the graph and the same for equal
// targets (the build is deterministic). A built graph is never changed, so its const functions
// may be called from several threads at once.
//
// Large targets take long to build (a 5x5 checkerboard square reaches the edge cap after 15 s
// and 1.4 GB; an 8x8 one runs out of memory first), so a build can be given a deadline and a
// stop token, as the global planner does with its time limit: looked at every kTcsaCheckWork
// joins and edges made, they end the build by throwing TcsaBuildStopped. A build either
// completes, the same every time, or gives no graph.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <stop_token>
#include <unordered_map>
#include <vector>

#include "core/polyomino.hpp"
#include "core/polyomino_multiset.hpp"
#include "planner/two_cuts.hpp"

namespace mmc::planner {

using TcsaNodeId = std::uint32_t;

/// Joining two parts along one cut. Shared by every edge that makes the same join, in whatever
/// node the two parts are.
struct TcsaJoin {
  Polyomino part_p;  // pieces[0] of the cut of `joined` (the piece with joined's first cell)
  Polyomino part_q;  // pieces[1]
  Polyomino joined;
  /// The faces to bring together: `first` a CellFace of part_p in part_p's canonical frame,
  /// `second` the touching CellFace of part_q in part_q's frame, so that
  /// join(part_p, pair.first, part_q, pair.second).shape == joined for every pair. North–south
  /// pairs come first.
  std::vector<FacePair> face_pairs;
};

/// An assembly edge: in node `from`, joining the parts of join `join` gives node `to`.
struct TcsaEdge {
  TcsaNodeId from = 0;
  TcsaNodeId to = 0;
  std::uint32_t join = 0;  // index for TcsaGraph::join
  auto operator<=>(const TcsaEdge&) const = default;
};

/// Default cap on the edges of a TCSA graph: random 16-cube targets stay below 2 million, the
/// 4x4 square has 7.0 million (about 250 MB, 1.5 s); an 18-cube 3x6 rectangle has 36 million.
inline constexpr std::size_t kDefaultMaxTcsaEdges = 20'000'000;

/// Joins and edges made between two looks at the deadline and the stop token. The work of a
/// build goes with them (each cut of a shape is a join; a node of a large target has thousands
/// of edges), and 4096 take 10-30 ms, so a build stops soon after its deadline (at worst
/// after finding the cuts of one more shape: 0.2 s for 64 cubes) and the clock costs nothing.
inline constexpr std::size_t kTcsaCheckWork = 4096;

/// What bounds one build.
struct TcsaBuildLimits {
  std::size_t max_edges = kDefaultMaxTcsaEdges;
  std::optional<std::chrono::steady_clock::time_point> deadline;  // none: no time limit
  std::stop_token stop;
};

/// A build ended by its deadline or its stop token, with the size it had reached.
class TcsaBuildStopped : public std::runtime_error {
 public:
  TcsaBuildStopped(bool cancelled, std::size_t nodes, std::size_t edges);
  bool cancelled() const { return cancelled_; }  // false: the deadline passed
  std::size_t nodes() const { return nodes_; }   // nodes found when it stopped
  std::size_t edges() const { return edges_; }

 private:
  bool cancelled_;
  std::size_t nodes_;
  std::size_t edges_;
};

class TcsaGraph {
 public:
  /// Builds the whole graph. `target` must be non-empty and connected (throws
  /// std::invalid_argument otherwise); validity (same-type east–west neighbours) is not checked.
  /// Throws UserError when the graph would have more than `limits.max_edges` edges (the target
  /// is too large to plan by two-cuts within that memory), and TcsaBuildStopped when the
  /// deadline passes or a stop is requested before the build is done.
  TcsaGraph(const Polyomino& target, const TcsaBuildLimits& limits);
  explicit TcsaGraph(const Polyomino& target, std::size_t max_edges = kDefaultMaxTcsaEdges)
      : TcsaGraph(target, TcsaBuildLimits{max_edges, std::nullopt, {}}) {}

  const Polyomino& target() const { return shapes_[0]; }
  std::size_t node_count() const { return node_begin_.size() - 1; }
  std::size_t edge_count() const { return edges_.size(); }
  std::size_t join_count() const { return joins_.size(); }

  /// The node {target}: always 0. Nodes are numbered breadth first, so a node with k parts comes
  /// before every node with k + 1 parts.
  TcsaNodeId target_node() const { return 0; }
  /// The node of the n single cubes (then the last node). Every node leads down to it as long as
  /// every polyomino of two or more cubes has a monotone two-cut; no polyomino without one is
  /// known (none among 117,000 random shapes of 2 to 40 cubes), but that is not proven, so this
  /// is empty should the single cubes not be reached.
  std::optional<TcsaNodeId> singles_node() const { return singles_; }

  /// The multiset a node stands for.
  PolyominoMultiset node(TcsaNodeId id) const;
  /// Number of polyominoes in a node, counting repeats.
  std::size_t part_count(TcsaNodeId id) const { return node_begin_[id + 1] - node_begin_[id]; }
  /// The node holding exactly `shapes`, if there is one (a hashed look-up).
  std::optional<TcsaNodeId> find(const PolyominoMultiset& shapes) const;
  bool contains(const PolyominoMultiset& shapes) const { return find(shapes).has_value(); }
  /// Whether some node holds `shape`: a structure of another shape is in no assembly of the
  /// target, and only pulling it apart brings the workspace back to the graph.
  bool has_part(const Polyomino& shape) const { return shape_ids_.contains(shape); }

  /// The joins that can be made in node `from`, sorted by (to, join); empty for the target node.
  std::span<const TcsaEdge> assembly_edges(TcsaNodeId from) const;
  /// Every edge, sorted by (from, to, join).
  std::span<const TcsaEdge> edges() const { return edges_; }
  const TcsaJoin& join(const TcsaEdge& edge) const { return joins_[edge.join]; }
  const TcsaJoin& join(std::uint32_t id) const { return joins_[id]; }

 private:
  using ShapeId = std::uint32_t;

  ShapeId intern(const Polyomino& shape);
  // The joins that make shape `id`, one per monotone two-cut, computed on first use; `look`
  // is called after each join made, `look_now` while the cuts are enumerated (both can throw).
  std::pair<std::uint32_t, std::uint32_t> joins_making(ShapeId id, const std::function<void()>& look,
                                                       const std::function<void()>& look_now);
  std::span<const ShapeId> parts(TcsaNodeId id) const;
  std::optional<TcsaNodeId> find_parts(std::span<const ShapeId> parts) const;
  TcsaNodeId find_or_add(const std::vector<ShapeId>& parts);
  void place(TcsaNodeId id);  // into table_, which must have room
  void build(const TcsaBuildLimits& limits);

  std::vector<Polyomino> shapes_;  // shapes_[0] is the target
  std::unordered_map<Polyomino, ShapeId> shape_ids_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> shape_joins_;  // [begin, end) into joins_
  std::vector<TcsaJoin> joins_;
  std::vector<ShapeId> join_parts_;  // for join j: part_p at 2j, part_q at 2j + 1

  // Node k holds the sorted shape ids node_parts_[node_begin_[k] .. node_begin_[k + 1]).
  std::vector<ShapeId> node_parts_;
  std::vector<std::size_t> node_begin_;
  std::vector<std::uint64_t> table_;  // open-addressing hash set of node ids (with hash tags)

  std::vector<TcsaEdge> edges_;         // sorted by (from, to, join)
  std::vector<std::size_t> edge_begin_;  // edges of node k: [edge_begin_[k], edge_begin_[k + 1])
  std::optional<TcsaNodeId> singles_;
};

}  // namespace mmc::planner
