#pragma once
// A multiset of polyominoes: what a workspace holds, by shape, regardless of where.

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/polyomino.hpp"

namespace mmc {

class PolyominoMultiset {
 public:
  struct Entry {
    Polyomino shape;
    int count = 0;
    auto operator<=>(const Entry&) const = default;
  };

  PolyominoMultiset() = default;
  explicit PolyominoMultiset(const std::vector<Polyomino>& shapes);

  void add(const Polyomino& shape, int count = 1);
  /// Removes one copy; returns false (and changes nothing) when there is none.
  bool remove(const Polyomino& shape);
  int count(const Polyomino& shape) const;
  bool contains(const Polyomino& shape) const { return count(shape) > 0; }

  /// Distinct shapes with their counts, in shape order.
  const std::vector<Entry>& entries() const { return entries_; }
  /// Number of polyominoes, counting repeats.
  int total() const;
  /// Number of cubes in all polyominoes.
  std::size_t cube_count() const;
  std::size_t hash() const;
  /// One line: "3×[R] 1×[RB]" style, for messages and logs.
  std::string to_string() const;

  auto operator<=>(const PolyominoMultiset&) const = default;

 private:
  std::vector<Entry> entries_;  // sorted by shape, counts > 0
};

}  // namespace mmc

template <>
struct std::hash<mmc::PolyominoMultiset> {
  std::size_t operator()(const mmc::PolyominoMultiset& m) const noexcept { return m.hash(); }
};
