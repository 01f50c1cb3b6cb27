// The sweep's plan: --vary and --seeds parsing, the design's sweep block, every value checked
// against the design before anything runs (nothing is written for bad input).
#include "fracopt/optimize/sweep_plan.hpp"

#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/variables.hpp"

namespace fracopt::optimize {
namespace {

std::string format(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Whole-string conversions; std::from_chars is locale-independent.
std::optional<double> to_double(std::string_view s) {
  s = trim(s);
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

template <class Int>
std::optional<Int> to_int(std::string_view s) {
  s = trim(s);
  Int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

}  // namespace

SweepAxis parse_vary(std::string_view spec) {
  const std::string arg = "--vary " + std::string(spec);
  const auto eq = spec.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError(arg + ": expected NAME=LO:HI:N (e.g. velocity_m_s=0.2:0.35:4)");
  SweepAxis axis{std::string(trim(spec.substr(0, eq))), {}};
  const std::string_view range = spec.substr(eq + 1);
  const auto c1 = range.find(':');
  const auto c2 = c1 == std::string_view::npos ? c1 : range.find(':', c1 + 1);
  if (c2 == std::string_view::npos || range.find(':', c2 + 1) != std::string_view::npos)
    throw InputError(arg + ": expected NAME=LO:HI:N, got '" + std::string(range) + "'");
  const auto lo = to_double(range.substr(0, c1));
  const auto hi = to_double(range.substr(c1 + 1, c2 - c1 - 1));
  const auto n = to_int<int>(range.substr(c2 + 1));
  if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi))
    throw InputError(arg + ": LO and HI must be finite numbers");
  if (!n || *n < 1) throw InputError(arg + ": N must be an integer >= 1");
  if (*lo > *hi)
    throw InputError(arg + ": LO must be <= HI, got " + format(*lo) + " > " + format(*hi));
  if (*n == 1 && *lo != *hi) throw InputError(arg + ": N = 1 needs LO = HI (one value)");
  if (*n > 1 && *lo == *hi) throw InputError(arg + ": N > 1 needs LO < HI (distinct values)");
  for (int i = 0; i < *n; ++i) {
    // The last value is HI exactly, not LO plus rounded steps.
    axis.values.push_back(i + 1 == *n ? *hi : *lo + (*hi - *lo) * i / (*n - 1));
  }
  return axis;
}

std::vector<std::uint64_t> parse_seeds(std::string_view spec) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  std::string_view rest = spec;
  while (true) {
    const auto comma = rest.find(',');
    const auto item = rest.substr(0, comma);
    const auto v = to_int<std::uint64_t>(item);
    if (!v) {
      throw InputError("--seeds " + std::string(spec) +
                       ": expected non-negative integers separated by commas, got '" +
                       std::string(trim(item)) + "'");
    }
    if (!seen.insert(*v).second)
      throw InputError("--seeds " + std::string(spec) + ": seed " + std::to_string(*v) +
                       " repeated");
    seeds.push_back(*v);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return seeds;
}

std::vector<std::string> SweepPlan::variable_names() const {
  std::vector<std::string> out;
  for (const auto& a : axes) out.push_back(a.name);
  return out;
}

std::vector<std::vector<double>> SweepPlan::points() const {
  std::vector<std::vector<double>> out;
  if (axes.empty()) return out;
  std::vector<std::size_t> at(axes.size(), 0);
  for (const auto& a : axes)
    if (a.values.empty()) return out;
  while (true) {
    std::vector<double> x;
    for (std::size_t k = 0; k < axes.size(); ++k) x.push_back(axes[k].values[at[k]]);
    out.push_back(std::move(x));
    std::size_t k = axes.size();
    while (k > 0) {
      --k;
      if (++at[k] < axes[k].values.size()) break;
      at[k] = 0;
      if (k == 0) return out;
    }
  }
}

std::vector<EvaluationRequest> SweepPlan::requests() const {
  std::vector<EvaluationRequest> out;
  for (const auto& x : points())
    for (auto s : seeds) out.push_back({x, fidelity, s});
  return out;
}

SweepPlan make_sweep_plan(const design::Design& d, const SweepOverrides& o) {
  SweepPlan plan;
  std::vector<std::string> problems;
  const bool from_cli = !o.vary.empty();
  if (from_cli) {
    plan.axes = o.vary;
  } else if (d.sweep) {
    for (auto v : design::kAllVariables)
      if (const auto& values = d.sweep->vary[v])
        plan.axes.push_back({std::string(design::to_string(v)), *values});
  }
  if (plan.axes.empty()) {
    problems.push_back(d.source_name +
                       ": /sweep: required to sweep (or give --vary NAME=LO:HI:N), got nothing");
  }
  std::set<std::string> names;
  for (const auto& axis : plan.axes) {
    const std::string where =
        from_cli ? "--vary " + axis.name : d.source_name + ": /sweep/vary/" + axis.name;
    try {
      design::parse_variable_name(axis.name);
    } catch (const InputError& e) {
      problems.push_back(where + ": " + e.what());
      continue;
    }
    if (!names.insert(axis.name).second) {
      problems.push_back(where + ": the variable is varied twice");
      continue;
    }
    if (axis.values.empty()) problems.push_back(where + ": at least one value expected");
    std::set<double> seen;
    for (double v : axis.values) {
      if (!seen.insert(v).second) {
        problems.push_back(where + ": value " + format(v) + " repeated");
        continue;
      }
      design::Design copy = d;
      try {
        design::set_design_variable(copy, axis.name, v);
      } catch (const InputError& e) {
        problems.push_back(where + ": " + e.what());
      }
    }
  }
  plan.seeds = !o.seeds.empty() ? o.seeds
               : d.sweep        ? d.sweep->seeds
                                : std::vector<std::uint64_t>{1, 2};
  if (plan.seeds.empty()) problems.push_back(d.source_name + ": /sweep/seeds: at least one seed");
  plan.fidelity = o.fidelity ? *o.fidelity : std::string(design::to_string(d.numerics.fidelity));
  if (!design::from_string<design::FidelityPreset>(plan.fidelity)) {
    problems.push_back("--fidelity " + plan.fidelity +
                       ": unknown preset; the presets are screening, standard, reference");
  }
  if (!problems.empty()) throw InputError(problems);
  plan.objective = objective_of(d);
  return plan;
}

}  // namespace fracopt::optimize
