// Where the sun is and how much of it reaches the balloon: the seed's solar
// geometry (QA from the Greenwich hour angle and declination), the optical
// air mass and transmittance, the below-horizon air-mass-altitude case, the
// albedo by latitude and the directional reflectivity factor.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace ascent {

class Atmosphere;

// The seed's solar constant GS = 96 ft*lbf/(s*ft^2), in W/m^2.
double seed_solar_constant_Wpm2();

// Sun position at flight time t. From the Greenwich hour angle and the
// declination at release (the seed's input), the declination stays and the
// hour angle advances at 360 degrees per day (the seed's GH - XG + T/240).
// From a release time (UTC), the sun follows the calendar: the declination
// and the equation of time change over the flight as sun_angles_at gives
// them (a frozen declination put the sun 0.023 off in cos(zenith) by a
// 5-day flight's end, its sunsets 5.6 min late), linear between nodes
// 6 h apart (within 2e-6 of sun_angles_at, itself good to 0.01 degree).
struct SolarClock {
  double greenwich_hour_angle_deg = 0.0;  // at flight time 0
  double declination_deg = 0.0;           // at flight time 0
  double latitude_deg = 0.0;
  double longitude_east_deg = 0.0;
  // The release time, seconds since 1970 UTC, when the sun follows the calendar.
  std::optional<double> release_unix_s;

  // QA: cosine of the solar zenith angle at flight time t.
  double cos_zenith(double flight_time_s) const;

  // Precomputes the trigonometry of latitude and declination (call after setting them).
  void prepare();

 private:
  // The calendar's sun at one node: SX and CX of its declination, and its
  // hour angle less the release's advanced at 360 degrees per day.
  struct Node {
    double sin_product, cos_product, hour_angle_drift_deg;
  };
  Node node_at(double flight_time_s) const;

  double sin_product_ = 0.0, cos_product_ = 0.0;
  bool prepared_ = false;
  // The nodes either side of the last time asked for (cos_zenith is called
  // in a step's stages, far more often than the 6 h between nodes).
  mutable double segment_ = std::numeric_limits<double>::quiet_NaN();
  mutable Node first_{}, last_{};
};

// Parses "YYYY-MM-DDThh:mm[:ss[.fff]][Z]" (UTC); throws InputError naming field.
double unix_seconds_from_iso8601(const std::string& text, const std::string& field);
std::string iso8601_from_unix_seconds(double unix_seconds);

// Greenwich hour angle and declination of the sun at a UTC instant (NOAA /
// Meeus low-precision algorithm, about 0.01 degree).
struct SunAngles {
  double greenwich_hour_angle_deg;
  double declination_deg;
};
SunAngles sun_angles_at(double unix_seconds);

struct SolarOptions {
  double solar_constant_Wpm2;
  double radiation_factor;          // CS (default 1, oracle README F5)
  bool air_mass_from_sea_level;     // false: ARMS scaled by the launch-site pressure PO (seed)
  // The share of Q6, Q9 kept below the horizon, where they follow QA and go
  // negative: 1 the seed, 0 none (model.readings.reflected_solar_at_night).
  double night_reflected_factor;
};

// The radiation environment of the balloon at one instant.
struct SolarEnvironment {
  double cos_zenith;                 // QA
  double direct_flux_Wpm2;           // FV, effective direct solar flux
  double reflected_flux_Wpm2;        // GS*FF*RL*(1-SQRT(AL/RE/2))*QA, before the 2*HC area
  double zenith_deg;                 // ZS
};

// FROUDE QB: the cosine of the zenith angle of the horizon seen from this
// altitude (negative: the horizon dips below the level). The sun is up for
// the balloon while QA exceeds it; below it Q2's direct sunlight is zero.
double horizon_cos_zenith(double geometric_altitude_m);

// The sun's elevation above the level, in degrees, for a cosine of its zenith angle QA.
double solar_elevation_deg(double cos_zenith);

// FROUDE "ROUTINE TO DETERMINE EFFECTIVE SOLAR ENERGY" and the Q6 factors.
SolarEnvironment solar_environment(double cos_zenith, double geometric_altitude_m, double air_pressure_Pa,
                                   double reference_pressure_Pa, double albedo, const Atmosphere& atmosphere,
                                   const SolarOptions& options);

// FROUDE "ALBEDO MODEL [SEE REF. 15, FIG. 10]": RL as a function of latitude.
double albedo_for_latitude(double latitude_deg);

}  // namespace ascent
