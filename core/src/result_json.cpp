#include "ascent/result_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "ascent/effects.hpp"
#include "ascent/error.hpp"
#include "ascent/scenario_json.hpp"

namespace ascent {

using nlohmann::ordered_json;

namespace {
ordered_json optional(const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); }
}  // namespace

ordered_json summary_to_json(const SimulationResult& r) {
  const FlightSummary& s = r.summary;
  ordered_json events = ordered_json::array();
  for (const FlightEvent& e : r.events) {
    ordered_json ej = {{"kind", event_name(e.kind)}, {"time_s", e.time_s}, {"altitude_m", e.altitude_m}};
    if (!e.description.empty()) ej["description"] = e.description;
    if (e.drop_kg) ej["drop_kg"] = *e.drop_kg;
    if (e.drop_rate_kgps) ej["drop_rate_kgps"] = *e.drop_rate_kgps;
    if (e.open_s) ej["open_s"] = *e.open_s;
    events.push_back(ej);
  }
  ordered_json oscillations = ordered_json::array();
  for (const Oscillation& o : float_oscillations(r.events))
    oscillations.push_back({{"first_event", o.begin},
                            {"last_event", o.end - 1},
                            {"count", o.count()},
                            {"time_s", o.time_s},
                            {"to_time_s", o.to_time_s},
                            {"lowest_m", o.lowest_m},
                            {"highest_m", o.highest_m}});
  ordered_json controls_not_done = ordered_json::array();
  for (const FlightSummary::ControlNotDone& c : s.controls_not_done)
    controls_not_done.push_back({{"index", c.index},
                                 {"reason", c.reason},
                                 {"effect", c.effect.empty() ? ordered_json() : ordered_json(c.effect)}});
  ordered_json sun_crossings = ordered_json::array();
  for (const FlightSummary::SunCrossing& c : s.sunsets_and_sunrises)
    sun_crossings.push_back({{"kind", c.sunrise ? "sunrise" : "sunset"}, {"time_s", c.time_s}, {"altitude_m", c.altitude_m}});
  return {{"time_to_float_s", optional(s.time_to_float_s)},
          {"float_altitude_m", optional(s.float_altitude_m)},
          {"reached_float", s.reached_float},
          {"envelope_full", s.envelope_full},
          {"max_ascent_rate_mps", s.max_ascent_rate_mps},
          {"min_ascent_rate_mps", s.min_ascent_rate_mps},
          {"max_altitude_m", s.max_altitude_m},
          {"max_altitude_time_s", s.max_altitude_time_s},
          {"gas_vented_kg", s.gas_vented_kg},
          {"ballast_used_kg", s.ballast_used_kg},
          {"initial_gas_mass_kg", s.initial_gas_mass_kg},
          {"final_time_s", s.final_time_s},
          {"final_altitude_m", s.final_altitude_m},
          {"termination", s.termination},
          {"controls_not_done", controls_not_done},
          {"sun_at_release",
           {{"greenwich_hour_angle_deg", s.sun_at_release.greenwich_hour_angle_deg},
            {"declination_deg", s.sun_at_release.declination_deg},
            {"elevation_deg", s.sun_elevation_at_release_deg},
            {"local_solar_time_h", s.local_solar_time_at_release_h}}},
          {"sunsets_and_sunrises", sun_crossings},
          {"above_atmosphere",
           s.above_atmosphere ? ordered_json{{"top_m", s.above_atmosphere->top_m},
                                             {"top_temperature_K", s.above_atmosphere->top_temperature_K},
                                             {"time_s", s.above_atmosphere->time_s}}
                              : ordered_json()},
          {"events", events},
          {"float_oscillations", oscillations},
          {"integration",
           {{"steps", r.stats.accepted}, {"rejected_steps", r.stats.rejected}, {"evaluations", r.stats.evaluations}}}};
}

namespace {
ordered_json metrics_to_json(const ComparisonMetrics& m) {
  return {{"points", m.points},
          {"rmse_altitude_m", m.rmse_altitude_m},
          {"max_abs_altitude_error_m", m.max_abs_altitude_error_m},
          {"mean_altitude_error_m", m.mean_altitude_error_m},
          {"rmse_ascent_rate_mps", m.rmse_ascent_rate_mps},
          {"float_altitude_error_m", optional(m.float_altitude_error_m)},
          {"time_to_float_error_s", optional(m.time_to_float_error_s)},
          {"rmse_gas_temperature_K", optional(m.rmse_gas_temperature_K)},
          {"rmse_film_temperature_K", optional(m.rmse_film_temperature_K)}};
}

ordered_json float_to_json(const std::optional<FloatPoint>& f) {
  if (!f) return nullptr;
  return {{"time_s", f->time_s}, {"altitude_m", f->altitude_m}};
}
}  // namespace

