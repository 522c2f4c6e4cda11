// mmc tcsa --target T.json [--two-cuts]: size of a target's two-cut sub-assembly graph.

#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "planner/tcsa_graph.hpp"
#include "planner/two_cuts.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {
namespace {

nlohmann::ordered_json cell_json(GridPos p) { return {{"x", p.x}, {"y", p.y}}; }

// Rows north first: the index of the piece holding each cell, '.' where there is none.
nlohmann::ordered_json picture(const Polyomino& shape, const planner::TwoCut& cut) {
  const GridBox box = shape.bounding_box();
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int y = box.max.y; y >= box.min.y; --y) {
    std::string row;
    for (int x = box.min.x; x <= box.max.x; ++x) {
      char c = '.';
      for (char k = 0; k < 2; ++k) {
        const planner::CutPiece& piece = cut.pieces[static_cast<std::size_t>(k)];
        if (piece.shape.contains(piece.to_piece({x, y}))) c = static_cast<char>('0' + k);
      }
      row += c;
    }
    rows.push_back(row);
  }
  return rows;
}

nlohmann::ordered_json cut_json(const Polyomino& shape, const planner::TwoCut& cut) {
  nlohmann::ordered_json pieces = nlohmann::ordered_json::array();
  for (const planner::CutPiece& piece : cut.pieces) {
    pieces.push_back({{"cubes", to_json(piece.shape)["cubes"]},
                      {"offset", cell_json(piece.to_original({0, 0}))}});
  }
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (const planner::FacePair& p : cut.face_pairs) {
    pairs.push_back({{"cell", cell_json(p.first.cell)},
                     {"face", to_string(p.first.face)},
                     {"neighbour", cell_json(p.second.cell)},
                     {"neighbour_face", to_string(p.second.face)}});
  }
  return {{"picture", picture(shape, cut)},
          {"rising", cut.rising},
          {"falling", cut.falling},
          {"pieces", pieces},
          {"face_pairs", pairs}};
}

}  // namespace

int run_tcsa(const Args& args) {
  cli::ArgParser p("mmc tcsa",
                   "Build the two-cut sub-assembly graph of a target and print its size as "
                   "{\"nodes\": N, \"edges\": E}.");
  p.add_required_option("--target", "T.json", "target polyomino file");
  p.add_flag("--two-cuts", "also list the monotone two-cuts of the target itself");
  p.add_option("--max-edges", "E", "give up when the graph has more edges than this",
               std::to_string(planner::kDefaultMaxTcsaEdges), cli::Range::at_least(1));
  p.set_epilog(
      "With --two-cuts each cut gives a picture of the target (north first, the digit of the "
      "piece holding each cube), whether a rising or a falling staircase makes it, its two "
      "pieces in canonical form with the offset of their origin in the target, and the face "
      "pairs it separates (north-south first), in target coordinates.");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  const std::string path = p.get("--target");
  const Target target = read_target_file(path);
  if (!target.shape.is_valid()) {
    throw UserError(path + ": the target is not a valid polyomino (two cubes of one colour are "
                    "east-west neighbours, and their magnets repel); see mmc describe");
  }
  const long long max_edges = p.get_int("--max-edges");
  const planner::TcsaGraph graph = [&] {
    try {
      return planner::TcsaGraph(target.shape, static_cast<std::size_t>(max_edges));
    } catch (const UserError& e) {
      throw UserError(path + ": " + e.what() + " (--max-edges raises the edge limit)");
    }
  }();
  nlohmann::ordered_json out = {{"nodes", graph.node_count()}, {"edges", graph.edge_count()}};
  if (!p.flag("--two-cuts")) {
    std::cout << out.dump() << "\n";
    return cli::kExitOk;
  }
  nlohmann::ordered_json cuts = nlohmann::ordered_json::array();
  for (const planner::TwoCut& cut : planner::monotone_two_cuts(target.shape)) cuts.push_back(cut_json(target.shape, cut));
  out["two_cuts"] = cuts;
  std::cout << out.dump(2) << "\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
