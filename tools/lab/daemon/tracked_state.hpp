#pragma once
// The workspace as the vision node tracks it (MMC_STATE), and when it has come to rest.
//
// The daemon plans from, and checks its plans against, the tracked workspace only — never the
// simulator's truth, which a real lab does not have. A state is usable when it tracks every
// cube of the lab, each seen in its latest frame; it is stable when several consecutive usable
// states show the same structures and no cube moving further than a small distance between
// them (vision noise is a few hundredths of r_C; a cube still settling moves more).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <mmc/workspace_state_t.hpp>

#include "core/configuration.hpp"
#include "core/polyomino_multiset.hpp"

namespace mmc::mmcd {

struct TrackedState {
  std::int64_t seq = 0;
  /// The tracked cubes by cube index; when `complete`, every lab cube, in cube order.
  Configuration config;
  PolyominoMultiset shapes;  // of the structures the vision node inferred
  bool complete = false;     // every lab cube tracked and seen in the latest frame
  int tracked = 0;           // lab cubes tracked (seen or predicted)
};

/// The state of a message for a lab of `lab_cubes` cubes; ids outside the lab are ignored.
TrackedState tracked_state(const workspace_state_t& message, std::size_t lab_cubes);

class StabilityWatch {
 public:
  /// Stable after `states` consecutive complete states with equal shapes and no cube moving
  /// more than `distance` (m) from one to the next.
  StabilityWatch(std::size_t lab_cubes, int states, double distance);

  /// Forgets every state seen so far.
  void restart();
  /// Takes the next state; true when it completes a stable run.
  bool add(const TrackedState& state);
  /// Why the states seen so far are not stable yet, for a timeout message.
  const std::string& waiting_for() const { return waiting_for_; }

 private:
  std::size_t lab_cubes_;
  int states_;
  double distance_;
  std::optional<TrackedState> previous_;
  int run_ = 0;
  std::string waiting_for_ = "no state from the vision node";
};

}  // namespace mmc::mmcd
