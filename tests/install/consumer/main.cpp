// A lab's own program on an installed mmc: the planner's assembly graph of a named shape, and
// an mmc message encoded and decoded. Prints "plus: N nodes, M edges; heartbeat: B bytes, node X".

#include <cstdint>
#include <iostream>
#include <vector>

#include <mmc/heartbeat_t.hpp>

#include "planner/shape_library.hpp"
#include "planner/tcsa_graph.hpp"

int main() {
  const mmc::Target plus = mmc::planner::named_shape("plus", mmc::planner::Colouring::kCheckerboard);
  const mmc::planner::TcsaGraph graph(plus.shape);
  mmc::heartbeat_t beat{};
  beat.node = "consumer";
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(beat.getEncodedSize()));
  beat.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  mmc::heartbeat_t back{};
  if (back.decode(bytes.data(), 0, static_cast<int>(bytes.size())) < 0) return 1;
  std::cout << "plus: " << graph.node_count() << " nodes, " << graph.edge_count() << " edges; heartbeat: "
            << bytes.size() << " bytes, node " << back.node << "\n";
  return 0;
}
