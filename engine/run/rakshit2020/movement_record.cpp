#include "engine/run/rakshit2020/movement_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/kernel/units.hpp"
#include "engine/run/csv.hpp"
#include "engine/run/text_format.hpp"
#include "models/control/summary_statistics.hpp"

namespace bcisim::run {

using nlohmann::ordered_json;

std::string MovementStatus::text() const {
  switch (end) {
    case MovementEnd::kOk: return "ok";
    case MovementEnd::kNoSelection: return "no_selection";
    case MovementEnd::kNoMotion: return "no_motion";
    case MovementEnd::kTimeLimit: return "time_limit";
    case MovementEnd::kFailed: return "failed: " + failure;
  }
  return "?";
}

void compute_movement_metrics(MovementRow& r, const MovementSamples& samples, const scenario::rakshit2020::TaskConfig& task) {
  const double move_deg = r.target_deg - r.start_deg;
  if (std::abs(move_deg) > 1e-9 && r.motion_s && !samples.t_s.empty() && samples.t_s.back() >= *r.motion_s) {
    control::MovementSpec spec{.start_angle_rad = r.start_deg * kernel::kDegToRad,
                               .target_angle_rad = r.target_deg * kernel::kDegToRad,
                               .start_time_s = *r.motion_s,
                               .time_limit_s = task.movement_time_limit,
                               .tolerance = task.tolerance_pct / 100.0};
    r.metrics = control::movement_metrics(samples.t_s, samples.angle_rad, spec);
    // A movement the time limit stopped, or that failed, is unsuccessful (task.movement_time_limit).
    if (r.status.end != MovementEnd::kOk) r.metrics->success = false;
  }
}

namespace {

// The median beside the mean: one link that runs away (a missed ERP) moves a mean of per-cent
// errors far more than it moves the typical movement.
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

ordered_json summary_json(const std::optional<control::Summary>& s, const std::vector<double>& values) {
  if (!s) return nullptr;
  ordered_json j;
  j["mean"] = s->mean;
  j["sd"] = s->sd;
  j["ci95"] = s->ci95_half_width ? ordered_json(*s->ci95_half_width) : ordered_json(nullptr);
  j["n"] = s->n;
  j["median"] = median(values);
  return j;
}

SummaryStat summary_stat(const std::optional<control::Summary>& s, const std::vector<double>& values) {
  SummaryStat out;
  out.n = values.size();
  if (s && !values.empty()) {
    out.mean = s->mean;
    out.median = median(values);
  }
  return out;
}

std::string opt(const std::optional<double>& v, const char* fmt = "%.6g") { return v ? format_double(fmt, *v) : std::string(); }

// An angle for trials.csv, deg: rounded to 1e-6 deg (the arm's angles are exact to about 1e-8 deg
// at the closed loop's CVODE tolerances), so a link at rest at 0 prints 0, not -2.94748e-10.
std::string angle_text(double deg) {
  const double rounded = std::round(deg * 1e6) / 1e6 + 0.0;  // + 0.0: no "-0"
  return format_double("%.10g", rounded);
}

}  // namespace

ControlAggregate aggregate(const std::vector<MovementRow>& rows) {
  std::vector<double> ess, overshoot;
  std::vector<std::optional<double>> settling;
  std::size_t successes = 0, failed = 0, counted = 0;
  control::DetectionAccounting det;
  int unseen = 0, seen = 0;
  for (const MovementRow& r : rows) {
    if (r.status.failed()) ++failed;
    det.true_detections += r.detections.true_detections;
    det.false_detections += r.detections.false_detections;
    det.missed_crossings += r.detections.missed_crossings;
    seen += r.seen_crossings;
    unseen += r.unseen_crossings;
    if (!r.metrics || r.status.failed()) continue;  // a failed movement's trace is cut short
    ++counted;
    ess.push_back(r.metrics->ess_pct);
    overshoot.push_back(r.metrics->overshoot_pct);
    settling.push_back(r.metrics->settling_s);
    if (r.metrics->success) ++successes;
  }
  ControlAggregate a;
  const auto s_ess = control::summarize(ess);
  const auto s_os = control::summarize(overshoot);
  const auto s_ts = control::summarize_present(settling);
  std::vector<double> settled;
  for (const auto& t : settling)
    if (t) settled.push_back(*t);
  a.json["ess_pct"] = summary_json(s_ess, ess);
  a.json["overshoot_pct"] = summary_json(s_os, overshoot);
  a.json["settling_s"] = summary_json(s_ts.summary, settled);
  a.json["never_settled"] = s_ts.excluded;
  // Success over every movement the person attempted (no selection / no motion count as failures);
  // null over no movement (a subject whose calibration failed), not a 0 % that looks measured.
  a.success = rows.empty() ? 0.0 : 100.0 * static_cast<double>(successes) / static_cast<double>(rows.size());
  a.json["success_pct"] = rows.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(a.success);
  a.json["movements"] = rows.size();
  a.json["movements_with_motion"] = counted;
  a.json["failed"] = failed;
  a.json["crossings_seen"] = seen;
  a.json["crossings_unseen"] = unseen;
  a.json["detections_true"] = det.true_detections;
  a.json["detections_false"] = det.false_detections;
  a.json["crossings_missed"] = det.missed_crossings;
  a.ess = summary_stat(s_ess, ess);
  a.overshoot = summary_stat(s_os, overshoot);
  a.settling = summary_stat(s_ts.summary, settled);
  a.movements = rows.size();
  a.with_motion = counted;
  a.failed = failed;
  return a;
}

std::string trials_csv(const std::vector<MovementRow>& rows) {
  std::string out =
      "movement,subject,trial,index,link,intended_link,status,decide_s,selected_s,motion_s,end_s,start_deg,target_deg,final_deg,"
      "move_deg,ess_pct,overshoot_pct,settling_s,success,crossings,crossings_seen,crossings_unseen,detections_true,"
      "detections_false,crossings_missed,reversals,duration_s\n";
  for (const MovementRow& r : rows) {
    const auto& m = r.metrics;
    char head[128];
    std::snprintf(head, sizeof head, "%lld,%llu,%llu,%d,%d,%d,", static_cast<long long>(r.id), static_cast<unsigned long long>(r.subject),
                  static_cast<unsigned long long>(r.trial), r.index, r.link, r.intended_link);
    out += head;
    out += csv_field(r.status.text()) + "," + format_double("%.6g", r.decide_s) + "," + opt(r.selected_s) + "," + opt(r.motion_s) + "," +
           format_double("%.6g", r.end_s) + "," + angle_text(r.start_deg) + "," + angle_text(r.target_deg) + "," + angle_text(r.final_deg) +
           "," + angle_text(r.target_deg - r.start_deg) + ",";
    if (m) {
      out += format_double("%.6g", m->ess_pct) + "," + format_double("%.6g", m->overshoot_pct) + "," + opt(m->settling_s) + "," +
             (m->success ? "1" : "0") + "," + std::to_string(m->crossing_count()) + ",";
    } else {
      out += ",,,0,0,";
    }
    out += std::to_string(r.seen_crossings) + "," + std::to_string(r.unseen_crossings) + "," +
           std::to_string(r.detections.true_detections) + "," + std::to_string(r.detections.false_detections) + "," +
           std::to_string(r.detections.missed_crossings) + "," + std::to_string(r.reversals) + "," +
           (m ? format_double("%.6g", m->duration_s) : std::string()) + "\n";
  }
  return out;
}

}  // namespace bcisim::run
