#include "core/polyomino_multiset.hpp"

#include <algorithm>

namespace mmc {

PolyominoMultiset::PolyominoMultiset(const std::vector<Polyomino>& shapes) {
  for (const Polyomino& p : shapes) add(p);
}

void PolyominoMultiset::add(const Polyomino& shape, int count) {
  if (count <= 0) return;
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), shape,
                                   [](const Entry& e, const Polyomino& p) { return e.shape < p; });
  if (it != entries_.end() && it->shape == shape) {
    it->count += count;
  } else {
    entries_.insert(it, Entry{shape, count});
  }
}

bool PolyominoMultiset::remove(const Polyomino& shape) {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), shape,
                                   [](const Entry& e, const Polyomino& p) { return e.shape < p; });
  if (it == entries_.end() || it->shape != shape) return false;
  if (--it->count == 0) entries_.erase(it);
  return true;
}

int PolyominoMultiset::count(const Polyomino& shape) const {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), shape,
                                   [](const Entry& e, const Polyomino& p) { return e.shape < p; });
  return it != entries_.end() && it->shape == shape ? it->count : 0;
}

int PolyominoMultiset::total() const {
  int n = 0;
  for (const Entry& e : entries_) n += e.count;
  return n;
}

std::size_t PolyominoMultiset::cube_count() const {
  std::size_t n = 0;
  for (const Entry& e : entries_) n += e.shape.size() * static_cast<std::size_t>(e.count);
  return n;
}

std::size_t PolyominoMultiset::hash() const {
  std::size_t h = entries_.size();
  for (const Entry& e : entries_) {
    h ^= e.shape.hash() + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h ^= static_cast<std::size_t>(e.count) * 0xbf58476d1ce4e5b9ULL;
  }
  return h;
}

std::string PolyominoMultiset::to_string() const {
  std::string out;
  for (const Entry& e : entries_) {
    if (!out.empty()) out += ' ';
    std::string rows = e.shape.to_ascii();
    if (!rows.empty()) rows.pop_back();
    std::replace(rows.begin(), rows.end(), '\n', '/');
    out += std::to_string(e.count) + "x[" + rows + "]";
  }
  return out.empty() ? "{}" : out;
}

}  // namespace mmc
