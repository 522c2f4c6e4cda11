// The simulated table's field from coil currents and from field commands.

#include <gtest/gtest.h>

#include "coil_driver/coil_config.hpp"
#include "tests/lab/test_lab.hpp"
#include "tools/lab/sim_node/table_field.hpp"

namespace mmc {
namespace {

TEST(TableField, CurrentsTurnBackIntoTheCommandedField) {
  const coil::CoilDriverConfig coils = coil::read_coil_driver_config(testing::example_lab_dir() / "coils.json");
  const coil::FieldCommandSettings& settings = coils.controller.command;
  for (const coil::ElevationMode mode :
       {coil::ElevationMode::kNeutral, coil::ElevationMode::kSouthUp, coil::ElevationMode::kNorthUp}) {
    for (double phi = -3.0; phi < 3.1; phi += 0.7) {
      const coil::Vec3 current = coils.model.currents(coil::field_vector({phi, mode, 0.0, 0.003}, settings));
      const std::optional<FieldState> field = sim_node::field_from_currents(coils.model, settings, current, 1e-4);
      ASSERT_TRUE(field.has_value());
      EXPECT_NEAR(field->azimuth, phi, 1e-9);
      const Elevation expected = mode == coil::ElevationMode::kSouthUp   ? Elevation::kSouthUp
                                 : mode == coil::ElevationMode::kNorthUp ? Elevation::kNorthUp
                                                                         : Elevation::kNeutral;
      EXPECT_EQ(field->elevation, expected);
    }
  }
  // Coils off: only the offset b0 (tens of microtesla) is left, which moves nothing.
  EXPECT_FALSE(sim_node::field_from_currents(coils.model, settings, coil::Vec3::Zero(), 1e-4));
}

TEST(TableField, FieldCommandsAreTakenAsTheyAreUnlessTooWeak) {
  field_cmd_t m{};
  m.azimuth = 1.2;
  m.elevation = field_cmd_t::ELEVATION_NORTH_UP;
  m.magnitude = 0.003;
  const coil::FieldCommandSettings settings{0.005, 0.3};
  EXPECT_EQ(sim_node::field_from_command(m, settings, 1e-4), (FieldState{1.2, Elevation::kNorthUp}));
  m.elevation = field_cmd_t::ELEVATION_EXPLICIT;
  m.elevation_angle = -0.29;
  EXPECT_EQ(sim_node::field_from_command(m, settings, 1e-4), (FieldState{1.2, Elevation::kSouthUp}));
  EXPECT_FALSE(sim_node::field_from_command(m, std::nullopt, 1e-4));  // no pivot elevation known
  m.elevation = field_cmd_t::ELEVATION_NEUTRAL;
  m.magnitude = 0.0;
  EXPECT_FALSE(sim_node::field_from_command(m, settings, 1e-4));
}

}  // namespace
}  // namespace mmc
