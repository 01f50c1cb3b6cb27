// Type and range checks of single values, and the text of their messages.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <regex>

#include "keys.hpp"

namespace fracopt::design::detail {

using nlohmann::json;

std::string format_number(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool Range::contains(double v) const {
  if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
  if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
  return true;
}

std::string Range::describe() const {
  if (lo && hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(*lo) + ", " +
           format_number(*hi) + (hi_open ? ")" : "]");
  }
  if (lo) return std::string(lo_open ? "> " : ">= ") + format_number(*lo);
  if (hi) return std::string(hi_open ? "< " : "<= ") + format_number(*hi);
  return "";
}

std::string describe_found(const json& v) {
  if (v.is_object()) return v.empty() ? "{}" : "an object";
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates) {
  auto lower = [](std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
  };
  // A typo is a few edits; a third of the name keeps "rate" from suggesting "gap_s".
  const std::size_t limit = std::clamp<std::size_t>(name.size() / 3, 1, 3);
  std::optional<std::string> best;
  std::size_t best_d = limit + 1;
  for (const auto& c : candidates) {
    const std::size_t dist = lower(name) == lower(c) ? 0 : edit_distance(name, c);
    if (dist < best_d) {
      best_d = dist;
      best = c;
    }
  }
  return best;
}

namespace {

bool is_integral(const json& v) {
  if (v.is_number_integer()) return true;
  if (!v.is_number_float()) return false;
  const double x = v.get<double>();
  // Only a value a long long holds can be cast to one (a larger one is undefined behaviour: the
  // design fuzzer found 3.1e64); beyond that range no integer key accepts it anyway.
  constexpr double kTwo63 = 9223372036854775808.0;
  if (!(x > -kTwo63 && x < kTwo63)) return false;
  return x == static_cast<double>(static_cast<long long>(x));
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += '"' + n + '"';
  }
  return out;
}

bool matches_pattern(const std::string& pattern, const std::string& s) {
  return std::regex_match(s, std::regex(pattern));
}

// Checks a scalar of the given kind; returns false (and appends) on a problem.
void check_scalar(const Key& key, Kind kind, const json& v, const std::string& ptr,
                  std::vector<Issue>& out) {
  switch (kind) {
    case Kind::kNumberOrName: {
      const std::string range = key.range.describe();
      const std::string expected = "must be a number" + (range.empty() ? "" : " " + range) +
                                   " or one of " + quoted_list(key.allowed) + ", got " +
                                   describe_found(v);
      if (v.is_number()) {
        if (!key.range.contains(v.get<double>())) out.push_back({ptr, expected});
      } else if (v.is_string()) {
        const auto s = v.get<std::string>();
        if (std::find(key.allowed.begin(), key.allowed.end(), s) != key.allowed.end()) return;
        std::string msg = expected;
        if (auto near = closest_name(s, key.allowed)) msg += " (did you mean \"" + *near + "\"?)";
        out.push_back({ptr, msg});
      } else {
        out.push_back({ptr, expected});
      }
      return;
    }
    case Kind::kNumber:
    case Kind::kInteger: {
      if (!v.is_number()) {
        out.push_back({ptr, std::string("must be ") +
                                (kind == Kind::kInteger ? "an integer" : "a number") + ", got " +
                                describe_found(v)});
        return;
      }
      if (kind == Kind::kInteger && !is_integral(v)) {
        out.push_back({ptr, "must be an integer, got " + describe_found(v)});
        return;
      }
      if (!key.range.contains(v.get<double>())) {
        out.push_back({ptr, "must be " + key.range.describe() + ", got " + describe_found(v)});
      }
      return;
    }
    case Kind::kBoolean:
      if (!v.is_boolean()) out.push_back({ptr, "must be true or false, got " + describe_found(v)});
      return;
    case Kind::kString:
      if (!v.is_string()) {
        out.push_back({ptr, "must be a string, got " + describe_found(v)});
      } else if (!key.pattern.empty() && !matches_pattern(key.pattern, v.get<std::string>())) {
        out.push_back({ptr, "must match " + key.pattern + ", got " + describe_found(v)});
      }
      return;
    case Kind::kEnum: {
      if (v.is_string()) {
        const auto s = v.get<std::string>();
        if (std::find(key.allowed.begin(), key.allowed.end(), s) != key.allowed.end()) return;
        std::string msg =
            "must be one of " + quoted_list(key.allowed) + ", got " + describe_found(v);
        if (auto near = closest_name(s, key.allowed)) msg += " (did you mean \"" + *near + "\"?)";
        out.push_back({ptr, msg});
      } else {
        out.push_back(
            {ptr, "must be one of " + quoted_list(key.allowed) + ", got " + describe_found(v)});
      }
      return;
    }
    default:
      return;
  }
}

Kind element_kind(Kind k) {
  switch (k) {
    case Kind::kNumberArray:
      return Kind::kNumber;
    case Kind::kIntegerArray:
      return Kind::kInteger;
    case Kind::kEnumArray:
      return Kind::kEnum;
    default:
      return k;
  }
}

const char* element_name(Kind k) {
  switch (k) {
    case Kind::kNumberArray:
      return "numbers";
    case Kind::kIntegerArray:
      return "integers";
    default:
      return "names";
  }
}

}  // namespace

void check_value(const Key& key, const json& v, std::vector<Issue>& out) {
  if (v.is_null() && key.nullable) return;
  const bool is_array_kind = key.kind == Kind::kNumberArray || key.kind == Kind::kIntegerArray ||
                             key.kind == Kind::kEnumArray;
  if (!is_array_kind) {
    check_scalar(key, key.kind, v, key.pointer, out);
    return;
  }
  const std::string shape =
      key.array_size
          ? "an array of " + std::to_string(key.array_size) + " " + element_name(key.kind)
          : std::string("a non-empty array of ") + element_name(key.kind);
  if (!v.is_array() || (key.array_size && v.size() != key.array_size) ||
      (!key.array_size && v.empty())) {
    out.push_back({key.pointer, "must be " + shape + ", got " + describe_found(v)});
    return;
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    check_scalar(key, element_kind(key.kind), v[i], key.pointer + "/" + std::to_string(i), out);
  }
}

}  // namespace fracopt::design::detail
