#include "planner/tcsa_graph.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace mmc::planner {
namespace {

// A hash-table slot holds (the upper 32 bits of the node's hash) << 32 | node id.
constexpr std::uint64_t kFreeSlot = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint32_t kNotComputed = std::numeric_limits<std::uint32_t>::max();

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 29;
  return h;
}

// A face of a piece's cell, given in the original polyomino's frame, in the piece's own frame.
CellFace in_piece(const CutPiece& piece, const CellFace& face) {
  return {piece.to_piece(face.cell), face.face};
}

std::uint64_t tag_of(std::uint64_t hash) { return hash >> 32; }

std::uint64_t hash_parts(std::span<const std::uint32_t> parts) {
  std::uint64_t h = parts.size();
  for (const std::uint32_t s : parts) h = mix(h, s);
  return h;
}

}  // namespace

TcsaBuildStopped::TcsaBuildStopped(bool cancelled, std::size_t nodes, std::size_t edges)
    : std::runtime_error(std::string("the two-cut sub-assembly graph was not finished: ") +
                         (cancelled ? "cancelled" : "time limit") + " after " + std::to_string(nodes) + " nodes"),
      cancelled_(cancelled),
      nodes_(nodes),
      edges_(edges) {}

TcsaGraph::TcsaGraph(const Polyomino& target, const TcsaBuildLimits& limits) {
  if (target.empty()) throw std::invalid_argument("TcsaGraph: the target is empty");
  if (!target.is_connected()) throw std::invalid_argument("TcsaGraph: the target is not connected");
  intern(target);
  build(limits);
}

TcsaGraph::ShapeId TcsaGraph::intern(const Polyomino& shape) {
  const auto [it, added] = shape_ids_.try_emplace(shape, static_cast<ShapeId>(shapes_.size()));
  if (added) {
    shapes_.push_back(shape);
    shape_joins_.emplace_back(kNotComputed, kNotComputed);
  }
  return it->second;
}

std::pair<std::uint32_t, std::uint32_t> TcsaGraph::joins_making(ShapeId id, const std::function<void()>& look,
                                                                 const std::function<void()>& look_now) {
  if (shape_joins_[id].first != kNotComputed) return shape_joins_[id];
  const Polyomino shape = shapes_[id];  // interning the pieces may move shapes_
  const auto begin = static_cast<std::uint32_t>(joins_.size());
  for (const TwoCut& cut : monotone_two_cuts(shape, look_now)) {
    const auto& [p, q] = cut.pieces;
    TcsaJoin join{p.shape, q.shape, shape, {}};
    join.face_pairs.reserve(cut.face_pairs.size());
    for (const FacePair& pair : cut.face_pairs) {
      join.face_pairs.push_back({in_piece(p, pair.first), in_piece(q, pair.second)});
    }
    joins_.push_back(std::move(join));
    join_parts_.push_back(intern(p.shape));
    join_parts_.push_back(intern(q.shape));
    look();
  }
  shape_joins_[id] = {begin, static_cast<std::uint32_t>(joins_.size())};
  return shape_joins_[id];
}

std::span<const TcsaGraph::ShapeId> TcsaGraph::parts(TcsaNodeId id) const {
  return {node_parts_.data() + node_begin_[id], node_begin_[id + 1] - node_begin_[id]};
}

std::optional<TcsaNodeId> TcsaGraph::find_parts(std::span<const ShapeId> parts) const {
  const std::uint64_t hash = hash_parts(parts);
  const std::size_t mask = table_.size() - 1;
  for (std::size_t slot = static_cast<std::size_t>(hash) & mask;; slot = (slot + 1) & mask) {
    const std::uint64_t entry = table_[slot];
    if (entry == kFreeSlot) return std::nullopt;
    if (entry >> 32 != tag_of(hash)) continue;  // spares a visit to the node's parts
    const auto id = static_cast<TcsaNodeId>(entry);
    const auto candidate = this->parts(id);
    if (std::equal(candidate.begin(), candidate.end(), parts.begin(), parts.end())) return id;
  }
}

void TcsaGraph::place(TcsaNodeId id) {
  const std::uint64_t hash = hash_parts(parts(id));
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = static_cast<std::size_t>(hash) & mask;
  while (table_[slot] != kFreeSlot) slot = (slot + 1) & mask;
  table_[slot] = (std::uint64_t{tag_of(hash)} << 32) | id;
}

TcsaNodeId TcsaGraph::find_or_add(const std::vector<ShapeId>& parts) {
  if (const auto found = find_parts(parts)) return *found;
  const auto id = static_cast<TcsaNodeId>(node_count());
  node_parts_.insert(node_parts_.end(), parts.begin(), parts.end());
  node_begin_.push_back(node_parts_.size());
  if (2 * node_count() > table_.size()) {
    // At most half full, so probes stay short: rebuild four times as large.
    table_.assign(std::bit_ceil(4 * node_count()), kFreeSlot);
    for (TcsaNodeId k = 0; k < node_count(); ++k) place(k);
  } else {
    place(id);
  }
  return id;
}

