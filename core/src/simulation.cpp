#include "ascent/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

#include "ascent/error.hpp"

namespace ascent {

FlightIntegratorOptions integrator_options(const FlightModel& model) {
  const Scenario& s = model.scenario();
  const StateVector y0 = model.initial_state();
  FlightIntegratorOptions o;
  o.relative_tolerance = s.integration.relative_tolerance;
  // Error scales: temperatures, speed and altitude are held to absolute
  // errors, masses and volumes to relative ones. The gas temperature's is
  // tighter than its share of the lift alone would ask (3 K weighs about as
  // much as 100 m of altitude): at float a grazing passage through the free
  // band hinges on it. With 3 K the default flight took 6 % fewer
  // evaluations, but oracle case b (day) ended 17 m from its converged
  // altitude at the default tolerance instead of 8 m.
  StateVector scale;
  StateVector weight = StateVector::Ones();
  scale[kVelocity] = 10.0;
  scale[kSuspendedMass] = std::max(y0[kSuspendedMass], 1.0);
  scale[kAltitude] = 100.0;
  scale[kFilmTemperature] = 10.0;
  scale[kGasMass] = y0[kGasMass];
  scale[kGasTemperature] = 1.0;
  scale[kVolume] = y0[kVolume];
  // Pa, the apex differential pressure at float: the ducts vent on hundredths
  // of a pascal, which an error scale of the gas pressure (1000 Pa) would drown.
  scale[kOverpressure] = 10.0;
  scale[kVentedGas] = y0[kGasMass];
  weight[kVelocity] = weight[kAltitude] = weight[kFilmTemperature] = weight[kGasTemperature] = 0.0;
  weight[kOverpressure] = 0.0;
  o.relative_weight = weight;
  o.absolute_tolerance = o.relative_tolerance * scale;
  // The Jacobian columns that matter: the stiff drag on the velocity, the
  // buoyancy loop through altitude and volume, the gas-film heat exchange and
  // the duct flow on the overpressure. The masses change only with ballast,
  // the valve or leaks, whose couplings are slow.
  o.jacobian_columns = {kVelocity, kAltitude, kFilmTemperature, kGasTemperature, kVolume, kOverpressure};
  return o;
}

namespace {

constexpr double hysteresis_s = 1.0;    // a mode switch cannot be undone for this long
constexpr long max_steps = 2000000;     // a flight that needs more has stalled
constexpr double ascent_window_start_s = 120.0;
constexpr double ceiling_speed_mps = 1.0;  // a ceiling is reached at rest, within this
// A ceiling that the balloon later climbs above by more than this fraction of
// its climb was only a stall, not its float.
constexpr double stall_fraction = 0.02;
// The flight ends when the gas left falls to this fraction of the gas at the
// start: a balloon with 1 % of its lift gas falls, its envelope nearly empty.
// The valve flows on the bubble's height, which shrinks with the gas, so the
// gas runs out in a finite time; flights that ran on failed below 0.1 %.
constexpr double gas_exhausted_fraction = 0.01;
// More events than this within event_storm_window_s of flight time: the
// state hovers at a switch (a drag so steep that the speed is pinned at the
// free band's edge, or held there by the switch itself), and the flight would
// otherwise crawl on to the step guard. A flight has a few at most: the float
// passes the band twice in a fraction of a second, then not for minutes; no
// test flight reaches 10.
constexpr int event_storm_count = 100;
constexpr double event_storm_window_s = 10.0;
// A trigger's next switch after one it made is sought from this long after
// it (see advance_to): a thousand ulps of the flight time, at least 1 ns.
double switch_guard_s(double t) { return std::max(1e-9, 1e3 * std::numeric_limits<double>::epsilon() * std::abs(t)); }

// A condition on the state that starts something when it becomes true:
// g(t, y) of kind `id` (TriggerId below), with a parameter.
struct Trigger {
  int id;
  bool rising;   // fires when g > 0 (rising) or g < 0 (falling)
  double param;
  bool on(double value) const { return rising ? value > 0.0 : value < 0.0; }
};

// Trigger values g at one time, so that the next step need not recompute them.
struct TriggerValues {
  struct Value {
    int id;
    double param;
    double g;
  };
  long restarts = -1;
  double t = 0.0;
  std::vector<Value> values;
  const double* find(const Trigger& tr) const {
    for (const Value& v : values)
      if (v.id == tr.id && v.param == tr.param) return &v.g;
    return nullptr;
  }
};

// The integrated system: the model's derivatives in the current mode.
struct FlightSystem {
  const FlightModel* model;
  const FlightMode* mode;
  void operator()(double t, const StateVector& y, StateVector& dy) const { model->derivatives(t, y, *mode, dy); }
};

}  // namespace

void check_run(const Scenario& scenario, const SimulationOptions& options) {
  const double stop_time = options.stop_time_s.value_or(scenario.integration.stop_time_s);
  require_range(options.stop_time_s ? options.stop_time_field : "integration.stop_time_s", stop_time, 1.0,
                max_stop_time_s, "s");
  require_range("integration.relative_tolerance", scenario.integration.relative_tolerance, 1e-10, 1e-2);
  require_range("integration.ascent_tolerance_factor", scenario.integration.ascent_tolerance_factor, 1.0, 1000.0);
  const double interval = options.sample_times_s.empty() ? options.sample_interval_s : 1.0;
  require_range(options.interval_field, interval, 1e-3, 86400.0, "s");
  const double span_s = stop_time + (options.include_prelaunch ? scenario.launch.stabilization_s : 0.0);
  // As many rows as times (QA: a million times in WASM took 560 MB, three million ran out of memory).
  if (options.record && static_cast<double>(options.sample_times_s.size()) > max_trajectory_rows)
    throw InputError(options.sample_times_field, format_number(static_cast<double>(options.sample_times_s.size())) +
                                                     " times would give as many rows; at most " +
                                                     format_number(max_trajectory_rows) + " are kept");
  if (options.record && options.sample_times_s.empty() && span_s / interval > max_trajectory_rows)
    throw InputError(options.interval_field,
                     format_number(interval) + " s would give " + format_number(std::floor(span_s / interval)) +
                         " rows over " + format_number(span_s) + " s of flight; at most " +
                         format_number(max_trajectory_rows) + " are kept (use at least " +
                         format_number(span_s / max_trajectory_rows) + " s, or a shorter stop time)");
  // A stop altitude at or below the launch ended the flight at release
  // without a word (QA: 500 m for a launch at 1260 m).
  if (const auto& stop = scenario.integration.stop_altitude_m) {
    if (!(*stop > scenario.launch.elevation_m))
      throw InputError("integration.stop_altitude_m",
                       "must be above the launch elevation, launch.elevation_m = " +
                           format_number(scenario.launch.elevation_m) + " m (got " + format_number(*stop) +
                           " m): the flight would stop at release");
    // Above the launch, which itself is refused (QA: "between 1260 m and
    // 100000 m" read as if 1260 m were allowed).
    if (!(*stop <= 100000.0))
      throw InputError("integration.stop_altitude_m", "must be above the launch elevation (" +
                                                          format_number(scenario.launch.elevation_m) +
                                                          " m) and at most 100000 m (got " + format_number(*stop) + " m)");
  }
  for (std::size_t i = 0; i < scenario.controls.size(); ++i) {
    const Control& c = scenario.controls[i];
    const std::string where = "controls[" + std::to_string(i) + "]";
    if (int{c.at_time_s.has_value()} + int{c.at_altitude_m.has_value()} + int{c.at_sun != Control::Sun::none} != 1)
      throw InputError(where, "needs exactly one of at_time_s, at_altitude_m and at_sun");
    if (c.at_time_s) require_range(where + ".at_time_s", *c.at_time_s, 0.0, max_stop_time_s, "s");
    if (c.at_altitude_m) require_range(where + ".at_altitude_m", *c.at_altitude_m, -1000.0, 100000.0, "m");
    if (c.at_sun != Control::Sun::none)
      require_range(where + ".delay_s", c.delay_s, 0.0, c.every ? max_every_sun_delay_s : max_sun_delay_s, "s");
    if (c.every && c.at_sun == Control::Sun::none)
      throw InputError(where + ".every", "applies to at_sun only (a command at a sunset or sunrise)");
    if (c.kind == Control::Kind::ballast) {
      require_above(where + ".mass_kg", c.mass_kg, 0.0, "kg");
      // More than the whole ballast was dropped as the ballast there was,
      // without a word (QA: "drop 1000 kg" with 150 kg on board).
      if (!(c.mass_kg <= scenario.load.ballast_mass_kg))
        throw InputError(where + ".mass_kg", "must be at most the ballast on board, load.ballast_mass_kg = " +
                                                 format_number(scenario.load.ballast_mass_kg) + " kg (got " +
                                                 format_number(c.mass_kg) + " kg)");
      // 0 takes the load's rate, as a negative one never did silently.
      require_range(where + ".rate_kgps", c.rate_kgps, 0.0, 1000.0, "kg/s");
      const double rate = c.rate_kgps > 0.0 ? c.rate_kgps : scenario.load.ballast_rate_kgps;
      if (!(rate > 0.0))
        throw InputError(where + ".rate_kgps", "must be greater than 0 kg/s (or set load.ballast_rate_kgps)");
    } else {
      require_above(where + ".duration_s", c.duration_s, 0.0, "s");
      require_range(where + ".duration_s", c.duration_s, 0.0, max_stop_time_s, "s");
    }
  }
}

class FlightRun::Impl {
  struct PendingControl {
    const Control* control;
    bool fired;
    // A command on the way down waits until the balloon has been above its
    // altitude: below it at release, it would otherwise fire on the pad.
    bool above = false;
    // When it is due, for a command in time: its time, or for one at the
    // sun, the crossing's plus its delay once the crossing has come.
    std::optional<double> due_s;
    std::optional<double> sun_crossing_s;
    // How many times it was carried out: once, or for one at every sunset
    // or sunrise, once a crossing (it is armed again after each).
    int times = 0;
  };

