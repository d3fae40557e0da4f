#include "engine/run/rakshit2020/closed_loop_trial.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "eeg_synth/amplifier.hpp"
#include "eeg_synth/eeg_generator.hpp"
#include "eeg_synth/montage.hpp"
#include "eeg_synth/subject_profile.hpp"
#include "engine/kernel/event_group.hpp"
#include "engine/kernel/simulator.hpp"
#include "engine/kernel/units.hpp"
#include "engine/run/rakshit2020/bci_sequencer.hpp"
#include "engine/run/rakshit2020/closed_loop_arm.hpp"
#include "engine/run/rakshit2020/movement_record.hpp"
#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "models/control/rakshit2020/detection_accounting.hpp"
#include "models/control/rakshit2020/mi_errp_controller.hpp"
#include "models/control/rakshit2020/mi_only_controller.hpp"
#include "models/control/movement_metrics.hpp"
#include "models/control/rakshit2020/p300_reversal_controller.hpp"
#include "models/subject/rakshit2020/crossing_perception.hpp"
#include "models/subject/rakshit2020/link_choice.hpp"
#include "models/subject/rakshit2020/link_task_person.hpp"

namespace bcisim::run {

using Strategy = scenario::rakshit2020::ControlStrategy;
using Family = scenario::rakshit2020::DecoderFamily;

// The decoders each strategy listens to (Table IX: "Only MI", "MI+ErrP", "Proposed scheme").
std::vector<Family> families_of(Strategy s) {
  switch (s) {
    case Strategy::kP300Reversal: return {Family::kSsvep, Family::kMi, Family::kP300};
    case Strategy::kMiOnly: return {Family::kMi};
    case Strategy::kMiErrp: return {Family::kMi, Family::kErrp};
  }
  return {};
}

namespace {

using kernel::Field;
using kernel::Phase;
using kernel::Time;

using kernel::kDegToRad;
using kernel::kRadToDeg;

// EEG recorded before the person starts: fills the first window and lets the causal 0.1 Hz
// high-pass of the P300 chain settle (its transient lasts a few seconds).
constexpr double kLeadInS = 5.0;

std::unique_ptr<control::LinkController> make_controller(const scenario::Scenario& sc, Strategy s) {
  const auto& c = sc.rakshit2020.controller;
  // The run enforces task.movement_time_limit from the motion start (t0); the controllers count
  // their own cap from begin_movement() (the selection), so theirs leaves room for the person's
  // selection reaction and MI time-out and never fires first.
  const double limit = sc.rakshit2020.task.movement_time_limit + sc.rakshit2020.person.selection_reaction + sc.rakshit2020.person.mi_timeout + 1.0;
  switch (s) {
    case Strategy::kP300Reversal: {
      control::P300ReversalParams p;
      p.v0_v = c.v0;
      p.lambda_per_s = c.lambda;
      p.epsilon_v = c.epsilon;
      p.decay = c.decay == scenario::rakshit2020::DecayMode::kPerCrossing ? control::DecayMode::kPerCrossing : control::DecayMode::kContinuous;
      p.per_crossing_dt_s = c.per_crossing_dt;
      p.reversal_pause_s = c.reversal_pause;
      p.max_duration_s = limit;
      return std::make_unique<control::P300ReversalController>(p);
    }
    case Strategy::kMiOnly: {
      control::MiOnlyParams p;
      p.v_mi_v = c.mi_only_voltage;
      p.max_duration_s = limit;
      return std::make_unique<control::MiOnlyController>(p);
    }
    case Strategy::kMiErrp: {
      control::MiErrpParams p;
      p.v_errp_v = c.errp_voltage;
      p.offset_rad = c.errp_offset * kDegToRad;
      p.max_duration_s = limit;
      return std::make_unique<control::MiErrpController>(p);
    }
  }
  return nullptr;
}

// Table III: RHMI turns a link clockwise (increasing angle, control/rotation.hpp), LHMI
// counter-clockwise (MI labels: models/subject/rakshit2020/link_task_person.hpp).
control::Rotation rotation_of_mi(int label) {
  return label == subject::kMiRight ? control::Rotation::kClockwise : control::Rotation::kCounterClockwise;
}

// The trial's arm: the scenario's, with the options a test's fault changes.
std::unique_ptr<arm::ArmPlant> make_trial_arm(const scenario::Scenario& sc, const TrialFaults& faults) {
  arm::ArmOptions options = to_arm_options(sc);
  if (faults.arm) faults.arm(options);
  return make_closed_loop_arm(options);
}

// One trial of one subject: the whole loop on one kernel::Simulator. The parts with their own
// state and tests are the person (models/subject/rakshit2020/link_task_person.hpp), the BCI's stage machine
// (bci_sequencer.hpp), the controller (models/control) and the movement record
// (movement_record.hpp); this class wires them to the EEG generator, the decoders and the arm,
// schedules their events and writes the event log.
class Trial {
 public:
  Trial(const scenario::Scenario& sc, std::uint64_t subject, std::uint64_t trial, const eeg::SubjectProfile& profile,
        const CalibratedDecoders* real, kernel::EventLog& log, std::string* trace, std::int64_t movement_base, const TrialFaults& faults)
      : sc_(sc),
        faults_(faults),
        movement_base_(movement_base),
        strategy_(sc.rakshit2020.controller.strategy),
        subject_(subject),
        trial_(trial),
        log_(log),
        trace_(trace),
        montage_(eeg::make_montage(sc.eeg.channels)),
        generator_(montage_, sc.eeg.sampling_rate, profile, eeg::GeneratorKey{.seed = sc.seed, .subject = subject, .trial = trial},
                   to_generator_options(sc.eeg)),
        person_(generator_),
        bci_(BciSequencer::Options{.ssvep_consecutive = static_cast<int>(sc.rakshit2020.online.ssvep_consecutive),
                                   .mi_consecutive = static_cast<int>(sc.rakshit2020.online.mi_consecutive),
                                   .erp_refractory = Time::from_seconds_rounded(sc.rakshit2020.online.erp_refractory),
                                   .moving_decoder = moving_decoder(sc.rakshit2020.controller.strategy)}),
        bank_(sc, families_of(strategy_), real),
        oracle_rng_(kernel::StreamKey{.seed = sc.seed, .subject = subject, .trial = trial, .path = "online/oracle"}),
        controller_(make_controller(sc, strategy_)),
        perception_(subject::PerceptionOptions{.threshold_rad = sc.rakshit2020.person.perceptual_threshold * kDegToRad,
                                               .delay_s = sc.rakshit2020.person.perceptual_delay}),
        arm_(make_trial_arm(sc, faults)) {
    h_ = Time::from_seconds_rounded(sc.plant.communication_step);
    control_period_ = Time::from_seconds_rounded(sc.rakshit2020.controller.control_period);
    hop_ = Time::from_seconds_rounded(sc.rakshit2020.online.hop);
    trace_every_ = Time::from_seconds_rounded(sc.trace.every);
    log_.begin_segment();  // this trial's clock starts at 0: keep its records together
    draw_targets();
    voltages_.assign(arm_->driven_joint_count(), 0.0);
    profiles_.assign(arm_->driven_joint_count(), plant::VoltageProfile{});
    for (std::size_t j = 0; j < arm_->driven_joint_count(); ++j) arm_->set_braked(j, true);
  }

