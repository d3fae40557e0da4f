#include "engine/run/ha2021/meal_trial.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "eeg_synth/eeg_generator.hpp"
#include "eeg_synth/montage.hpp"
#include "engine/kernel/event_group.hpp"
#include "engine/kernel/simulator.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "models/arm/arm_factory.hpp"
#include "models/arm/caremeal.hpp"
#include "models/arm/robot_description.hpp"
#include "models/control/ha2021/meal_cycle_controller.hpp"
#include "models/subject/ha2021/meal_person.hpp"

namespace bcisim::run::ha2021 {
namespace {

using control::ha2021::MealCycleController;
using control::ha2021::MealStage;
using kernel::Field;
using kernel::Phase;
using kernel::Time;
namespace cm = arm::caremeal;

subject::ha2021::MealPersonOptions person_options(const scenario::Scenario& sc) {
  const auto& m = sc.ha2021.meal;
  subject::ha2021::MealPersonOptions o;
  o.food_choice = m.food_choice == "in_turn" ? subject::ha2021::FoodChoice::kInTurn : subject::ha2021::FoodChoice::kRandom;
  o.foods = static_cast<int>(sc.ha2021.protocol.led_frequencies.size());
  o.reaction_s = m.reaction;
  o.blink_spacing_min_s = sc.ha2021.protocol.blink_spacing_min;
  o.blink_spacing_max_s = sc.ha2021.protocol.blink_spacing_max;
  o.retry_s = m.blink_retry;
  o.gaze_delay_s = m.gaze_delay;
  o.chew_delay_s = m.chew_delay;
  o.chew_min_s = m.chew_min;
  o.chew_max_s = m.chew_max;
  o.spontaneous_chews_per_min = m.spontaneous_chews;
  o.spontaneous_chew_s = m.spontaneous_chew_duration;
  return o;
}

// The Caremeal on ODE with the plant section's step and solver (the arm section is paper 1's Jaco).
arm::ArmOptions meal_arm_options(const scenario::Scenario& sc) {
  arm::ArmOptions o = cm::arm_options();
  o.communication_step_s = sc.plant.communication_step;
  o.solver = to_solver_options(sc.plant.solver);
  return o;
}

class MealTrial {
 public:
  MealTrial(const scenario::Scenario& sc, std::uint64_t subject, const eeg::SubjectProfile& profile, const CalibratedMealDetectors* real,
            kernel::EventLog& log, std::string* trace, const MealFaults& faults)
      : sc_(sc),
        subject_(subject),
        log_(log),
        trace_(trace),
        generator_(eeg::make_montage(sc.eeg.channels), sc.eeg.sampling_rate, profile,
                   eeg::GeneratorKey{.seed = sc.seed, .subject = subject, .trial = 1}, to_generator_options(sc.eeg)),
        person_(generator_, person_options(sc), kernel::RandomStream(kernel::StreamKey{.seed = sc.seed, .subject = subject, .path = "meal/person"})),
        bank_(sc, real),
        oracle_rng_(kernel::StreamKey{.seed = sc.seed, .subject = subject, .path = "online/oracle"}),
        faults_(faults) {
    const arm::ArmOptions arm_options = meal_arm_options(sc);
    auto made = arm::make_arm_plant(arm_options);
    if (!made) throw std::runtime_error("caremeal arm: " + made.error);
    arm_ = std::move(*made.value);
    std::string error;
    auto params = control::ha2021::caremeal_cycle_params(arm_options, sc.ha2021.meal.speed_fraction,
                                                         control::ServoDesign{15.0, 1.0, cm::kRatedVoltageV}, &error);
    if (!params) throw std::runtime_error("meal controller: " + error);
    params->settle_s = sc.ha2021.meal.settle;
    params->no_emg_end_s = sc.ha2021.meal.no_emg_end;
    params->emg_in_a_row = static_cast<int>(sc.ha2021.meal.emg_in_a_row);
    controller_ = std::make_unique<MealCycleController>(*params);
    auto robot = arm::load_robot_description(arm_options.urdf_path, arm_options.robot_load);
    if (!robot) throw std::runtime_error("caremeal URDF: " + robot.error);
    robot_ = std::move(*robot.value);
    h_ = Time::from_seconds_rounded(sc.plant.communication_step);
    hop_ = Time::from_seconds_rounded(sc.ha2021.online.hop);
    window_ = Time::from_seconds_rounded(sc.ha2021.online.window);
    trace_every_ = Time::from_seconds_rounded(sc.trace.every);
    voltages_.assign(cm::kJointCount, 0.0);
    generator_.set_spontaneous_blinks(sc.ha2021.protocol.spontaneous_blinks, Time{});
    log_.begin_segment();
  }

