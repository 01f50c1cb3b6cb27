#pragma once
/// @file
/// @brief Escaping of the five XML specials, shared by the XDMF sidecar and the HTML report.

#include <string>
#include <string_view>

namespace fracopt::io {

/// @brief `text` with & < > " ' replaced by entities (&#39; for the apostrophe, valid in both
/// XML and HTML), so user strings (paths, design names) cannot break a document.
inline std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace fracopt::io
