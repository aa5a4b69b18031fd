// Physics outside the seed's model that an effect (effects.hpp) adds to the
// equations of motion: each hook defaults to "no change". A Perturbation
// sees the instantaneous flight state and returns its contribution.
#pragma once

namespace ascent {

struct PerturbationContext {
  double time_s;
  double altitude_m;
  double velocity_mps;          // balloon velocity over the ground
  double air_density_kgpm3;
  double gas_mass_kg;
  double volume_m3;
  double fractional_volume;
  double reynolds_number;
  double froude_number;
  double cos_zenith;
  bool launched;
  bool full;
};

class Perturbation {
 public:
  virtual ~Perturbation() = default;
  // Vertical wind, m/s upward; the drag and convection see v - w. It may
  // read only the time, the altitude and the velocity: the convection switch
  // asks for it without the rest, and Re and Fr depend on it.
  virtual double vertical_air_velocity_mps(const PerturbationContext&) const { return 0.0; }
  // Multiplies the drag coefficient of the drag model.
  virtual double drag_coefficient_factor(const PerturbationContext&) const { return 1.0; }
  // Mass carried that the scenario's loads do not list (water or ice on the
  // film), kg (>= 0): it adds to the weight and the inertia of Eq. (1).
  virtual double carried_mass_kg(const PerturbationContext&) const { return 0.0; }
  // Lifting gas lost through the film or seams, kg/s (>= 0).
  virtual double gas_loss_kgps(const PerturbationContext&) const { return 0.0; }
  // Heat added to the gas / the film, W.
  virtual double gas_heat_W(const PerturbationContext&) const { return 0.0; }
  virtual double film_heat_W(const PerturbationContext&) const { return 0.0; }
};

}  // namespace ascent