  MealSession run() {
    sim_.schedule_every(h_, h_, Phase::physics, [this] { physics(); });
    sim_.schedule_every(hop_, hop_, Phase::eeg, [this] { record_eeg(); });
    sim_.schedule_every(hop_, hop_, Phase::decode, [this] { decode(); });
    sim_.schedule_every(h_, Time{}, Phase::control, [this] { control(); });
    if (trace_ != nullptr) sim_.schedule_every(trace_every_, Time{}, Phase::record, [this] { sample(); });
    schedule_spontaneous_chew(Time{});
    const double bound_s = static_cast<double>(sc_.ha2021.meal.meals) * sc_.ha2021.meal.meal_time_limit + 60.0;
    sim_.run_until(Time::from_seconds_rounded(bound_s));
    if (row_open_) close_row("the session's time bound");
    return std::move(session_);
  }

 private:
  Field subject_field() const { return {"subject", static_cast<std::int64_t>(subject_)}; }
  Field meal_field() const { return {"meal", static_cast<std::int64_t>(session_.rows.size()) - 1}; }
  double now_s() const { return sim_.now().seconds(); }
  MealRow& row() { return session_.rows.back(); }
  void note(std::string_view source, std::string_view kind, std::vector<Field> fields = {}) {
    fields.insert(fields.begin(), {subject_field(), meal_field()});
    log_.record(sim_.now(), source, kind, std::move(fields));
  }

  // Events of one stage (a pending retry blink, a decision on its way): cancelled when it ends.
  void schedule_for_stage(Time at, Phase phase, kernel::Simulator::Action action) {
    stage_events_.schedule(at, phase, std::move(action));
  }
  void cancel_stage_events() {
    stage_events_.cancel_all();
  }

  // ---- the person ---------------------------------------------------------------------------
  // He sees the system ready (Section 3.2 (6)): the next meal's row, his food, his blinks.
  void on_ready() {
    if (row_open_) close_row("");
    if (static_cast<std::int64_t>(session_.rows.size()) >= sc_.ha2021.meal.meals || failed_) {
      sim_.stop();
      return;
    }
    MealRow r;
    r.subject = subject_;
    r.meal = static_cast<int>(session_.rows.size());
    r.ready_s = now_s();
    r.energy_j = arm_->energy().electrical_input_j;  // the start; the meal's share at its end
    session_.rows.push_back(r);
    row_open_ = true;
    waiting_since_ = sim_.now();
    row().wanted = person_.choose_food();
    note("person", "wants", {{"food", static_cast<std::int64_t>(row().wanted)}});
    const Time pause = Time::from_seconds_rounded(r.meal == 0 ? 0.0 : sc_.ha2021.meal.pause_between_meals);
    schedule_for_stage(person_.blink_time(sim_.now() + pause), Phase::perception, [this] { blink(); });
  }

  void blink() {
    const auto onsets = person_.triple_blink(sim_.now());
    ++session_.deliberate_blinks;
    note("brain", "triple_blink", {{"first_s", onsets[0].seconds()}, {"last_s", onsets[2].seconds()}});
    schedule_for_stage(person_.retry_time(onsets), Phase::perception, [this] { blink(); });
  }

  void schedule_spontaneous_chew(Time from) {
    const auto episode = person_.next_spontaneous_chew(from);
    if (!episode) return;
    sim_.schedule(episode->start, Phase::perception, [this, e = *episode] {
      const MealStage s = controller_->stage();
      const bool idle = s == MealStage::kWaiting || s == MealStage::kSelecting || s == MealStage::kGrabbing;
      if (idle && person_.chew_spontaneously(e)) note("brain", "chew", {{"spontaneous", true}, {"duration_s", (e.end - e.start).seconds()}});
      schedule_spontaneous_chew(e.end);
    });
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
    for (const eeg::BlinkRecord& b : generator_.take_spontaneous_blinks()) log_.record(b.at, "brain", "blink", {subject_field(), {"spontaneous", true}});
  }

