// Reading a design: bytes -> JSON (syntax, UTF-8, duplicate keys) -> keys (unknown, type, range)
// -> the typed Design -> cross-field rules. Every stage collects all its problems before failing.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "fracopt/design/json_text.hpp"
#include "fracopt/design/load.hpp"

#include "cross_rules.hpp"
#include "keys.hpp"

namespace fracopt::design {
namespace {

using detail::Issue;
using detail::Key;
using nlohmann::json;

std::string escape_pointer_token(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

// Tracks the JSON pointer of the parser's position to name duplicate keys; nlohmann itself keeps
// the last of two equal keys without a word.
class DuplicateFinder {
 public:
  explicit DuplicateFinder(std::vector<Issue>& out) : out_(out) {}

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        enter_child();
        frames_.push_back({false, 0, {}, {}});
        break;
      case json::parse_event_t::array_start:
        enter_child();
        frames_.push_back({true, 0, {}, {}});
        break;
      case json::parse_event_t::key: {
        auto& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.seen.insert(f.key).second) {
          out_.push_back(
              {path() + "/" + escape_pointer_token(f.key),
               "duplicate key (JSON keeps only one of them silently; remove the other)"});
        }
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        leave_child();
        break;
      case json::parse_event_t::value:
        enter_child();
        leave_child();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::set<std::string> seen;
    std::string key;
  };
  // A value or container starts inside the current frame: nothing to do until it ends.
  void enter_child() {}
  void leave_child() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const auto& f = frames_[i];
      p += '/';
      p += f.array ? std::to_string(f.index) : escape_pointer_token(f.key);
    }
    return p;
  }
  std::vector<Issue>& out_;
  std::vector<Frame> frames_;
};

std::string hint_for_syntax(std::string_view text, std::size_t offset) {
  // `offset` is the byte the parser stopped at; step back to the start of its word.
  std::size_t start = std::min(offset, text.empty() ? 0 : text.size() - 1);
  while (start > 0 && std::isalpha(static_cast<unsigned char>(text[start - 1]))) --start;
  const std::string_view rest = text.substr(std::min(start, text.size()));
  auto starts = [&](std::string_view p) { return rest.substr(0, p.size()) == p; };
  if (starts("NaN") || starts("nan") || starts("Infinity") || starts("inf") || starts("-Inf")) {
    return " (JSON has no NaN or Infinity: give a finite number)";
  }
  if (start < text.size() && text[start] == '/') {
    return " (comments are not JSON; design files may not contain them)";
  }
  if (start < text.size() && text[start] == '\'') return " (JSON strings use double quotes)";
  return "";
}

std::vector<std::string> prefix_all(const std::string& source, const std::vector<Issue>& issues) {
  std::vector<std::string> lines;
  for (const auto& i : issues) {
    lines.push_back(source + ": " + (i.pointer.empty() ? std::string("/") : i.pointer) + ": " +
                    i.message);
  }
  return lines;
}

// Containers (objects that hold keys) and the names each may hold, from the key table.
struct Layout {
  std::set<std::string> containers;
  std::map<std::string, std::vector<std::string>> children;
};

const Layout& layout() {
  static const Layout l = [] {
    Layout out;
    out.containers.insert("");
    for (const auto& k : detail::keys()) {
      std::string parent;
      std::size_t pos = 0;
      while (true) {
        const auto next = k.pointer.find('/', pos + 1);
        const std::string name = k.pointer.substr(
            pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
        auto& siblings = out.children[parent];
        if (std::find(siblings.begin(), siblings.end(), name) == siblings.end()) {
          siblings.push_back(name);
        }
        if (next == std::string::npos) break;
        parent = k.pointer.substr(0, next);
        out.containers.insert(parent);
        pos = next;
      }
    }
    return out;
  }();
  return l;
}

// Where else a key of this name lives (the user put it at the wrong level).
std::vector<std::string> pointers_ending_in(const std::string& name) {
  std::vector<std::string> found;
  const std::string tail = "/" + name;
  for (const auto& k : detail::keys()) {
    if (k.pointer.size() > tail.size() &&
        k.pointer.compare(k.pointer.size() - tail.size(), tail.size(), tail) == 0) {
      found.push_back(k.pointer);
    }
  }
  for (const auto& c : layout().containers) {
    if (c.size() > tail.size() && c.compare(c.size() - tail.size(), tail.size(), tail) == 0) {
      found.push_back(c);
    }
  }
  return found;
}

void find_unknown_keys(const json& obj, const std::string& ptr, std::vector<Issue>& out,
                       std::set<std::string>& broken) {
  const auto& lay = layout();
  const auto& known = lay.children.at(ptr);
  for (const auto& [name, child] : obj.items()) {
    const std::string child_ptr = ptr + "/" + escape_pointer_token(name);
    if (detail::find_key(child_ptr)) continue;
    if (lay.containers.count(child_ptr)) {
      if (child.is_object()) {
        find_unknown_keys(child, child_ptr, out, broken);
      } else {
        out.push_back({child_ptr, "must be an object, got " + detail::describe_found(child)});
        broken.insert(child_ptr);
      }
      continue;
    }
    std::string msg = "unknown key";
    if (auto near = detail::closest_name(name, known)) {
      msg += "; did you mean \"" + *near + "\"?";
    } else if (auto elsewhere = pointers_ending_in(name); !elsewhere.empty()) {
      msg += "; \"" + name + "\" belongs at " + elsewhere.front();
    } else {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      msg += " (known here: " + list + ")";
    }
    out.push_back({child_ptr, msg});
  }
}

bool under(const std::string& ptr, const std::string& prefix) {
  return ptr == prefix || (ptr.size() > prefix.size() &&
                           ptr.compare(0, prefix.size(), prefix) == 0 && ptr[prefix.size()] == '/');
}

// The value at a key's pointer; nullptr when it (or a parent) is absent or a parent is broken.
const json* lookup(const json& root, const std::string& pointer, bool& parent_broken) {
  parent_broken = false;
  const json* cur = &root;
  std::size_t pos = 0;
  while (pos < pointer.size()) {
    const auto next = pointer.find('/', pos + 1);
    const std::string name =
        pointer.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
    if (!cur->is_object()) {
      parent_broken = true;
      return nullptr;
    }
    auto it = cur->find(name);
    if (it == cur->end()) return nullptr;
    cur = &*it;
    if (next == std::string::npos) break;
    pos = next;
  }
  return cur;
}

json parse_json(std::string_view text, const std::string& source, std::vector<Issue>& duplicates) {
  check_json_text(text, source, "save the file as UTF-8", "a design is a JSON object");
  DuplicateFinder finder(duplicates);
  return parse_json_checked<json>(text, source, std::ref(finder), [&](std::size_t offset) {
    return hint_for_syntax(text, offset);
  });
}

}  // namespace

