// The sun: the seed's QA from the hour angle and declination, the sun's
// position at a UTC instant against almanac values, the UTC time stamps, the
// solar radiation environment of FROUDE ("ROUTINE TO DETERMINE EFFECTIVE SOLAR
// ENERGY", the directional reflectivity factor and the albedo model), and
// cross-checks against rows of the oracle's reference output.
#include "ascent/sun.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "ascent/atmosphere.hpp"
#include "ascent/error.hpp"
#include "core/oracle_units.hpp"

namespace ascent {
namespace {

using namespace ascent::test;
constexpr double deg = units::rad_per_deg;

// The seed's QA = SX + CX*COS(C(1)*(GH-XG+T/240.)), SX = SIN(XL)*SIN(XD), CX = COS(XL)*COS(XD).
double seed_qa(double gh, double xd, double xg_west, double xl, double t) {
  return std::sin(xl * deg) * std::sin(xd * deg) +
         std::cos(xl * deg) * std::cos(xd * deg) * std::cos((gh - xg_west + t / 240.0) * deg);
}

SolarClock clock_for(double gh, double xd, double xg_west, double xl) {
  SolarClock c;
  c.greenwich_hour_angle_deg = gh;
  c.declination_deg = xd;
  c.latitude_deg = xl;
  c.longitude_east_deg = -xg_west;  // the deck's XG is west positive
  return c;
}

TEST(Sun, CosZenithIsTheSeedFormula) {
  struct Case {
    double gh, xd, xg, xl, t;
  };
  const Case cases[] = {{256.1, 10.0, 106.1, 32.85, 0.0},  {46.1, 10.0, 106.1, 32.85, 3600.0},
                        {0.0, 23.44, 0.0, 0.0, 0.0},      {90.0, -20.0, -45.0, -60.0, 10000.0},
                        {300.0, 5.0, 200.0, 75.0, 86400.0}};
  for (const Case& c : cases)
    EXPECT_NEAR(clock_for(c.gh, c.xd, c.xg, c.xl).cos_zenith(c.t), seed_qa(c.gh, c.xd, c.xg, c.xl, c.t), 1e-14);
  // T/240: 360 degrees per day, so the same QA a day later.
  const SolarClock c = clock_for(46.1, 10.0, 106.1, 32.85);
  EXPECT_NEAR(c.cos_zenith(86400.0), c.cos_zenith(0.0), 1e-12);
}

TEST(Sun, CosZenithMatchesOracleRows) {
  // qa column of shared/oracle/cases/out/a_night_constcd.csv (first row, t_s = -592: the
  // flight clock T stays 0 before release) and b_day_constcd.csv (t_s = 0.00 and 3600.00).
  // Decks: night.fly GH 256.1, day.fly GH 46.1; both XD 10, XG 106.1 (west), XL 32.85.
  EXPECT_NEAR(clock_for(256.1, 10.0, 106.1, 32.85).cos_zenith(0.0), -6.222953717E-01, 2e-10);
  EXPECT_NEAR(clock_for(46.1, 10.0, 106.1, 32.85).cos_zenith(0.0), 5.078593069E-01, 2e-10);
  EXPECT_NEAR(clock_for(46.1, 10.0, 106.1, 32.85).cos_zenith(3600.0), 6.792050938E-01, 2e-10);
}

// Instants of the 2026 equinoxes and solstices (U.S. Naval Observatory, "Earth's Seasons",
// to the minute) and the true obliquity of 2026, 23.436 deg (Astronomical Almanac).
TEST(Sun, DeclinationAtSolsticesAndEquinoxes) {
  const auto dec = [](const char* utc) {
    return sun_angles_at(unix_seconds_from_iso8601(utc, "t")).declination_deg;
  };
  // The algorithm is good to about 0.01 deg; the declination moves 0.017 deg/h at the equinoxes.
  EXPECT_NEAR(dec("2026-03-20T14:46Z"), 0.0, 0.02);
  EXPECT_NEAR(dec("2026-06-21T08:24Z"), 23.436, 0.02);
  EXPECT_NEAR(dec("2026-09-23T00:05Z"), 0.0, 0.02);
  EXPECT_NEAR(dec("2026-12-21T20:50Z"), -23.436, 0.02);
  // A solstice is an extremum: a day either side the declination is lower.
  EXPECT_LT(dec("2026-06-20T08:24Z"), dec("2026-06-21T08:24Z"));
  EXPECT_LT(dec("2026-06-22T08:24Z"), dec("2026-06-21T08:24Z"));
}

TEST(Sun, GreenwichHourAngleAtNoonIsTheEquationOfTime) {
  // At 12:00 UTC the sun's GHA is the equation of time (apparent minus mean solar time) in
  // degrees: local noon at longitude 0 comes EoT minutes before 12:00 UTC. EoT from the
  // almanac (its extremes; year-to-year changes are a few seconds): Feb 11 -14 min 14 s,
  // May 14 +3 min 39 s, Jul 26 -6 min 32 s, Nov 3 +16 min 26 s. Tolerance 0.1 deg = 24 s.
  struct Case {
    const char* utc;
    double eot_minutes;
  };
  const Case cases[] = {{"2026-02-11T12:00:00Z", -14.0 - 14.0 / 60.0},
                        {"2026-05-14T12:00:00Z", 3.0 + 39.0 / 60.0},
                        {"2026-07-26T12:00:00Z", -6.0 - 32.0 / 60.0},
                        {"2026-11-03T12:00:00Z", 16.0 + 26.0 / 60.0}};
  for (const Case& c : cases) {
    double gha = sun_angles_at(unix_seconds_from_iso8601(c.utc, "t")).greenwich_hour_angle_deg;
    EXPECT_GE(gha, 0.0);
    EXPECT_LT(gha, 360.0);
    if (gha > 180.0) gha -= 360.0;
    EXPECT_NEAR(gha, c.eot_minutes / 4.0, 0.1) << c.utc;
  }
  // The hour angle advances 360.9856 deg per sidereal day minus the sun's 0.9856 deg: 360 per day,
  // so 15 deg per hour (to the EoT drift, under 0.01 deg per hour).
  const double t0 = unix_seconds_from_iso8601("2026-06-21T00:00Z", "t");
  const double a = sun_angles_at(t0).greenwich_hour_angle_deg;
  const double b = sun_angles_at(t0 + 3600.0).greenwich_hour_angle_deg;
  EXPECT_NEAR(std::fmod(b - a + 360.0, 360.0), 15.0, 0.01);
}

TEST(Sun, LocalNoonAtLongitudeZeroIsNearNoonUtc) {
  // QA is largest when the local hour angle is 0: at longitude 0, within the equation of time
  // (at most 16.5 minutes) of 12:00 UTC, and then the zenith angle is |latitude - declination|.
  const double day = unix_seconds_from_iso8601("2026-06-21T00:00Z", "t");
  double best_t = 0.0, best_qa = -2.0;
  for (double t = 11.0 * 3600.0; t <= 13.0 * 3600.0; t += 10.0) {
    const SunAngles s = sun_angles_at(day + t);
    SolarClock c;
    c.greenwich_hour_angle_deg = s.greenwich_hour_angle_deg;
    c.declination_deg = s.declination_deg;
    c.latitude_deg = 45.0;
    const double qa = c.cos_zenith(0.0);
    if (qa > best_qa) best_qa = qa, best_t = t;
  }
  EXPECT_NEAR(best_t, 12.0 * 3600.0, 16.5 * 60.0);
  EXPECT_NEAR(std::acos(best_qa) / deg, 45.0 - 23.436, 0.05);
}

// From a release time the sun follows the calendar over a flight of up to
// 30 days (QA: with the declination frozen at release, a 5-day flight's
// cos(zenith) was 0.023 off by its end, at the default site, and its
// sunsets 35 to 338 s late); from the seed's angles it stays as the seed has it.
TEST(Sun, FromAReleaseTimeTheSunFollowsTheCalendarOverTheFlight) {
  for (const auto& [latitude, longitude, release] :
       {std::tuple{34.47, -104.24, "2026-09-15T14:00:00Z"}, std::tuple{-77.85, 166.67, "2026-12-25T00:00:00Z"},
        std::tuple{67.88, 21.1, "2026-06-21T10:00:00Z"}, std::tuple{-23.8, 133.9, "2028-02-28T23:30:00Z"}}) {
    const double release_s = unix_seconds_from_iso8601(release, "t");
    const SunAngles at_release = sun_angles_at(release_s);
    SolarClock clock;
    clock.greenwich_hour_angle_deg = at_release.greenwich_hour_angle_deg;
    clock.declination_deg = at_release.declination_deg;
    clock.latitude_deg = latitude;
    clock.longitude_east_deg = longitude;
    clock.release_unix_s = release_s;
    clock.prepare();
    SolarClock seed = clock;
    seed.release_unix_s.reset();
    double worst = 0.0, seed_worst = 0.0;
    for (double t = -3600.0; t <= 30 * 86400.0; t += 997.0) {
      const SunAngles sun = sun_angles_at(release_s + t);
      const double exact = std::sin(latitude * deg) * std::sin(sun.declination_deg * deg) +
                           std::cos(latitude * deg) * std::cos(sun.declination_deg * deg) *
                               std::cos((sun.greenwich_hour_angle_deg + longitude) * deg);
      worst = std::max(worst, std::abs(clock.cos_zenith(t) - exact));
      seed_worst = std::max(seed_worst, std::abs(seed.cos_zenith(t) - exact));
    }
    EXPECT_LT(worst, 2e-6) << release;  // sun_angles_at itself is good to 0.01 degree, 2e-4
    EXPECT_GT(seed_worst, 0.01) << release;  // what the seed's fixed declination leaves over 30 days
    EXPECT_EQ(clock.cos_zenith(0.0), seed.cos_zenith(0.0)) << release;
  }
}

TEST(Sun, Iso8601RoundTripsAndKnownInstants) {
  EXPECT_EQ(unix_seconds_from_iso8601("1970-01-01T00:00:00Z", "f"), 0.0);
  EXPECT_EQ(unix_seconds_from_iso8601("2000-01-01T12:00:00Z", "f"), 946728000.0);  // J2000.0
  EXPECT_EQ(unix_seconds_from_iso8601("2024-02-29T00:00:00Z", "f"), 1709164800.0);  // leap day
  EXPECT_EQ(unix_seconds_from_iso8601("2026-06-21T08:24:00Z", "f"), 1782030240.0);
  EXPECT_EQ(unix_seconds_from_iso8601("1969-07-20T20:17:40Z", "f"), -14182940.0);   // before 1970
  // The accepted spellings: seconds optional, fractions, a space for T, Z / +00:00 / UTC / none.
  EXPECT_EQ(unix_seconds_from_iso8601("2026-06-21T08:24Z", "f"), 1782030240.0);
  EXPECT_EQ(unix_seconds_from_iso8601("2026-06-21 08:24:00", "f"), 1782030240.0);
  EXPECT_EQ(unix_seconds_from_iso8601("2026-06-21T08:24:00+00:00", "f"), 1782030240.0);
  EXPECT_EQ(unix_seconds_from_iso8601("2026-06-21T08:24:00UTC", "f"), 1782030240.0);
  EXPECT_DOUBLE_EQ(unix_seconds_from_iso8601("2026-06-21T08:24:30.25Z", "f"), 1782030270.25);
  for (const char* text : {"1970-01-01T00:00:00Z", "2000-02-29T23:59:59Z", "2026-06-21T08:24:00Z",
                           "1969-07-20T20:17:40Z", "2099-12-31T00:00:01Z"}) {
    const double t = unix_seconds_from_iso8601(text, "f");
    EXPECT_EQ(iso8601_from_unix_seconds(t), text);
    EXPECT_EQ(unix_seconds_from_iso8601(iso8601_from_unix_seconds(t), "f"), t);
  }
}

TEST(Sun, Iso8601ErrorsNameTheField) {
  // Digits as ISO 8601 writes them (QA: "20:40:nan" flew, and failed as a model error).
  for (const char* text : {"2026-09-15T20:40:nan", "2026-09-15T20:40:inf", "2026-09-15T20:40:0x1p4Z",
                           "2026-09-15T20:40:1e1Z", "2026-09-15T 2:40Z", "2026-09-15T20:40:-1Z", "2026-09-15T20:40:.5Z",
                           "2026-09-15T20:40:05.Z", "+2026-09-15T20:40Z", "2026-09-15T20:4Z"})
    EXPECT_EQ(input_error([&] { unix_seconds_from_iso8601(text, "launch.time_utc"); }).where(), "launch.time_utc")
        << text;
  EXPECT_DOUBLE_EQ(unix_seconds_from_iso8601("2026-09-15T9:05:7.125Z", "f"),
                   unix_seconds_from_iso8601("2026-09-15T09:05:07.125Z", "f"));
  for (const char* bad : {"", "yesterday", "2026-13-01T00:00Z", "2026-06-32T00:00Z", "2026-06-21T24:00Z",
                          "2026-06-21T08:60Z", "2026-06-21X08:24Z", "2026-06-21T08:24:00+02:00",
                          "2026-06-21T08:24:xxZ"}) {
    try {
      unix_seconds_from_iso8601(bad, "launch.time_utc");
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "launch.time_utc") << bad;
      const std::string what = e.what();
      EXPECT_NE(what.find("launch.time_utc"), std::string::npos) << what;
      EXPECT_NE(what.find(std::string("\"") + bad + "\""), std::string::npos) << what;  // quotes the text
    }
  }
}

TEST(Sun, Iso8601RejectsDaysPastTheEndOfTheMonth) {
  // Gregorian month lengths: 2026 and 2100 are not leap years, 2000 is.
  for (const char* bad : {"2026-02-29T00:00Z", "2026-02-30T00:00Z", "2026-04-31T00:00Z", "2100-02-29T00:00Z"})
    EXPECT_THROW(unix_seconds_from_iso8601(bad, "launch.time_utc"), InputError) << bad;
  EXPECT_NO_THROW(unix_seconds_from_iso8601("2000-02-29T00:00Z", "launch.time_utc"));
}

SolarOptions seed_options(bool sea_level = false, double cs = 1.0, bool night = true) {
  return {seed_solar_constant_Wpm2(), cs, sea_level, night ? 1.0 : 0.0};
}

double two_band_transmittance(double air_mass) {
  // FROUDE "SEE REF. 12, EQ. 48": TRM = .5*(EXP(-.65*ARMS)+EXP(-.095*ARMS)).
  return 0.5 * (std::exp(-0.65 * air_mass) + std::exp(-0.095 * air_mass));
}

TEST(Sun, SeedSolarConstantIs96FtLbfPerSecondPerSquareFoot) {
  // GS/96./ (FROUDE DATA) = 1401.0 W/m^2.
  EXPECT_REL(seed_solar_constant_Wpm2(), 96.0 * 1.3558179483314004 / 0.09290304, 1e-12);
  EXPECT_NEAR(seed_solar_constant_Wpm2(), 1401.0, 0.05);
}

TEST(Sun, AirMassIsOneOverheadAtSeaLevel) {
  // ARMS = (BP/PO)*(SQRT(1228.6+376750.44*QA*QA)-613.8*ABS(QA)); 613.8^2 = 376750.44 and
  // 2*613.8+1 = 1228.6, so ARMS(QA=1) = SQRT(614.8^2) - 613.8 = 1 at BP = PO.
  EXPECT_DOUBLE_EQ(613.8 * 613.8, 376750.44);
  EXPECT_DOUBLE_EQ(2.0 * 613.8 + 1.0, 1228.6);
  const Atmosphere a = Atmosphere::us_standard_1962();
  const double gs = seed_solar_constant_Wpm2();
  const SolarEnvironment sea = solar_environment(1.0, 0.0, 101325.0, 87188.3, 0.1, a, seed_options(true));
  EXPECT_REL(sea.direct_flux_Wpm2, gs * two_band_transmittance(1.0), 1e-12);
  EXPECT_NEAR(sea.zenith_deg, 0.0, 1e-12);
  // The seed's reading scales by the launch-site pressure PO instead: air mass 1 at BP = PO.
  const SolarEnvironment site = solar_environment(1.0, 1250.0, 87188.3, 87188.3, 0.1, a, seed_options(false));
  EXPECT_REL(site.direct_flux_Wpm2, gs * two_band_transmittance(1.0), 1e-12);
  // At the horizon the formula gives SQRT(1228.6) = 35.05, the 35.1 of the tangent-ray air mass.
  const SolarEnvironment horizon = solar_environment(0.0, 0.0, 101325.0, 1.0, 0.1, a, seed_options(true));
  EXPECT_REL(horizon.direct_flux_Wpm2, gs * two_band_transmittance(std::sqrt(1228.6)), 1e-12);
  // Half way up at half an atmosphere, launch-site reference.
  const double qa = 0.5, p = 50000.0, po = 87188.3;
  const double arms = p / po * (std::sqrt(1228.6 + 376750.44 * qa * qa) - 613.8 * qa);
  const SolarEnvironment mid = solar_environment(qa, 5500.0, p, po, 0.1, a, seed_options(false, 1.3));
  EXPECT_REL(mid.direct_flux_Wpm2, 1.3 * gs * two_band_transmittance(arms), 1e-12);  // FV=GS*CS*TRM1
}

TEST(Sun, BelowTheHorizon) {
  // QA < 0: FV = 0 unless the sun is above the dip of the horizon, QB = -SQRT(1-(RE/(RE+Z))**2);
  // then the ray's tangent height ZZ = SQRT(1-QA*QA)*(RE+Z)-RE sets AM = 35.1*P(ZZ)/PO and
  // FV = GS*CS*TRM2*TRM2/TRM1 (FROUDE, "SEE REF. 12, EQS. 48 & 52").
  const Atmosphere a = Atmosphere::us_standard_1962();
  const double gs = seed_solar_constant_Wpm2();
  const double z = 30000.0, re = earth_radius_m;
  const double p = a.pressure_Pa(z), po = 87188.3;
  const double qb = -std::sqrt(1.0 - std::pow(re / (re + z), 2));
  ASSERT_NEAR(qb, -0.0968, 0.001);
  // Below the dip (QA = -0.3): dark.
  EXPECT_EQ(solar_environment(-0.3, z, p, po, 0.1, a, seed_options()).direct_flux_Wpm2, 0.0);
  // Above the dip (QA = -0.05): the tangent ray passes 22 km up.
  const double qa = -0.05;
  const double zz = std::sqrt(1.0 - qa * qa) * (re + z) - re;
  ASSERT_NEAR(zz, 22010.0, 10.0);
  const double trm1 = two_band_transmittance(p / po * (std::sqrt(1228.6 + 376750.44 * qa * qa) - 613.8 * 0.05));
  const double trm2 = two_band_transmittance(35.1 * a.pressure_Pa(zz) / po);
  const SolarEnvironment s = solar_environment(qa, z, p, po, 0.1, a, seed_options(false, 1.2));
  EXPECT_REL(s.direct_flux_Wpm2, 1.2 * gs * trm2 * trm2 / trm1, 1e-9);
  EXPECT_GT(s.direct_flux_Wpm2, 0.0);
  // On the ground the dip is 0: any QA < 0 is dark.
  EXPECT_EQ(solar_environment(-0.001, 0.0, 101325.0, po, 0.1, a, seed_options()).direct_flux_Wpm2, 0.0);
}

TEST(Sun, ReflectedFluxUsesTheDirectionalFactor) {
  // Q6 factors GS*FF*RL*(1.-SQRT(AL/RE/2.))*QA with FROUDE's FF of the zenith angle ZS:
  // FF = 1 up to 25 deg, .0153*ZS+.6169 to 77.2 deg, .09375*ZS-5.4375 beyond.
  const Atmosphere a = Atmosphere::us_standard_1962();
  const double gs = seed_solar_constant_Wpm2(), rl = 0.11425;
  struct Case {
    double zenith, ff;
  };
  const Case cases[] = {{10.0, 1.0},       {24.9, 1.0},  {26.0, 0.0153 * 26.0 + 0.6169},
                        {60.0, 1.5349},    {77.0, 0.0153 * 77.0 + 0.6169},
                        {80.0, 2.0625},    {89.0, 0.09375 * 89.0 - 5.4375}};
  for (const Case& c : cases) {
    const double qa = std::cos(c.zenith * deg);
    const SolarEnvironment s = solar_environment(qa, 0.0, 101325.0, 101325.0, rl, a, seed_options());
    EXPECT_NEAR(s.zenith_deg, c.zenith, 1e-9);
    EXPECT_REL(s.reflected_flux_Wpm2, gs * c.ff * rl * qa, 1e-9) << "ZS " << c.zenith;
  }
  // The altitude factor f(AL,RE) = 1 - SQRT(AL/RE/2), and CS does not scale the reflected term.
  const double z = 20000.0, qa = 0.5;
  const SolarEnvironment s = solar_environment(qa, z, 5500.0, 87188.3, rl, a, seed_options(false, 2.0));
  EXPECT_REL(s.reflected_flux_Wpm2,
             gs * (0.0153 * 60.0 + 0.6169) * rl * (1.0 - std::sqrt(z / earth_radius_m / 2.0)) * qa, 1e-9);
}

TEST(Sun, ReflectedFluxAtNightIsNegativeAsPrintedOrZero) {
  // Oracle README section 8 item 3: Q6 and Q9 follow QA < 0 in both copies (negative). The
  // option reflected_solar_at_night = false zeroes them (the oracle's KQ6=1).
  const Atmosphere a = Atmosphere::us_standard_1962();
  const double qa = -0.6222953717;  // night.fly at launch: ZS = 51.5 deg
  const double zs = std::atan(std::sqrt((1.0 - qa * qa) / (qa * qa))) / deg;
  const double expected = seed_solar_constant_Wpm2() * (0.0153 * zs + 0.6169) * 0.11425 * qa;
  const SolarEnvironment seed = solar_environment(qa, 0.0, 101325.0, 101325.0, 0.11425, a, seed_options());
  EXPECT_REL(seed.reflected_flux_Wpm2, expected, 1e-9);
  EXPECT_LT(seed.reflected_flux_Wpm2, 0.0);
  const SolarEnvironment zero =
      solar_environment(qa, 0.0, 101325.0, 101325.0, 0.11425, a, seed_options(false, 1.0, false));
  EXPECT_EQ(zero.reflected_flux_Wpm2, 0.0);
  EXPECT_EQ(zero.direct_flux_Wpm2, 0.0);
}

TEST(Sun, SolarEnvironmentMatchesOracleDayRow) {
  // shared/oracle/cases/out/b_day_constcd.csv, row t_s = 3600.00: alt_ft 6.910357201E+04,
  // hc_ft2 1.699314044E+04, pair_psf 9.780170061E+01, q2 3.167042937E+03, q6 6.502216918E+02,
  // qa 6.792050938E-01. AGAS = 0, so AV = AYV*(1+TYV/(1-RYV)). PO = 871.88306243 mb (day.fly);
  // the oracle's PE = 2.08858*P(mb) (VIRON); XL = 32.85 gives RL = .005*32.85-.05.
  const double av = 0.001 * (1.0 + 0.885 / (1.0 - 0.114));
  const double hc = 1.699314044E+04, q2 = 3.167042937E+03, q6 = 6.502216918E+02;
  const double bp_mb = 9.780170061E+01 / 2.08858, po_mb = 871.88306243;
  const Atmosphere a = Atmosphere::us_standard_1962();  // not used above the horizon
  const SolarEnvironment s = solar_environment(6.792050938E-01, ft(6.910357201E+04), bp_mb * 100.0, po_mb * 100.0,
                                               albedo_for_latitude(32.85), a, seed_options());
  // Q2 = CQ2*AV*FV*HC.
  EXPECT_REL(s.direct_flux_Wpm2, ftlbf_per_s_ft2(q2 / (av * hc)), 1e-8);
  // Q6 = CQ6*AV*(2*HC)*GS*FF*RL*(1-SQRT(Z/RE/2))*QA. FROUDE's RE is 20,855,278 ft (6,356,689 m),
  // the core's 6,356,766 m: 3E-7 in this factor.
  EXPECT_REL(s.reflected_flux_Wpm2, ftlbf_per_s_ft2(q6 / (av * 2.0 * hc)), 1e-6);
}

TEST(Sun, AlbedoByLatitudeBands) {
  // FROUDE "ALBEDO MODEL [SEE REF. 15, FIG. 10]": XL < 20: -.0025*XL+.15; < 30: .1;
  // < 40: .005*XL-.05; else .0075*XL-.15.
  EXPECT_DOUBLE_EQ(albedo_for_latitude(0.0), 0.15);
  EXPECT_DOUBLE_EQ(albedo_for_latitude(10.0), 0.125);
  EXPECT_DOUBLE_EQ(albedo_for_latitude(25.0), 0.1);
  EXPECT_DOUBLE_EQ(albedo_for_latitude(32.85), 0.005 * 32.85 - 0.05);
  EXPECT_DOUBLE_EQ(albedo_for_latitude(50.0), 0.225);
  EXPECT_DOUBLE_EQ(albedo_for_latitude(90.0), 0.525);
  // The bands meet: 0.1 at 20 and 30, 0.15 at 40.
  for (double edge : {20.0, 30.0, 40.0})
    EXPECT_NEAR(albedo_for_latitude(std::nextafter(edge, 0.0)), albedo_for_latitude(edge), 1e-12) << edge;
  // Southern latitudes mirror the northern ones (the seed's model is for XL >= 0 only).
  for (double xl : {5.0, 25.0, 35.0, 60.0}) EXPECT_DOUBLE_EQ(albedo_for_latitude(-xl), albedo_for_latitude(xl));
}

}  // namespace
}  // namespace ascent
