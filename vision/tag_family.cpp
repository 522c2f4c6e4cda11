#include "vision/tag_family.hpp"

#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>

#include "core/error.hpp"

namespace mmc::vision {
namespace {

using Family = std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)>;

Family create_family(std::string_view name) {
  if (name == "tag36h11") return {tag36h11_create(), tag36h11_destroy};
  if (name == "tagStandard41h12") return {tagStandard41h12_create(), tagStandard41h12_destroy};
  std::string known;
  for (const std::string& s : TagFamily::supported()) known += (known.empty() ? "" : ", ") + s;
  throw UserError("unknown AprilTag family \"" + std::string(name) + "\" (supported: " + known + ")");
}

}  // namespace

TagFamily::TagFamily(std::string_view name) : name_(name), family_(create_family(name)) {}

const std::vector<std::string>& TagFamily::supported() {
  static const std::vector<std::string> names = {"tag36h11", "tagStandard41h12"};
  return names;
}

}  // namespace mmc::vision
