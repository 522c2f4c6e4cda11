#pragma once
// Experiment results files: JSON Lines (core/json_lines.hpp), one planner/experiment_record.hpp
// record a line, read strictly and appended so that a killed run loses nothing.

#include <cstddef>
#include <filesystem>
#include <vector>

#include "core/json_lines.hpp"
#include "planner/experiment_record.hpp"

namespace mmc::planner {

struct ResultsLine {
  std::size_t line = 0;  // 1-based
  ExperimentRecord record;
};

struct ResultsContents {
  std::vector<ResultsLine> lines;
  std::size_t incomplete_line = 0;  // number of the incomplete last line, 0 when there is none
};

/// Reads every record of `path`, which must exist. Throws UserError "path:line: what is wrong"
/// for a line that is not a record.
ResultsContents read_results_file(const std::filesystem::path& path);

/// The output file of a run (locked for its length; see JsonLinesWriter), with its records.
class ResultsWriter {
 public:
  /// Throws UserError naming the file when it cannot be opened, is locked by another run, or
  /// holds a line that is not a record.
  explicit ResultsWriter(std::filesystem::path path);

  /// What the file held when opened.
  const ResultsContents& existing() const { return existing_; }
  void append(const ExperimentRecord& record) { file_.append(to_json(record)); }

 private:
  JsonLinesWriter file_;
  ResultsContents existing_;
};

}  // namespace mmc::planner
