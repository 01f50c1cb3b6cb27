#pragma once
// The machinery behind the key table (key_table.cpp): file units, ranges, the bindings that
// move a value between the file and the typed Design, and a builder with one call per key.

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "keys.hpp"

namespace fracopt::design::detail {

// A file unit: si = file * mul / div (division keeps 300 mm -> 0.3 m -> 300 mm exact).
struct Unit {
  const char* name;
  double mul;
  double div;
};
inline constexpr Unit kNone{"", 1, 1};
inline constexpr Unit kMm{"mm", 1, 1000};
inline constexpr Unit kUm{"um", 1, 1e6};
inline constexpr Unit kMPa{"MPa", 1e6, 1};
inline constexpr Unit kMPaS{"mPa s", 1, 1000};
inline constexpr Unit kMmPerS{"mm/s", 1, 1000};
inline constexpr Unit kM3PerMin{"m3/min", 1, 60};
inline constexpr Unit kTonne{"t", 1000, 1};
inline constexpr Unit kS{"s", 1, 1};
inline constexpr Unit kMin{"min", 1, 1};
inline constexpr Unit kMinPerS{"min/s", 1, 1};
inline constexpr Unit kM{"m", 1, 1};
inline constexpr Unit kMPerS{"m/s", 1, 1};
inline constexpr Unit kKgM3{"kg/m3", 1, 1};
inline constexpr Unit kN{"N", 1, 1};
inline constexpr Unit kM3{"m3", 1, 1};

inline double to_si(const Unit& u, double v) {
  return v * u.mul / u.div;
}
inline double from_si(const Unit& u, double v) {
  return v * u.div / u.mul;
}

inline Range unbounded() {
  return Range{};
}
inline Range gt(double lo) {
  return Range{lo, std::nullopt, true, false};
}
inline Range ge(double lo) {
  return Range{lo, std::nullopt, false, false};
}
inline Range closed(double lo, double hi) {
  return Range{lo, hi, false, false};
}
inline Range closed_open(double lo, double hi) {
  return Range{lo, hi, false, true};
}
inline Range open_closed(double lo, double hi) {
  return Range{lo, hi, true, false};
}
inline constexpr double kIntMax = 2147483647.0;
inline constexpr double kSeedMax = 9007199254740991.0;  // 2^53 - 1: exact in a JSON number

/// A key's default: a value, or none (`kRequired`: the file must give it).
struct Default {
  nlohmann::json value;
  bool required = false;

