#include "fracopt/optimize/trend_shape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fracopt::optimize {
namespace {

std::string g4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "literal" + string.
std::string difference_text(const MeanDifference& d) {
  std::string s = d.difference >= 0 ? "+" : "";
  s += g4(d.difference);
  s += " (2 SE ";
  s += g4(d.two_se);
  s += ")";
  return s;
}

}  // namespace

std::string TrendShape::verdict() const {
  if (!not_tested.empty()) return "not tested (" + not_tested + ")";
  std::vector<std::string> parts;
  if (interior_maximum()) parts.push_back("interior maximum");
  if (rises()) parts.push_back("rise");
  if (falls()) parts.push_back("fall");
  if (parts.empty()) return "flat within the scatter";
  std::string s = parts[0];
  for (std::size_t i = 1; i < parts.size(); ++i) s += " and " + parts[i];
  return s;
}

std::string TrendShape::describe() const {
  std::string s = quantity + " along " + variable + ": " + verdict();
  if (!not_tested.empty()) return s;
  s += "; last - first " + difference_text(end_change);
  if (peak_x) {
    s += "; interior peak at " + g4(*peak_x) + ": above the first " +
         difference_text(peak_above_first) + ", above the last " + difference_text(peak_above_last);
  }
  s += "; pooled std " + g4(pooled_std_dev) + " (" + std::to_string(dof) + " dof)";
  return s;
}

TrendShape trend_shape(const std::string& quantity, const std::string& variable,
                       std::vector<TrendPoint> points) {
  TrendShape t;
  t.quantity = quantity;
  t.variable = variable;
  std::erase_if(points, [](const TrendPoint& p) { return p.n < 1 || !std::isfinite(p.mean); });
  std::sort(points.begin(), points.end(),
            [](const TrendPoint& a, const TrendPoint& b) { return a.x < b.x; });
  double ss = 0.0;
  for (const auto& p : points) {
    if (p.n < 2 || !std::isfinite(p.std_dev)) continue;
    ss += (p.n - 1) * p.std_dev * p.std_dev;
    t.dof += p.n - 1;
  }
  if (points.size() < 2) {
    t.not_tested = "fewer than two points with a successful replica";
    return t;
  }
  t.first_x = points.front().x;
  t.last_x = points.back().x;
  if (t.dof == 0) {
    t.not_tested = "no point has two successful replicas: no scatter to test against";
    return t;
  }
  t.pooled_std_dev = std::sqrt(ss / t.dof);
  const auto diff = [&](const TrendPoint& a, const TrendPoint& b) {
    return MeanDifference{a.mean - b.mean,
                          2.0 * t.pooled_std_dev * std::sqrt(1.0 / a.n + 1.0 / b.n)};
  };
  t.end_change = diff(points.back(), points.front());
  if (points.size() >= 3) {
    const auto peak =
        std::max_element(points.begin() + 1, points.end() - 1,
                         [](const TrendPoint& a, const TrendPoint& b) { return a.mean < b.mean; });
    t.peak_x = peak->x;
    t.peak_above_first = diff(*peak, points.front());
    t.peak_above_last = diff(*peak, points.back());
  }
  return t;
}

}  // namespace fracopt::optimize