  // Every hop: the detector of the stage (EB while waiting, EMG while eating); the SSVEP decision
  // is the one at the end of the LED period (leds_off()).
  void decode() {
    const MealStage stage = controller_->stage();
    const Time start = sim_.now() - window_;
    if (stage == MealStage::kWaiting && row_open_) {
      // The oracle's truth: a triple blink of his, offered once (its first whole window).
      const bool fresh = person_.blinked_triple_in(start, sim_.now()) && offered_blinks_ < person_.triple_blinks().size();
      const auto d = bank_.decide(run::ha2021::MealDetector::kBlink, fresh ? 1 : 0, oracle_rng_);
      if (refused(d, "blink")) return;
      if (d && fresh) offered_blinks_ = person_.triple_blinks().size();
      if (!d || d->label != 1) return;
      const bool deliberate = person_.blinked_triple_in(start, sim_.now());
      schedule_for_stage(sim_.now() + Time::from_seconds_rounded(d->delay_s), Phase::decode, [this, deliberate] {
        note("bci", "triple_blink_detected", {{"deliberate", deliberate}});
        if (!deliberate) row().false_activation = true;
        command(control::ha2021::TripleBlink{});
      });
    } else if (stage == MealStage::kEating) {
      const int truth = person_.chewed_in(start, sim_.now(), sc_.ha2021.detectors.emg.min_active) ? 1 : 0;
      const auto d = bank_.decide(run::ha2021::MealDetector::kEmg, truth, oracle_rng_);
      if (!d || refused(d, "EMG")) return;
      const bool detected = d->label == 1;
      schedule_for_stage(sim_.now() + Time::from_seconds_rounded(d->delay_s), Phase::decode, [this, detected] {
        note("bci", "emg", {{"detected", detected}});
        command(control::ha2021::Chewing{detected});
      });
    }
  }

  void leds_off() {
    person_.leds_off(sim_.now());
    note("system", "leds_off");
    const Time start = sim_.now() - window_;
    const int truth = person_.gazed_led_over(start, sim_.now());
    const auto d = bank_.decide(run::ha2021::MealDetector::kSsvep, truth, oracle_rng_);
    if (refused(d, "SSVEP")) return;
    const int led = d ? d->label - 1 : -1;
    schedule_for_stage(sim_.now() + Time::from_seconds_rounded(d ? d->delay_s : 0.0), Phase::decode, [this, led] {
      note("bci", "ssvep", {{"led", static_cast<std::int64_t>(led)}});
      command(control::ha2021::FoodChosen{led});
    });
  }

  // A window the detector refused (a NaN or an infinity in it: issue 17's numerical faults, never
  // in a sound run) is no evidence either way, and the session cannot go on blind: the open meal
  // fails with the reason, as paper 1's closed loop fails its trial.
  bool refused(const std::optional<MealDecision>& d, const char* detector) {
    if (!d || !d->rejected) return false;
    fail(std::string("non-finite EEG reached the ") + detector + " detector", "bci");
    return true;
  }

  void command(const control::ha2021::MealCommand& c) {
    controller_->on_command(now_s(), c);
    drain_controller_events();
  }

  // ---- the controller's happenings -> the person, the row, the log --------------------------
  void drain_controller_events() {
    for (const control::ControlEvent& e : controller_->take_events()) {
      std::vector<Field> fields;
      for (const control::ControlField& f : e.fields) fields.emplace_back(f.key, f.value);
      if (row_open_ || e.kind == "ready") {
        fields.insert(fields.begin(), subject_field());
        log_.record(Time::from_seconds_rounded(e.t_s), "controller", e.kind, std::move(fields));
      }
      react(e);
    }
  }

  void react(const control::ControlEvent& e) {
    if (e.kind == "ready") {
      cancel_stage_events();
      on_ready();
    } else if (e.kind == "meal_start") {
      cancel_stage_events();
      session_.listening_s += (sim_.now() - waiting_since_).seconds();
      row().eb_s = e.t_s;
      if (row().false_activation) ++session_.false_activations;
    } else if (e.kind == "leds_on") {
      // Section 3.2 (2): the LEDs flicker; he gazes at his food's LED. The decision is on the
      // window that ends at the last hop inside the LED period.
      const int food = row().wanted;
      person_.see_leds(sim_.now(), sc_.ha2021.protocol.led_frequencies.at(static_cast<std::size_t>(food)), food);
      const std::int64_t hops = (sim_.now() + Time::from_seconds_rounded(sc_.ha2021.meal.leds_on)).ns() / hop_.ns();
      schedule_for_stage(hop_ * hops, Phase::decode, [this] { leds_off(); });
    } else if (e.kind == "food_chosen") {
      cancel_stage_events();
      row().food_s = e.t_s;
      row().served = controller_->chosen_led();
      if (row().wrong_food()) note("bci", "wrong_food", {{"wanted", static_cast<std::int64_t>(row().wanted)}});
    } else if (e.kind == "at_mouth") {
      row().at_mouth_s = e.t_s;
      row().spoon_error_mm = spoon_error_m() * 1e3;
      const subject::ha2021::Interval chew = person_.eat(sim_.now());
      note("brain", "chew", {{"spontaneous", false}, {"start_s", chew.start.seconds()}, {"end_s", chew.end.seconds()}});
    } else if (e.kind == "move_start" && e.field("move") == static_cast<double>(control::ha2021::MealMove::kToMouth)) {
      row().feeding_s = e.t_s;
    } else if (e.kind == "chewing_counted") {
      ++row().chewing_counted;
    } else if (e.kind == "meal_end") {
      row().meal_end_s = e.t_s;
    } else if (e.kind == "failure") {
      fail(controller_->failure().value_or("controller failure"));
    }
  }