  template <class T>
  Default(T v) : value(std::move(v)) {}  // NOLINT: a default reads as its value in the table
  Default(nlohmann::json v, bool req) : value(std::move(v)), required(req) {}
};
inline const Default kRequired{nullptr, true};

// Bindings: `acc` is a generic lambda returning a reference into the Design.
template <class E>
void allow_names(Key& k) {
  for (auto n : enum_names<E>()) k.allowed.emplace_back(n);
}
template <class Acc>
void bind_number(Key& k, Acc acc, Unit u) {
  k.unit = std::string(u.name);
  k.store = [acc, u](Design& d, const nlohmann::json& v) { acc(d) = to_si(u, v.get<double>()); };
  k.load = [acc, u](const Design& d) { return nlohmann::json(from_si(u, acc(d))); };
}
template <class Acc>
void bind_optional_number(Key& k, Acc acc, Unit u) {
  k.unit = std::string(u.name);
  k.nullable = true;
  k.store = [acc, u](Design& d, const nlohmann::json& v) {
    if (v.is_null()) {
      acc(d).reset();
    } else {
      acc(d) = to_si(u, v.get<double>());
    }
  };
  k.load = [acc, u](const Design& d) {
    return acc(d) ? nlohmann::json(from_si(u, *acc(d))) : nlohmann::json(nullptr);
  };
}
// NumberOrRule<E>: a number in the key's unit, or the name of a rule of enum E.
template <class E, class Acc>
void bind_number_or_rule(Key& k, Acc acc, Unit u) {
  k.unit = std::string(u.name);
  allow_names<E>(k);
  k.store = [acc, u](Design& d, const nlohmann::json& v) {
    auto& target = acc(d);
    if (v.is_string()) {
      target.rule = *from_string<E>(v.get<std::string>());
      target.value = 0.0;
    } else {
      target.rule.reset();
      target.value = to_si(u, v.get<double>());
    }
  };
  k.load = [acc, u](const Design& d) {
    const auto& source = acc(d);
    return source.rule ? nlohmann::json(std::string(to_string(*source.rule)))
                       : nlohmann::json(from_si(u, source.value));
  };
}
template <class Acc>
void bind_integer(Key& k, Acc acc) {
  k.store = [acc](Design& d, const nlohmann::json& v) {
    acc(d) = static_cast<std::remove_reference_t<decltype(acc(d))>>(v.get<double>());
  };
  k.load = [acc](const Design& d) { return nlohmann::json(acc(d)); };
}
template <class Acc>
void bind_plain(Key& k, Acc acc) {  // bool and string
  k.store = [acc](Design& d, const nlohmann::json& v) { v.get_to(acc(d)); };
  k.load = [acc](const Design& d) { return nlohmann::json(acc(d)); };
}
template <class E, class Acc>
void bind_enum(Key& k, Acc acc) {
  allow_names<E>(k);
  k.store = [acc](Design& d, const nlohmann::json& v) {
    acc(d) = *from_string<E>(v.get<std::string>());
  };
  k.load = [acc](const Design& d) { return nlohmann::json(std::string(to_string(acc(d)))); };
}
template <class E, class Acc>
void bind_optional_enum(Key& k, Acc acc) {
  allow_names<E>(k);
  k.nullable = true;
  k.store = [acc](Design& d, const nlohmann::json& v) {
    if (v.is_null()) {
      acc(d).reset();
    } else {
      acc(d) = *from_string<E>(v.get<std::string>());
    }
  };
  k.load = [acc](const Design& d) {
    return acc(d) ? nlohmann::json(std::string(to_string(*acc(d)))) : nlohmann::json(nullptr);
  };
}
template <class E, class Acc>
void bind_enum_list(Key& k, Acc acc) {
  allow_names<E>(k);
  k.store = [acc](Design& d, const nlohmann::json& v) {
    auto& target = acc(d);
    target.clear();
    for (const auto& e : v) target.push_back(*from_string<E>(e.get<std::string>()));
  };
  k.load = [acc](const Design& d) {
    nlohmann::json a = nlohmann::json::array();
    for (auto e : acc(d)) a.push_back(std::string(to_string(e)));
    return a;
  };
}
template <class Acc>
void bind_integer_list(Key& k, Acc acc) {
  k.store = [acc](Design& d, const nlohmann::json& v) {
    auto& target = acc(d);
    using T = typename std::remove_reference_t<decltype(target)>::value_type;
    target.clear();
    for (const auto& e : v) target.push_back(static_cast<T>(e.get<double>()));
  };
  k.load = [acc](const Design& d) { return nlohmann::json(acc(d)); };
}
// std::array<double, N>, std::vector<double> or std::optional of either.
template <class Acc>
void bind_numbers(Key& k, Acc acc, Unit u) {
  k.unit = std::string(u.name);
  k.store = [acc, u](Design& d, const nlohmann::json& v) {
    auto& target = acc(d);
    auto fill = [&](auto& c) {
      if constexpr (requires { c.resize(0); }) c.resize(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) c[i] = to_si(u, v[i].get<double>());
    };
    if constexpr (requires { target.emplace(); }) {
      fill(target.emplace());
    } else {
      fill(target);
    }
  };
  k.load = [acc, u](const Design& d) {
    const auto& source = acc(d);
    auto dump = [&](const auto& c) {
      nlohmann::json a = nlohmann::json::array();
      for (double x : c) a.push_back(from_si(u, x));
      return a;
    };
    if constexpr (requires { source.has_value(); }) {
      return source ? dump(*source) : nlohmann::json(nullptr);
    } else {
      return dump(source);
    }
  };
}

/// Appends keys to a table, one call per key, in the order `--describe` lists them. `section`
/// is the optional block ("/optimization", ...) the keys added next belong to.
class KeyBuilder {
 public:
  explicit KeyBuilder(std::vector<Key>& table) : table_(table) {}
  void section(std::string s) { section_ = std::move(s); }

