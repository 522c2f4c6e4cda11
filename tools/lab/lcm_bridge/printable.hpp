#pragma once
// Text from the bus as it may go into a log: a string field of a datagram can hold any bytes
// (NULs, terminal escapes, a megabyte of them), and a log must stay one readable line each.

#include <cstddef>
#include <string>
#include <string_view>

namespace mmc::lcm_bridge {

/// `text` with every byte outside printable ASCII shown as '?', cut to `max_length` bytes
/// (then "...").
inline std::string printable(std::string_view text, std::size_t max_length = 120) {
  std::string out;
  for (const char c : text.substr(0, max_length)) out.push_back(c >= 0x20 && c < 0x7f ? c : '?');
  if (text.size() > max_length) out += "...";
  return out;
}

}  // namespace mmc::lcm_bridge