 public:
  Impl(const FlightModel& model, const SimulationOptions& options)
      : model_(model),
        scenario_(model.scenario()),
        options_(options),
        trajectory_(options.diagnostics),
        integrator_(FlightSystem{&model, &mode_}, integrator_options(model)) {
    stop_time_ = options.stop_time_s.value_or(scenario_.integration.stop_time_s);
    check_run(scenario_, options);
    for (const Control& c : scenario_.controls) controls_.push_back({&c, false, false, c.at_time_s, std::nullopt});
    start();
  }

  void start() {
    const double ts = scenario_.launch.stabilization_s;
    double t = ts > 0.0 ? -ts : 0.0;
    mode_.launched = ts <= 0.0;
    StateVector y = model_.initial_state();
    mode_.free_convection = model_.convection_switch(t, y, mode_.launched) < 0.0;
    set_forced_direction(t, y);
    payload_ = model_.payload_mass_kg();
    initial_suspended_ = y[kSuspendedMass];
    summary_.initial_gas_mass_kg = y[kGasMass];
    const SolarClock& sun = model_.solar_clock();
    summary_.sun_at_release = {sun.greenwich_hour_angle_deg, sun.declination_deg};
    const double solar_time_h = std::fmod(12.0 + (sun.greenwich_hour_angle_deg + sun.longitude_east_deg) / 15.0, 24.0);
    summary_.local_solar_time_at_release_h = solar_time_h < 0.0 ? solar_time_h + 24.0 : solar_time_h;
    summary_.max_altitude_m = y[kAltitude];
    const SoundingLevel& top = model_.atmosphere().levels().back();
    atmosphere_top_m_ = geometric_from_geopotential(top.geopotential_altitude_m);
    atmosphere_top_K_ = top.temperature_K;
    build_samples(t);
    sound_t_ = t;
    sound_y_ = y;
    restart(t, y);
    emit_samples_through(t, /*from_dense=*/false);
    if (mode_.launched) on_release(t);
  }

