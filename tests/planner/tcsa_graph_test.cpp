// The TCSA graph: hand-built graphs of small targets, and the structure of random ones.

#include "planner/tcsa_graph.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <map>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "planner/instance_generators.hpp"
#include "planner/shape_library.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::shape_from_rows;

const Polyomino kRed = Polyomino::single(CubeType::kRed);
const Polyomino kBlue = Polyomino::single(CubeType::kBlue);

std::set<PolyominoMultiset> node_set(const TcsaGraph& graph) {
  std::set<PolyominoMultiset> nodes;
  for (TcsaNodeId id = 0; id < graph.node_count(); ++id) nodes.insert(graph.node(id));
  return nodes;
}

// (from, to) -> number of parallel edges, by multiset.
std::map<std::pair<PolyominoMultiset, PolyominoMultiset>, int> edge_counts(const TcsaGraph& graph) {
  std::map<std::pair<PolyominoMultiset, PolyominoMultiset>, int> counts;
  for (const TcsaEdge& e : graph.edges()) ++counts[{graph.node(e.from), graph.node(e.to)}];
  return counts;
}

// Everything the graph must satisfy for any target.
void check_structure(const TcsaGraph& graph) {
  const Polyomino& target = graph.target();
  const std::size_t n = target.size();
  EXPECT_EQ(graph.node(graph.target_node()), PolyominoMultiset({target}));
  PolyominoMultiset singles;
  singles.add(kRed, static_cast<int>(target.count(CubeType::kRed)));
  singles.add(kBlue, static_cast<int>(target.count(CubeType::kBlue)));
  ASSERT_TRUE(graph.singles_node()) << target.to_ascii();
  const TcsaNodeId singles_id = *graph.singles_node();
  EXPECT_EQ(singles_id, graph.node_count() - 1);
  EXPECT_EQ(graph.find(singles), singles_id);
  EXPECT_EQ(graph.node(singles_id), singles);
  EXPECT_TRUE(graph.assembly_edges(graph.target_node()).empty());

  for (TcsaNodeId id = 0; id < graph.node_count(); ++id) {
    const PolyominoMultiset m = graph.node(id);
    EXPECT_EQ(m.cube_count(), n);
    EXPECT_EQ(graph.part_count(id), static_cast<std::size_t>(m.total()));
    EXPECT_EQ(graph.find(m), id);
    if (id > 0) {
      EXPECT_GE(graph.part_count(id), graph.part_count(id - 1)) << "breadth first";
    }
  }
  // Every edge joins two parts of its node into the polyomino of its result.
  for (TcsaNodeId id = 0; id < graph.node_count(); ++id) {
    for (const TcsaEdge& e : graph.assembly_edges(id)) {
      EXPECT_EQ(e.from, id);
      const TcsaJoin& join = graph.join(e);
      PolyominoMultiset after = graph.node(e.from);
      ASSERT_TRUE(after.remove(join.part_p));
      ASSERT_TRUE(after.remove(join.part_q));
      after.add(join.joined);
      EXPECT_EQ(after, graph.node(e.to));
    }
  }
  // Shortest and longest path from the single cubes to each node, over the assembly edges
  // (which only ever lower the part count, so node order from the singles down is topological).
  std::vector<int> shortest(graph.node_count(), INT_MAX);
  std::vector<int> longest(graph.node_count(), INT_MIN);
  shortest[singles_id] = longest[singles_id] = 0;
  for (TcsaNodeId id = singles_id + 1; id-- > 0;) {
    if (shortest[id] == INT_MAX) continue;
    for (const TcsaEdge& e : graph.assembly_edges(id)) {
      ASSERT_LT(e.to, id);
      shortest[e.to] = std::min(shortest[e.to], shortest[id] + 1);
      longest[e.to] = std::max(longest[e.to], longest[id] + 1);
    }
  }
  // Each join lowers the part count by one, so every path from the singles to a node of k parts
  // has n − k edges — n − 1 to the target — and every node is reached (every part can be cut).
  for (TcsaNodeId id = 0; id < graph.node_count(); ++id) {
    const int joins = static_cast<int>(n) - static_cast<int>(graph.part_count(id));
    EXPECT_EQ(shortest[id], joins) << graph.node(id).to_string();
    EXPECT_EQ(longest[id], joins) << graph.node(id).to_string();
  }
  EXPECT_EQ(longest[graph.target_node()], static_cast<int>(n) - 1) << target.to_ascii();
}

