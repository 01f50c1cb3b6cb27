#include "fracopt/report/document.hpp"

#include <sstream>

#include "fracopt/io/xml_escape.hpp"

namespace fracopt::report {

std::string html_escape(std::string_view text) {
  return io::xml_escape(text);
}

std::string markdown_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '\n':
      case '\r':
        out += ' ';
        break;
      case '\\':
      case '`':
      case '*':
      case '_':
      case '[':
      case ']':
      case '|':
      case '#':
        out += '\\';
        out += ch;
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 1) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (rest == 2) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

namespace {

constexpr const char* kStyle = R"(
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;color:#1d2733;max-width:1100px;
margin:24px auto;padding:0 24px;line-height:1.45;font-size:15px}
h1{font-size:26px;margin-bottom:2px}h2{font-size:20px;border-bottom:2px solid #d5dde6;
padding-bottom:4px;margin-top:34px}.subtitle{color:#4a5b6c;margin-top:0}
table{border-collapse:collapse;margin:10px 0 18px;font-size:13.5px}
th,td{border:1px solid #c9d3dd;padding:4px 9px;vertical-align:top}
th{background:#eef3f7;text-align:left}td.num{text-align:right;font-variant-numeric:tabular-nums}
tr:nth-child(even) td{background:#f8fafc}caption{caption-side:top;text-align:left;
font-weight:bold;padding:4px 0}dl.kv{display:grid;grid-template-columns:max-content auto;
gap:3px 18px;margin:10px 0}dl.kv dt{color:#4a5b6c}dl.kv dd{margin:0;font-weight:600}
figure{margin:14px 0 24px}figure img{max-width:100%;border:1px solid #e1e6eb}
figcaption{color:#4a5b6c;font-size:13px}p.note{background:#fff6e0;border-left:4px solid #e0a800;
padding:6px 10px}
)";

struct HtmlBlock {
  std::ostringstream& o;
  void operator()(const Paragraph& p) const {
    o << (p.note ? "<p class=\"note\">" : "<p>") << html_escape(p.text) << "</p>\n";
  }
  void operator()(const KeyValues& kv) const {
    o << "<dl class=\"kv\">\n";
    for (const auto& [k, v] : kv.items)
      o << "<dt>" << html_escape(k) << "</dt><dd>" << html_escape(v) << "</dd>\n";
    o << "</dl>\n";
  }
  void operator()(const Bullets& b) const {
    o << "<ul>\n";
    for (const auto& item : b.items) o << "<li>" << html_escape(item) << "</li>\n";
    o << "</ul>\n";
  }
  void operator()(const Table& t) const {
    o << "<table>\n";
    if (!t.caption.empty()) o << "<caption>" << html_escape(t.caption) << "</caption>\n";
    o << "<tr>";
    for (const auto& h : t.header) o << "<th>" << html_escape(h) << "</th>";
    o << "</tr>\n";
    for (const auto& row : t.rows) {
      o << "<tr>";
      for (std::size_t c = 0; c < row.size(); ++c) {
        const bool num = c < t.numeric.size() && t.numeric[c];
        o << (num ? "<td class=\"num\">" : "<td>") << html_escape(row[c]) << "</td>";
      }
      o << "</tr>\n";
    }
    o << "</table>\n";
  }
  void operator()(const Figure& f) const {
    o << "<figure>\n<img alt=\"" << html_escape(f.title) << "\" src=\"data:" << f.mime << ";base64,"
      << base64(f.content) << "\">\n";
    if (!f.caption.empty()) o << "<figcaption>" << html_escape(f.caption) << "</figcaption>\n";
    o << "</figure>\n";
  }
};

struct MarkdownBlock {
  std::ostringstream& o;
  void operator()(const Paragraph& p) const {
    o << (p.note ? "> **Note.** " : "") << markdown_escape(p.text) << "\n\n";
  }
  void operator()(const KeyValues& kv) const {
    for (const auto& [k, v] : kv.items)
      o << "- " << markdown_escape(k) << ": **" << markdown_escape(v) << "**\n";
    o << '\n';
  }
  void operator()(const Bullets& b) const {
    for (const auto& item : b.items) o << "- " << markdown_escape(item) << '\n';
    o << '\n';
  }
  void operator()(const Table& t) const {
    if (!t.caption.empty()) o << "**" << markdown_escape(t.caption) << "**\n\n";
    o << '|';
    for (const auto& h : t.header) o << ' ' << markdown_escape(h) << " |";
    o << "\n|";
    for (std::size_t c = 0; c < t.header.size(); ++c)
      o << (c < t.numeric.size() && t.numeric[c] ? "---:|" : "---|");
    o << '\n';
    for (const auto& row : t.rows) {
      o << '|';
      for (const auto& cell : row) o << ' ' << markdown_escape(cell) << " |";
      o << '\n';
    }
    o << '\n';
  }
  void operator()(const Figure& f) const {
    o << "![" << markdown_escape(f.title) << "](" << f.file << ")\n\n";
    if (!f.caption.empty()) o << '*' << markdown_escape(f.caption) << "*\n\n";
  }
};

}  // namespace

std::string render_html(const Document& doc) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
       "img-src data:; style-src 'unsafe-inline'\">\n<title>"
    << html_escape(doc.title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  o << "<h1>" << html_escape(doc.title) << "</h1>\n";
  if (!doc.subtitle.empty()) o << "<p class=\"subtitle\">" << html_escape(doc.subtitle) << "</p>\n";
  for (const auto& s : doc.sections) {
    o << "<h2>" << html_escape(s.title) << "</h2>\n";
    for (const auto& b : s.blocks) std::visit(HtmlBlock{o}, b);
  }
  o << "</body>\n</html>\n";
  return o.str();
}

std::string render_markdown(const Document& doc) {
  std::ostringstream o;
  o << "# " << markdown_escape(doc.title) << "\n\n";
  if (!doc.subtitle.empty()) o << markdown_escape(doc.subtitle) << "\n\n";
  for (const auto& s : doc.sections) {
    o << "## " << markdown_escape(s.title) << "\n\n";
    for (const auto& b : s.blocks) std::visit(MarkdownBlock{o}, b);
  }
  return o.str();
}

}  // namespace fracopt::report