  // Integrates, with every event, until flight time t_target or the end of the flight.
  void advance_to(double t_target) {
    while (!finished_ && integrator_.t() < t_target) {
      if (++steps_taken_ > max_steps) {
        // Say where it stalled, and what to look at there: a balloon pinned
        // by a steep drag moves, one held on the pad or at rest does not.
        const StateVector& y = integrator_.y();
        const char* hint = !mode_.launched ? "during the pre-launch stabilisation; check the gas and film properties, "
                                             "or loosen integration.relative_tolerance"
                           : std::abs(y[kVelocity]) < 0.1 ? "with the balloon nearly at rest; check the gas and film "
                                                            "properties, or loosen integration.relative_tolerance"
                                                          : "check model.drag";
        throw ModelError("the flight needed more than 2,000,000 steps by t = " + format_number(integrator_.t()) +
                         " s (last step " + format_number(integrator_.step_size()) + " s), at altitude " +
                         format_number(y[kAltitude]) + " m and speed " + format_number(y[kVelocity]) + " m/s (" +
                         hint + ")");
      }
      const double t_start = integrator_.t();
      sound_t_ = t_start;
      sound_y_ = integrator_.y();
      if (t_start >= stop_time_) {
        finish_with("stop_time", FlightEvent::Kind::stop_time, t_start, integrator_.y());
        break;
      }
      integrator_.step(std::min({next_time_limit(t_start), band_entry_limit(t_start),
                                 std::max(t_target, t_start + 1e-9)}));
      const double t_end = integrator_.t();
      check_finite(t_end, integrator_.y());

      // The earliest state event in the step, if any.
      double t_event = std::numeric_limits<double>::infinity();
      int which = -1;
      const std::vector<Trigger>& triggers = armed_triggers(t_start);
      // The values at the step's start are those at the last step's end unless
      // the flight was restarted (a mode change or a jump of the state) since.
      const bool reuse = previous_.restarts == integrator_.restarts() && previous_.t == t_start;
      current_.restarts = integrator_.restarts();
      current_.t = t_end;
      current_.values.clear();
      for (std::size_t k = 0; k < triggers.size(); ++k) {
        const Trigger& tr = triggers[k];
        const double g_end = evaluate(tr, t_end, integrator_.y());
        current_.values.push_back({tr.id, tr.param, g_end});
        const double* cached = reuse ? previous_.find(tr) : nullptr;
        const double g_start = cached ? *cached : evaluate(tr, t_start, integrator_.dense(t_start));
        auto g = [&](double tt) { return evaluate(tr, tt, integrator_.dense(tt)); };
        // Just after the switch this trigger made, its condition is zero to
        // within rounding, and a step's interpolant can put it on again a few
        // ulps later: the reverse switch, then this one, and so on, with time
        // creeping forward by ulps (QA: a balloon riding an updraft entered the
        // free-convection band at v - w = -VL and left it at the same edge
        // 4e-16 s later, a hundred times, and the flight ended in "the
        // film-air convection switched ... more than 100 times"). Its next
        // switch is sought from switch_guard_s after it, where the condition
        // is its own again; the step's other root, at the band's far edge,
        // is then found.
        // Where the condition is on there already, the switch back is real
        // (a drag that holds the speed at VL): it fires at once, as before,
        // and the event storm ends such a flight with a message naming the drag.
        double t_from = t_start, g_from = g_start;
        if (tr.id == last_event_id_ && t_start < last_event_time_ + switch_guard_s(last_event_time_) &&
            last_event_time_ >= t_start) {
          t_from = std::min(last_event_time_ + switch_guard_s(last_event_time_), t_end);
          g_from = t_from == t_end ? g_end : g(t_from);
          if (tr.on(g_from)) {
            t_from = t_start;
            g_from = g_start;
          }
        }
        // Where the condition is off at both ends, it may still have come on
        // and gone off again inside the step: at a turning point of the
        // component it watches (the velocity touching the free-convection
        // band at the top of a float oscillation).
        double t_on = t_end, g_on = g_end;
        if (!tr.on(g_from) && !tr.on(g_end)) {
          const int component = watched_component(tr);
          std::array<double, 2> turns{};
          const int n = component < 0 ? 0 : integrator_.turning_points(component, turns);
          for (int i = 0; i < n; ++i) {
            if (turns[i] <= t_from) continue;
            const double gt = g(turns[i]);
            if (tr.on(gt)) {
              t_on = turns[i];
              g_on = gt;
              break;
            }
          }
        }
        double te;
        if (tr.on(g_from)) te = t_from;
        else if (tr.on(g_on)) {
          // Located to a few ulps: a looser stop would let the last bits of the
          // arithmetic (which differ between native and WASM) move the event.
          te = locate_root(g, t_from, t_on, g_from, g_on, 1e-13 * std::max(1.0, std::abs(t_end)));
        } else continue;
        // A switch handled at this very time does not fire again at it: where
        // g is exactly zero at the restart (a root found to the last bit), the
        // switch and its reverse would otherwise trade places while time
        // stands still. Once the flight has moved on, it may.
        if (tr.id == last_event_id_ && te <= last_event_time_) continue;
        if (te < t_event) {
          t_event = te;
          which = static_cast<int>(k);
        }
      }
      std::swap(previous_, current_);
      if (which < 0) {
        // Rows exactly at a time event (release, a command) show the state after it.
        emit_samples_before(t_end);
        track(t_end, integrator_.y());
        track_sun(t_end, integrator_.y());
        if (handle_time_events(t_end)) finished_ = true;
        emit_samples_through(t_end, false);
        continue;
      }
      StateVector ye = integrator_.dense(t_event);
      // The interpolant at the event, not only the step's end, is a sound state.
      check_finite(t_event, ye);
      emit_samples_through(t_event, true);
      track(t_event, ye);
      track_sun(t_event, ye);
      last_event_id_ = triggers[static_cast<std::size_t>(which)].id;
      last_event_time_ = t_event;
      count_towards_storm(last_event_id_, t_event, ye);
      const bool stop = fire(last_event_id_, t_event, ye);
      restart(t_event, ye);
      if (stop) finished_ = true;
    }
  }

  SimulationResult finish() {
    try {
      advance_to(stop_time_);
    } catch (const ModelError& e) {
      throw FlightFailure(e, partial_result("model_error"));
    } catch (const InputError& e) {
      // Found partway: a drag sum below zero where the flight goes. One found
      // at the start has no flight to carry.
      auto partial = partial_result("input_error");
      const std::vector<double>& rows_s = partial->trajectory.column(Channel::time_s);
      if (rows_s.empty() || partial->summary.final_time_s <= rows_s.front()) throw;
      throw FlightInputError(e, std::move(partial));
    }
    // A flight that ends between the grid's rows (landed, at the stop
    // altitude, out of gas) gets a row at its end, as the stop time has one:
    // the trajectory's last row is the summary's end state (QA: a landing's
    // CSV ended 23 s and 53 m above the ground, its vented gas short of the
    // summary's). Rows at given times keep to those times.
    if (options_.record && options_.sample_times_s.empty() &&
        (trajectory_.size() == 0 || trajectory_.column(Channel::time_s).back() < integrator_.t()))
      record_row(integrator_.t(), integrator_.y());
    return result(termination_, integrator_.t(), integrator_.y());
  }

  // The flight up to the last sound state, with a row there when it lies
  // past the last one. Its diagnostics were computed once already; if they
  // fail now, the rows before it still stand.
  std::shared_ptr<const SimulationResult> partial_result(const std::string& termination) {
    if (options_.record && (trajectory_.size() == 0 || trajectory_.column(Channel::time_s).back() < sound_t_)) {
      try {
        record_row(sound_t_, sound_y_);
      } catch (const std::exception&) {
      }
    }
    return std::make_shared<const SimulationResult>(result(termination, sound_t_, sound_y_));
  }

