#pragma once
/// @file
/// @brief A small document model rendered twice: a self-contained HTML page (charts inline as
/// base64 data URIs) and its Markdown twin (charts as files beside it). Every text is plain text,
/// escaped by the renderer: design strings are untrusted input.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace fracopt::report {

/// @brief A paragraph of plain text.
struct Paragraph {
  std::string text;
  bool note = false;  ///< rendered as a highlighted caveat
};
/// @brief "label: value" pairs.
struct KeyValues {
  std::vector<std::pair<std::string, std::string>> items;
};
/// @brief A bullet list.
struct Bullets {
  std::vector<std::string> items;
};
/// @brief A table; `numeric[c]` right-aligns column c.
struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> numeric;
};
/// @brief A chart image: `file` is its name under the output folder (e.g. "charts/history.svg").
struct Figure {
  std::string title;
  std::string file;
  std::string mime;     ///< "image/svg+xml" or "image/png"
  std::string content;  ///< the image bytes
  std::string caption;
};

using Block = std::variant<Paragraph, KeyValues, Bullets, Table, Figure>;

struct Section {
  std::string title;
  std::vector<Block> blocks;
};

struct Document {
  std::string title;
  std::string subtitle;
  std::vector<Section> sections;
};

/// @brief Escape &, <, >, " and ' for HTML text and attribute values.
std::string html_escape(std::string_view text);
/// @brief Escape text for Markdown: HTML metacharacters as entities, Markdown punctuation with a
/// backslash, newlines as spaces (a table cell stays on one line).
std::string markdown_escape(std::string_view text);
/// @brief Standard base64 (RFC 4648) with padding.
std::string base64(std::string_view bytes);

/// @brief The page: one file, no external resources.
std::string render_html(const Document& doc);
/// @brief The Markdown twin; figures link their `file`.
std::string render_markdown(const Document& doc);

}  // namespace fracopt::report
