// The schedule against the stage's own plan (issue 17): proppant, fluid and pumping time, each
// difference said as what it is (saved or more), against the same stage pumped continuously and
// against the stage's reference design.
#include <cmath>
#include <string>

#include "sections.hpp"

namespace fracopt::report::sections {

namespace {

using nlohmann::json;

// "12.3 t saved (4.5 %)", "12.3 t more (4.5 %)" or "the same", as ours stands to theirs.
std::string difference(double ours, double theirs, double scale, const char* unit, int digits) {
  if (!std::isfinite(ours) || !std::isfinite(theirs)) return "–";
  const double d = (theirs - ours) / scale;
  if (std::abs(d) < 0.5 * std::pow(10.0, -digits)) return "the same";
  std::string text = fixed(std::abs(d), digits) + " " + unit + (d > 0 ? " saved" : " more");
  if (theirs != 0.0) text += " (" + fixed(100.0 * std::abs(theirs - ours) / theirs, 1) + " %)";
  return text;
}

std::string cell(double v, double scale, int digits, const char* absent) {
  return std::isfinite(v) ? fixed(v / scale, digits) : absent;
}

}  // namespace

std::vector<Block> stage_comparison(const json& stage) {
  const json& cmp = sub(stage, "comparison");
  const json& ours = sub(cmp, "as_scheduled");
  const json& cont = sub(cmp, "continuous");
  const json& ref = sub(cmp, "reference");
  if (!ours.is_object() || !cont.is_object() || !ref.is_object())
    return {};  // a file from before it

  Table t;
  t.caption = "Against the stage's plan";
  t.header = {"", "this schedule", "the same stage pumped continuously", "the stage's own plan"};
  t.numeric = {false, true, true, true};
  struct Row {
    const char* label;
    const char* key;
    double scale;
    int digits;
  };
  for (const Row& r :
       {Row{"pump rate (m³/min)", "rate_m3_min", 1.0, 2},
        Row{"proppant (t)", "proppant_kg", 1e3, 1}, Row{"clean fluid (m³)", "clean_m3", 1.0, 0},
        Row{"slurry (m³)", "slurry_m3", 1.0, 0}, Row{"pumping time (min)", "time_min", 1.0, 0}})
    t.rows.push_back({r.label, cell(num_at(ours, r.key), r.scale, r.digits, "–"),
                      cell(num_at(cont, r.key), r.scale, r.digits, "–"),
                      cell(num_at(ref, r.key), r.scale, r.digits, "not given")});

  const auto against = [&](const json& other) {
    return "proppant " +
           difference(num_at(ours, "proppant_kg"), num_at(other, "proppant_kg"), 1e3, "t", 1) +
           "; clean fluid " +
           difference(num_at(ours, "clean_m3"), num_at(other, "clean_m3"), 1.0, "m³", 0) +
           "; pumping time " +
           (std::isfinite(num_at(other, "time_min"))
                ? difference(num_at(ours, "time_min"), num_at(other, "time_min"), 1.0, "min", 0)
                : std::string("not compared (the stage names no pump rate for its plan: "
                              "/stage/reference_pump_rate_m3_min)"));
  };
  Bullets b;
  b.items.push_back(
      "Against the same stage pumped continuously (the gaps carrying sand at the "
      "same concentration and rate): " +
      against(cont) + ".");
  b.items.push_back("Against the stage's own plan (its planned fluid and proppant mass" +
                    std::string(std::isfinite(num_at(ref, "rate_m3_min"))
                                    ? " at " + fixed(num_at(ref, "rate_m3_min"), 1) + " m³/min"
                                    : "") +
                    "): " + against(ref) + ".");
  b.items.push_back(
      "The schedule is built on the stage's planned clean fluid, so fluid is the same in all "
      "three; what the pulses change is the proppant and, through the rate, the pumping time. "
      "The savings are the schedule's arithmetic at the optimum's concentration, not a "
      "prediction of conductivity.");
  return {t, b};
}

}  // namespace fracopt::report::sections
