// The effect catalog: one line per effect.
#include <algorithm>
#include <cmath>

#include "ascent/effects.hpp"
#include "ascent/error.hpp"
#include "ascent/scenario.hpp"

namespace ascent {

std::unique_ptr<Effect> make_drag_scale_effect();
std::unique_ptr<Effect> make_drag_froude_effect();
std::unique_ptr<Effect> make_drag_reynolds_effect();
std::unique_ptr<Effect> make_drag_fractional_volume_effect();
std::unique_ptr<Effect> make_added_mass_effect();
std::unique_ptr<Effect> make_gas_ir_effect();
std::unique_ptr<Effect> make_solar_absorption_effect();
std::unique_ptr<Effect> make_albedo_effect();
std::unique_ptr<Effect> make_film_ir_effect();
std::unique_ptr<Effect> make_film_ir_absorption_effect();
std::unique_ptr<Effect> make_film_ir_emission_effect();
std::unique_ptr<Effect> make_gas_film_convection_effect();
std::unique_ptr<Effect> make_film_air_convection_effect();
std::unique_ptr<Effect> make_film_mass_effect();
std::unique_ptr<Effect> make_free_lift_effect();
std::unique_ptr<Effect> make_payload_mass_effect();
std::unique_ptr<Effect> make_balloon_mass_effect();
std::unique_ptr<Effect> make_air_temperature_effect();
std::unique_ptr<Effect> make_tropopause_effect();
std::unique_ptr<Effect> make_launch_pressure_effect();
std::unique_ptr<Effect> make_ballast_drop_effect();
std::unique_ptr<Effect> make_gas_leak_effect();
std::unique_ptr<Effect> make_vertical_air_motion_effect();
std::unique_ptr<Effect> make_venting_energy_effect();
std::unique_ptr<Effect> make_reflected_solar_at_night_effect();

const std::vector<std::unique_ptr<Effect>>& effect_catalog() {
  static const std::vector<std::unique_ptr<Effect>> catalog = [] {
    std::vector<std::unique_ptr<Effect>> c;
    c.push_back(make_drag_scale_effect());
    c.push_back(make_drag_froude_effect());
    c.push_back(make_drag_reynolds_effect());
    c.push_back(make_drag_fractional_volume_effect());
    c.push_back(make_added_mass_effect());
    c.push_back(make_gas_ir_effect());
    c.push_back(make_solar_absorption_effect());
    c.push_back(make_albedo_effect());
    c.push_back(make_film_ir_effect());
    c.push_back(make_film_ir_absorption_effect());
    c.push_back(make_film_ir_emission_effect());
    c.push_back(make_gas_film_convection_effect());
    c.push_back(make_film_air_convection_effect());
    c.push_back(make_film_mass_effect());
    c.push_back(make_free_lift_effect());
    c.push_back(make_payload_mass_effect());
    c.push_back(make_balloon_mass_effect());
    c.push_back(make_air_temperature_effect());
    c.push_back(make_tropopause_effect());
    c.push_back(make_launch_pressure_effect());
    c.push_back(make_ballast_drop_effect());
    c.push_back(make_gas_leak_effect());
    c.push_back(make_vertical_air_motion_effect());
    c.push_back(make_venting_energy_effect());
    c.push_back(make_reflected_solar_at_night_effect());
    return c;
  }();
  return catalog;
}

const Effect& find_effect(const std::string& id, const std::string& field) {
  for (const auto& e : effect_catalog())
    if (e->id() == id) return *e;
  std::string ids;
  for (const auto& e : effect_catalog()) ids += (ids.empty() ? "" : ", ") + e->id();
  throw InputError(field, "unknown effect " + quoted(id) + " (known: " + ids + ")");
}

Scenario with_effects_applied(const Scenario& s) {
  Scenario out = s;
  for (std::size_t i = 0; i < s.model.effects.size(); ++i) {
    const std::string field = "model.effects[" + std::to_string(i) + "]";
    const Effect& effect = find_effect(s.model.effects[i].id, field + ".id");
    effect.configure(effect_values(effect, s.model.effects[i], out, field), out);
  }
  return out;
}

void Effect::configure(const std::vector<double>&, Scenario&) const {}

std::vector<std::shared_ptr<const Perturbation>> Effect::perturbations(const std::vector<double>&) const { return {}; }

std::vector<std::vector<double>> grid_starts(double from, double to, double step) {
  std::vector<std::vector<double>> starts;
  const long n = std::lround((to - from) / step);
  for (long i = 0; i <= n; ++i) starts.push_back({from + static_cast<double>(i) * step});
  return starts;
}

std::vector<std::vector<double>> geometric_starts(double also, double first, double last, double ratio) {
  std::vector<std::vector<double>> starts{{also}};
  for (double v = first; v <= last * (1.0 + 1e-9); v *= ratio) starts.push_back({v});
  return starts;
}

std::vector<double> effect_values(const Effect& effect, const AppliedEffect& applied, const Scenario& scenario,
                                  const std::string& field) {
  const std::vector<EffectParameter> params = effect.parameters(scenario);
  std::vector<double> values;
  for (const EffectParameter& p : params) {
    const auto it = applied.params.find(p.name);
    const double v = it == applied.params.end() ? p.nominal : it->second;
    require_range(field + ".params." + p.name, v, p.lower, p.upper, p.unit.c_str());
    values.push_back(v);
  }
  for (const auto& entry : applied.params) {
    const std::string& name = entry.first;
    const bool known = std::any_of(params.begin(), params.end(), [&](const EffectParameter& p) { return p.name == name; });
    if (!known) {
      std::string names;
      for (const EffectParameter& p : params) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError(field + ".params." + name, "is not a parameter of " + effect.id() + " (parameters: " + names + ")");
    }
  }
  return values;
}

}  // namespace ascent