  std::vector<MovementRow> run() {
    sim_.schedule_every(h_, h_, Phase::physics, [this] { physics(); });
    sim_.schedule_every(control_period_, Time{}, Phase::perception, [this] { perceive(); });
    sim_.schedule_every(hop_, hop_, Phase::eeg, [this] { record_eeg(); });
    sim_.schedule_every(hop_, hop_, Phase::decode, [this] { decode(); });
    sim_.schedule_every(control_period_, Time{}, Phase::control, [this] { control(); });
    sim_.schedule_every(control_period_, Time{}, Phase::record, [this] { sample(); });
    sim_.schedule(Time::from_seconds_rounded(kLeadInS), Phase::perception, [this] { person_decides(); });
    // A generous bound: every link may use all of its time-outs.
    const double per_link = sc_.rakshit2020.person.gaze_timeout + sc_.rakshit2020.person.mi_timeout + sc_.rakshit2020.task.movement_time_limit +
                            sc_.rakshit2020.task.settle_hold + sc_.rakshit2020.person.gaze_shift + sc_.rakshit2020.person.selection_reaction + 5.0;
    const double bound = kLeadInS + per_link * static_cast<double>(links_.size()) * 2.0;
    sim_.run_until(Time::from_seconds_rounded(bound));
    close_row({MovementEnd::kTimeLimit, {}});
    return std::move(rows_);
  }

