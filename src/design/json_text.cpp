// JSON text from outside: positions for every defect, limits the library does not enforce.
#include "fracopt/design/json_text.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fracopt::design {

std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++col;
    }
  }
  return {line, col};
}

std::string text_position(const std::string& source, std::string_view text, std::size_t offset,
                          std::size_t first_line) {
  const auto [line, col] = line_column(text, offset);
  return source + ":" + std::to_string(line + first_line - 1) + ":" + std::to_string(col);
}

std::optional<std::size_t> first_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF;
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return i;
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return i;
      const auto b = static_cast<unsigned char>(s[i + k]);
      const unsigned l = k == 1 ? lo : 0x80, h = k == 1 ? hi : 0xBF;
      if (b < l || b > h) return i;
    }
    i += n + 1;
  }
  return std::nullopt;
}

std::optional<JsonTextDefect> first_limit_defect(std::string_view text) {
  std::size_t depth = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '"') {
      // Skip the string; an unterminated one ends the scan and the parser names it.
      ++i;
      while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
      ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        return JsonTextDefect{i, "nested deeper than " + std::to_string(kMaxJsonDepth) +
                                     " arrays/objects; expected a flatter document"};
      }
      ++i;
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;
      ++i;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      const std::size_t start = i;
      while (i < text.size() &&
             (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '-' ||
              text[i] == '+' || text[i] == '.' || text[i] == 'e' || text[i] == 'E')) {
        ++i;
      }
      const std::string token(text.substr(start, i - start));
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() && !std::isfinite(v)) {
        return JsonTextDefect{start, "number " + token +
                                         " overflows a double (largest ~1.8e308); expected a "
                                         "finite number"};
      }
    } else {
      ++i;
    }
  }
  return std::nullopt;
}

namespace detail {
// "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while
// parsing value - invalid literal; last read: 'N'" -> "syntax error while parsing value - ...":
// the position is ours, in characters, where the library's counts bytes.
std::string json_error_text(const std::string& what) {
  const auto colon = what.find(": ");
  if (what.rfind("[json.exception.parse_error", 0) == 0 && colon != std::string::npos) {
    return what.substr(colon + 2);
  }
  const auto bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}
}  // namespace detail

template <class Json>
Json parse_json_checked(std::string_view text, const std::string& source,
                        typename Json::parser_callback_t callback,
                        const std::function<std::string(std::size_t)>& syntax_hint,
                        std::size_t first_line) {
  const auto defect = first_limit_defect(text);
  // Parse only up to a defect: a syntax error before it is reported first, as a reader meets
  // it, and a too-deep tail is never built into a tree.
  const std::string_view head = defect ? text.substr(0, defect->offset) : text;
  try {
    Json j = Json::parse(head.begin(), head.end(), std::move(callback),
                         /*allow_exceptions=*/true, /*ignore_comments=*/false);
    if (!defect) return j;
  } catch (const typename Json::parse_error& e) {
    const std::size_t at = e.byte ? e.byte - 1 : 0;
    if (!defect || at < defect->offset) {
      throw InputError(text_position(source, text, at, first_line) + ": " +
                       detail::json_error_text(e.what()) +
                       (syntax_hint ? syntax_hint(at) : std::string()));
    }
  } catch (const typename Json::exception& e) {
    // Anything else the library raises (out_of_range 406, a number overflow, carries no
    // position; first_limit_defect finds those) still names the file.
    if (!defect) throw InputError(source + ": " + detail::json_error_text(e.what()));
  }
  throw InputError(text_position(source, text, defect->offset, first_line) + ": " +
                   defect->message);
}

template nlohmann::json parse_json_checked<nlohmann::json>(
    std::string_view, const std::string&, nlohmann::json::parser_callback_t,
    const std::function<std::string(std::size_t)>&, std::size_t);
template nlohmann::ordered_json parse_json_checked<nlohmann::ordered_json>(
    std::string_view, const std::string&, nlohmann::ordered_json::parser_callback_t,
    const std::function<std::string(std::size_t)>&, std::size_t);

void check_json_text(std::string_view text, const std::string& source, std::string_view utf8_hint,
                     std::string_view empty_hint) {
  if (auto bad = first_invalid_utf8(text)) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[*bad]));
    throw InputError(text_position(source, text, *bad) + ": invalid UTF-8 (byte " + byte + "); " +
                     std::string(utf8_hint));
  }
  if (std::all_of(text.begin(), text.end(),
                  [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; })) {
    throw InputError(source + ": the file is empty; " + std::string(empty_hint));
  }
}

namespace {
template <class Json>
Json parse_any(std::string_view text, const std::string& source) {
  check_json_text(text, source, "expected UTF-8 text", "expected a JSON object");
  return parse_json_checked<Json>(text, source, nullptr);
}
}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
  return parse_any<nlohmann::json>(text, source);
}

nlohmann::ordered_json parse_ordered_json_text(std::string_view text, const std::string& source) {
  return parse_any<nlohmann::ordered_json>(text, source);
}

}  // namespace fracopt::design