  template <class Acc>
  void number(std::string pointer, Default def, Range range, Unit unit, std::string doc, Acc acc) {
    bind_number(add(std::move(pointer), Kind::kNumber, std::move(def), range, std::move(doc)), acc,
                unit);
  }
  /// A number in `range`, or one of the names of enum E: the rule that derives the value.
  template <class E, class Acc>
  void number_or_name(std::string pointer, Default def, Range range, Unit unit, std::string doc,
                      Acc acc) {
    bind_number_or_rule<E>(
        add(std::move(pointer), Kind::kNumberOrName, std::move(def), range, std::move(doc)), acc,
        unit);
  }
  /// A number whose default is null (the program chooses).
  template <class Acc>
  void optional_number(std::string pointer, Range range, Unit unit, std::string doc, Acc acc) {
    bind_optional_number(add(std::move(pointer), Kind::kNumber, nullptr, range, std::move(doc)),
                         acc, unit);
  }
  template <class Acc>
  void integer(std::string pointer, Default def, Range range, std::string doc, Acc acc) {
    bind_integer(add(std::move(pointer), Kind::kInteger, std::move(def), range, std::move(doc)),
                 acc);
  }
  template <class Acc>
  void boolean(std::string pointer, Default def, std::string doc, Acc acc) {
    bind_plain(add(std::move(pointer), Kind::kBoolean, std::move(def), {}, std::move(doc)), acc);
  }
  /// A string; `pattern`, when given, is the character class its value must match.
  template <class Acc>
  void string(std::string pointer, Default def, std::string doc, Acc acc,
              std::string pattern = "") {
    Key& k = add(std::move(pointer), Kind::kString, std::move(def), {}, std::move(doc));
    k.pattern = std::move(pattern);
    bind_plain(k, acc);
  }
  /// One of the names of enum E.
  template <class E, class Acc>
  void name(std::string pointer, Default def, std::string doc, Acc acc) {
    bind_enum<E>(add(std::move(pointer), Kind::kEnum, std::move(def), {}, std::move(doc)), acc);
  }
  /// One of the names of enum E, or null (the default: the program chooses).
  template <class E, class Acc>
  void optional_name(std::string pointer, std::string doc, Acc acc) {
    bind_optional_enum<E>(add(std::move(pointer), Kind::kEnum, nullptr, {}, std::move(doc)), acc);
  }
  /// One of `allowed`, kept as the string.
  template <class Acc>
  void choice(std::string pointer, Default def, std::vector<std::string> allowed, std::string doc,
              Acc acc) {
    Key& k = add(std::move(pointer), Kind::kEnum, std::move(def), {}, std::move(doc));
    k.allowed = std::move(allowed);
    bind_plain(k, acc);
  }
  /// Names of enum E, one or more.
  template <class E, class Acc>
  void names(std::string pointer, Default def, std::string doc, Acc acc) {
    bind_enum_list<E>(add(std::move(pointer), Kind::kEnumArray, std::move(def), {}, std::move(doc)),
                      acc);
  }
  /// Numbers, each in `range`; `size` elements exactly, or one or more when 0.
  template <class Acc>
  void numbers(std::string pointer, Default def, std::size_t size, Range range, Unit unit,
               std::string doc, Acc acc) {
    Key& k = add(std::move(pointer), Kind::kNumberArray, std::move(def), range, std::move(doc));
    k.array_size = size;
    bind_numbers(k, acc, unit);
  }
  /// Integers, each in `range`, one or more.
  template <class Acc>
  void integers(std::string pointer, Default def, Range range, std::string doc, Acc acc) {
    bind_integer_list(
        add(std::move(pointer), Kind::kIntegerArray, std::move(def), range, std::move(doc)), acc);
  }

 private:
  Key& add(std::string pointer, Kind kind, Default def, Range range, std::string doc) {
    Key k;
    k.pointer = std::move(pointer);
    k.kind = kind;
    k.default_value = std::move(def.value);
    k.required = def.required;
    k.range = range;
    k.doc = std::move(doc);
    k.section = section_;
    table_.push_back(std::move(k));
    return table_.back();
  }

  std::vector<Key>& table_;
  std::string section_;
};

}  // namespace fracopt::design::detail