ordered_json comparison_to_json(const Comparison& c, bool with_series) {
  ordered_json segments = ordered_json::array();
  for (const SegmentStats& s : c.segments)
    segments.push_back({{"kind", s.kind},
                        {"name", s.name},
                        {"points", s.points},
                        {"rmse_altitude_m", s.rmse_altitude_m},
                        {"mean_altitude_error_m", s.mean_altitude_error_m},
                        {"rmse_ascent_rate_mps", s.rmse_ascent_rate_mps},
                        {"first_time_s", s.first_time_s},
                        {"last_time_s", s.last_time_s}});
  ordered_json spans = ordered_json::array();
  for (const ExceedanceSpan& e : c.exceedances)
    spans.push_back({{"start_s", e.start_s},
                     {"end_s", e.end_s},
                     {"max_abs_error_m", e.max_abs_error_m},
                     {"mean_error_m", e.mean_error_m}});
  ordered_json j = {{"metrics", metrics_to_json(c.metrics)},
                    {"noise_m", c.noise_m},
                    {"segments", segments},
                    {"exceedances", spans},
                    {"measured_float", float_to_json(c.measured_float)},
                    {"model_float", float_to_json(c.model_float)},
                    {"notes", c.notes},
                    {"release", nullptr},
                    {"model_failure", nullptr}};
  if (c.release)
    j["release"] = {{"time_s", c.release->time_s},
                    {"standard_error_s", c.release->standard_error_s},
                    {"earliest_s", c.release->earliest_s},
                    {"latest_s", c.release->latest_s},
                    {"at_bound", c.release->at_bound}};
  if (c.model_failure)
    j["model_failure"] = {{"code", c.model_failure->code},
                          {"message", c.model_failure->message},
                          {"time_s", c.model_failure->time_s},
                          {"altitude_m", c.model_failure->altitude_m},
                          {"points_after", c.model_failure->points_after}};
  if (with_series)
    j["series"] = {{"time_s", c.time_s},
                   {"measured_altitude_m", c.measured_altitude_m},
                   {"model_altitude_m", c.model_altitude_m},
                   {"altitude_error_m", c.altitude_error_m},
                   {"measured_rate_mps", c.measured_rate_mps},
                   {"model_rate_mps", c.model_rate_mps}};
  if (with_series && !c.measured_superheat_K.empty()) {
    ordered_json superheat = ordered_json::array();  // null where the record has no gas reading
    for (double v : c.measured_superheat_K) superheat.push_back(std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr));
    j["series"]["measured_superheat_K"] = superheat;
  }
  return j;
}

ordered_json drag_fit_to_json(const DragFit& f) {
  const auto value = [](const FittedValue& v) { return ordered_json{{"value", v.value}, {"sigma", v.standard_error}}; };
  ordered_json terms = ordered_json::array();
  for (const DragTerm& t : f.model.terms)
    terms.push_back({{"coefficient", t.coefficient},
                     {"reynolds_exponent", t.reynolds_exponent},
                     {"froude_exponent", t.froude_exponent},
                     {"fractional_volume_exponent", t.fractional_volume_exponent}});
  return {{"method", f.method},
          {"segment", f.segment},
          {"points", f.points},
          {"offset", value(f.offset)},
          {"coefficient", value(f.coefficient)},
          {"reynolds_exponent", value(f.reynolds_exponent)},
          {"froude_exponent", value(f.froude_exponent)},
          {"fractional_volume_exponent", value(f.fractional_volume_exponent)},
          {"r_squared", f.r_squared},
          {"rms_residual", f.rms_residual},
          {"variance_explained", f.variance_explained},
          {"unique_variance", f.unique_variance},
          {"dominant_group", f.dominant_group},
          {"drag", {{"kind", "power_sum"}, {"terms", terms}}},
          {"warnings", f.warnings}};
}

