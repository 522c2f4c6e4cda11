#include "tools/lab/sim_node/field_playout.hpp"

#include <cmath>

namespace mmc::sim_node {

std::optional<FieldPlayout::Field> FieldPlayout::receive(Field field, double lab_time, double table_time,
                                                         double wall_now) {
  const bool known = std::isfinite(lab_time) && lab_time > 0.0;
  if (known && lab_time > commanded_lab_time_) {
    commanded_lab_time_ = lab_time;
    commanded_wall_ = wall_now;
  }
  if (!known || lab_time <= table_time) return field;
  while (!waiting_.empty() && waiting_.back().first >= lab_time) waiting_.pop_back();
  waiting_.emplace_back(lab_time, field);
  return std::nullopt;
}

std::deque<FieldPlayout::Field> FieldPlayout::take_due(double now) {
  std::deque<Field> due;
  while (!waiting_.empty() && waiting_.front().first <= now) {
    due.push_back(waiting_.front().second);
    waiting_.pop_front();
  }
  return due;
}

std::optional<double> FieldPlayout::next_due() const {
  if (waiting_.empty()) return std::nullopt;
  return waiting_.front().first;
}

std::optional<double> FieldPlayout::hold_until(double wall_now) const {
  if (commanded_lab_time_ <= 0.0 || wall_now - commanded_wall_ > release_after_) return std::nullopt;
  return commanded_lab_time_;
}

}  // namespace mmc::sim_node
