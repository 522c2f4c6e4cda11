#pragma once
// When the simulated table feels each field the lab sends. Every command says the lab time it
// is for (field_cmd_t.lab_time, passed on by the coil driver as coil_cmd_t.field_cmd_lab_time);
// one for a time the table has not reached waits until the table gets there, so the table feels
// the field trajectory at the lab times it was planned for, whatever the delays of the bus and
// the coil driver. One for a time already past — or for no known time — applies at once.
//
// The table also waits for its commands: it runs up to the lab time of the latest command and
// no further, so a commander the machine slows down slows the table too, instead of the table
// running on with a stale field. Nothing holds it when commands carry no lab time or have not
// advanced for `release_after` wall seconds (an idle or stopped commander).

#include <deque>
#include <optional>
#include <utility>

#include "core/configuration.hpp"

namespace mmc::sim_node {

class FieldPlayout {
 public:
  /// A field to apply (nullopt: one the table cannot feel, counted by the caller when due).
  using Field = std::optional<FieldState>;

  explicit FieldPlayout(double release_after = 0.5) : release_after_(release_after) {}

  /// A command for `lab_time`, received at wall time `wall_now` with the table at `table_time`.
  /// Returns it when it is due at once; otherwise it waits. A command for an earlier lab time
  /// than ones waiting is the newer word on those times: it replaces them.
  std::optional<Field> receive(Field field, double lab_time, double table_time, double wall_now);
  /// The waiting commands due by lab time `now`, in order; they stop waiting.
  std::deque<Field> take_due(double now);
  /// The lab time of the next waiting command, if any.
  std::optional<double> next_due() const;
  /// How far the table may run now, if anything holds it.
  std::optional<double> hold_until(double wall_now) const;

 private:
  double release_after_;
  std::deque<std::pair<double, Field>> waiting_;  // by lab time
  double commanded_lab_time_ = 0.0;  // the latest lab time a command was for
  double commanded_wall_ = 0.0;      // wall s when it advanced
};

}  // namespace mmc::sim_node
