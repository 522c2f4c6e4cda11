#pragma once
// Experiment results files (JSON Lines, one planner/experiment_record.hpp record a line):
// reading them strictly, and appending to them so that a killed run loses nothing.
//
// A run that is killed while writing leaves its last line without the final newline, and
// usually cut short. Reading tells such a line apart: a last line that does not end in '\n'
// and is not a complete JSON value is "incomplete" (the instance will be planned again); any
// other line that is not a valid record is an error naming the file and line. Blank lines are
// skipped, so files may be concatenated carelessly.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/experiment_record.hpp"

namespace mmc::planner {

struct ResultsLine {
  std::size_t line = 0;  // 1-based
  ExperimentRecord record;
};

struct ResultsContents {
  std::vector<ResultsLine> lines;
  std::size_t incomplete_line = 0;  // number of the incomplete last line, 0 when there is none
  std::uintmax_t kept_bytes = 0;    // bytes of the file before the incomplete line
  bool missing_final_newline = false;  // the last complete line lacks its '\n'
};

/// Reads every record of `path`, which must exist. Throws UserError "path:line: what is wrong"
/// for a line that is not a record.
ResultsContents read_results_file(const std::filesystem::path& path);

/// The output file of a run: holds an exclusive lock on it for the run's length (so that two
/// runs never plan into one file by mistake), reads what it holds, and appends records, one
/// line each, with one write() on a file opened for appending.
class ResultsWriter {
 public:
  /// Opens (creating) and locks `path`, then reads it: an incomplete last line is cut off, and
  /// a missing final newline added. Throws UserError naming the file when it cannot be opened,
  /// is locked by another run, or holds a line that is not a record.
  explicit ResultsWriter(std::filesystem::path path);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  /// What the file held when opened.
  const ResultsContents& existing() const { return existing_; }
  void append(const ExperimentRecord& record);

 private:
  void write_all(const std::string& bytes);

  std::filesystem::path path_;
  int fd_ = -1;
  ResultsContents existing_;
};

}  // namespace mmc::planner