ordered_json inversion_to_json(const DragInversion& inv, const std::vector<DragFit>& fits) {
  ordered_json intervals = ordered_json::array();
  for (const DragInterval& i : inv.intervals)
    intervals.push_back({{"t0_s", i.t0_s},
                         {"t1_s", i.t1_s},
                         {"reynolds_number", i.reynolds_number},
                         {"froude_number", i.froude_number},
                         {"fractional_volume", i.fractional_volume},
                         {"drag_coefficient", i.drag_coefficient},
                         {"closure_error_m", i.closure_error_m},
                         {"altitude_gain_m", i.altitude_gain_m},
                         {"above_tropopause", i.above_tropopause},
                         {"converged", i.converged}});
  ordered_json f = ordered_json::array();
  for (const DragFit& fit : fits) f.push_back(drag_fit_to_json(fit));
  ordered_json j = {{"intervals", intervals}, {"fits", f}};
  if (!inv.stopped.empty()) j["stopped"] = inv.stopped;
  return j;
}

ordered_json diagnosis_to_json(const Diagnosis& d) {
  ordered_json effects = ordered_json::array();
  for (const EffectDiagnosis& e : d.effects) {
    ordered_json params = ordered_json::object();
    for (const FittedParameter& p : e.params)
      params[p.name] = {{"value", p.value},
                        {"sigma", p.sigma},
                        {"nominal", p.nominal},
                        {"unit", p.unit},
                        {"at_bound", p.at_bound.empty() ? ordered_json(nullptr) : ordered_json(p.at_bound)},
                        {"bound_stops_fit", p.at_bound.empty() ? ordered_json(nullptr) : ordered_json(p.bound_stops_fit)}};
    ordered_json applied = ordered_json::array();
    for (const AppliedEffect& a : e.applied) applied.push_back({{"id", a.id}, {"params", a.params}});
    effects.push_back({{"id", e.id},
                       {"members", e.members},
                       {"title", e.title},
                       {"significant", e.significant},
                       {"explains_residual", e.explains_residual},
                       {"rmse_before_m", e.rmse_before_m},
                       {"rmse_after_m", e.rmse_after_m},
                       {"reduction", e.reduction},
                       {"bic_delta", e.bic_delta},
                       {"residual_correlation", e.residual_correlation},
                       {"effective_points", e.effective_points ? ordered_json(*e.effective_points) : ordered_json()},
                       {"effective_bic_delta", e.effective_bic_delta ? ordered_json(*e.effective_bic_delta) : ordered_json()},
                       {"params", params},
                       {"applied", applied},
                       {"reason", e.reason},
                       {"sun_control", e.sun_control ? control_to_json(*e.sun_control) : ordered_json()},
                       {"physics", e.physics},
                       {"simulations", e.simulations}});
  }
  ordered_json correlations = ordered_json::array();
  for (const ResidualCorrelation& c : d.correlations)
    correlations.push_back({{"variable", c.variable}, {"r", c.r}, {"words", c.words}});
  return {{"metrics", metrics_to_json(d.baseline.metrics)},
          {"noise_m", d.noise_m},
          {"model_accuracy_m", d.model_accuracy_m},
          {"tolerance_m", d.tolerance_m},
          {"effects", effects},
          {"explained_by", d.explained_by ? ordered_json(*d.explained_by) : ordered_json(nullptr)},
          {"also_explained_by", d.also_explained_by},
          {"why", d.why},
          {"correlations", correlations},
          {"notes", d.baseline.notes},
          {"simulations", d.simulations}};
}

ordered_json effect_catalog_to_json(const Scenario& scenario) {
  // One more effect is read against the scenario's own effects applied (an
  // albedo of 0.3 in the model is the nominal of another); with an effect the
  // scenario itself gets wrong, which its run reports, against the scenario as given.
  Scenario base = scenario;
  try {
    base = with_effects_applied(scenario);
  } catch (const InputError&) {
  }
  ordered_json list = ordered_json::array();
  for (const auto& e : effect_catalog()) {
    ordered_json params = ordered_json::array();
    for (const EffectParameter& p : e->parameters(base))
      params.push_back({{"name", p.name}, {"unit", p.unit}, {"nominal", p.nominal}, {"lower", p.lower},
                        {"upper", p.upper}, {"meaning", p.meaning}});
    list.push_back({{"id", e->id()}, {"title", e->title()}, {"physics", e->physics()}, {"params", params}});
  }
  return list;
}

}  // namespace ascent
