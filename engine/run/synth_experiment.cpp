#include "engine/run/synth_experiment.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "eeg_synth/edf_writer.hpp"
#include "eeg_synth/eeg_generator.hpp"
#include "eeg_synth/montage.hpp"
#include "eeg_synth/subject_profile.hpp"
#include "engine/kernel/simulator.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "models/subject/calibration_protocol.hpp"

namespace bcisim::run {
namespace {

using kernel::Phase;
using kernel::Time;
using nlohmann::ordered_json;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string subject_folder(std::uint64_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "s%02llu", static_cast<unsigned long long>(index));
  return buf;
}

// The text of a cue's EDF annotation and event-log fields.
std::string cue_annotation(const subject::Cue& c) {
  switch (c.kind) {
    case subject::CueKind::kGaze: return "ssvep f=" + fmt("%g", c.frequency_hz);
    case subject::CueKind::kMotorImagery: return std::string("mi side=") + std::string(subject::to_string(c.mi_side));
    default: return std::string(subject::to_string(c.kind));
  }
}

// Running statistics of one subject's recording, measured on the generated samples.
struct RecordingStats {
  std::int64_t samples = 0;
  Eigen::VectorXd sum, sum_squares;
  void add(const Eigen::Ref<const Eigen::MatrixXd>& block) {
    if (sum.size() == 0) {
      sum = Eigen::VectorXd::Zero(block.rows());
      sum_squares = Eigen::VectorXd::Zero(block.rows());
    }
    sum += block.rowwise().sum();
    sum_squares += block.array().square().matrix().rowwise().sum();
    samples += block.cols();
  }
};

struct SubjectResult {
  ordered_json metrics;
  std::string summary_line;
};

SubjectResult run_one_subject(const scenario::Scenario& sc, std::uint64_t index, kernel::EventLog& log, OutputDirectory* files) {
  const eeg::SubjectProfile profile = eeg::draw_subject(eeg::PopulationParams{}, sc.subjects.population_seed, index);
  const eeg::Montage montage = eeg::make_montage(sc.eeg.channels);
  eeg::EegGenerator generator(montage, sc.eeg.sampling_rate, profile, eeg::GeneratorKey{.seed = sc.seed, .subject = index},
                              to_generator_options(sc.eeg));
  kernel::RandomStream order(kernel::StreamKey{.seed = sc.seed, .subject = index, .path = "protocol/order"});
  const subject::CalibrationOptions options = to_calibration_options(sc.calibration);
  const std::vector<subject::Cue> cues = subject::rakshit2020_calibration(options, order);
  const Time t_end = subject::protocol_end(cues, options);

  std::unique_ptr<eeg::EdfWriter> edf;
  const std::string edf_name = subject_folder(index) + "/eeg.edf";
  if (files != nullptr && sc.eeg.edf) {
    eeg::EdfOptions o;
    o.physical_min_uv = -sc.eeg.edf_physical_range;
    o.physical_max_uv = sc.eeg.edf_physical_range;
    o.patient_code = subject_folder(index);
    edf = std::make_unique<eeg::EdfWriter>(files->staging_path(edf_name), sc.eeg.channels, static_cast<double>(sc.eeg.sampling_rate), o);
  }
  auto annotate = [&](Time onset, Time duration, const std::string& text) {
    if (edf) edf->add_annotation(onset, duration, text);
  };
  const auto subject_field = kernel::Field("subject", static_cast<std::int64_t>(index));

  kernel::Simulator sim;
  // The scripted person follows each cue at its onset (perception phase: before the EEG of the
  // instant is generated, so the brain's response starts on time).
  int erps_elicited = 0;
  std::vector<double> p300_latencies_ms;
  for (const subject::Cue& cue : cues) {
    sim.schedule(cue.onset, Phase::perception, [&, cue] {
      std::vector<kernel::Field> fields{subject_field, {"cue", std::string(subject::to_string(cue.kind))}, {"repetition", cue.repetition},
                                        {"duration_s", cue.duration.seconds()}};
      if (cue.kind == subject::CueKind::kGaze) fields.emplace_back("frequency_hz", cue.frequency_hz);
      if (cue.kind == subject::CueKind::kMotorImagery) fields.emplace_back("mi_side", std::string(subject::to_string(cue.mi_side)));
      if (cue.kind == subject::CueKind::kTargetCrossing) fields.emplace_back("crossing_t_s", cue.event.seconds());
      log.record(sim.now(), "protocol", "cue", std::move(fields));
      annotate(cue.onset, cue.duration, cue_annotation(cue));
      const Time end = cue.onset + cue.duration;
      switch (cue.kind) {
        case subject::CueKind::kGaze:
          generator.start_gaze(cue.frequency_hz, cue.onset);
          generator.stop_gaze(end);
          break;
        case subject::CueKind::kMotorImagery:
          generator.start_motor_imagery(cue.mi_side == subject::MiSide::kLeft ? eeg::MotorImagery::kLeftHand : eeg::MotorImagery::kRightHand,
                                        cue.onset);
          generator.stop_motor_imagery(end);
          break;
        case subject::CueKind::kTargetCrossing:
          // The crossing is an oddball the person perceives at its instant (Section V.B, last slide).
          sim.schedule(cue.event, Phase::perception, [&, cue] {
            log.record(sim.now(), "arm", "crossing", {subject_field, {"repetition", cue.repetition}});
            const eeg::ErpDraw d = generator.emit_erp(eeg::ErpKind::kP300, sim.now());
            log.record(sim.now(), "brain", "erp",
                       {subject_field, {"erp", "p300"}, {"elicited", d.elicited}, {"latency_s", d.latency_s}, {"amplitude_uv", d.amplitude_uv}});
            annotate(sim.now(), Time{}, d.elicited ? "p300 latency_ms=" + fmt("%.1f", d.latency_s * 1e3) + " amplitude_uv=" + fmt("%.2f", d.amplitude_uv)
                                                   : std::string("p300 missed"));
            if (d.elicited) {
              ++erps_elicited;
              p300_latencies_ms.push_back(d.latency_s * 1e3);
            }
          });
          break;
        default: break;
      }
    });
  }

  // EEG in blocks (eeg phase): every sample with time < now is generated, written and measured.
  const Time block = Time::from_seconds_rounded(sc.eeg.block_duration);
  Eigen::MatrixXd buffer(montage.size(), std::max<std::int64_t>(1, generator.samples_until(block) + 2));
  RecordingStats stats;
  int blinks = 0;
  auto generate_until = [&](Time t) {
    std::int64_t n = generator.samples_until(t);
    while (n > 0) {
      const std::int64_t m = std::min<std::int64_t>(n, buffer.cols());
      generator.generate(m, buffer);
      const auto part = buffer.leftCols(m);
      stats.add(part);
      if (edf) edf->append(part);
      n -= m;
    }
    for (const eeg::BlinkRecord& b : generator.take_spontaneous_blinks()) {
      ++blinks;
      log.record(b.at, "brain", "blink", {subject_field, {"spontaneous", true}, {"amplitude_uv", b.amplitude_uv}, {"duration_s", b.duration_s}});
      annotate(b.at, Time::from_seconds_rounded(b.duration_s), "blink spontaneous amplitude_uv=" + fmt("%.1f", b.amplitude_uv));
    }
  };
  sim.schedule_every(block, block, Phase::eeg, [&] { generate_until(sim.now()); });
  sim.run_until(t_end);
  generate_until(t_end);
  if (edf) edf->close();

  // ---- Metrics of this subject, from the generated signal and the log ----------------------
  SubjectResult r;
  ordered_json& m = r.metrics;
  m["subject"] = index;
  m["recording"] = edf ? ordered_json(edf_name) : ordered_json(nullptr);
  m["duration_s"] = t_end.seconds();
  m["samples"] = stats.samples;
  m["edf_clipped_samples"] = edf ? ordered_json(edf->samples_clipped()) : ordered_json(nullptr);
  ordered_json rms = ordered_json::object();
  for (std::size_t c = 0; c < montage.size(); ++c) {
    const double mean = stats.sum[static_cast<Eigen::Index>(c)] / static_cast<double>(stats.samples);
    const double var = stats.sum_squares[static_cast<Eigen::Index>(c)] / static_cast<double>(stats.samples) - mean * mean;
    rms[sc.eeg.channels[c]] = std::sqrt(std::max(0.0, var));
  }
  m["channel_rms_uv"] = rms;
  m["cues"] = cues.size();
  m["crossings"] = sc.calibration.repetitions;
  m["p300_elicited"] = erps_elicited;
  double mean_latency = 0, sd_latency = 0;
  for (double l : p300_latencies_ms) mean_latency += l;
  if (!p300_latencies_ms.empty()) mean_latency /= static_cast<double>(p300_latencies_ms.size());
  for (double l : p300_latencies_ms) sd_latency += (l - mean_latency) * (l - mean_latency);
  if (p300_latencies_ms.size() > 1) sd_latency = std::sqrt(sd_latency / static_cast<double>(p300_latencies_ms.size() - 1));
  m["p300_latency_ms"] = {{"mean", p300_latencies_ms.empty() ? ordered_json(nullptr) : ordered_json(mean_latency)},
                          {"sd", p300_latencies_ms.size() > 1 ? ordered_json(sd_latency) : ordered_json(nullptr)}};
  m["spontaneous_blinks"] = blinks;
  ordered_json prof = ordered_json::object();
  for (const eeg::ProfileRow& row : eeg::describe(profile)) prof[row.name] = row.value;
  m["profile"] = prof;
  r.summary_line = "  " + subject_folder(index) + "  " + fmt("%.0f", t_end.seconds()) + " s, " + std::to_string(cues.size()) + " cues, P300 " +
                   std::to_string(erps_elicited) + "/" + std::to_string(sc.calibration.repetitions) + " elicited (latency " +
                   fmt("%.1f", mean_latency) + " +- " + fmt("%.1f", sd_latency) + " ms), " + std::to_string(blinks) + " blinks, RMS " +
                   sc.eeg.channels.front() + " " + fmt("%.1f", rms[sc.eeg.channels.front()].get<double>()) + " uV\n";
  return r;
}

}  // namespace