  // The result of a flight that ended (termination) at time t in state y.
  SimulationResult result(const std::string& termination, double t, const StateVector& y) {
    summary_.termination = termination;
    summary_.final_time_s = t;
    summary_.final_altitude_m = y[kAltitude];
    summary_.gas_vented_kg = y[kVentedGas];
    // The suspended mass only falls; a difference at rounding level is no ballast.
    const double dropped_kg = initial_suspended_ - y[kSuspendedMass];
    summary_.ballast_used_kg = dropped_kg > 1e-9 * initial_suspended_ ? dropped_kg : 0.0;
    // A balloon that never fills and climbs on after its first ceiling by more
    // than 2 % of its climb only stalled there (its gas supercooled while a
    // strong updraft carried it: QA, a ceiling at 13.7 km, then 8.5 km more):
    // it floats at its top.
    if (!summary_.envelope_full && summary_.time_to_float_s &&
        summary_.max_altitude_m - *summary_.float_altitude_m >
            stall_fraction * (summary_.max_altitude_m - scenario_.launch.elevation_m)) {
      if (summary_.max_altitude_time_s >= t && y[kVelocity] > ceiling_speed_mps) {
        // Its top is where the flight ended, and it was still climbing
        // there: it has not floated (QA: released at night, it stalled near
        // 14 km, climbed after sunrise and was "floating at 30000 m after
        // 28800 s", the stop time, at 4.2 m/s). Its ascent-rate range runs
        // over the whole flight.
        summary_.time_to_float_s.reset();
        summary_.float_altitude_m.reset();
        summary_.min_ascent_rate_mps = std::min(summary_.min_ascent_rate_mps, rates_past_ceiling_[0]);
        summary_.max_ascent_rate_mps = std::max(summary_.max_ascent_rate_mps, rates_past_ceiling_[1]);
      } else {
        summary_.time_to_float_s = summary_.max_altitude_time_s;
        summary_.float_altitude_m = summary_.max_altitude_m;
      }
    }
    summary_.reached_float = summary_.time_to_float_s.has_value();
    const std::string ended = std::string("the flight ") +
                              (termination == "landed"          ? "landed"
                               : termination == "stop_altitude" ? "reached its stop altitude"
                               : termination == "gas_exhausted" ? "lost its gas"
                               : termination == "model_error"   ? "was cut short by the model's failure"
                               : termination == "input_error"   ? "was cut short by an input error"
                                                                : "reached its stop time") +
                              " at " + format_number(std::round(summary_.final_time_s)) + " s";
    for (std::size_t i = 0; i < controls_.size(); ++i) {
      const PendingControl& pc = controls_[i];
      if (pc.fired || pc.times > 0) continue;
      const Control& c = *pc.control;
      std::string reason;
      const char* crossing = c.at_sun == Control::Sun::sunset ? "sunset" : "sunrise";
      if (c.at_time_s)
        reason = ended + ", before " + format_number(*c.at_time_s) + " s";
      else if (c.at_sun != Control::Sun::none && pc.sun_crossing_s)
        reason = ended + ", before " + format_number(std::round(*pc.due_s)) + " s (" + format_number(c.delay_s) +
                 " s after the balloon's " + crossing + " at " + format_number(std::round(*pc.sun_crossing_s)) + " s)";
      else if (c.at_sun != Control::Sun::none)
        reason = std::string("the balloon saw no ") + crossing + " before " + ended;
      else if (!c.when_descending)
        reason = "the balloon never rose through " + format_number(*c.at_altitude_m) + " m (highest " +
                 format_number(std::round(summary_.max_altitude_m)) + " m)";
      else if (!pc.above)
        reason = "the balloon never rose above " + format_number(*c.at_altitude_m) + " m to come down through it (highest " +
                 format_number(std::round(summary_.max_altitude_m)) + " m)";
      else
        reason = "the balloon did not come down through " + format_number(*c.at_altitude_m) + " m before " + ended;
      summary_.controls_not_done.push_back({i, reason, c.effect});
    }
    return {std::move(trajectory_), std::move(events_), summary_, integrator_.stats()};
  }

  // Everything that changes while flying, for snapshots.
  struct Progress {
    double t;
    StateVector y;
    double step_size;
    FlightMode mode;
    std::size_t next_sample;
    std::vector<bool> fired;
    std::size_t events;
    std::size_t rows;
    FlightSummary summary;
    double ballast_target, valve_close_at, armed_after, forced_direction, last_event_time;
    int last_event_id;
    bool released, fast, window_started, finished;
    std::string termination;
    StepMethod method;  // Dormand-Prince or Rodas4, for the slack balloon
    double storm_start;
    int storm_events;
    std::vector<bool> above;
    std::vector<std::optional<double>> due, sun_crossing;
    std::vector<int> times;
    double sun_t, sun_g;
    bool float_at_ceiling;
    std::array<double, 2> rates_past_ceiling;
  };

  Progress progress() const {
    Progress p{integrator_.t(),    integrator_.y(),  integrator_.step_size(), mode_,
               next_sample_,       {},               events_.size(),          trajectory_.size(),
               summary_,           ballast_target_,  valve_close_at_,         armed_after_,
               forced_direction_,  last_event_time_, last_event_id_,          released_,
               fast_,              window_started_,  finished_,               termination_,
               integrator_.method(), storm_start_s_,  storm_events_, {},
               {},                 {},               {},                      sun_t_,  sun_g_,
               float_at_ceiling_,  rates_past_ceiling_};
    for (const auto& c : controls_) {
      p.fired.push_back(c.fired);
      p.above.push_back(c.above);
      p.due.push_back(c.due_s);
      p.sun_crossing.push_back(c.sun_crossing_s);
      p.times.push_back(c.times);
    }
    return p;
  }

  void restore(const Progress& p) {
    mode_ = p.mode;
    next_sample_ = p.next_sample;
    for (std::size_t i = 0; i < controls_.size(); ++i) {
      controls_[i].fired = p.fired[i];
      controls_[i].above = p.above[i];
      controls_[i].due_s = p.due[i];
      controls_[i].sun_crossing_s = p.sun_crossing[i];
      controls_[i].times = p.times[i];
    }
    sun_t_ = p.sun_t;
    sun_g_ = p.sun_g;
    float_at_ceiling_ = p.float_at_ceiling;
    rates_past_ceiling_ = p.rates_past_ceiling;
    events_.resize(p.events);
    trajectory_.truncate(p.rows);
    summary_ = p.summary;
    ballast_target_ = p.ballast_target;
    valve_close_at_ = p.valve_close_at;
    armed_after_ = p.armed_after;
    forced_direction_ = p.forced_direction;
    last_event_time_ = p.last_event_time;
    last_event_id_ = p.last_event_id;
    storm_start_s_ = p.storm_start;
    storm_events_ = p.storm_events;
    released_ = p.released;
    fast_ = p.fast;
    window_started_ = p.window_started;
    finished_ = p.finished;
    termination_ = p.termination;
    // The method and the Jacobian in hand belong to whatever was flown last:
    // take the snapshot's method and form the Jacobian afresh, so that a
    // restored flight depends on the snapshot alone.
    integrator_.set_method(p.method);
    restarted_full_ = false;
    restart(p.t, p.y);
    integrator_.set_step_size(p.step_size);
  }

  double time() const { return integrator_.t(); }
  const StateVector& state() const { return integrator_.y(); }
  const FlightMode& mode() const { return mode_; }
  bool finished() const { return finished_; }
  const IntegratorStats& stats() const { return integrator_.stats(); }

 private:
  enum class TriggerId {
    full,
    slack,
    convection,
    ballast_end,
    stop_altitude,
    landed,
    ceiling,
    gas_exhausted,
    control_base  // + the control's index: at an altitude or at the sun
  };

  // Restarts the integrator at (t, y) after a mode change or a jump of the
  // state. The slack balloon is stiff only where its drag or film relax
  // faster than the flight changes (low in the ascent of a large balloon):
  // Dormand-Prince takes it, handing stiff spells to Rodas4 and back, and a
  // restart keeps whichever of the two was flying. The full balloon oscillates
  // at float while its ducts vent, a stiff flow whose Jacobian changes faster
  // than a step: there ROS34PW2, whose W-method order holds with a lagged
  // Jacobian, costs less than Rodas4, which needs a fresh one each step.
  void restart(double t, const StateVector& y) {
    // The ascent forgets its errors at float (see IntegrationSpec): until the
    // balloon first fills or tops out, its tolerances are looser.
    integrator_.set_tolerance_factor(summary_.time_to_float_s ? 1.0 : scenario_.integration.ascent_tolerance_factor);
    if (mode_.full) integrator_.set_method(StepMethod::ros34pw2);
    else
      integrator_.set_method(integrator_.method() == StepMethod::rodas4 ? StepMethod::rodas4 : StepMethod::dopri5,
                             /*switching=*/true);
    // Nothing depends on the overpressure of a slack balloon (Eq. 8), and the
    // volume of a full one does not change (Eq. 7a): those columns vanish.
    std::array<bool, kStateSize> zero{};
    zero[mode_.full ? kVolume : kOverpressure] = true;
    integrator_.set_zero_columns(zero);
    // A full balloon that stays full (the film-air convection switching, a
    // command) keeps ROS34PW2's Jacobian: its columns are those of the same equations.
    integrator_.reset(t, y, /*keep_jacobian=*/mode_.full && restarted_full_);
    restarted_full_ = mode_.full;
  }