void TcsaGraph::build(const TcsaBuildLimits& limits) {
  node_begin_ = {0};
  table_.assign(64, kFreeSlot);
  find_or_add({0});
  // Breadth first: cutting one part of a node adds one part, so each level of the search holds
  // the nodes with one more part than the level before, and node ids follow the levels.
  std::vector<ShapeId> current;
  std::vector<ShapeId> child;
  // The work done so far is the joins made (one per cut of a shape) and the edges made; the
  // limits are looked at after every kTcsaCheckWork of it.
  // The two-cuts of one wide shape can take long by themselves, so they look at the time too.
  std::size_t next_look = kTcsaCheckWork;
  const std::function<void()> look_now = [&] {
    if (limits.stop.stop_requested()) throw TcsaBuildStopped(true, node_count(), edges_.size());
    if (limits.deadline && std::chrono::steady_clock::now() > *limits.deadline) {
      throw TcsaBuildStopped(false, node_count(), edges_.size());
    }
  };
  const std::function<void()> look_at_limits = [&] {
    const std::size_t work = joins_.size() + edges_.size();
    if (work < next_look) return;
    next_look = work + kTcsaCheckWork;
    look_now();
  };
  for (TcsaNodeId node = 0; node < node_count(); ++node) {
    const auto node_parts = parts(node);
    current.assign(node_parts.begin(), node_parts.end());  // adding nodes may move node_parts_
    const auto first_edge = static_cast<std::ptrdiff_t>(edges_.size());
    for (std::size_t k = 0; k < current.size(); ++k) {
      if (k > 0 && current[k] == current[k - 1]) continue;  // each distinct shape once
      const auto [begin, end] = joins_making(current[k], look_at_limits, look_now);
      for (std::uint32_t j = begin; j < end; ++j) {
        child.assign(current.begin(), current.end());
        child.erase(child.begin() + static_cast<std::ptrdiff_t>(k));
        for (const ShapeId part : {join_parts_[2 * j], join_parts_[2 * j + 1]}) {
          child.insert(std::upper_bound(child.begin(), child.end(), part), part);
        }
        edges_.push_back({find_or_add(child), node, j});
        look_at_limits();
      }
    }
    if (edges_.size() > limits.max_edges) {
      throw UserError("the two-cut sub-assembly graph of this " + std::to_string(target().size()) +
                      "-cube target has more than " + std::to_string(limits.max_edges) +
                      " edges, the limit: the target is too large to plan by two-cuts");
    }
    std::sort(edges_.begin() + first_edge, edges_.end());  // the same `to`: by (from, join)
  }
  // The edges are now in (to, from, join) order; a stable counting sort by `from` gives the
  // (from, to, join) order and the range of each node's assembly edges.
  edge_begin_.assign(node_count() + 1, 0);
  for (const TcsaEdge& e : edges_) ++edge_begin_[e.from + 1];
  for (std::size_t k = 0; k < node_count(); ++k) edge_begin_[k + 1] += edge_begin_[k];
  std::vector<TcsaEdge> by_from(edges_.size());
  std::vector<std::size_t> next(edge_begin_.begin(), edge_begin_.end() - 1);
  for (const TcsaEdge& e : edges_) by_from[next[e.from]++] = e;
  edges_ = std::move(by_from);

  std::vector<ShapeId> singles;
  for (const Cell& c : target().cells()) singles.push_back(intern(Polyomino::single(c.type)));
  std::sort(singles.begin(), singles.end());
  singles_ = find_parts(singles);
}

PolyominoMultiset TcsaGraph::node(TcsaNodeId id) const {
  PolyominoMultiset shapes;
  for (const ShapeId s : parts(id)) shapes.add(shapes_[s]);
  return shapes;
}

std::optional<TcsaNodeId> TcsaGraph::find(const PolyominoMultiset& shapes) const {
  if (shapes.cube_count() != target().size()) return std::nullopt;
  std::vector<ShapeId> wanted;
  for (const PolyominoMultiset::Entry& e : shapes.entries()) {
    const auto it = shape_ids_.find(e.shape);
    if (it == shape_ids_.end()) return std::nullopt;
    wanted.insert(wanted.end(), static_cast<std::size_t>(e.count), it->second);
  }
  std::sort(wanted.begin(), wanted.end());
  return find_parts(wanted);
}

std::span<const TcsaEdge> TcsaGraph::assembly_edges(TcsaNodeId from) const {
  return {edges_.data() + edge_begin_[from], edge_begin_[from + 1] - edge_begin_[from]};
}

}  // namespace mmc::planner