// join(P, first, Q, second) rebuilds the joined polyomino for every face pair of every join.
void check_joins(const TcsaGraph& graph) {
  for (std::uint32_t j = 0; j < graph.join_count(); ++j) {
    const TcsaJoin& join = graph.join(j);
    ASSERT_FALSE(join.face_pairs.empty());
    EXPECT_EQ(join.part_p.size() + join.part_q.size(), join.joined.size());
    EXPECT_TRUE(std::is_partitioned(join.face_pairs.begin(), join.face_pairs.end(),
                                    [](const FacePair& p) { return is_north_south(p.first.face); }));
    for (const FacePair& pair : join.face_pairs) {
      const JoinResult rebuilt = mmc::join(join.part_p, pair.first, join.part_q, pair.second);
      ASSERT_EQ(rebuilt.status, JoinStatus::kOk) << to_string(rebuilt.status);
      EXPECT_EQ(rebuilt.shape, join.joined);
    }
  }
}

TEST(TcsaGraph, Domino) {
  const TcsaGraph graph(shape_from_rows({"RB"}));
  EXPECT_EQ(graph.node_count(), 2u);
  EXPECT_EQ(graph.edge_count(), 1u);
  const auto edges = graph.assembly_edges(*graph.singles_node());
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].to, graph.target_node());
  const TcsaJoin& join = graph.join(edges[0]);
  EXPECT_EQ(join.part_p, kRed);
  EXPECT_EQ(join.part_q, kBlue);
  ASSERT_EQ(join.face_pairs.size(), 1u);
  EXPECT_EQ(join.face_pairs[0], (FacePair{{{0, 0}, Face::kEast}, {{0, 0}, Face::kWest}}));
  check_structure(graph);
  check_joins(graph);
}

TEST(TcsaGraph, RedColumnOfThreeHasParallelEdges) {
  const Polyomino column3 = shape_from_rows({"R", "R", "R"});
  const Polyomino column2 = shape_from_rows({"R", "R"});
  const TcsaGraph graph(column3);
  EXPECT_EQ(node_set(graph), (std::set<PolyominoMultiset>{PolyominoMultiset({column3}),
                                                          PolyominoMultiset({kRed, column2}),
                                                          PolyominoMultiset({kRed, kRed, kRed})}));
  EXPECT_EQ(graph.edge_count(), 3u);
  const auto middle = graph.find(PolyominoMultiset({column2, kRed}));
  ASSERT_TRUE(middle);
  const auto edges = graph.assembly_edges(*middle);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0].to, graph.target_node());
  EXPECT_EQ(edges[1].to, graph.target_node());
  // The cube goes under the column, or on top of it.
  const bool under_first = graph.join(edges[0]).part_p == kRed;
  const TcsaJoin& under = graph.join(edges[under_first ? 0 : 1]);
  const TcsaJoin& over = graph.join(edges[under_first ? 1 : 0]);
  EXPECT_EQ(under.part_p, kRed);
  EXPECT_EQ(under.part_q, column2);
  EXPECT_EQ(under.face_pairs, (std::vector<FacePair>{{{{0, 0}, Face::kNorth}, {{0, 0}, Face::kSouth}}}));
  EXPECT_EQ(over.part_p, column2);
  EXPECT_EQ(over.part_q, kRed);
  EXPECT_EQ(over.face_pairs, (std::vector<FacePair>{{{{0, 1}, Face::kNorth}, {{0, 0}, Face::kSouth}}}));
  check_structure(graph);
  check_joins(graph);
}

TEST(TcsaGraph, LTromino) {
  const Polyomino l = shape_from_rows({"B.", "RB"});
  const Polyomino row = shape_from_rows({"RB"});
  const Polyomino column = shape_from_rows({"B", "R"});
  const TcsaGraph graph(l);
  EXPECT_EQ(node_set(graph), (std::set<PolyominoMultiset>{
                                 PolyominoMultiset({l}), PolyominoMultiset({kBlue, row}),
                                 PolyominoMultiset({kBlue, column}),
                                 PolyominoMultiset({kRed, kBlue, kBlue})}));
  using Key = std::pair<PolyominoMultiset, PolyominoMultiset>;
  EXPECT_EQ(edge_counts(graph),
            (std::map<Key, int>{
                {{PolyominoMultiset({kBlue, row}), PolyominoMultiset({l})}, 1},
                {{PolyominoMultiset({kBlue, column}), PolyominoMultiset({l})}, 1},
                {{PolyominoMultiset({kRed, kBlue, kBlue}), PolyominoMultiset({kBlue, row})}, 1},
                {{PolyominoMultiset({kRed, kBlue, kBlue}), PolyominoMultiset({kBlue, column})}, 1},
            }));
  check_structure(graph);
  check_joins(graph);
}

