#pragma once
// The program's version, the same in every executable and in every file they write (results
// records, plan files, mmcd's result.json and recordings), so a result can be traced to the code
// that made it.

#include <string_view>

namespace mmc {

/// "0.1.0+<git describe --always --dirty>" of the source tree when it was built ("0.1.0"
/// outside a git checkout). "-dirty" marks a build with uncommitted changes.
std::string_view mmc_version();

}  // namespace mmc
