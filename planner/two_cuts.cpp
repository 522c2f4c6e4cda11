#include "planner/two_cuts.hpp"

#include <algorithm>
#include <cassert>
#include <climits>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace mmc::planner {
namespace {

// Which side of a staircase each cell is on, by cell index: 0 below it, 1 above it.
using Sides = std::vector<char>;
using NeighbourTable = std::vector<std::array<int, 4>>;  // cell index across each face, or -1

NeighbourTable neighbour_table(const Polyomino& shape) {
  const std::vector<Cell>& cells = shape.cells();
  NeighbourTable table(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    for (std::size_t f = 0; f < kAllFaces.size(); ++f) {
      const Cell* n = shape.find(cells[i].pos.neighbour(kAllFaces[f]));
      table[i][f] = n == nullptr ? -1 : static_cast<int>(n - cells.data());
    }
  }
  return table;
}

// Whether the cells on side `side` are non-empty and connected among themselves.
bool side_is_connected(const NeighbourTable& table, const Sides& sides, char side) {
  const auto first = std::find(sides.begin(), sides.end(), side);
  if (first == sides.end()) return false;
  std::vector<char> seen(sides.size(), 0);
  std::vector<int> stack = {static_cast<int>(first - sides.begin())};
  seen[static_cast<std::size_t>(stack.back())] = 1;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const auto i = static_cast<std::size_t>(stack.back());
    stack.pop_back();
    for (const int n : table[i]) {
      if (n < 0) continue;
      const auto j = static_cast<std::size_t>(n);
      if (seen[j] || sides[j] != side) continue;
      seen[j] = 1;
      ++reached;
      stack.push_back(n);
    }
  }
  return reached == static_cast<std::size_t>(std::count(sides.begin(), sides.end(), side));
}

// Index ranges [begin, end) of the cells of each column, west to east. Canonical cells are sorted
// by x, then y, so a column is a run of cells with its y ascending.
std::vector<std::pair<std::size_t, std::size_t>> columns_of(const std::vector<Cell>& cells) {
  std::vector<std::pair<std::size_t, std::size_t>> columns;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i == 0 || cells[i].pos.x != cells[i - 1].pos.x) columns.emplace_back(i, i);
    columns.back().second = i + 1;
  }
  return columns;
}

// Visits the sides of every staircase whose height never decreases along `columns` (west to
// east: rising; east to west: falling). A staircase is its height over each column; cells at or
// above it are on side 1. Heights that split a column's cells the same way are one staircase, and
// only the lowest such height is tried: it leaves the most room for the columns after it, so
// every distinct split of the cells is visited exactly once.
class StaircaseWalk {
 public:
  StaircaseWalk(const std::vector<Cell>& cells,
                std::vector<std::pair<std::size_t, std::size_t>> columns,
                std::function<void(const Sides&)> visit, const std::function<void()>& look, std::int64_t& tried)
      : cells_(cells), columns_(std::move(columns)), visit_(std::move(visit)), look_(look), tried_(tried),
        sides_(cells.size(), 0) {}

  void run() { descend(0, INT_MIN); }

 private:
  void descend(std::size_t column, int floor) {
    if (column == columns_.size()) {
      if (++tried_ % kStaircasesPerLook == 0) {
        if (tried_ > kMaxStaircases) {
          throw UserError("the two-cuts of a " + std::to_string(cells_.size()) + "-cube shape need more than " +
                          std::to_string(kMaxStaircases) + " staircases tried: too wide a target");
        }
        if (look_) look_();
      }
      visit_(sides_);
      return;
    }
    const auto [begin, end] = columns_[column];
    // The cells below `floor` must stay below the staircase.
    std::size_t below = begin;
    while (below < end && cells_[below].pos.y < floor) sides_[below++] = 0;
    for (std::size_t k = below; k < end; ++k) sides_[k] = 1;
    descend(column + 1, floor);
    for (std::size_t split = below + 1; split <= end; ++split) {
      sides_[split - 1] = 0;
      descend(column + 1, std::max(floor, cells_[split - 1].pos.y + 1));
    }
  }

  const std::vector<Cell>& cells_;
  std::vector<std::pair<std::size_t, std::size_t>> columns_;
  std::function<void(const Sides&)> visit_;
  const std::function<void()>& look_;
  std::int64_t& tried_;  // staircases, over both walks
  Sides sides_;
};

CutPiece make_piece(const std::vector<Cell>& cells, const Sides& sides, char side) {
  std::vector<Cell> own;
  int min_x = INT_MAX;
  int min_y = INT_MAX;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (sides[i] != side) continue;
    own.push_back(cells[i]);
    min_x = std::min(min_x, cells[i].pos.x);
    min_y = std::min(min_y, cells[i].pos.y);
  }
  return {Polyomino(std::move(own)), {-min_x, -min_y}};
}

struct Slopes {
  bool rising = false;
  bool falling = false;
};

}  // namespace

std::vector<TwoCut> monotone_two_cuts(const Polyomino& shape, const std::function<void()>& look) {
  assert(shape.is_connected());
  const std::vector<Cell>& cells = shape.cells();
  if (cells.size() < 2) return {};
  const NeighbourTable table = neighbour_table(shape);

  // Sides normalised so that cell 0 is on side 0, with the slopes that reach them.
  std::map<Sides, Slopes> found;
  const auto record = [&](bool rising) {
    return [&found, &table, rising](const Sides& sides) {
      Sides normal = sides;
      if (normal[0] != 0) {
        for (char& s : normal) s = static_cast<char>(1 - s);
      }
      const auto it = found.find(normal);
      if (it == found.end()) {
        if (!side_is_connected(table, normal, 0) || !side_is_connected(table, normal, 1)) return;
        Slopes& slopes = found[normal];
        (rising ? slopes.rising : slopes.falling) = true;
      } else {
        (rising ? it->second.rising : it->second.falling) = true;
      }
    };
  };
  auto columns = columns_of(cells);
  std::int64_t tried = 0;
  StaircaseWalk(cells, columns, record(true), look, tried).run();
  std::reverse(columns.begin(), columns.end());
  StaircaseWalk(cells, columns, record(false), look, tried).run();

  std::vector<TwoCut> cuts;
  cuts.reserve(found.size());
  for (const auto& [sides, slopes] : found) {
    TwoCut cut;
    cut.pieces = {make_piece(cells, sides, 0), make_piece(cells, sides, 1)};
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (sides[i] != 0) continue;
      for (std::size_t f = 0; f < kAllFaces.size(); ++f) {
        const int n = table[i][f];
        if (n < 0 || sides[static_cast<std::size_t>(n)] != 1) continue;
        cut.face_pairs.push_back({{cells[i].pos, kAllFaces[f]},
                                  {cells[static_cast<std::size_t>(n)].pos, opposite(kAllFaces[f])}});
      }
    }
    std::stable_partition(cut.face_pairs.begin(), cut.face_pairs.end(),
                          [](const FacePair& p) { return is_north_south(p.first.face); });
    cut.rising = slopes.rising;
    cut.falling = slopes.falling;
    cuts.push_back(std::move(cut));
  }
  return cuts;
}

}  // namespace mmc::planner