 private:
  using Stage = BciSequencer::Stage;
  using Activity = subject::LinkTaskPerson::Activity;

  struct LinkTarget {
    int joint = 0;          // 0-based driven joint
    double start_rad = 0.0;
    double target_rad = 0.0;
    int movements = 0;
  };

  // While the link moves the BCI listens to the P300 (proposed), the ErrP (MI+ErrP) or MI (MI only).
  static Family moving_decoder(Strategy s) {
    return s == Strategy::kP300Reversal ? Family::kP300 : s == Strategy::kMiErrp ? Family::kErrp : Family::kMi;
  }

  // ---- set-up -------------------------------------------------------------------------------
  void draw_targets() {
    kernel::RandomStream rng(kernel::StreamKey{.seed = sc_.seed, .subject = subject_, .trial = trial_, .path = "task/targets"});
    for (const std::string& name : sc_.rakshit2020.task.links) {
      LinkTarget t;
      t.joint = std::stoi(name) - 1;
      t.start_rad = angle(t.joint);
      // Two statements: the operands of * are evaluated in an unspecified order.
      const double magnitude_deg = rng.uniform(sc_.rakshit2020.task.move_min, sc_.rakshit2020.task.move_max);
      const double sign = rng.bernoulli(0.5) ? 1.0 : -1.0;
      const double move_deg = magnitude_deg * sign;
      t.target_rad = t.start_rad + move_deg * kDegToRad;
      links_.push_back(t);
      log_.record(Time{}, "task", "target",
                  {subject_field(), trial_field(), {"link", static_cast<std::int64_t>(t.joint + 1)},
                   {"start_deg", t.start_rad * kRadToDeg}, {"target_deg", t.target_rad * kRadToDeg}});
    }
  }

  double angle(int joint) const { return arm_->link_angle_rad(static_cast<std::size_t>(joint)); }
  Field subject_field() const { return {"subject", static_cast<std::int64_t>(subject_)}; }
  Field trial_field() const { return {"trial", static_cast<std::int64_t>(trial_)}; }
  // Movements are numbered across the whole run (trace.csv, events.jsonl, trials.csv agree).
  std::int64_t movement_id() const { return movement_base_ + static_cast<std::int64_t>(rows_.size()) - 1; }
  Field movement_field() const { return {"movement", movement_id()}; }
  double now_s() const { return sim_.now().seconds(); }

  LinkTarget* target_of_joint(int joint) {
    for (LinkTarget& t : links_)
      if (t.joint == joint) return &t;
    return nullptr;
  }

  // Events of the current BCI stage (a decision being delivered, the person's reaction to a
  // selection): cancelled when the stage ends, so that nothing of an earlier stage arrives late.
  void schedule_for_stage(Time at, Phase phase, kernel::Simulator::Action action) {
    stage_events_.schedule(at, phase, std::move(action));
  }
  void cancel_stage_events() {
    stage_events_.cancel_all();
  }

