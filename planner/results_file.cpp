#include "planner/results_file.hpp"

namespace mmc::planner {
namespace {

constexpr const char* kWhat = "an experiment results file";

ResultsContents records_of(const std::filesystem::path& path, const JsonLinesContents& lines) {
  ResultsContents contents;
  contents.incomplete_line = lines.incomplete_line;
  for (const JsonLine& l : lines.lines) {
    const std::string where = path.string() + ":" + std::to_string(l.line);
    contents.lines.push_back({l.line, experiment_record_from_json(JsonReader(l.value, where))});
  }
  return contents;
}

}  // namespace

ResultsContents read_results_file(const std::filesystem::path& path) {
  return records_of(path, read_json_lines(path, kWhat));
}

ResultsWriter::ResultsWriter(std::filesystem::path path)
    : file_(std::move(path), kWhat), existing_(records_of(file_.path(), file_.existing())) {}

}  // namespace mmc::planner
