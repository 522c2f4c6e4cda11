#pragma once
// An AprilTag family from the AprilTag library, owned (RAII) and chosen by name.
//
// The project supports the two families a lab would print for cubes this small: tag36h11
// (587 tags, 10 × 10 cells) and tagStandard41h12 (2115 tags, 9 × 9 cells, more tags per area).
// A detector adds decoding tables to the family it is given, so every detector owns its own
// TagFamily; renderers may share one.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <apriltag/apriltag.h>

namespace mmc::vision {

class TagFamily {
 public:
  /// Throws mmc::UserError for a family the project does not support, naming the supported ones.
  explicit TagFamily(std::string_view name);

  const std::string& name() const { return name_; }
  int size() const { return static_cast<int>(family_->ncodes); }
  const apriltag_family_t& family() const { return *family_; }
  apriltag_family_t* get() { return family_.get(); }

  static const std::vector<std::string>& supported();

 private:
  using Destroy = void (*)(apriltag_family_t*);
  std::string name_;
  std::unique_ptr<apriltag_family_t, Destroy> family_;
};

}  // namespace mmc::vision