  // ---- the person ---------------------------------------------------------------------------
  void person_decides() {
    if (bci_.stage() == Stage::kDone) return;
    std::vector<subject::LinkStatus> status;
    for (const LinkTarget& t : links_) status.push_back({t.target_rad - angle(t.joint), t.movements});
    const auto strategy = sc_.rakshit2020.person.link_selection == scenario::rakshit2020::LinkSelection::kFixedOrder ? subject::LinkSelection::kFixedOrder
                                                                                            : subject::LinkSelection::kLargestError;
    auto choice = subject::choose_link(status, strategy, sc_.rakshit2020.person.done_threshold * kDegToRad, 1);
    // Wrong selections and failed attempts cost movements; after twice as many movements as
    // links the person ends the trial (a real session would not go on for ever either).
    if (rows_.size() >= 2 * links_.size()) choice.reset();
    if (!choice) {
      bci_.done();
      log_.record(sim_.now(), "person", "done", {subject_field(), trial_field()});
      sim_.stop();
      return;
    }
    intended_ = *choice;
    LinkTarget& t = links_[static_cast<std::size_t>(intended_)];
    ++t.movements;
    begin_row(t.joint);
    log_.record(sim_.now(), "person", "decide", {subject_field(), trial_field(), movement_field(), {"link", static_cast<std::int64_t>(t.joint + 1)}});
    if (strategy_ == Strategy::kP300Reversal) {
      // Section II.A: gaze at the chosen link's LED; the SSVEP decoder selects it.
      const Time at = sim_.now() + Time::from_seconds_rounded(sc_.rakshit2020.person.gaze_shift);
      const double f = sc_.rakshit2020.calibration.ssvep_frequencies.at(static_cast<std::size_t>(t.joint));
      sim_.schedule(at, Phase::perception, [this, f] {
        person_.gaze_at(f, links_[static_cast<std::size_t>(intended_)].joint, sim_.now());
        log_.record(sim_.now(), "person", "gaze_start", {subject_field(), trial_field(), movement_field(), {"frequency_hz", f}});
        bci_.start_selecting(sim_.now() + Time::from_seconds_rounded(sc_.rakshit2020.person.gaze_timeout));
      });
    } else {
      // The baselines' fixed order: the link is active at once (their ref. [14]); the person
      // starts imagining after the cue reaction time.
      select(t.joint);
    }
  }

  // The joint of the link person_decides() would choose now (the first link once all are done).
  int next_link_joint() const {
    std::vector<subject::LinkStatus> status;
    for (const LinkTarget& t : links_) status.push_back({t.target_rad - angle(t.joint), t.movements});
    const auto strategy = sc_.rakshit2020.person.link_selection == scenario::rakshit2020::LinkSelection::kFixedOrder ? subject::LinkSelection::kFixedOrder
                                                                                            : subject::LinkSelection::kLargestError;
    const auto choice = subject::choose_link(status, strategy, sc_.rakshit2020.person.done_threshold * kDegToRad, 1);
    return links_[choice ? static_cast<std::size_t>(*choice) : 0].joint;
  }

  void start_imagining() {
    if (bci_.stage() != Stage::kDirection) return;  // the BCI gave up (or moved on) meanwhile
    const LinkTarget* t = target_of_joint(moving_joint_);
    if (t == nullptr) return;  // a link without a target: the person does not move it
    const double error = t->target_rad - angle(moving_joint_);
    if (std::abs(error) < sc_.rakshit2020.person.done_threshold * kDegToRad) return;  // already there
    const int side = error > 0 ? subject::kMiRight : subject::kMiLeft;
    person_.imagine(side, sim_.now());
    log_.record(sim_.now(), "person", "mi_start",
                {subject_field(), trial_field(), movement_field(), {"side", std::string(side == subject::kMiRight ? "right" : "left")}});
  }

  void stop_imagining() {
    if (!person_.stop_imagining(sim_.now())) return;
    log_.record(sim_.now(), "person", "mi_stop", {subject_field(), trial_field(), movement_field()});
  }

  // Every control tick (perception phase): the person watches the moving link.
  void perceive() {
    if (!active_ || !motion_started_) return;
    const auto seen = perception_.observe(now_s(), angle(moving_joint_));
    if (!seen) return;
    log_.record(Time::from_seconds_rounded(seen->crossing_t_s), "arm", "crossing",
                {subject_field(), trial_field(), movement_field(), {"link", static_cast<std::int64_t>(moving_joint_ + 1)},
                 {"direction", static_cast<std::int64_t>(seen->direction)}});
    seen_onsets_.push_back(seen->onset_t_s);
    const Time onset = std::max(sim_.now(), Time::from_seconds_rounded(seen->onset_t_s));
    const std::int64_t movement = movement_id();
    sim_.schedule(onset, Phase::perception, [this, movement] { elicit_erps(movement); });
    // MI only: the person stops imagining once he sees the target reached.
    if (strategy_ == Strategy::kMiOnly) stop_imagining();
  }