TEST(TcsaGraph, CheckerboardSquare) {
  // Level 1: two straight cuts and four corners; level 2: a domino and two cubes, for each of
  // the four dominoes; then the four cubes. Edges: 6 + (1 + 1) + (1 + 1) + 4·2 + 4·1.
  const TcsaGraph graph(shape_from_rows({"BR", "RB"}));
  EXPECT_EQ(graph.node_count(), 12u);
  EXPECT_EQ(graph.edge_count(), 22u);
  for (const auto& [key, count] : edge_counts(graph)) EXPECT_EQ(count, 1) << key.first.to_string();
  EXPECT_TRUE(graph.contains(PolyominoMultiset({shape_from_rows({"RB"}), shape_from_rows({"BR"})})));
  EXPECT_TRUE(graph.contains(PolyominoMultiset({shape_from_rows({"R", "B"}), shape_from_rows({"B", "R"})})));
  EXPECT_TRUE(graph.contains(PolyominoMultiset({kRed, shape_from_rows({"B.", "RB"})})));
  EXPECT_TRUE(graph.contains(PolyominoMultiset({kRed, kBlue, shape_from_rows({"RB"})})));
  check_structure(graph);
  check_joins(graph);
}

TEST(TcsaGraph, RedColumnNodesAreTheIntegerPartitions) {
  // One colour in a column: a node is a multiset of column lengths summing to n.
  EXPECT_EQ(TcsaGraph(named_shape("6x1", Colouring::kColumns).shape).node_count(), 11u);
  EXPECT_EQ(TcsaGraph(named_shape("10x1", Colouring::kColumns).shape).node_count(), 42u);
}

TEST(TcsaGraph, FindRejectsWhatIsNotANode) {
  const TcsaGraph graph(shape_from_rows({"B.", "RB"}));
  EXPECT_FALSE(graph.contains(PolyominoMultiset()));
  EXPECT_FALSE(graph.contains(PolyominoMultiset({kRed, kBlue})));                 // too few cubes
  EXPECT_FALSE(graph.contains(PolyominoMultiset({kRed, kRed, kBlue})));           // wrong colours
  EXPECT_FALSE(graph.contains(PolyominoMultiset({kBlue, shape_from_rows({"BR"})})));  // wrong domino
  EXPECT_FALSE(graph.contains(PolyominoMultiset({shape_from_rows({"RBB"})})));     // unknown shape
  EXPECT_TRUE(graph.contains(PolyominoMultiset({kBlue, shape_from_rows({"RB"})})));
}

TEST(TcsaGraph, RejectsEmptyAndDisconnectedTargets) {
  const Polyomino empty;
  EXPECT_THROW(TcsaGraph{empty}, std::invalid_argument);
  EXPECT_THROW(TcsaGraph{shape_from_rows({"R.B"})}, std::invalid_argument);
}

TEST(TcsaGraph, TooLargeGraphsAreUserErrors) {
  const Polyomino square = shape_from_rows({"BR", "RB"});
  EXPECT_EQ(TcsaGraph(square, 22).edge_count(), 22u);
  try {
    TcsaGraph{square, 21};
    ADD_FAILURE() << "the limit was not applied";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("4-cube target has more than 21 edges"));
  }
}

