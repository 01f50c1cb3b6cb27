#include "fracopt/sim/objective_average.hpp"

#include <algorithm>
#include <cmath>

namespace fracopt::sim {

RunPlan plan_run(const design::Design& d, bool injects) {
  const auto& sch = d.injection.schedule;
  RunPlan p;
  const bool pulsed = sch.mode == design::ScheduleMode::kPulsed;
  p.last_pulse_end_s = sch.duration_s;
  if (injects && pulsed) {
    // The last pulse is the one that starts before duration_s; it may be cut by duration_s.
    const double period = sch.pulse_s + sch.gap_s;
    const double k = std::ceil(sch.duration_s / period - 1e-9) - 1.0;
    p.last_pulse_end_s = std::min(std::max(k, 0.0) * period + sch.pulse_s, sch.duration_s);
  }
  const bool settle_after = sch.stop == design::StopRule::kSettleAfter && injects;
  p.stop_rule = std::string(design::to_string(sch.stop));
  p.end_s = settle_after ? p.last_pulse_end_s + sch.settle_after_s : sch.duration_s;
  if (d.bank.average_window_s) {
    p.window_s = *d.bank.average_window_s;
    p.window_rule = "design";
  } else if (pulsed) {
    p.window_s = sch.pulse_s + sch.gap_s;
    p.window_rule = "final pulse period";
  } else {
    p.window_s = sch.settle_after_s;
    p.window_rule = "settle_after_s";
  }
  p.window_s = std::min(p.window_s, p.end_s);
  if (!(p.window_s > 0.0)) p.window_s = p.end_s;  // continuous with settle_after_s = 0
  const double per_interval = p.window_s / d.output.series_interval_s;
  p.samples = std::max<std::size_t>(10, static_cast<std::size_t>(std::llround(per_interval)));
  return p;
}

double sample_time(const RunPlan& plan, std::size_t k) {
  return plan.end_s - plan.window_s +
         plan.window_s * static_cast<double>(k) / static_cast<double>(plan.samples);
}

void add_sample(ObjectiveAverageState& s, double time_s, double c, double score) {
  if (s.taken == 0) s.first_s = time_s;
  s.last_s = time_s;
  ++s.taken;
  const double n = static_cast<double>(s.taken);
  const double dc = c - s.mean_c;
  s.mean_c += dc / n;
  s.m2_c += dc * (c - s.mean_c);
  const double ds = score - s.mean_score;
  s.mean_score += ds / n;
  s.m2_score += ds * (score - s.mean_score);
}

TimeAverage time_average(const RunPlan& plan, const ObjectiveAverageState& s) {
  TimeAverage a;
  a.samples = s.taken;
  a.window_start_s = plan.end_s - plan.window_s;
  a.window_end_s = plan.end_s;
  a.first_s = s.first_s;
  a.last_s = s.last_s;
  a.pore_volume_ratio_mean = s.mean_c;
  a.pore_score_mean = s.mean_score;
  if (s.taken >= 2) {
    const double n1 = static_cast<double>(s.taken - 1);
    a.pore_volume_ratio_std = std::sqrt(std::max(0.0, s.m2_c / n1));
    a.pore_score_std = std::sqrt(std::max(0.0, s.m2_score / n1));
  }
  return a;
}

}  // namespace fracopt::sim
