#include "fracopt/io/journal_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/json_text.hpp"

namespace fracopt::io {
namespace {

std::string read_all(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, expected a journal file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the journal");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A short description of what stood where a header was expected.
std::string found(const nlohmann::json& j) {
  if (!j.is_object()) return j.type_name();
  if (!j.contains("schema")) return "an object without \"schema\"";
  const std::string s = j["schema"].dump();
  return "schema " + (s.size() > 60 ? s.substr(0, 60) + "..." : s);
}

}  // namespace

JournalContents read_journal(const std::string& path) {
  const std::string text = read_all(path);
  JournalContents out;
  std::size_t pos = 0;
  std::size_t line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      // No newline: the writer was killed mid-line. The record is lost, not corrupt.
      out.torn_tail = true;
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(line_no);
    if (auto bad = design::first_invalid_utf8(line)) {
      throw InputError(design::text_position(path, line, *bad, line_no) +
                       ": invalid UTF-8; expected a JSON object on one line");
    }
    const nlohmann::json j =
        design::parse_json_checked<nlohmann::json>(line, path, nullptr, {}, line_no);
    if (line_no == 1) {
      if (!j.is_object() || !j.contains("schema") || j["schema"] != kJournalSchema) {
        throw InputError(where + ": expected a header object with \"schema\": \"" +
                         std::string(kJournalSchema) + "\", found " + found(j));
      }
      out.header = std::move(j);
      continue;
    }
    try {
      out.records.push_back(evaluation_record_from_json(j));
    } catch (const nlohmann::json::exception& e) {
      // JSON_DIAGNOSTICS puts the pointer of the bad member in the message: "(/x/0) type ...".
      throw InputError(
          where + ": expected an evaluation record: " + design::detail::json_error_text(e.what()));
    }
  }
  if (out.header.is_null()) throw InputError(path + ": empty journal (no header line)");
  return out;
}

JournalWriter JournalWriter::create(const std::string& path, nlohmann::json header) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw OutputError(path + ": cannot create the journal: " + std::strerror(errno));
  header["schema"] = kJournalSchema;
  JournalWriter w(path, f);
  w.write_line(header.dump());
  return w;
}

JournalWriter JournalWriter::append_to(const std::string& path) {
  const std::string text = read_all(path);
  const std::size_t last_nl = text.rfind('\n');
  const std::size_t keep = last_nl == std::string::npos ? 0 : last_nl + 1;
  if (keep != text.size()) std::filesystem::resize_file(path, keep);
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw OutputError(path + ": cannot append to the journal: " + std::strerror(errno));
  return JournalWriter(path, f);
}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : path_(std::move(other.path_)), file_(other.file_) {
  other.file_ = nullptr;
}

JournalWriter& JournalWriter::operator=(JournalWriter&& other) noexcept {
  if (this != &other) {
    if (file_) std::fclose(file_);
    path_ = std::move(other.path_);
    file_ = other.file_;
    other.file_ = nullptr;
  }
  return *this;
}

JournalWriter::~JournalWriter() {
  if (file_) std::fclose(file_);
}

void JournalWriter::append(const EvaluationRecord& record) {
  write_line(to_json(record).dump());
}

void JournalWriter::write_line(const std::string& line) {
  // One fwrite of line + '\n', then fsync: a crash leaves either the whole line or a torn tail
  // that read_journal() ignores, never a half record in the middle.
  const std::string buf = line + '\n';
  if (std::fwrite(buf.data(), 1, buf.size(), file_) != buf.size() || std::fflush(file_) != 0 ||
      ::fsync(::fileno(file_)) != 0) {
    throw OutputError(path_ + ": cannot write the journal: " + std::strerror(errno));
  }
}

}  // namespace fracopt::io