  void build_samples(double t0) {
    if (!options_.record) return;
    if (!options_.sample_times_s.empty()) {
      samples_ = options_.sample_times_s;
      std::sort(samples_.begin(), samples_.end());
      samples_.erase(std::remove_if(samples_.begin(), samples_.end(),
                                    [&](double s) { return s < t0 || s > stop_time_ || !std::isfinite(s); }),
                     samples_.end());
      reserve_rows();
      return;
    }
    const double step = options_.sample_interval_s;
    const double first = options_.include_prelaunch ? t0 : 0.0;
    // Rows on a grid through release (t = 0), plus the start and the end.
    if (first < 0.0) {
      samples_.push_back(first);
      for (double s = -std::floor(-first / step) * step + (std::fmod(first, step) == 0.0 ? step : 0.0); s < 0.0;
           s += step)
        if (s > first) samples_.push_back(s);
    }
    const long n = static_cast<long>(std::floor(stop_time_ / step + 1e-9));
    for (long i = 0; i <= n; ++i) samples_.push_back(static_cast<double>(i) * step);
    if (samples_.back() < stop_time_) samples_.push_back(stop_time_);
    reserve_rows();
  }

  // Rows for the whole flight up front, as far as a few megabytes go (a
  // month-long stop time on a flight that lands in a day should not claim it all).
  void reserve_rows() { trajectory_.reserve(std::min<std::size_t>(samples_.size(), 20000)); }

  void emit_samples_before(double t_end) {
    while (next_sample_ < samples_.size() && samples_[next_sample_] < t_end - 1e-9)
      record_row(samples_[next_sample_], integrator_.dense(samples_[next_sample_])), ++next_sample_;
  }

  void emit_samples_through(double t_end, bool from_dense) {
    while (next_sample_ < samples_.size() && samples_[next_sample_] <= t_end + 1e-9) {
      const double ts = samples_[next_sample_++];
      const StateVector y = from_dense ? integrator_.dense(ts) : integrator_.y();
      record_row(ts, y);
    }
  }

  void record_row(double t, const StateVector& y) {
    if (options_.diagnostics) {
      Diagnostics d{};
      StateVector dy;
      model_.derivatives(t, y, mode_, dy, &d);
      trajectory_.append(t, y, mode_, &d, payload_, d.air.pressure_Pa);
    } else {
      trajectory_.append(t, y, mode_, nullptr, payload_, model_.ambient_pressure_Pa(y[kAltitude]));
    }
    track(t, y);
  }

  double next_time_limit(double t) const {
    double limit = stop_time_;
    if (!mode_.launched) limit = std::min(limit, 0.0);
    for (const auto& pc : controls_)
      if (!pc.fired && pc.due_s && *pc.due_s > t) limit = std::min(limit, *pc.due_s);
    if (valve_close_at_ > t) limit = std::min(limit, valve_close_at_);
    if (armed_after_ > t) limit = std::min(limit, armed_after_);
    return limit;
  }

  // Where forced film-air convection is heading for the free band, the end
  // of a step that would reach halfway from the band's edge to v - w = 0 on
  // the present rate of change (with no band, VL = 0, a tenth of the way
  // beyond the crossing, so that the step carries it). The forced law's
  // Re^0.6 turns infinitely steep at v = w: a step that carries the old law
  // across it fails the error test two or three times before it is short
  // enough, once for every passage of a float oscillation through the band.
  double band_entry_limit(double t) const {
    constexpr double none = std::numeric_limits<double>::infinity();
    if (!mode_.launched || mode_.free_convection) return none;
    const double vl = scenario_.model.heat.effective_zero_velocity_mps;
    const StateVector& y = integrator_.y();
    const double g = forced_direction_ * model_.relative_air_velocity_mps(t, y) - vl;
    const double rate = forced_direction_ * integrator_.f()[kVelocity];  // the air's own motion changes slowly
    if (!(g > 0.0) || !(rate < 0.0)) return none;
    const double reach_s = (g + (vl > 0.0 ? 0.5 * vl : 0.1 * g)) / -rate;
    // A drag so steep that the band is a rounding error away is left to the
    // convection trigger: a limit at t itself would be a step of no length.
    return reach_s < integrator_.step_size() && t + reach_s > t ? t + reach_s : none;
  }

  // Time-triggered happenings at exactly t; true if the flight stops.
  bool handle_time_events(double t) {
    if (!mode_.launched && t >= 0.0) on_release(t);
    for (auto& pc : controls_)
      if (!pc.fired && pc.due_s && *pc.due_s <= t) start_control(pc, t);
    if (valve_close_at_ >= 0.0 && t >= valve_close_at_) {
      mode_.valve_open = false;
      valve_close_at_ = -1.0;
      record_event(FlightEvent::Kind::valve_close, t, integrator_.y());
      restart(t, integrator_.y());
    }
    if (t >= stop_time_) {
      finish_with("stop_time", FlightEvent::Kind::stop_time, t, integrator_.y());
      return true;
    }
    return false;
  }

  void finish_with(const char* reason, FlightEvent::Kind kind, double t, const StateVector& y) {
    record_event(kind, t, y);
    termination_ = reason;
    finished_ = true;
  }

  void on_release(double t) {
    mode_.launched = true;
    mode_.free_convection = model_.convection_switch(t, integrator_.y(), true) < 0.0;
    set_forced_direction(t, integrator_.y());
    released_ = true;
    record_event(FlightEvent::Kind::release, t, integrator_.y());
    const double qa = model_.solar_clock().cos_zenith(t);
    summary_.sun_elevation_at_release_deg = solar_elevation_deg(qa);
    sun_t_ = t;
    sun_g_ = qa - horizon_cos_zenith(integrator_.y()[kAltitude]);
    restart(t, integrator_.y());
    integrator_.set_step_size(0.5);
  }

