#pragma once
// Overloaded{lambdas...}: one visitor for std::visit built from one lambda per alternative.

namespace mmc {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};

}  // namespace mmc
