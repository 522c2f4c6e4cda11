# mmc_check: the project's JSON Schema, built in, and validation against it (mmc check).
find_package(valijson REQUIRED)
set(MMC_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/docs/schemas/mmc.schema.json)
set(MMC_SCHEMA_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/schema_text.cpp)
add_custom_command(
  OUTPUT ${MMC_SCHEMA_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${MMC_SCHEMA_FILE} -DOUT=${MMC_SCHEMA_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_schema.cmake
  DEPENDS ${MMC_SCHEMA_FILE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_schema.cmake
  COMMENT "Building the JSON Schema into mmc"
  VERBATIM)
add_library(mmc_check schema_validation.cpp ${MMC_SCHEMA_CPP})
target_include_directories(mmc_check PUBLIC ${MMC_SOURCE_ROOT})
target_link_libraries(mmc_check PUBLIC nlohmann_json::nlohmann_json PRIVATE valijson)