  void start_control(PendingControl& pc, double t) {
    pc.fired = true;
    pc.times += 1;
    const Control& c = *pc.control;
    const StateVector& y = integrator_.y();
    // Why now, where the command itself does not say: at the sun, or an effect's.
    std::string at_sun;
    if (c.at_sun != Control::Sun::none)
      at_sun = std::string(" (") + (c.delay_s > 0.0 ? format_number(c.delay_s) + " s after" : "at") + " the balloon's " +
               (c.every ? ordinal(pc.times) + " " : std::string()) +
               (c.at_sun == Control::Sun::sunset ? "sunset" : "sunrise") + ")";
    if (c.every) {
      // Armed again for the next crossing, once the sun has gone to its other
      // side: the next day's, as a balloon cannot climb back into the sun
      // (the horizon's dip grows 0.1 degree a km, the sun sinks 0.2 degree a minute).
      pc.fired = false;
      pc.due_s.reset();
      pc.sun_crossing_s.reset();
    }
    if (!c.effect.empty()) at_sun += " (the " + c.effect + " effect)";
    if (c.kind == Control::Kind::ballast) {
      const double rate = c.rate_kgps > 0.0 ? c.rate_kgps : scenario_.load.ballast_rate_kgps;
      const bool under_way = mode_.ballast_rate_kgps > 0.0;
      const double from = under_way ? ballast_target_ : y[kSuspendedMass];
      ballast_target_ = std::max(from - c.mass_kg, payload_);
      mode_.ballast_rate_kgps = std::max(rate, mode_.ballast_rate_kgps);
      // Earlier drops may have left less than this one asks for: it drops what is left, and says so.
      const double left_kg = from - payload_;
      // A drop under way goes on with this one: what is left of both pours
      // at the faster rate (QA: the first of two said its own 0.5 kg/s, and
      // all 50 kg went at the second's 1 kg/s).
      std::string said = left_kg < 1e-6          ? "no ballast left"
                         : c.mass_kg > left_kg ? "only " + format_number(left_kg) + " kg left: all of it"
                                               : "";
      if (under_way && left_kg >= 1e-6)
        said += (said.empty() ? "" : "; ") + std::string("with the drop under way, ") +
                format_number(y[kSuspendedMass] - ballast_target_) + " kg in all at " +
                format_number(mode_.ballast_rate_kgps) + " kg/s";
      record_event(FlightEvent::Kind::ballast_start, t, y,
                   "drop " + format_number(c.mass_kg) + " kg at " + format_number(rate) + " kg/s" +
                       (said.empty() ? "" : " (" + said + ")") + at_sun);
      events_.back().drop_kg = left_kg < 1e-6 ? 0.0 : std::min(c.mass_kg, left_kg);
      events_.back().drop_rate_kgps = rate;
    } else {
      mode_.valve_open = true;
      valve_close_at_ = std::max(valve_close_at_, t + c.duration_s);
      record_event(FlightEvent::Kind::valve_open, t, y, "for " + format_number(c.duration_s) + " s" + at_sun);
      events_.back().open_s = c.duration_s;
    }
    restart(t, y);
  }

  // The triggers that can fire in a step starting at t_start.
  const std::vector<Trigger>& armed_triggers(double t_start) {
    armed_.clear();
    if (!mode_.launched) return armed_;
    // Forced and free film-air convection meet at |v - w| = VL (a jump in Q4).
    // Forced convection ends where v - w, of the sign it had, falls to VL: a
    // single root even when a step carries v - w through the whole band
    // (|v - w| - VL would be positive at both ends and hide two).
    armed_.push_back({static_cast<int>(TriggerId::convection), mode_.free_convection,
                      mode_.free_convection ? 0.0 : forced_direction_});
    const bool armed = t_start >= armed_after_;
    if (!mode_.full && armed) armed_.push_back({static_cast<int>(TriggerId::full), true, 0.0});
    if (mode_.full && armed) armed_.push_back({static_cast<int>(TriggerId::slack), false, 0.0});
    if (mode_.ballast_rate_kgps > 0.0) armed_.push_back({static_cast<int>(TriggerId::ballast_end), false, ballast_target_});
    if (scenario_.integration.stop_altitude_m)
      armed_.push_back({static_cast<int>(TriggerId::stop_altitude), true, *scenario_.integration.stop_altitude_m});
    if (fast_ && !summary_.time_to_float_s) armed_.push_back({static_cast<int>(TriggerId::ceiling), false, 0.0});
    // Below the launch site is below the ground: a balloon too heavy to rise
    // (negative free lift) lands at release.
    armed_.push_back({static_cast<int>(TriggerId::landed), false, scenario_.launch.elevation_m});
    // A valve left open (or a leak) lets out nearly all the gas: the balloon
    // falls, its envelope emptying, and the model's shape fits run out before
    // the gas does (QA: random controls, a 4,800 m3 balloon whose valve stayed
    // open for 41 min ended in "the flight state became unphysical" at 2.4 km).
    armed_.push_back({static_cast<int>(TriggerId::gas_exhausted), false, gas_exhausted_fraction * model_.initial_gas_mass_kg()});
    for (std::size_t i = 0; i < controls_.size(); ++i) {
      const PendingControl& pc = controls_[i];
      const int id = static_cast<int>(TriggerId::control_base) + static_cast<int>(i);
      if (pc.fired) continue;
      if (pc.control->at_altitude_m) armed_.push_back({id, true, *pc.control->at_altitude_m});
      // A command at the sunset is armed while the balloon sees the sun (QA -
      // QB > 0 at the step's start, as track_sun left it), at the sunrise
      // while it does not: a night release waits for the next sunset, not
      // the one before it.
      const Control::Sun sun = pc.control->at_sun;
      if (sun != Control::Sun::none && !pc.sun_crossing_s && (sun_g_ > 0.0) == (sun == Control::Sun::sunset))
        armed_.push_back({id, sun == Control::Sun::sunrise, 0.0});
    }
    return armed_;
  }

  // The state component a trigger's condition follows, whose turning points
  // inside a step are checked (-1: none; the condition is monotone in a step
  // or depends on several components).
  static int watched_component(const Trigger& tr) {
    switch (static_cast<TriggerId>(std::min(tr.id, static_cast<int>(TriggerId::control_base)))) {
      case TriggerId::convection:
      case TriggerId::ceiling: return kVelocity;
      case TriggerId::full: return kVolume;
      case TriggerId::stop_altitude:
      case TriggerId::landed:
      case TriggerId::control_base: return kAltitude;
      case TriggerId::slack:
      case TriggerId::ballast_end:
      case TriggerId::gas_exhausted: return -1;
    }
    return -1;
  }

  double evaluate(const Trigger& tr, double t, const StateVector& y) const {
    switch (static_cast<TriggerId>(std::min(tr.id, static_cast<int>(TriggerId::control_base)))) {
      case TriggerId::convection:
        if (tr.param == 0.0) return model_.convection_switch(t, y, true);
        return tr.param * model_.relative_air_velocity_mps(t, y) -
               scenario_.model.heat.effective_zero_velocity_mps;
      case TriggerId::full: return y[kVolume] - model_.max_volume_m3(y[kSuspendedMass]);
      case TriggerId::slack: {
        // Venting ends when the gas pressure falls below ambient (oracle README
        // F1) and a slack bubble would shrink: at the ceiling, where both
        // vanish together, this keeps the balloon from flickering in and out.
        // While the gas is above ambient only the sign matters (g > 0) and the
        // slack derivatives are not needed; the roots stay those of the max.
        const double pa = model_.ambient_pressure_Pa(y[kAltitude]);
        const double overpressure = y[kOverpressure] / pa;
        if (overpressure > 0.0) return overpressure;
        FlightMode slack = mode_;
        slack.full = false;
        StateVector dy;
        model_.derivatives(t, y, slack, dy);
        return std::max(overpressure, dy[kVolume] / y[kVolume]);
      }
      case TriggerId::ballast_end: return y[kSuspendedMass] - tr.param - 1e-9;
      case TriggerId::stop_altitude: return y[kAltitude] - tr.param;
      // The balloon stops rising through its air (a vertical wind's pause in
      // the ground speed is no ceiling: QA, "float at 7776 m after 1272 s").
      case TriggerId::ceiling: return ceiling_condition(t, y);
      case TriggerId::landed: return y[kAltitude] - tr.param;
      case TriggerId::gas_exhausted: return y[kGasMass] - tr.param;
      case TriggerId::control_base: {
        const PendingControl& pc = controls_[static_cast<std::size_t>(tr.id - static_cast<int>(TriggerId::control_base))];
        if (pc.control->at_sun != Control::Sun::none) return sun_height(t, y);
        return pc.control->when_descending && pc.above ? tr.param - y[kAltitude] : y[kAltitude] - tr.param;
      }
    }
    return 0.0;
  }

