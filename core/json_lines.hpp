#pragma once
// JSON Lines files that runs append to and resume from: one JSON object a line, read strictly,
// appended so that a killed run loses nothing.
//
// A run that is killed while writing leaves its last line without the final newline, and
// usually cut short. Reading tells such a line apart: a last line that does not end in '\n'
// and is the beginning of a JSON object cut short is "incomplete" (its work is done again on
// resume); any other line that is not JSON is an error naming the file and line. Blank lines
// are skipped, so files may be concatenated carelessly.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mmc {

struct JsonLine {
  std::size_t line = 0;  // 1-based
  nlohmann::json value;
};

struct JsonLinesContents {
  std::vector<JsonLine> lines;
  std::size_t incomplete_line = 0;  // number of the incomplete last line, 0 when there is none
  std::uintmax_t kept_bytes = 0;    // bytes of the file before the incomplete line
  bool missing_final_newline = false;  // the last complete line lacks its '\n'
};

/// Reads every line of `path`, which must exist and not be a directory; `what` names the
/// file's kind in errors ("an experiment results file"). Throws UserError "path:line: ..." for a
/// line that is not JSON.
JsonLinesContents read_json_lines(const std::filesystem::path& path, const std::string& what);

/// The output file of a run: holds an exclusive lock on it for the run's length (so that two
/// runs never write one file by mistake), reads what it holds, and appends lines, each with one
/// write() on a file opened for appending.
class JsonLinesWriter {
 public:
  /// Opens (creating) and locks `path`, then reads it: an incomplete last line is cut off, and
  /// a missing final newline added. Throws UserError naming the file when it cannot be opened,
  /// is locked by another run, or holds a line that is not JSON.
  JsonLinesWriter(std::filesystem::path path, const std::string& what);
  ~JsonLinesWriter();
  JsonLinesWriter(const JsonLinesWriter&) = delete;
  JsonLinesWriter& operator=(const JsonLinesWriter&) = delete;

  /// What the file held when opened.
  const JsonLinesContents& existing() const { return existing_; }
  const std::filesystem::path& path() const { return path_; }
  /// Appends `value` (dumped on one line) and its newline.
  void append(const nlohmann::ordered_json& value);

 private:
  void write_all(const std::string& bytes);

  std::filesystem::path path_;
  int fd_ = -1;
  JsonLinesContents existing_;
};

}  // namespace mmc