  // The brain answers the crossing even if the movement has ended meanwhile; only an ERP of
  // the current movement can be the oracle twins' truth.
  void elicit_erps(std::int64_t movement) {
    for (const std::string& name : sc_.rakshit2020.person.crossing_erps) {
      const eeg::ErpKind kind = name == "errp" ? eeg::ErpKind::kErrP : eeg::ErpKind::kP300;
      const eeg::ErpDraw d = person_.react(kind, sim_.now(), row_open_ && movement == movement_id());
      log_.record(sim_.now(), "brain", "erp",
                  {subject_field(), trial_field(), movement_field(), {"erp", name}, {"elicited", d.elicited},
                   {"latency_s", d.latency_s}, {"amplitude_uv", d.amplitude_uv}});
    }
  }

  // ---- the BCI ------------------------------------------------------------------------------
  void record_eeg() {
    std::int64_t n = generator_.samples_until(sim_.now());
    while (n > 0) {
      const std::int64_t m = std::min<std::int64_t>(n, eeg::EegGenerator::kBlockSamples);
      if (block_.cols() != m) block_.resize(generator_.channels(), m);
      generator_.generate(m, block_);
      if (faults_.eeg) faults_.eeg(block_, eeg_samples_);
      eeg_samples_ += m;
      bank_.push(block_);
      n -= m;
    }
    for (const eeg::BlinkRecord& b : generator_.take_spontaneous_blinks()) {
      log_.record(b.at, "brain", "blink", {subject_field(), trial_field(), {"spontaneous", true}});
    }
  }

  // The person's true state for the oracle twins (the real decoders never see it).
  int true_label(Family family) {
    const Time now = sim_.now();
    if (family == Family::kSsvep) return person_.ssvep_truth(now);
    if (family == Family::kMi) return person_.mi_truth(now);
    // P300 / ErrP: present in the first window that contains an elicited ERP's peak.
    return person_.take_erp_truth(family == Family::kErrp ? eeg::ErpKind::kErrP : eeg::ErpKind::kP300, now);
  }

  void decode() {
    const std::optional<Family> listened = bci_.listened();
    // Deadlines of the person's patience.
    if (bci_.patience_over(sim_.now())) {
      give_up(bci_.stage() == Stage::kSelecting ? MovementEnd::kNoSelection : MovementEnd::kNoMotion);
      return;
    }
    if (!listened) return;
    const Family family = *listened;
    const int truth = bank_.real(family) ? 0 : true_label(family);
    const auto d = bank_.decide(family, truth, oracle_rng_);
    if (!d) return;
    // A NaN or an infinity in the window (never in a sound run: the simulated EEG is finite) has
    // also entered the family's streaming filters, so nothing it decides from now on could be
    // trusted: the trial ends here as failed, and the run goes on with the next one.
    if (d->decision.rejected) {
      fail_trial("bci", "non-finite EEG reached the " + std::string(scenario::rakshit2020::to_string(family)) + " decoder");
      return;
    }
    const Time at = sim_.now() + Time::from_seconds_rounded(d->delay_s);
    const int label = d->decision.label;
    schedule_for_stage(at, Phase::decode, [this, family, label] { deliver(family, label); });
  }

  void deliver(Family family, int label) {
    const double t = now_s();
    using Kind = BciSequencer::Action::Kind;
    const BciSequencer::Action a = bci_.deliver(family, label, sim_.now());
    switch (a.kind) {
      case Kind::kSelect:
        log_.record(sim_.now(), "bci", "selection",
                    {subject_field(), trial_field(), movement_field(), {"link", static_cast<std::int64_t>(a.label)},
                     {"intended", static_cast<std::int64_t>(links_[static_cast<std::size_t>(intended_)].joint + 1)}});
        // The person sees the highlight (Section V.B) and stops gazing.
        person_.stop_gazing(sim_.now());
        select(a.label - 1);
        break;
      case Kind::kStartMotion: start_motion(t, a.label); break;
      case Kind::kMiRest:
        controller_->on_command(t, control::MiRest{});
        drain_controller_events();
        break;
      case Kind::kMiDirection:
        controller_->on_command(t, control::MiDirection{rotation_of_mi(a.label)});
        drain_controller_events();
        break;
      case Kind::kErpDetected:
        detections_.push_back(t);
        if (family == Family::kP300) {
          controller_->on_command(t, control::P300Detected{});
        } else {
          controller_->on_command(t, control::ErrpDetected{});
        }
        drain_controller_events();
        break;
      case Kind::kNone: break;
    }
  }

