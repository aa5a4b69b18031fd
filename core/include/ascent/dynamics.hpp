// The flight-performance model of Section 2.1: eight differential equations
// for the slack balloon (Eqs. 1-8) and, once the envelope is full, the
// venting balloon (Eqs. 5a-8a). FlightModel is a scenario prepared for
// integration: validated, with its atmosphere, envelope and sun built.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "ascent/atmosphere.hpp"
#include "ascent/envelope.hpp"
#include "ascent/heat_transfer.hpp"
#include "ascent/perturbation.hpp"
#include "ascent/scenario.hpp"
#include "ascent/sun.hpp"

namespace ascent {

// The seed's Y(1..8) plus the vented-gas tally. The gas pressure Pg is carried
// as its excess over the air's pressure at the balloon, Pg - Pa(Z): at float
// the ducts vent on a few hundredths of a pascal out of a thousand, which an
// absolute Pg would hold only to its relative tolerance.
enum StateIndex : int {
  kVelocity = 0,       // v, m/s (Eq. 1)
  kSuspendedMass,      // W, payload + ballast, kg (Eq. 2)
  kAltitude,           // Z, geometric above MSL, m (Eq. 3)
  kFilmTemperature,    // Tf, K (Eq. 4)
  kGasMass,            // Wg, kg (Eqs. 5, 5a)
  kGasTemperature,     // Tg, K (Eqs. 6, 6a)
  kVolume,             // V, m^3 (Eqs. 7, 7a)
  kOverpressure,       // Pg - Pa(Z), Pa: Eqs. (8, 8a) less the air's change (see above)
  kVentedGas,          // gas that has left through ducts, valve or leaks, kg
  kStateSize
};
using StateVector = Eigen::Matrix<double, kStateSize, 1>;

// The discrete part of the state: which equations apply.
struct FlightMode {
  bool launched = false;        // false during the thermal stabilisation (no vertical motion)
  bool full = false;            // the envelope is full and the ducts may vent (Eqs. 5a-8a)
  bool valve_open = false;      // EV-13 apex valve
  double ballast_rate_kgps = 0.0;
  bool free_convection = false; // film-air convection is free: |v - w| below VL (Section 2.2.4.1)
};

// Everything the equations compute on the way, for output and tests.
struct Diagnostics {
  AirState air;
  double max_volume_m3;
  EnvelopeState envelope;
  double ir_area_m2;               // SR
  double specific_lift_kgpm3;      // BE
  double apex_differential_Pa;     // PG = DH*BE
  double relative_speed_mps;       // v - w, or the ground wind before release
  double vertical_air_velocity_mps;
  double reynolds_number;
  double froude_number;
  double drag_coefficient;
  double drag_N;
  double buoyancy_N;
  double weight_N;
  double gas_density_kgpm3;
  SolarEnvironment sun;
  HeatRates heat;
  double duct_flow_m3ps;
  double valve_flow_m3ps;
  double gas_loss_kgps;
};

class FlightModel {
 public:
  explicit FlightModel(const Scenario& scenario);

  StateVector initial_state() const;

  // The right-hand side D[.] of Eqs. (1)-(8) or (1)-(4), (5a)-(8a).
  void derivatives(double t, const StateVector& y, const FlightMode& mode, StateVector& dy,
                   Diagnostics* diagnostics = nullptr) const;

  // Pa(z) - the ambient pressure the full balloon's gas pressure is compared with.
  double ambient_pressure_Pa(double altitude_m) const { return atmosphere_.pressure_Pa(altitude_m); }
  double max_volume_m3(double suspended_mass_kg) const;
  // |v - w| - VL: where the film-air convection switches between forced and free.
  double convection_switch(double t, const StateVector& y, bool launched) const;
  // v - w: the balloon's speed through the air (w from the vertical-air-motion effects).
  double relative_air_velocity_mps(double t, const StateVector& y) const;

  const Scenario& scenario() const { return scenario_; }
  const Atmosphere& atmosphere() const { return atmosphere_; }
  const Envelope& envelope() const { return envelope_; }
  const SolarClock& solar_clock() const { return clock_; }
  double launch_pressure_Pa() const { return launch_pressure_Pa_; }
  double payload_mass_kg() const { return scenario_.load.payload_mass_kg; }
  double initial_gas_mass_kg() const { return initial_state()[kGasMass]; }
  // Eq. (1) at release from rest: dv/dt at the launch state (what sets how
  // long the balloon takes to reach its climbing speed).
  double release_acceleration_mps2() const;

  void add_perturbation(std::shared_ptr<const Perturbation> p) { perturbations_.push_back(std::move(p)); }

 private:
  Scenario scenario_;
  Atmosphere atmosphere_;
  Envelope envelope_;
  SolarClock clock_;
  SolarOptions solar_options_;
  double albedo_;
  double launch_pressure_Pa_;   // PO, pressure at the launch site
  std::vector<std::shared_ptr<const Perturbation>> perturbations_;
  // One-entry caches (a FlightModel is used by one thread at a time): VT, and
  // what the last evaluation computed from the altitude, the volume and the
  // time, which the integrator's Jacobian columns perturb one at a time.
  mutable double cached_suspended_kg_ = -1.0;
  mutable double cached_max_volume_m3_ = 0.0;
  struct AirCache {
    double altitude_m = std::numeric_limits<double>::quiet_NaN();
    AirState air;
  };
  struct EnvelopeCache {
    double volume_m3 = std::numeric_limits<double>::quiet_NaN();
    double max_volume_m3 = std::numeric_limits<double>::quiet_NaN();
    EnvelopeState state;
  };
  struct SunCache {
    double time_s = std::numeric_limits<double>::quiet_NaN();
    double altitude_m = std::numeric_limits<double>::quiet_NaN();
    double cos_zenith = 0.0;
    SolarEnvironment sun;
  };
  mutable AirCache air_cache_;
  mutable EnvelopeCache envelope_cache_;
  mutable SunCache sun_cache_;
};

// The atmosphere a scenario describes, pinned to the launch-site pressure when one is given.
Atmosphere build_atmosphere(const Scenario& scenario);

}  // namespace ascent
