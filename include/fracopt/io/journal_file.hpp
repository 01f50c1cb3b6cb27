#pragma once
/// @file
/// @brief The optimization journal: a JSON-lines file (`<results>.journal`), one object per line.
///
/// Line 1 is a header object (`"schema": "fracopt.journal/1"` plus whatever the writer describes
/// the run with); every further line is one EvaluationRecord, appended and fsync'd as soon as the
/// evaluation finishes, so a killed run loses at most the evaluation in flight. A last line
/// without its newline (the process died mid-write) is ignored on reading.

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fracopt/io/evaluation_record.hpp"

namespace fracopt::io {

inline constexpr const char* kJournalSchema = "fracopt.journal/1";

/// @brief What a journal held: its header and every complete record, in file order.
struct JournalContents {
  nlohmann::json header;
  std::vector<EvaluationRecord> records;
  bool torn_tail = false;  ///< true: an incomplete last line was found and ignored
};

/// @brief Read a journal. Throws fracopt::InputError when the file cannot be opened, its header
/// is missing or of another schema, or a complete line is not a record.
JournalContents read_journal(const std::string& path);

/// @brief Appends records to a journal, each line flushed and fsync'd before append() returns.
class JournalWriter {
 public:
  /// @brief Create (truncate) `path` and write `header` (its "schema" is set) as line 1.
  static JournalWriter create(const std::string& path, nlohmann::json header);
  /// @brief Open an existing journal for appending; a torn last line is cut off first.
  static JournalWriter append_to(const std::string& path);

  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&& other) noexcept;
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  ~JournalWriter();

  /// @brief Append one record as one line; throws std::runtime_error on an I/O error.
  void append(const EvaluationRecord& record);
  const std::string& path() const { return path_; }

 private:
  JournalWriter(std::string path, std::FILE* file) : path_(std::move(path)), file_(file) {}
  void write_line(const std::string& line);
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace fracopt::io