  void select(int joint) {
    // SSVEP may select another link than the intended one: the person then drives the
    // highlighted link (the paper offers no undo), and it is that link's movement.
    if (LinkTarget* intended = &links_[static_cast<std::size_t>(intended_)]; intended->joint != joint) {
      --intended->movements;
      if (LinkTarget* other = target_of_joint(joint)) ++other->movements;
      log_.record(sim_.now(), "bci", "wrong_selection", {subject_field(), trial_field(), movement_field()});
    }
    moving_joint_ = joint;
    row().link = joint + 1;
    row().selected_s = now_s();
    const LinkTarget* t = target_of_joint(joint);
    row().start_deg = angle(joint) * kRadToDeg;
    row().target_deg = (t != nullptr ? t->target_rad : angle(joint)) * kRadToDeg;
    cancel_stage_events();
    bci_.start_direction(sim_.now() + Time::from_seconds_rounded(sc_.rakshit2020.person.selection_reaction + sc_.rakshit2020.person.mi_timeout));
    controller_->begin_movement(now_s(), angle(joint));
    drain_controller_events();
    schedule_for_stage(sim_.now() + Time::from_seconds_rounded(sc_.rakshit2020.person.selection_reaction), Phase::perception,
                       [this] { start_imagining(); });
  }

  void start_motion(double t, int label) {
    bci_.start_moving();
    cancel_stage_events();
    active_ = true;
    motion_started_ = true;
    row().motion_s = t;
    arm_->set_braked(static_cast<std::size_t>(moving_joint_), false);
    const LinkTarget* target = target_of_joint(moving_joint_);
    perception_.reset(t, angle(moving_joint_),
                      target != nullptr ? target->target_rad : angle(moving_joint_));
    controller_->on_command(t, control::MiDirection{rotation_of_mi(label)});
    drain_controller_events();
    // The person sees the link move and stops imagining (MI once per link, Section VIII); in the
    // MI-only baseline he goes on until he sees the target reached (perceive()).
    if (strategy_ != Strategy::kMiOnly) {
      sim_.schedule(sim_.now() + Time::from_seconds_rounded(sc_.rakshit2020.person.motion_reaction), Phase::perception,
                    [this] { stop_imagining(); });
    }
  }

  void give_up(MovementEnd why) {
    person_.give_up(sim_.now());
    row().status = MovementStatus{why, {}};
    log_.record(sim_.now(), "person", "give_up", {subject_field(), trial_field(), movement_field(), {"reason", row().status.text()}});
    row().end_s = now_s();
    row().final_deg = angle(moving_joint_) * kRadToDeg;
    finish_row();
    next_decision();
  }

  // ---- physics, control, recording ----------------------------------------------------------
  // The step [now - h, now]. With controller.voltage_output: continuous the moving link's voltage
  // is the controller's function of time (LinkController::continuous_voltage), handed to the
  // arm as that function; otherwise, and whenever the controller has none, every joint gets the
  // last control tick's voltage held (a staircase).
  void physics() {
    if (failed_) return;
    for (std::size_t j = 0; j < voltages_.size(); ++j) profiles_[j] = plant::VoltageProfile::constant(voltages_[j]);
    if (continuous_output_ && active_ && bci_.stage() == Stage::kMoving) {
      if (const auto f = controller_->continuous_voltage(now_s())) {
        const auto j = static_cast<std::size_t>(moving_joint_);
        profiles_[j] = *f;
        voltages_[j] = f->at(now_s());   // the trace's voltage column
      }
    }
    if (faults_.voltages) faults_.voltages(profiles_, now_s());
    const plant::StepResult r = arm_->advance_to(now_s(), std::span<const plant::VoltageProfile>(profiles_));
    if (!r.ok) fail_trial("arm", r.reason);
  }

  // A fault the trial cannot go on from (the arm or its motors failed, the decoders met a
  // non-finite window): the open movement ends as "failed: <reason>" and the trial stops; the
  // run goes on with the next trial, which builds its own arm and decoder streams.
  void fail_trial(const char* source, const std::string& reason) {
    failed_ = true;
    log_.record(sim_.now(), source, "failure", {subject_field(), trial_field(), {"reason", reason}});
    // Between movements (e.g. in the lead-in, before the first one) no row is open: the failure is
    // then an attempt without motion at the link the person would have chosen next, so that
    // trials.csv shows every failed trial.
    if (!row_open_) begin_row(next_link_joint());
    close_row(MovementStatus::failed_with(reason));
    bci_.done();
    sim_.stop();
  }