  // The ceiling's condition, below zero where the balloon tops out (see
  // fire): it no longer rises through its air, it is at rest and it does not
  // accelerate upwards. Its acceleration is only needed where the first two
  // hold. The condition was once the speed through the air alone, checked
  // for the rest when it fell below zero: where the air outran a balloon
  // under way (an updraft at release, or at 17 km), it stayed below zero,
  // fired at every step, and ended the flight in "the flight's events fired
  // more than 100 times within 10 s".
  double ceiling_condition(double t, const StateVector& y) const {
    const double moving = std::max(model_.relative_air_velocity_mps(t, y), std::abs(y[kVelocity]) - ceiling_speed_mps);
    if (moving > 0.0) return moving;
    StateVector dy;
    model_.derivatives(t, y, mode_, dy);
    return dy[kVelocity] > 0.0 ? dy[kVelocity] : moving;
  }

  // Applies the trigger that fired at (t, y); true if the flight stops.
  bool fire(int id, double t, StateVector& y) {
    switch (static_cast<TriggerId>(id)) {
      case TriggerId::full:
        mode_.full = true;
        // The volume is pinned at VT and the gas pressure, which in the slack
        // state only follows the air, starts from ambient (oracle README F2).
        y[kVolume] = model_.max_volume_m3(y[kSuspendedMass]);
        y[kOverpressure] = 0.0;
        armed_after_ = t + hysteresis_s;
        record_event(FlightEvent::Kind::full, t, y);
        // The first fill is the float, unless a ceiling well below it came
        // first: a balloon that stalls at night near the tropopause, sinks,
        // and climbs at sunrise to fill 15 km higher floats there, not at
        // the stall (its summary once read "float: 17369 m after 1.41 h,
        // envelope full").
        if (!summary_.time_to_float_s ||
            (!summary_.envelope_full && float_at_ceiling_ &&
             y[kAltitude] - *summary_.float_altitude_m > stall_fraction * (y[kAltitude] - scenario_.launch.elevation_m))) {
          if (summary_.time_to_float_s) {
            summary_.min_ascent_rate_mps = std::min(summary_.min_ascent_rate_mps, rates_past_ceiling_[0]);
            summary_.max_ascent_rate_mps = std::max(summary_.max_ascent_rate_mps, rates_past_ceiling_[1]);
          }
          set_float(t, y);
        }
        summary_.envelope_full = true;
        return false;
      case TriggerId::slack:
        // Venting ends when the gas pressure falls below ambient (oracle README F1).
        mode_.full = false;
        armed_after_ = t + hysteresis_s;
        record_event(FlightEvent::Kind::slack, t, y);
        return false;
      case TriggerId::convection:
        mode_.free_convection = !mode_.free_convection;
        set_forced_direction(t, y);
        return false;
      case TriggerId::ballast_end:
        mode_.ballast_rate_kgps = 0.0;
        record_event(FlightEvent::Kind::ballast_end, t, y);
        return false;
      case TriggerId::stop_altitude:
        finish_with("stop_altitude", FlightEvent::Kind::stop_altitude, t, y);
        return true;
      case TriggerId::landed:
        finish_with("landed", FlightEvent::Kind::landed, t, y);
        return true;
      case TriggerId::gas_exhausted:
        finish_with("gas_exhausted", FlightEvent::Kind::gas_exhausted, t, y);
        return true;
      case TriggerId::ceiling: {
        // The first ascent tops out without filling the envelope (its
        // condition, ceiling_condition): it no longer rises through its air,
        // it is at rest (within ceiling_speed_mps) and, with no drag, heavier
        // than the air it displaces (dv/dt <= 0). A balloon only carried
        // along by a strong updraft, its gas supercooled by the climb, is no
        // ceiling (QA: 4.5 m/s over 30 min stalled it at 19 km, climbing at
        // 4 m/s, and the summary called that float).
        set_float(t, y);
        float_at_ceiling_ = true;
        return false;
      }
      case TriggerId::control_base: break;
    }
    PendingControl& pc = controls_[static_cast<std::size_t>(id - static_cast<int>(TriggerId::control_base))];
    if (const Control::Sun sun = pc.control->at_sun; sun != Control::Sun::none) {
      // The balloon's sunset or sunrise: each command waiting for it is due
      // now, or after its delay. One trigger fires for them all: past the
      // crossing, the others are no longer armed (a second command at the
      // same sunset once never came).
      bool restarted = false;
      for (PendingControl& other : controls_) {
        if (other.fired || other.sun_crossing_s || other.control->at_sun != sun) continue;
        other.sun_crossing_s = t;
        other.due_s = t + other.control->delay_s;
        if (other.control->delay_s > 0.0) continue;
        if (!restarted) restart(t, y);
        restarted = true;
        start_control(other, t);
      }
      if (restarted) y = integrator_.y();
      return false;
    } else if (pc.control->when_descending && !pc.above) {
      // Up through the altitude: from here the command waits for the way down.
      pc.above = true;
      return false;
    }
    restart(t, y);
    start_control(pc, t);
    y = integrator_.y();
    return false;
  }

  // Ends the flight when events come in a storm (event_storm_count above).
  void count_towards_storm(int id, double t, const StateVector& y) {
    if (!(t - storm_start_s_ <= event_storm_window_s)) {
      storm_start_s_ = t;
      storm_events_ = 0;
    }
    if (++storm_events_ <= event_storm_count) return;
    const bool convection = id == static_cast<int>(TriggerId::convection);
    throw ModelError(std::string(convection ? "the film-air convection switched between free and forced"
                                            : "the flight's events fired") +
                     " more than " + std::to_string(event_storm_count) + " times within " +
                     format_number(event_storm_window_s) + " s of flight time at t = " + format_number(t) +
                     " s, altitude " + format_number(y[kAltitude]) + " m: " +
                     (convection ? "the balloon's speed through the air stays at the switch, |v - w| = VL (check "
                                   "model.drag and model.heat_transfer.effective_zero_velocity_mps)"
                                 : "the flight hovers at a switch"));
  }

  // The sign of v - w while the film-air convection is forced.
  void set_forced_direction(double t, const StateVector& y) {
    forced_direction_ = model_.relative_air_velocity_mps(t, y) < 0.0 ? -1.0 : 1.0;
  }

