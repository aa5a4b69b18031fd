// VIRON's atmosphere against the published standard-atmosphere tables and
// against the seed's own formulas.
#include "ascent/atmosphere.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "ascent/error.hpp"
#include "test_support.hpp"

namespace ascent {
namespace {

const std::string tables = test::shared_path("data/standard-atmosphere-tables/");

TEST(Atmosphere, MatchesUssa1976Table1PointsTo32km) {
  // U.S. Standard Atmosphere 1976, Table 1 (equal to the 1962 standard below 51 km).
  const std::string path = tables + "ussa1976_table1_points_quoted.csv";
  ASCENT_SKIP_UNLESS_EXISTS(path);
  const Atmosphere a = Atmosphere::us_standard_1962();
  int checked = 0;
  for (const auto& row : test::read_csv(path)) {
    if (row[0] == "H_geopotential_m") continue;
    const double h = std::stod(row[0]);
    if (h > 32000.0) continue;
    EXPECT_NEAR(a.temperature_at_geopotential(h), std::stod(row[1]), 0.01) << "H = " << h;
    EXPECT_NEAR(a.pressure_at_geopotential(h) / std::stod(row[2]), 1.0, 5e-4) << "H = " << h;
    const AirState s = a.at(geometric_from_geopotential(h));
    EXPECT_NEAR(s.density_kgpm3 / std::stod(row[3]), 1.0, 5e-4) << "H = " << h;
    ++checked;
  }
  EXPECT_GE(checked, 12);
}

TEST(Atmosphere, MatchesDensePdasTableInGeometricAltitude) {
  // PDAS US76 program output every 0.5 km of geometric altitude, 4-5 significant figures.
  const std::string path = tables + "pdas_us1976_table_-0.5to20km_0.5km_SI.csv";
  ASCENT_SKIP_UNLESS_EXISTS(path);
  const Atmosphere a = Atmosphere::us_standard_1962();
  int checked = 0;
  for (const auto& row : test::read_csv(path)) {
    if (row[0] == "alt_km") continue;
    const double z = std::stod(row[0]) * 1000.0;
    const AirState s = a.at(z);
    EXPECT_NEAR(s.temperature_K, std::stod(row[4]), 0.06) << "z = " << z;
    EXPECT_NEAR(s.pressure_Pa / std::stod(row[5]), 1.0, 5e-4) << "z = " << z;
    EXPECT_NEAR(s.viscosity_Pa_s * 1e6 / std::stod(row[8]), 1.0, 6e-4) << "z = " << z;
    ++checked;
  }
  EXPECT_EQ(checked, 42);
}

TEST(Atmosphere, ViscosityAndConductivityMatchIcaoTable) {
  // ICAO Doc 7488/3. Its conductivity constant (2.648151E-3) is 0.07 % above the
  // 1962/1976 standard's 2.64638E-3 that VIRON uses, hence 0.1 %.
  const std::string path = tables + "icao1993_doc7488_table_points.csv";
  ASCENT_SKIP_UNLESS_EXISTS(path);
  int checked = 0;
  for (const auto& row : test::read_csv(path)) {
    if (row[0] == "z_geometric_m") continue;
    const double t = std::stod(row[2]);
    EXPECT_NEAR(air_viscosity_Pa_s(t) / std::stod(row[8]), 1.0, 1e-4) << "T = " << t;
    EXPECT_NEAR(air_conductivity_WpmK(t) / std::stod(row[10]), 1.0, 1e-3) << "T = " << t;
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

TEST(Atmosphere, GeopotentialConversionRoundTrips) {
  for (double z : {-500.0, 0.0, 1000.0, 33000.0, 80000.0}) {
    EXPECT_NEAR(geometric_from_geopotential(geopotential_from_geometric(z)), z, 1e-7);
  }
  // 11 km' is 11019 m geometric (ICAO table).
  EXPECT_NEAR(geometric_from_geopotential(11000.0), 11019.0, 0.5);
}

TEST(Atmosphere, IsothermalLayerIsExponential) {
  // VIRON's isothermal branch: P = PX*EXP(-CC*DX/T).
  const Atmosphere a({{0.0, 250.0}, {10000.0, 250.0}}, 0.0, 100000.0);
  EXPECT_NEAR(a.pressure_at_geopotential(5000.0), 100000.0 * std::exp(-hydrostatic_constant_K_per_m * 5000.0 / 250.0),
              1e-6);
}

TEST(Atmosphere, PressureGradientIsTheSlopeOfThePressure) {
  // dP/dZ in geometric altitude, in lapse-rate layers, an isothermal one
  // (11-20 km) and above the last level, against a central difference over
  // 1 m, whose truncation error is (0.5 m / 7 km scale height)^2 / 6, ~1e-9.
  const Atmosphere a = Atmosphere::us_standard_1962();
  for (double z : {500.0, 8000.0, 15000.0, 25000.0, 32500.0, 45000.0, 95000.0}) {
    const double dz = 0.5;
    const double numeric = (a.pressure_Pa(z + dz) - a.pressure_Pa(z - dz)) / (2.0 * dz);
    EXPECT_NEAR(a.at(z).pressure_gradient_Pa_per_m, numeric, 1e-7 * std::abs(numeric)) << "z = " << z << " m";
  }
  // Hydrostatic balance: dP/dZ = -rho*g(Z), g falling as (R/(R+Z))^2, to the
  // 7e-7 by which VIRON's CC = 34.163195 K/km differs from g0/R.
  const AirState air = a.at(30000.0);
  const double r = earth_radius_m / (earth_radius_m + 30000.0);
  EXPECT_NEAR(air.pressure_gradient_Pa_per_m, -air.density_kgpm3 * 9.80665 * r * r,
              1e-6 * std::abs(air.pressure_gradient_Pa_per_m));
}

TEST(Atmosphere, BelowTheFirstLevelTheFirstLayerGoesOnWithinTheDryAdiabatAndNoInversion) {
  // VIRON's extension of the first layer, where it is a plausible lapse rate:
  // the seed's decks start at -6.5 K/km, and nothing changes for them.
  const Atmosphere standard_first({{1249.45, 280.0286}, {2000.0, 275.15}, {11000.0, 216.65}}, 1249.45, 87000.0);
  const double lapse = (275.15 - 280.0286) / (2000.0 - 1249.45);
  EXPECT_NEAR(standard_first.temperature_at_geopotential(249.45), 280.0286 - lapse * 1000.0, 1e-9);
  EXPECT_NEAR(standard_first.pressure_at_geopotential(249.45),
              87000.0 * std::pow(280.0286 / (280.0286 - lapse * 1000.0), hydrostatic_constant_K_per_m / lapse), 1e-6);
  // A first layer 0.8 m thick that warms by 0.31 K (a dense radiosonde's
  // noise, or a surface inversion) carried down 1,260 m would reach -200 K:
  // the pressure was NaN at 1,000 m and a flight's sunset ray stopped it.
  // Below the sounding the air is isothermal instead.
  const Atmosphere inversion({{1260.0, 288.15}, {1260.8, 288.456}, {11000.0, 225.0}}, 1260.0, 87000.0);
  for (double h : {1000.0, 0.0, -3000.0}) {
    EXPECT_DOUBLE_EQ(inversion.temperature_at_geopotential(h), 288.15) << "X = " << h;
    EXPECT_NEAR(inversion.pressure_at_geopotential(h),
                87000.0 * std::exp(hydrostatic_constant_K_per_m * (1260.0 - h) / 288.15), 1e-6 * 87000.0)
        << "X = " << h;
    EXPECT_TRUE(std::isfinite(inversion.at(geometric_from_geopotential(h)).pressure_gradient_Pa_per_m)) << "X = " << h;
  }
  // A superadiabatic first layer (an afternoon's 20 K/km near the ground)
  // goes on at the dry adiabat's 9.8 K/km.
  const Atmosphere superadiabatic({{1260.0, 300.0}, {1310.0, 299.0}, {11000.0, 225.0}}, 1260.0, 87000.0);
  EXPECT_NEAR(superadiabatic.temperature_at_geopotential(260.0), 309.8, 1e-9);
  EXPECT_NEAR(superadiabatic.pressure_at_geopotential(260.0),
              87000.0 * std::pow(300.0 / 309.8, hydrostatic_constant_K_per_m / -9.8e-3), 1e-6);
  // Above the first level nothing changes.
  EXPECT_NEAR(superadiabatic.temperature_at_geopotential(1285.0), 299.5, 1e-9);
}

TEST(Atmosphere, ReferencePressureCanBePinnedAtTheLaunchSite) {
  const Atmosphere standard = Atmosphere::us_standard_1962();
  const double h = 1250.0;
  const Atmosphere pinned = standard.with_reference_pressure(h, 85000.0);
  EXPECT_NEAR(pinned.pressure_at_geopotential(h), 85000.0, 1e-6);
  // The shape of the profile is unchanged: ratios of pressures are preserved.
  EXPECT_NEAR(pinned.pressure_at_geopotential(20000.0) / pinned.pressure_at_geopotential(h),
              standard.pressure_at_geopotential(20000.0) / standard.pressure_at_geopotential(h), 1e-12);
}

TEST(Atmosphere, TropopauseRules) {
  EXPECT_DOUBLE_EQ(Atmosphere::us_standard_1962().tropopause_geopotential_m(), 11000.0);
  // A surface inversion: the seed's rule stops at it, the WMO rule does not.
  const std::vector<SoundingLevel> inversion = {
      {1000.0, 280.0}, {1500.0, 283.0}, {6000.0, 250.0}, {12000.0, 215.0}, {16000.0, 214.0}, {20000.0, 217.0}};
  EXPECT_DOUBLE_EQ(Atmosphere(inversion, 1000.0, 90000.0, TropopauseRule::first_warming).tropopause_geopotential_m(),
                   1000.0);
  EXPECT_DOUBLE_EQ(Atmosphere(inversion, 1000.0, 90000.0, TropopauseRule::wmo).tropopause_geopotential_m(), 12000.0);
}

TEST(Atmosphere, IrTemperatureFallsToTir1AtTheTropopause) {
  // VIRON: TI = TIRO + DTI*(X - E(1,1)) below the tropopause, TIR1 = .74*TIRO above.
  const Atmosphere a = Atmosphere::us_standard_1962();
  const double tiro = 288.15 - 5.55 / 1.8;
  EXPECT_NEAR(a.at(0.0).ir_temperature_K, tiro, 1e-9);
  EXPECT_NEAR(a.at(geometric_from_geopotential(5500.0)).ir_temperature_K, tiro * (1.0 - 0.13), 1e-9);
  EXPECT_NEAR(a.at(30000.0).ir_temperature_K, 0.74 * tiro, 1e-9);
}

// The effect air_temperature's air: the standard atmosphere plus 0 K at the
// launch (1,200 m), +2 K from 1,700 m to the tropopause (11 km) and -3 K from
// 12 km; the pressure integrated from the launch by the trapezoid rule on
// d(ln P)/dZ = -CC/T, independently of the layers' closed forms.
TEST(Atmosphere, TemperatureOffsetsAddToTheSoundingAndKeepTheLaunchPressure) {
  const Atmosphere base = Atmosphere::us_standard_1962();
  const double launch = 1200.0;
  const Atmosphere warm = base.with_temperature_offsets(launch, 2.0, -3.0);
  const auto offset = [](double h) {
    if (h <= 1200.0) return 0.0;
    if (h < 1700.0) return 2.0 * (h - 1200.0) / 500.0;
    if (h <= 11000.0) return 2.0;
    if (h < 12000.0) return 2.0 - 5.0 * (h - 11000.0) / 1000.0;
    return -3.0;
  };
  for (double h : {0.0, 1200.0, 1450.0, 1700.0, 6000.0, 11000.0, 11500.0, 12000.0, 25000.0, 40000.0})
    EXPECT_NEAR(warm.temperature_at_geopotential(h), base.temperature_at_geopotential(h) + offset(h), 1e-9) << h;
  EXPECT_NEAR(warm.pressure_at_geopotential(launch), base.pressure_at_geopotential(launch), 1e-9);
  EXPECT_NEAR(warm.pressure_at_geopotential(500.0), base.pressure_at_geopotential(500.0), 1e-9);
  double log_p = std::log(base.pressure_at_geopotential(launch));
  const double dh = 1.0;
  for (double h = launch; h < 30000.0 - 1e-9; h += dh)
    log_p -= hydrostatic_constant_K_per_m * 0.5 *
             (1.0 / warm.temperature_at_geopotential(h) + 1.0 / warm.temperature_at_geopotential(h + dh)) * dh;
  EXPECT_NEAR(warm.pressure_at_geopotential(30000.0) / std::exp(log_p), 1.0, 1e-6);
  // Air 2 K warmer throughout lifts the pressure levels: at 30 km some
  // 2 K/T times the column's 29 km over the scale height (5 to 7 km) more,
  // 3 to 4 %. Here the 18 km of 3 K colder stratosphere win: 2.8 % less.
  const double warmer = base.with_temperature_offsets(launch, 2.0, 2.0).pressure_at_geopotential(30000.0);
  EXPECT_NEAR(warmer / base.pressure_at_geopotential(30000.0), 1.035, 0.01);
  EXPECT_NEAR(warm.pressure_at_geopotential(30000.0) / base.pressure_at_geopotential(30000.0), 0.972, 0.01);
  // The tropopause stays where the sounding has it.
  EXPECT_NEAR(warm.tropopause_geopotential_m(), 11000.0, 1e-9);
}

// The 1962 standard's tropopause (11 km, 216.65 K, 6.5 K/km below it) moved.
TEST(Atmosphere, ATropopauseShiftMovesTheTropopauseAndRejoinsTheSounding) {
  const Atmosphere base = Atmosphere::us_standard_1962();
  const double launch = 1200.0;
  // 2 km higher: the lapse rate goes on to 13 km (203.65 K), back to the sounding at 15 km.
  const Atmosphere higher = base.with_tropopause_shift(launch, 2000.0);
  const auto raised = [&](double h) {
    if (h <= 11000.0 || h >= 15000.0) return base.temperature_at_geopotential(h);
    if (h <= 13000.0) return 216.65 - 6.5e-3 * (h - 11000.0);
    return 203.65 + 13.0 * (h - 13000.0) / 2000.0;
  };
  for (double h : {0.0, 1200.0, 6000.0, 11000.0, 12000.0, 13000.0, 14000.0, 15000.0, 25000.0, 40000.0})
    EXPECT_NEAR(higher.temperature_at_geopotential(h), raised(h), 1e-9) << h;
  EXPECT_NEAR(higher.tropopause_geopotential_m(), 13000.0, 1e-9);
  // 1 km lower: isothermal at 10 km's 223.15 K up to 12 km, back to the sounding at 14 km.
  const Atmosphere lower = base.with_tropopause_shift(launch, -1000.0);
  const auto lowered = [&](double h) {
    if (h <= 10000.0 || h >= 14000.0) return base.temperature_at_geopotential(h);
    if (h <= 12000.0) return 223.15;
    return 223.15 - 6.5 * (h - 12000.0) / 2000.0;
  };
  for (double h : {0.0, 9000.0, 10000.0, 11000.0, 12000.0, 13000.0, 14000.0, 20000.0})
    EXPECT_NEAR(lower.temperature_at_geopotential(h), lowered(h), 1e-9) << h;
  EXPECT_NEAR(lower.tropopause_geopotential_m(), 10000.0, 1e-9);
  // The launch pressure stays; above the layer a colder one lowers the
  // pressure levels and a warmer one lifts them.
  for (const Atmosphere* a : {&higher, &lower})
    EXPECT_NEAR(a->pressure_at_geopotential(launch) / base.pressure_at_geopotential(launch), 1.0, 1e-12);
  EXPECT_LT(higher.pressure_at_geopotential(30000.0), base.pressure_at_geopotential(30000.0));
  EXPECT_GT(lower.pressure_at_geopotential(30000.0), base.pressure_at_geopotential(30000.0));
  // The WMO rule finds the moved tropopause too; no shift is the sounding itself.
  const Atmosphere wmo(Atmosphere::us_standard_1962_levels(), 0.0, 101325.0, TropopauseRule::wmo);
  EXPECT_NEAR(wmo.with_tropopause_shift(launch, 2000.0).tropopause_geopotential_m(), 13000.0, 1e-9);
  EXPECT_EQ(base.with_tropopause_shift(launch, 0.0).levels().size(), base.levels().size());
  // A small shift changes a sounding with levels above its tropopause little.
  const Atmosphere wavy({{0.0, 288.15}, {11000.0, 216.65}, {11800.0, 220.0}, {20000.0, 216.65}}, 0.0, 101325.0,
                        TropopauseRule::first_warming);
  for (double shift : {-1.0, 1.0})
    for (double h : {11400.0, 11800.0, 12500.0})
      EXPECT_NEAR(wavy.with_tropopause_shift(launch, shift).temperature_at_geopotential(h),
                  wavy.temperature_at_geopotential(h), 0.02) << shift << " " << h;
  // A WMO tropopause need not be the coldest level (a radiosonde's cools on
  // above it, then warms): the shift moves the cold point above it, and moved
  // up it cools the air, moved down it warms it.
  const Atmosphere cold_above({{0.0, 288.15}, {9000.0, 229.65}, {10000.0, 228.65}, {10100.0, 228.5},
                               {11000.0, 220.0}, {12100.0, 227.0}, {20000.0, 225.0}},
                              0.0, 101325.0, TropopauseRule::wmo);
  ASSERT_NEAR(cold_above.tropopause_geopotential_m(), 10000.0, 1e-9);
  const Atmosphere up = cold_above.with_tropopause_shift(launch, 1000.0);
  const Atmosphere down = cold_above.with_tropopause_shift(launch, -1000.0);
  for (double h = 0.0; h <= 20000.0; h += 100.0) {
    EXPECT_LE(up.temperature_at_geopotential(h), cold_above.temperature_at_geopotential(h) + 1e-9) << h;
    EXPECT_GE(down.temperature_at_geopotential(h), cold_above.temperature_at_geopotential(h) - 1e-9) << h;
  }
  EXPECT_NEAR(cold_above.cold_point_geopotential_m(), 11000.0, 1e-9);
  // Up from 11 km at the mean 4.8 K/km of 9 to 11 km: 217.6 K at 11.5 km, where
  // the sounding has 223.2 K; down to 10 km: its 228.65 K, where it has 224.7 K at 10.5 km.
  EXPECT_LT(up.temperature_at_geopotential(11500.0), cold_above.temperature_at_geopotential(11500.0) - 4.0);
  EXPECT_GT(down.temperature_at_geopotential(10500.0), cold_above.temperature_at_geopotential(10500.0) + 3.0);
  // A layer below the tropopause steeper than the dry adiabat goes on at 9.8 K/km.
  const Atmosphere steep({{0.0, 288.15}, {10000.0, 240.0}, {10500.0, 220.0}, {20000.0, 220.0}}, 0.0, 101325.0,
                         TropopauseRule::first_warming);
  EXPECT_NEAR(steep.with_tropopause_shift(launch, 3000.0).temperature_at_geopotential(13500.0), 220.0 - 29.4, 1e-9);
  // A shift that would put the tropopause under the launch stops 1,000 m above it.
  EXPECT_NEAR(base.with_tropopause_shift(launch, -20000.0).tropopause_geopotential_m(), 2200.0, 1e-9);
}

TEST(Atmosphere, RejectsLevelsThatDoNotIncrease) {
  try {
    Atmosphere({{0.0, 288.0}, {1000.0, 280.0}, {900.0, 281.0}}, 0.0, 101325.0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "atmosphere.levels[2].geopotential_altitude_m");
  }
}

}  // namespace
}  // namespace ascent