Design parse_design(std::string_view text, const std::string& source_name) {
  std::vector<Issue> issues;
  const json root = parse_json(text, source_name, issues);
  if (!root.is_object()) {
    throw InputError(source_name + ": /: a design must be a JSON object, got " +
                     std::string(root.type_name()));
  }

  // A different schema version gives keys other meanings: say only that.
  if (auto it = root.find("schema"); it != root.end() && *it != json(kSchema)) {
    const std::string got = it->is_string() ? it->get<std::string>() : it->dump();
    std::string msg;
    if (got.rfind("fracopt.design/", 0) == 0) {
      msg = "this file is " + got + "; this fracopt reads " + std::string(kSchema) +
            " only (convert the file or use a fracopt that reads " + got + ")";
    } else {
      msg = "must be \"" + std::string(kSchema) + "\", got " + detail::describe_found(*it);
    }
    throw InputError(source_name + ": /schema: " + msg);
  }

  std::set<std::string> broken;
  find_unknown_keys(root, "", issues, broken);

  Design d;
  for (const char* s : {"/optimization", "/sweep", "/stage"}) {
    bool pb = false;
    const json* v = lookup(root, s, pb);
    if (!v || !v->is_object()) continue;
    if (std::string_view(s) == "/optimization") d.optimization.emplace();
    if (std::string_view(s) == "/sweep") d.sweep.emplace();
    if (std::string_view(s) == "/stage") d.stage.emplace();
  }

  std::set<std::string> invalid;  // keys whose value failed: cross rules skip them
  for (const Key& k : detail::keys()) {
    if (!k.section.empty()) {
      bool pb = false;
      const json* s = lookup(root, k.section, pb);
      if (!s || !s->is_object()) continue;
    }
    bool parent_broken = false;
    const json* v = lookup(root, k.pointer, parent_broken);
    if (parent_broken) {
      invalid.insert(k.pointer);
      continue;
    }
    if (!v) {
      if (k.required) {
        std::string msg = "required key missing";
        if (k.pointer == "/schema") msg += " (expected \"" + std::string(kSchema) + "\")";
        issues.push_back({k.pointer, msg});
        invalid.insert(k.pointer);
      } else if (!k.default_value.is_null() || k.nullable) {
        k.store(d, k.default_value);
      }
      continue;
    }
    const std::size_t before = issues.size();
    detail::check_value(k, *v, issues);
    if (issues.size() != before) {
      invalid.insert(k.pointer);
      continue;
    }
    k.store(d, *v);
  }

  detail::check_cross_rules(d, root, invalid, issues);

  if (!issues.empty()) {
    // Report in the order the keys appear in the table, which is the order of the schema.
    std::stable_sort(issues.begin(), issues.end(), [](const Issue& a, const Issue& b) {
      auto rank = [](const Issue& i) {
        const auto& ks = detail::keys();
        // An unknown key sorts with its nearest known parent.
        for (std::string p = i.pointer; !p.empty(); p = p.substr(0, p.rfind('/'))) {
          for (std::size_t n = 0; n < ks.size(); ++n) {
            if (under(p, ks[n].pointer) || under(ks[n].pointer, p)) return n;
          }
        }
        return ks.size();
      };
      return rank(a) < rank(b);
    });
    throw InputError(prefix_all(source_name, issues));
  }
  d.source_name = source_name;
  d.source_json = std::string(text);
  return d;
}

Design load_design_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw InputError(source + ": cannot read: no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(source + ": cannot read: is a directory, not a design file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(source + ": cannot read: permission denied or not readable");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(source + ": cannot read: I/O error");
  return parse_design(buf.str(), source);
}

}  // namespace fracopt::design