  void control() {
    if (!active_ || bci_.stage() != Stage::kMoving) return;
    const std::array<double, 1> measured_rad{angle(moving_joint_)};
    std::array<double, 1> voltage_v{};
    controller_->control(now_s(), measured_rad, voltage_v);
    const double v = voltage_v[0];
    voltages_[static_cast<std::size_t>(moving_joint_)] = v;
    drain_controller_events();
    const bool over_time = row().motion_s && now_s() - *row().motion_s >= sc_.rakshit2020.task.movement_time_limit;
    if (controller_->finished() || over_time) {
      voltages_[static_cast<std::size_t>(moving_joint_)] = 0.0;
      bci_.start_holding();
      motion_end_s_ = now_s();
      if (over_time && !controller_->finished()) row().status = MovementStatus{MovementEnd::kTimeLimit, {}};
      // Read the final error once the link has come to rest (settle_hold).
      sim_.schedule(sim_.now() + Time::from_seconds_rounded(sc_.rakshit2020.task.settle_hold), Phase::control,
                    [this] { end_movement(row().status); });
    }
  }

  void sample() {
    if (!active_) return;
    const double a = angle(moving_joint_);
    samples_.t_s.push_back(now_s());
    samples_.angle_rad.push_back(a);
    if (trace_ != nullptr && (sim_.now().ns() % trace_every_.ns()) == 0) {
      char line[160];
      std::snprintf(line, sizeof line, "%.6f,%lld,%llu,%llu,%d,%.9g,%.9g,%.9g\n", now_s(), static_cast<long long>(movement_id()),
                    static_cast<unsigned long long>(subject_), static_cast<unsigned long long>(trial_), moving_joint_ + 1,
                    a * kRadToDeg, row().target_deg, voltages_[static_cast<std::size_t>(moving_joint_)]);
      trace_->append(line);
    }
  }

  void drain_controller_events() {
    for (const control::ControlEvent& e : controller_->take_events()) {
      std::vector<Field> fields{subject_field(), trial_field(), movement_field(), {"link", static_cast<std::int64_t>(moving_joint_ + 1)}};
      for (const control::ControlField& f : e.fields) fields.emplace_back(f.key, f.value);
      log_.record(Time::from_seconds_rounded(e.t_s), "controller", e.kind, std::move(fields));
      if (e.kind == "reversal") ++row().reversals;
    }
  }

  // ---- movements ----------------------------------------------------------------------------
  MovementRow& row() { return rows_.back(); }

  void begin_row(int joint) {
    MovementRow r;
    r.subject = subject_;
    r.trial = trial_;
    r.index = static_cast<int>(rows_.size());
    r.id = movement_base_ + r.index;
    r.intended_link = joint + 1;
    r.link = joint + 1;
    r.decide_s = now_s();
    r.start_deg = angle(joint) * kRadToDeg;
    const LinkTarget* t = target_of_joint(joint);
    r.target_deg = (t != nullptr ? t->target_rad : 0.0) * kRadToDeg;
    rows_.push_back(r);
    row_open_ = true;
    moving_joint_ = joint;
    samples_.clear();
    seen_onsets_.clear();
    detections_.clear();
    person_.forget_erps();
  }

  // Ends the open movement whatever its stage: with its metrics when the link moved, else as an
  // attempt without motion (an arm failure during selection, the trial's bound).
  void close_row(const MovementStatus& status) {
    if (!row_open_) return;
    if (active_) {
      end_movement(status);
      return;
    }
    row().status = status;
    row().end_s = now_s();
    row().final_deg = angle(moving_joint_) * kRadToDeg;
    finish_row();
  }