// An 8x8 checkerboard's build ran for minutes, whatever the planner's time limit, until memory
// ran out; a 5x5 one reaches the edge cap after 15 s. Past its deadline a build stops at its
// first look at the clock, after kTcsaCheckWork joins and edges, far short of the whole graph;
// a stop request likewise. Smaller builds never look.
TEST(TcsaGraph, ABuildStopsAtItsDeadlineOrWhenAskedSoonAfterItsStart) {
  const Polyomino board = named_shape("5x5", Colouring::kCheckerboard).shape;
  const auto past = std::chrono::steady_clock::now();
  std::size_t edges_at_deadline = 0;
  try {
    TcsaGraph(board, TcsaBuildLimits{kDefaultMaxTcsaEdges, past, {}});
    ADD_FAILURE() << "the deadline was not applied";
  } catch (const TcsaBuildStopped& e) {
    EXPECT_FALSE(e.cancelled());
    EXPECT_GT(e.edges(), 0u);
    EXPECT_LT(e.edges(), kTcsaCheckWork);
    EXPECT_LE(e.nodes(), e.edges() + 1);  // each edge finds at most one node
    EXPECT_THAT(e.what(), ::testing::HasSubstr("time limit after " + std::to_string(e.nodes()) + " nodes"));
    edges_at_deadline = e.edges();
  }
  std::stop_source stop;
  stop.request_stop();
  try {
    TcsaGraph(board, TcsaBuildLimits{kDefaultMaxTcsaEdges, std::nullopt, stop.get_token()});
    ADD_FAILURE() << "the stop request was not applied";
  } catch (const TcsaBuildStopped& e) {
    EXPECT_TRUE(e.cancelled());
    EXPECT_EQ(e.edges(), edges_at_deadline);  // where a build looks does not depend on time
  }
  const TcsaGraph square(shape_from_rows({"BR", "RB"}), TcsaBuildLimits{kDefaultMaxTcsaEdges, past, stop.get_token()});
  EXPECT_EQ(square.node_count(), 12u);
}

// The two-cuts of one wide shape alone took hours (a 200-cube random target): their enumeration
// looks at the deadline too, before the graph has a single edge.
TEST(TcsaGraph, AWideTargetsFirstCutsStopAtTheDeadline) {
  const Polyomino wide = random_target(200, 100, 1);
  try {
    TcsaGraph(wide, TcsaBuildLimits{kDefaultMaxTcsaEdges, std::chrono::steady_clock::now(), {}});
    ADD_FAILURE() << "the deadline was not applied";
  } catch (const TcsaBuildStopped& e) {
    EXPECT_FALSE(e.cancelled());
    EXPECT_EQ(e.edges(), 0u);
  }
}

TEST(TcsaGraph, RandomTargetsReachTheSingleCubesInNMinusOneJoins) {
  for (int n = 1; n <= 10; ++n) {
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const TcsaGraph graph(random_target(n, (n + static_cast<int>(seed)) % (n + 1), seed));
      check_structure(graph);
      check_joins(graph);
    }
  }
}

TEST(TcsaGraph, NamedShapesReachTheSingleCubes) {
  for (const Target& t : shapes_suite()) {
    SCOPED_TRACE(t.name);
    const TcsaGraph graph(t.shape);
    check_structure(graph);
    check_joins(graph);
  }
}

// The literature's cut definition (paths along cube sides from each connection, kept when they
// leave two pieces), re-implemented to compare, gives these node counts for the checkerboard
// named shapes; ours are the same but for O, where two more cuts cross the ring's hole
// (MonotoneTwoCuts.AWideRingIsCutStraightAcrossItsHole).
TEST(TcsaGraph, NamedShapesHaveTheLiteraturesNodeCountsButForTheWideRing) {
  const std::map<std::string, std::size_t> literature = {
      {"3x3", 1016}, {"5x2", 1663}, {"2x5", 1663}, {"10x1", 132}, {"1x10", 132}, {"C", 641},
      {"S", 736},    {"A", 2574},   {"O", 3008},   {"I", 1327},   {"H", 1327},   {"plus", 2736}};
  for (const auto& [name, nodes] : literature) {
    const TcsaGraph graph(named_shape(name, Colouring::kCheckerboard).shape);
    EXPECT_EQ(graph.node_count(), name == "O" ? nodes + 2 : nodes) << name;
  }
}

TEST(TcsaGraph, BuildIsDeterministic) {
  const Polyomino target = random_target(12, 6, 3);
  const TcsaGraph a(target);
  const TcsaGraph b(target);
  ASSERT_EQ(a.node_count(), b.node_count());
  EXPECT_TRUE(std::equal(a.edges().begin(), a.edges().end(), b.edges().begin(), b.edges().end()));
  for (TcsaNodeId id = 0; id < a.node_count(); ++id) EXPECT_EQ(a.node(id), b.node(id));
}

}  // namespace
}  // namespace mmc::planner
