#pragma once
// A lab configuration copied into one folder with everything it names, so that a recorded run
// says exactly what it ran with and runs again from there (`mmcd --config DIR/config/lab.json`),
// after the original files have changed or gone.
//
// The copies are the files as they were read, with each path in them rewritten to the copy's
// name: lab.json, vision.json, tags.json (the tag table), camera_calibration.json, coils.json,
// coil_calibration.json and start.json (a simulated table's start). Simulator parameters that
// the lab names by path are put inline into the copied lab.json. Two things are not copied:
// the lab's key (a secret; the copy names the original by its absolute path) and a vision
// node's recorded video or image folder (large; named by absolute path). Paths of files a node
// writes (the vision overlay) stay as written, so a relative one points into the copy's folder.

#include <filesystem>

#include <nlohmann/json.hpp>

namespace mmc::lab {

/// Copies the lab file `lab_file` and the files it names into `dir` (made if missing). Returns
/// an object: copy name → the absolute path it was read from. The lab must be one that
/// read_lab_config accepts; a file that cannot be read or written is a UserError naming it.
nlohmann::json copy_lab_bundle(const std::filesystem::path& lab_file, const std::filesystem::path& dir);

}  // namespace mmc::lab
