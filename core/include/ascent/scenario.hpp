// The scenario: everything a flight needs (balloon, load, launch,
// atmosphere, model options, controls, integration settings and an optional
// measured flight), in SI. It is the in-memory form of the scenario JSON
// document (scenario_json.hpp) and of an imported .FLY deck (deck_io.hpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ascent/atmosphere.hpp"
#include "ascent/drag.hpp"
#include "ascent/effects.hpp"
#include "ascent/heat_transfer.hpp"

namespace ascent {

struct BalloonSpec {
  double max_volume_m3 = 0.0;      // VTM, theoretical maximum volume
  double gore_length_m = 0.0;      // GL (0: derived from the volume and the design sigma)
  double design_sigma = 0.0;       // SIG, Smalley's shape factor (0: derived from the load)
  double cap_length_m = 0.0;       // CLEN, from the apex
  double cap_thickness_m = 0.0;    // TCP, sum of cap thicknesses
  double film_thickness_m = 0.0;   // THK
  double balloon_mass_kg = 0.0;    // WB (0: derived from the film and caps)
  double duct_area_m2 = 0.0;       // AD, total duct area
};

struct LoadSpec {
  double payload_mass_kg = 0.0;    // WP, irreducible payload
  double ballast_mass_kg = 0.0;    // WT
  double free_lift_fraction = 0.1; // FL, free lift / gross load
  double ballast_rate_kgps = 0.0;  // DBB, default rate of a ballast drop
};

struct LaunchSpec {
  std::string site;
  double elevation_m = 0.0;                 // ELL
  std::optional<double> pressure_Pa;        // measured site pressure (else from the atmosphere)
  double latitude_deg = 0.0;                // XL
  double longitude_deg = 0.0;               // east positive (the seed's XG is west positive)
  std::optional<std::string> time_utc;      // launch instant; or the two angles below
  double greenwich_hour_angle_deg = 0.0;    // GH, of the sun at launch
  double declination_deg = 0.0;             // XD
  double ground_wind_mps = 0.0;             // SPD
  double stabilization_s = 0.0;             // TS, thermal stabilisation before release
};

struct AtmosphereSpec {
  enum class Kind { us_standard_1962, sounding };
  Kind kind = Kind::us_standard_1962;
  std::vector<SoundingLevel> levels;               // Kind::sounding
  std::optional<double> first_level_pressure_Pa;   // pressure at levels[0] (the seed's PO)
  TropopauseRule tropopause = TropopauseRule::wmo;
  std::string source;                              // where the sounding came from
  // The air warmer (+) or colder than the levels say, above the launch site
  // (Atmosphere::with_temperature_offsets); set by the effect air_temperature.
  double troposphere_offset_K = 0.0;
  double stratosphere_offset_K = 0.0;
  // The tropopause higher (+) or lower than the levels', before the offsets
  // (Atmosphere::with_tropopause_shift); set by the effect tropopause.
  double tropopause_shift_m = 0.0;
};

// Readings of the seed that its oracle README records as uncertain. Each
// defaults to the printed program; the alternative is the physically
// consistent reading.
struct SeedReadings {
  bool venting_heats_gas = true;          // Eq. (6a) -PE*D[Wg]/SWG, else the open-system +Pg*D[Wg]/SWG
  bool reflected_solar_at_night = true;   // Q6, Q9 follow QA < 0 (negative), else zero at night
  bool air_mass_from_launch_site = true;  // ARMS scaled by PO, else by sea-level pressure
  // Eqs. (6)-(8) as printed, with constant G and RA = 53.35 ft/R; else with the
  // local gravity and the gas constant behind VIRON's pressures (no drift).
  bool seed_hydrostatics = true;
};

struct ModelSpec {
  std::string preset;  // the named set the values came from ("seed_1985", "calibrated_carlson_horn")
  GasProperties gas{};
  FilmProperties film{};
  HeatTransferOptions heat{};
  DragModel drag{};
  double added_mass_coefficient = 0.5;  // CM
  double solar_radiation_factor = 1.0;  // CS
  SeedReadings readings{};
  // Film outside the bubble that takes part in Eq. (4), as a share of it (effect film_mass).
  double whole_envelope_film_fraction = 0.0;
  // Eq. (6a)'s flow work as a multiple of the open-system Pg*D[Wg]/SWG: +1
  // the open system, -1 FROUDE's printed -PE*D[Wg]/SWG (effect
  // venting_energy); unset, readings.venting_heats_gas decides.
  std::optional<double> venting_flow_work_factor;
  // The share of the seed's negative Q6, Q9 kept while the sun is below the
  // horizon: 1 the seed, 0 none (effect reflected_solar_at_night); unset,
  // readings.reflected_solar_at_night decides.
  std::optional<double> night_reflected_solar_factor;
  // The albedo RL that Q6 and Q9 act on (effect albedo); unset, FROUDE's
  // latitude model for the launch latitude.
  std::optional<double> albedo;
  std::vector<AppliedEffect> effects;  // effects added to the model, applied in order
};

// A command the flight crew gives: drop ballast or open the apex valve, at a
// time, when an altitude is crossed, or at the balloon's sunset or sunrise.
struct Control {
  enum class Kind { ballast, valve };
  // The sun crossing the horizon seen from the balloon's altitude (FROUDE's
  // QB), as in FlightSummary::sunsets_and_sunrises.
  enum class Sun { none, sunset, sunrise };
  Kind kind = Kind::ballast;
  std::optional<double> at_time_s;        // flight time
  std::optional<double> at_altitude_m;    // when this altitude is crossed...
  bool when_descending = false;           // ...going down (else going up)
  Sun at_sun = Sun::none;                 // the first such crossing after release...
  bool every = false;                     // ...or every one (at_sun only)...
  double delay_s = 0.0;                   // ...and this long after it
  double mass_kg = 0.0;                   // ballast: mass to drop
  double rate_kgps = 0.0;                 // ballast: pour rate (0: the load's ballast rate)
  double duration_s = 0.0;                // valve: how long it stays open
  std::string effect;                     // the effect that added it (model.effects), "" for the scenario's own
};

struct IntegrationSpec {
  double relative_tolerance = 3e-6;
  // The ascent's tolerances are this many times looser, until the balloon
  // first fills or tops out. Its errors are forgotten at float: the float's
  // equilibrium sets the altitude afresh, and a slack balloon's gas mass does
  // not change unless the valve is open. Errors made at float last, and the
  // envelope filling and going slack at each oscillation amplifies them about
  // tenfold. 10 moves the default 3-hour flight by 0.16 m (README, "The model
  // and its verification").
  double ascent_tolerance_factor = 10.0;
  double output_interval_s = 10.0;
  double stop_time_s = 10800.0;
  std::optional<double> stop_altitude_m;
};

// A measured flight profile (time from release, altitude above MSL).
// Where a record's release may lie when the reader found it from the
// record's rows on the pad: record times (from the release found, t = 0)
// between which the comparison places the model's release, where the
// model's climb meets the record's (the rows place it to a few seconds, and
// on a fast climb a few seconds are tens of metres).
struct ReleaseRange {
  double earliest_s;
  double latest_s;
};

struct MeasuredFlight {
  std::string source;
  std::vector<double> time_s;
  std::vector<double> altitude_m;
  std::vector<double> gas_temperature_K;   // empty or same length
  std::vector<double> film_temperature_K;
  std::vector<double> pressure_Pa;
  std::vector<double> ascent_rate_mps;     // measured directly (else derived from altitude)
  // Absent when the record's times count from release as they are (time_s,
  // launch.time_utc, no pad rows): the release is then t = 0.
  std::optional<ReleaseRange> release_range;
};

// FINDCD's settings from the deck (CD, ERR, DCD).
struct InversionSpec {
  double initial_drag_coefficient = 0.5;
  double closure_tolerance = 0.002;  // of the interval's altitude gain, at most 100 ft
  double initial_step = 0.125;
};

struct Scenario {
  std::string title;
  BalloonSpec balloon;
  LoadSpec load;
  LaunchSpec launch;
  AtmosphereSpec atmosphere;
  ModelSpec model;
  std::vector<Control> controls;
  IntegrationSpec integration;
  std::optional<MeasuredFlight> measured;
  InversionSpec inversion;
  // Where an importer read a field, by its path: a .FLY deck's
  // "deck.fly:12 FL (fractional free lift) = 0.1" for load.free_lift_fraction.
  // A refusal of the field then names that line too (InputError::at_file).
  // Not part of the scenario document.
  std::map<std::string, std::string> field_origins;
  // What an importer said of the file beside its values (a deck's levels
  // past XIN, which FROUDE does not read). Not part of the document.
  std::vector<std::string> import_notes;
};

// Model presets. "seed_1985" is FROUDE's DATA statement; the calibrated
// preset (see README, "The calibrated preset") is the default of new scenarios.
ModelSpec seed_1985_model();
ModelSpec calibrated_model();
ModelSpec model_preset(const std::string& name, const std::string& field);
std::vector<std::string> model_preset_names();
GasProperties seed_gas_properties();
FilmProperties seed_film_properties();

// The built-in scenario that `make run` and the web page open with.
Scenario default_scenario();

}  // namespace ascent