  void end_movement(MovementStatus status) {
    if (!active_) return;
    if (bci_.stage() == Stage::kMoving) motion_end_s_ = now_s();
    MovementRow& r = row();
    r.status = status;
    r.end_s = now_s();
    r.final_deg = angle(moving_joint_) * kRadToDeg;
    voltages_[static_cast<std::size_t>(moving_joint_)] = 0.0;
    arm_->set_braked(static_cast<std::size_t>(moving_joint_), true);
    compute_movement_metrics(r, samples_, sc_.rakshit2020.task);
    r.seen_crossings = static_cast<int>(seen_onsets_.size());
    r.unseen_crossings = perception_.unseen_crossings() + (perception_.crossing_pending() ? 1 : 0);
    if (strategy_ != Strategy::kMiOnly) {  // MI only listens to no ERP decoder: nothing to account
      // A detection answers a seen crossing when it comes within erp_window plus one decoder
      // window and one hop of the ERP's onset; crossings seen too late for that before the
      // motion stopped (the BCI stops listening then) are not counted as missed.
      const double window = sc_.rakshit2020.online.erp_window + sc_.rakshit2020.online.window + sc_.rakshit2020.online.hop;
      r.detections = control::account_detections(seen_onsets_, detections_, window);
      log_detections(r.detections);
      for (std::size_t c = 0; c < seen_onsets_.size(); ++c) {
        if (!r.detections.crossing_answered[c] && seen_onsets_[c] + window > motion_end_s_) --r.detections.missed_crossings;
      }
    }
    finish_row();
    active_ = false;
    motion_started_ = false;
    next_decision();
  }

  // One record per ERP detection, with whether it answered a crossing the person saw
  // (control::account_detections; both lists are in time order).
  void log_detections(const control::DetectionAccounting& accounting) {
    const char* kind = strategy_ == Strategy::kMiErrp ? "errp_detection" : "p300_detection";
    for (std::size_t k = 0; k < detections_.size(); ++k) {
      log_.record(Time::from_seconds_rounded(detections_[k]), "bci", kind,
                  {subject_field(), trial_field(), movement_field(), {"link", static_cast<std::int64_t>(moving_joint_ + 1)},
                   {"true", static_cast<bool>(accounting.detection_true[k])}});
    }
  }

  void finish_row() {
    row_open_ = false;
    cancel_stage_events();
    bci_.idle();
    if (person_.activity() == Activity::kImagining) stop_imagining();
    person_.rest();
  }

  void next_decision() {
    if (failed_) return;
    sim_.schedule(sim_.now() + h_, Phase::perception, [this] { person_decides(); });
  }

  const scenario::Scenario& sc_;
  const TrialFaults& faults_;
  std::int64_t movement_base_;
  Strategy strategy_;
  std::uint64_t subject_, trial_;
  kernel::EventLog& log_;
  std::string* trace_;
  eeg::Montage montage_;
  eeg::EegGenerator generator_;
  subject::LinkTaskPerson person_;
  BciSequencer bci_;
  OnlineDecoderBank bank_;
  kernel::RandomStream oracle_rng_;
  std::unique_ptr<control::LinkController> controller_;
  subject::CrossingPerception perception_;
  std::unique_ptr<arm::ArmPlant> arm_;
  kernel::Simulator sim_;
  Time h_, control_period_, hop_, trace_every_;
  Eigen::MatrixXd block_;
  std::int64_t eeg_samples_ = 0;  // recorded so far (TrialFaults::eeg's first_sample)

  std::vector<LinkTarget> links_;
  std::vector<double> voltages_;
  std::vector<plant::VoltageProfile> profiles_;   // physics(): each driven joint's voltage over the step
  bool continuous_output_ = sc_.rakshit2020.controller.voltage_output == scenario::rakshit2020::VoltageOutput::kContinuous;
  std::vector<MovementRow> rows_;
  kernel::EventGroup stage_events_{sim_};
  int intended_ = 0;
  int moving_joint_ = 0;
  double motion_end_s_ = 0.0;  // when the controller stopped the link (or the time limit)
  bool active_ = false, motion_started_ = false, failed_ = false, row_open_ = false;
  MovementSamples samples_;
  std::vector<double> seen_onsets_, detections_;
};

}  // namespace

std::vector<MovementRow> run_closed_loop_trial(const scenario::Scenario& sc, std::uint64_t subject, std::uint64_t trial,
                                               const eeg::SubjectProfile& profile, const CalibratedDecoders* real, kernel::EventLog& log,
                                               std::string* trace, std::int64_t movement_base, const TrialFaults& faults) {
  Trial t(sc, subject, trial, profile, real, log, trace, movement_base, faults);
  return t.run();
}

}  // namespace bcisim::run