ExperimentOutput run_synth(const scenario::Scenario& sc, OutputDirectory* files) {
  ExperimentOutput out;
  out.metrics["scenario"] = sc.name;
  out.metrics["experiment"] = "synth";
  out.metrics["seed"] = sc.seed;
  out.metrics["sampling_rate_hz"] = sc.eeg.sampling_rate;
  out.metrics["channels"] = sc.eeg.channels;
  out.metrics["population_seed"] = sc.subjects.population_seed;
  ordered_json subjects = ordered_json::array();
  out.trials_csv = "subject,recording,status\n";
  out.summary = sc.name + " (synth), seed " + std::to_string(sc.seed) + ": " + std::to_string(sc.subjects.count) + " subjects, " +
                std::to_string(sc.eeg.channels.size()) + " channels at " + std::to_string(sc.eeg.sampling_rate) + " Hz, " +
                std::to_string(sc.calibration.repetitions) + " repetitions of the Section V.B session\n";
  for (std::int64_t i = 0; i < sc.subjects.count; ++i) {
    const auto index = static_cast<std::uint64_t>(sc.subjects.first + i);
    SubjectResult r = run_one_subject(sc, index, out.events, files);
    out.trials_csv += std::to_string(index) + "," + (r.metrics["recording"].is_null() ? std::string() : r.metrics["recording"].get<std::string>()) + ",ok\n";
    out.summary += r.summary_line;
    subjects.push_back(std::move(r.metrics));
  }
  out.metrics["subjects"] = std::move(subjects);
  return out;
}

}  // namespace bcisim::run
