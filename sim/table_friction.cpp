#include "sim/table_friction.hpp"

#include <Eigen/Dense>

namespace mmc::sim {

Twist2 implicit_velocity_step(const Twist2& velocity, const BodyInertia& body, const Wrench& applied,
                              const std::vector<TableContact>& contacts, double angular_drag,
                              double spring, double h) {
  // Friction at offset r with coefficient c: force −c·(v + ω×r), torque r × force, so
  // D = c·[[1, 0, −r_y], [0, 1, r_x], [−r_y, r_x, |r|²]].
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  a(0, 0) = a(1, 1) = body.mass;
  a(2, 2) = body.inertia + h * (angular_drag + h * spring);
  for (const TableContact& c : contacts) {
    const double k = h * c.coefficient;
    const double rx = c.offset.x();
    const double ry = c.offset.y();
    a(0, 0) += k;
    a(1, 1) += k;
    a(0, 2) -= k * ry;
    a(2, 0) -= k * ry;
    a(1, 2) += k * rx;
    a(2, 1) += k * rx;
    a(2, 2) += k * (rx * rx + ry * ry);
  }
  const Eigen::Vector3d b(body.mass * velocity.linear.x() + h * applied.force.x(),
                          body.mass * velocity.linear.y() + h * applied.force.y(),
                          body.inertia * velocity.angular + h * applied.torque);
  // A is symmetric positive definite (mass plus positive semi-definite terms).
  const Eigen::Vector3d u = a.llt().solve(b);
  return {{u.x(), u.y()}, u.z()};
}

}  // namespace mmc::sim
