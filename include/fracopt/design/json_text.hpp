#pragma once
/// @file
/// @brief Reading JSON text that a user (or a damaged disk) gave us: every defect becomes a
/// fracopt::InputError at `<source>:<line>:<column>`, never the JSON library's bare exception.
///
/// nlohmann-json reports syntax errors with a byte offset but a number that overflows a double
/// (`1e400`) without one, and it accepts any nesting depth, which later recursive code (dump,
/// comparison) turns into a stack overflow. The checks here close both gaps.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fracopt/design/errors.hpp"

namespace fracopt::design {

/// @brief Deepest nesting of arrays and objects accepted. Designs nest four levels; summaries
/// and journal records fewer; 64 leaves room without letting recursion run away.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// @brief A defect found in JSON text: where (0-based byte offset) and what.
struct JsonTextDefect {
  std::size_t offset = 0;
  std::string message;
};

/// @brief 1-based line and column (in characters, not bytes) of a 0-based byte offset.
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset);

/// @brief `<source>:<line>:<column>` of a byte offset.
std::string text_position(const std::string& source, std::string_view text, std::size_t offset,
                          std::size_t first_line = 1);

/// @brief The byte offset of the first malformed UTF-8 sequence, if any (RFC 3629: no overlongs,
/// no surrogates, nothing above U+10FFFF).
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

/// @brief The first place where the text nests deeper than kMaxJsonDepth or holds a number that
/// does not fit a double. Only strings are skipped exactly; the rest is left to the parser.
std::optional<JsonTextDefect> first_limit_defect(std::string_view text);

/// @brief Parse JSON text, checking UTF-8, emptiness, syntax, depth and number range.
/// @throws fracopt::InputError with one message `<source>:<line>:<column>: <what>`.
/// @brief Throws InputError for text that is not UTF-8 (at the first bad byte, "...; " +
/// utf8_hint) or holds only white space ("...: the file is empty; " + empty_hint): the checks
/// before any JSON parse, with the caller's advice.
void check_json_text(std::string_view text, const std::string& source, std::string_view utf8_hint,
                     std::string_view empty_hint);

nlohmann::json parse_json_text(std::string_view text, const std::string& source);
/// @brief As parse_json_text, keeping the order of object keys.
nlohmann::ordered_json parse_ordered_json_text(std::string_view text, const std::string& source);

/// @brief Parse with nlohmann, passing `callback` (may be empty) on, and turn its failures and
/// the defects of first_limit_defect into one InputError. `syntax_hint(offset)` may add advice
/// to a syntax error. The design parser uses this with its duplicate-key callback; UTF-8 and
/// emptiness are the caller's to check first. `first_line` numbers the text's first line (a
/// line of a JSON-lines file).
template <class Json>
Json parse_json_checked(std::string_view text, const std::string& source,
                        typename Json::parser_callback_t callback,
                        const std::function<std::string(std::size_t)>& syntax_hint = {},
                        std::size_t first_line = 1);

namespace detail {
/// @brief An nlohmann-json exception's text without its "[json.exception...]" tag and, for a
/// parse error, without the library's byte-based position (callers give line:column instead).
std::string json_error_text(const std::string& what);
}  // namespace detail

}  // namespace fracopt::design