  void set_float(double t, const StateVector& y) {
    summary_.time_to_float_s = t;
    summary_.float_altitude_m = y[kAltitude];
  }

  void track(double t, const StateVector& y) {
    if (y[kAltitude] > summary_.max_altitude_m) {
      summary_.max_altitude_m = y[kAltitude];
      summary_.max_altitude_time_s = t;
      if (!summary_.above_atmosphere && y[kAltitude] > atmosphere_top_m_)
        summary_.above_atmosphere = FlightSummary::AboveAtmosphere{atmosphere_top_m_, atmosphere_top_K_, t};
    }
    if (!mode_.launched) return;
    const double v = y[kVelocity];
    if (v > 1.0) fast_ = true;
    if (summary_.time_to_float_s) {
      // Past a ceiling, the rates until the fill, which count if the fill
      // turns out to be the float (the ceiling only a stall).
      if (float_at_ceiling_ && !summary_.envelope_full) {
        rates_past_ceiling_[0] = std::min(rates_past_ceiling_[0], v);
        rates_past_ceiling_[1] = std::max(rates_past_ceiling_[1], v);
      }
      return;
    }
    // The rates from 120 s after release, past the launch transient; until
    // then those since release, which a flight stopped sooner keeps (it once
    // reported 0 to 0 m/s for a balloon 380 m up after 100 s).
    if (t >= ascent_window_start_s && !window_started_) {
      summary_.max_ascent_rate_mps = summary_.min_ascent_rate_mps = v;
      window_started_ = true;
    }
    summary_.max_ascent_rate_mps = std::max(summary_.max_ascent_rate_mps, v);
    summary_.min_ascent_rate_mps = std::min(summary_.min_ascent_rate_mps, v);
  }

  // A sunset or sunrise at the balloon since the last step's end: where QA
  // crosses QB at its altitude, located in this step's dense output.
  void track_sun(double t, const StateVector& y) {
    if (!mode_.launched || t <= sun_t_) return;
    const double g = sun_height(t, y);
    if ((g > 0.0) != (sun_g_ > 0.0)) {
      auto height = [&](double tt) { return sun_height(tt, integrator_.dense(tt)); };
      const double tc = locate_root(height, sun_t_, t, sun_g_, g, 1e-3);
      summary_.sunsets_and_sunrises.push_back({g > 0.0, tc, integrator_.dense(tc)[kAltitude]});
    }
    sun_t_ = t;
    sun_g_ = g;
  }

  // QA - QB: the sun's height above the horizon seen from the balloon's
  // altitude, in cosines of the zenith angle (positive by day).
  double sun_height(double t, const StateVector& y) const {
    return model_.solar_clock().cos_zenith(t) - horizon_cos_zenith(y[kAltitude]);
  }

  void check_finite(double t, const StateVector& y) const {
    if (!y.allFinite() || y[kGasMass] <= 0.0 || y[kVolume] <= 0.0 || y[kGasTemperature] <= 0.0 ||
        y[kFilmTemperature] <= 0.0)
      throw ModelError("the flight state became unphysical at t = " + format_number(t) + " s, altitude " +
                       format_number(y[kAltitude]) + " m (check the inputs)");
    // No balloon, nor a payload falling from one, comes near the speed of
    // sound: a speed beyond it is a drag law the integrator ran away on
    // (CD with Re^5 pinning the balloon: 1.07e8 m/s 0.17 s after release,
    // then "landed" there, once a last bit of the sun had moved).
    if (std::abs(y[kVelocity]) > 1000.0)
      throw ModelError("the balloon's speed reached " + format_number(y[kVelocity]) + " m/s at t = " +
                       format_number(t) + " s, altitude " + format_number(y[kAltitude]) +
                       " m, far beyond any balloon's (check model.drag)");
  }

  void record_event(FlightEvent::Kind kind, double t, const StateVector& y, std::string description = {}) {
    events_.push_back({kind, t, y[kAltitude], std::move(description), {}, {}, {}});
  }

  const FlightModel& model_;
  const Scenario& scenario_;
  SimulationOptions options_;
  Trajectory trajectory_;
  FlightMode mode_;
  AdaptiveIntegrator<kStateSize, kJacobianColumns, FlightSystem> integrator_;
  std::vector<Trigger> armed_;
  TriggerValues previous_, current_;  // trigger values at the end of the last step, and of this one
  std::vector<double> samples_;
  std::size_t next_sample_ = 0;
  // The state at the start of the step being taken: the last one known sound
  // (a step that fails, or ends in a state check_finite refuses, is not).
  double sound_t_ = 0.0;
  StateVector sound_y_ = StateVector::Zero();
  std::vector<PendingControl> controls_;
  std::vector<FlightEvent> events_;
  FlightSummary summary_;
  double stop_time_ = 0.0;
  double payload_ = 0.0;
  double initial_suspended_ = 0.0;
  double ballast_target_ = 0.0;
  double valve_close_at_ = -1.0;
  double armed_after_ = -std::numeric_limits<double>::infinity();
  double forced_direction_ = 1.0;
  // The last step's end and QA - QB there, for the sunsets and sunrises.
  double sun_t_ = std::numeric_limits<double>::infinity();
  double sun_g_ = 0.0;
  int last_event_id_ = -1;  // the trigger that fired last, and when
  double last_event_time_ = -std::numeric_limits<double>::infinity();
  double storm_start_s_ = -std::numeric_limits<double>::infinity();  // events counted since, towards a storm
  int storm_events_ = 0;
  bool released_ = false;
  bool fast_ = false;
  bool window_started_ = false;
  bool float_at_ceiling_ = false;  // the float so far is a ceiling's, not a fill's
  double atmosphere_top_m_ = 0.0;  // the atmosphere's top level, geometric
  double atmosphere_top_K_ = 0.0;  // and its temperature, held above it
  // The lowest and highest rate since that ceiling.
  std::array<double, 2> rates_past_ceiling_{std::numeric_limits<double>::infinity(),
                                            -std::numeric_limits<double>::infinity()};
  bool finished_ = false;
  long steps_taken_ = 0;
  bool restarted_full_ = false;  // the last restart was of a full balloon
  std::string termination_;
};

struct FlightRun::Snapshot {
  FlightRun::Impl::Progress progress;
};

FlightRun::FlightRun(const FlightModel& model, const SimulationOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {}
FlightRun::~FlightRun() = default;
FlightRun::FlightRun(FlightRun&&) noexcept = default;
void FlightRun::advance_to(double flight_time_s) { impl_->advance_to(flight_time_s); }
double FlightRun::time() const { return impl_->time(); }
const StateVector& FlightRun::state() const { return impl_->state(); }
const FlightMode& FlightRun::mode() const { return impl_->mode(); }
bool FlightRun::finished() const { return impl_->finished(); }
std::shared_ptr<const FlightRun::Snapshot> FlightRun::snapshot() const {
  return std::make_shared<const Snapshot>(Snapshot{impl_->progress()});
}
void FlightRun::restore(const Snapshot& s) { impl_->restore(s.progress); }
SimulationResult FlightRun::finish() { return impl_->finish(); }

SimulationResult simulate(const FlightModel& model, const SimulationOptions& options) {
  return FlightRun(model, options).finish();
}

}  // namespace ascent