  // The spoon bowl's distance from the mouth point (caremeal.hpp), by forward kinematics of the
  // measured angles.
  double spoon_error_m() const {
    std::vector<double> q(robot_.joints.size(), 0.0);
    for (std::size_t i = 0; i < cm::kJointCount; ++i)
      if (auto j = robot_.joint_index(cm::kJointNames[i])) q[*j] = arm_->link_angle_rad(i);
    const std::vector<Eigen::Isometry3d> poses = arm::link_poses(robot_, q);
    const auto bowl = robot_.link_index(cm::kSpoonBowlLink);
    if (poses.empty() || !bowl) return -1.0;
    const auto& m = cm::kMouthPoint_m;
    return (poses[*bowl].translation() - Eigen::Vector3d(m[0], m[1], m[2])).norm();
  }

  // ---- physics, control, rows ---------------------------------------------------------------
  void physics() {
    if (failed_) return;
    const plant::StepResult r = arm_->advance_to(now_s(), voltages_, voltage_hold_);
    if (!r.ok) fail("arm: " + r.reason);
  }

  void control() {
    if (failed_) return;
    std::array<double, cm::kJointCount> q{};
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = arm_->link_angle_rad(i);
    controller_->control(now_s(), q, voltages_);
    drain_controller_events();
    if (row_open_ && now_s() - row().ready_s > sc_.ha2021.meal.meal_time_limit) fail("meal time limit");
  }

  void sample() {
    char line[96];
    std::snprintf(line, sizeof line, "%.6f,%llu,%d,%s", now_s(), static_cast<unsigned long long>(subject_),
                  row_open_ ? row().meal : -1, control::ha2021::to_string(controller_->stage()));
    trace_->append(line);
    for (std::size_t i = 0; i < cm::kJointCount; ++i) {
      std::snprintf(line, sizeof line, ",%.9g", arm_->link_angle_rad(i));
      trace_->append(line);
    }
    for (const double v : voltages_) {
      std::snprintf(line, sizeof line, ",%.9g", v);
      trace_->append(line);
    }
    trace_->push_back('\n');
  }

  // A diverging arm or a failing solver is a failed meal with its reason, and ends the session.
  void fail(const std::string& why, std::string_view source = "arm") {
    if (failed_) return;
    failed_ = true;
    std::fill(voltages_.begin(), voltages_.end(), 0.0);
    log_.record(sim_.now(), source, "failure", {subject_field(), {"reason", why}});
    if (row_open_) close_row(why);
    sim_.stop();
  }

  void close_row(const std::string& failure) {
    MealRow& r = row();
    r.done_s = now_s();
    r.failure = failure;
    r.completed = failure.empty() && r.meal_end_s >= 0;
    r.energy_j = arm_->energy().electrical_input_j - r.energy_j;
    if (r.eb_s < 0) session_.listening_s += (sim_.now() - waiting_since_).seconds();
    row_open_ = false;
    log_.record(sim_.now(), "meal", r.completed ? "completed" : "failed",
                {subject_field(), {"meal", static_cast<std::int64_t>(r.meal)}, {"reason", failure}});
  }

  const scenario::Scenario& sc_;
  std::uint64_t subject_;
  kernel::EventLog& log_;
  std::string* trace_;
  eeg::EegGenerator generator_;
  subject::ha2021::MealPerson person_;
  MealDetectorBank bank_;
  kernel::RandomStream oracle_rng_;
  std::unique_ptr<arm::ArmPlant> arm_;
  arm::RobotDescription robot_;
  std::unique_ptr<MealCycleController> controller_;
  kernel::Simulator sim_;
  Time h_, hop_, window_, trace_every_, waiting_since_;
  Eigen::MatrixXd block_;
  std::vector<double> voltages_;
  arm::VoltageHold voltage_hold_ = sc_.ha2021.meal.voltage_hold == "zero_order" ? arm::VoltageHold::kZeroOrder : arm::VoltageHold::kRamp;
  kernel::EventGroup stage_events_{sim_};
  std::size_t offered_blinks_ = 0;
  MealSession session_;
  bool row_open_ = false, failed_ = false;
  MealFaults faults_;
  std::int64_t eeg_samples_ = 0;  // recorded so far
};

}  // namespace

MealSession run_meal_session(const scenario::Scenario& sc, std::uint64_t subject, const eeg::SubjectProfile& profile,
                             const CalibratedMealDetectors* real, kernel::EventLog& log, std::string* trace, const MealFaults& faults) {
  MealTrial t(sc, subject, profile, real, log, trace, faults);
  return t.run();
}

}  // namespace bcisim::run::ha2021
