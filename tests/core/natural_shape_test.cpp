// UPSON's natural-shape fits and the balloon sizing built on them, against
// the oracle's component reference values (tests/fixtures/oracle/components.txt,
// from shared/oracle/tests/components.f) and its balloon design
// (shared/oracle/tools/design.py, README section 4, cases/out/design.txt).
#include "ascent/natural_shape.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "ascent/bubble_shape.hpp"
#include "ascent/error.hpp"
#include "core/oracle_units.hpp"

namespace ascent {
namespace {

using namespace ascent::test;

TEST(NaturalShape, UpsonFitsMatchOracleComponents) {
  // components.txt "# UPSON": sigma, A/GL2 (J=1), V/GL3 (J=3), X, sigma (J=2).
  // Same polynomials (seed L1874-1884 with README readings 37-41): 1e-12 relative.
  const auto rows = components_block("UPSON");
  ASSERT_EQ(rows.size(), 11u);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 5u);
    EXPECT_TRUE(near_rel(natural_shape_area_ratio(r[0]), r[1], 1e-12)) << "sigma " << r[0];
    EXPECT_TRUE(near_rel(natural_shape_volume_ratio(r[0]), r[2], 1e-12)) << "sigma " << r[0];
    EXPECT_TRUE(near_rel(natural_shape_sigma(r[3]), r[4], 1e-12, 1e-15)) << "X " << r[3];
  }
}

TEST(NaturalShape, UpsonConstantTermsAreTheReadingsTheOracleChose) {
  // README reading 37: UP(1,1) = 1.235984785 (A/GL^2 at sigma 0), not the second copy's 1.0359...;
  // UP(1,3) = .126055081 (V/GL^3 at sigma 0); UPSON J=2 has no constant term (sigma(0) = 0).
  EXPECT_DOUBLE_EQ(natural_shape_area_ratio(0.0), 1.235984785);
  EXPECT_DOUBLE_EQ(natural_shape_volume_ratio(0.0), 0.126055081);
  EXPECT_EQ(natural_shape_sigma(0.0), 0.0);
  // Reading 39: UP(6,2) = 2.25926217923E-04 (a lost leading "2"). With the printed
  // .25926217923E-04 sigma(X=2.5) would be lower by (2.25926-0.25926)E-4 * 2.5^5 = 0.0195.
  EXPECT_NEAR(natural_shape_sigma(2.5), 7.812915701280E-01, 1e-12);
}

TEST(NaturalShape, FlightSigmaIsUpson2OfLogWeightRatio) {
  // FROUDE: X = LOG(1.+WB/(WT+WP)); CALL UPSON(2,X,SIGX). For the oracle balloon the design is
  // self-consistent (README section 4): the flight sigma equals the design sigma 0.10886282121.
  EXPECT_NEAR(flight_sigma(lb(oracle_balloon_lb), lb(oracle_payload_lb + oracle_ballast_lb)), oracle_sigma, 1e-10);
  // Only the weight ratio matters (units cancel).
  const double x = std::log(1.0 + 500.0 / 1500.0);
  EXPECT_DOUBLE_EQ(flight_sigma(500.0, 1500.0), natural_shape_sigma(x));
  EXPECT_NEAR(flight_sigma(lb(500.0), lb(1500.0)), natural_shape_sigma(x), 1e-15);
}

TEST(NaturalShape, DesignReproducesOracleBalloon) {
  // shared/oracle/tools/design.py 5.142E6 0.8 0.8 0.35 2000 200 0.10 (README section 4):
  // SIG 0.10886282121, GL 338.53845162 ft, WB 780.84055597 lb (night.fly, 11 digits;
  // cases/out/design.txt prints SIG 0.10886282, GL 338.53845, WB 780.84056, AREA 146388.32 ft2).
  const NaturalShapeDesign d =
      design_natural_shape(ft3(oracle_max_volume_ft3), mil(oracle_film_mil), mil(oracle_cap_mil), 0.35,
                           lb(oracle_payload_lb + oracle_ballast_lb), wow_density(oracle_wow), 0.10);
  EXPECT_NEAR(d.sigma, oracle_sigma, 1e-9);
  EXPECT_REL(d.gore_length_m, ft(oracle_gore_ft), 1e-9);
  EXPECT_REL(d.balloon_mass_kg, lb(oracle_balloon_lb), 1e-9);
  EXPECT_REL(d.envelope_area_m2, ft2(146388.32), 1e-7);
  // The parts design.txt lists: film 562.13113 lb (before the 10 % allowance), caps WC 162.49631 lb.
  const double film_kg = d.envelope_area_m2 * wow_density(oracle_wow) * mil(oracle_film_mil);
  EXPECT_REL(film_kg, lb(562.13113), 1e-7);
  const double caps_kg = cap_area_fraction(0.35, d.sigma) * d.envelope_area_m2 * wow_density(oracle_wow) *
                         mil(oracle_cap_mil);
  EXPECT_REL(caps_kg, lb(162.49631), 1e-7);
  EXPECT_REL(1.1 * film_kg + caps_kg, d.balloon_mass_kg, 1e-12);
}

TEST(NaturalShape, DesignIsAFixedPoint) {
  // The design's own volume, area and sigma agree with UPSON J=1..3 at its sigma.
  const double volume = 1.0e5;
  const NaturalShapeDesign d = design_natural_shape(volume, mil(1.0), mil(1.0), 0.3, 1000.0, 920.0, 0.05);
  EXPECT_REL(natural_shape_volume_ratio(d.sigma) * std::pow(d.gore_length_m, 3), volume, 1e-12);
  EXPECT_REL(natural_shape_area_ratio(d.sigma) * d.gore_length_m * d.gore_length_m, d.envelope_area_m2, 1e-12);
  EXPECT_NEAR(flight_sigma(d.balloon_mass_kg, 1000.0), d.sigma, 1e-11);
}

TEST(NaturalShape, DesignRejectsNonPositiveInputsNamingTheField) {
  EXPECT_EQ(input_error([] { design_natural_shape(0.0, mil(0.8), mil(0.8), 0.35, 1000.0, 920.0, 0.1); }).where(),
            "balloon.max_volume_m3");
  EXPECT_EQ(input_error([] { design_natural_shape(1e5, 0.0, mil(0.8), 0.35, 1000.0, 920.0, 0.1); }).where(),
            "balloon.film_thickness_m");
}

// QA: a 1 kg load under the default balloon said "balloon: no natural shape
// fits this volume and load (sigma -nan ...)", the fixed point running away
// beyond UPSON's range. It names the load and the lightest one that fits.
TEST(NaturalShape, ALoadTooLightForAnyNaturalShapeNamesTheLightestThatFits) {
  const double volume = 113267.0;
  for (const double load_kg : {0.01, 1.0, 5.0}) {
    const InputError e = input_error([&] { design_natural_shape(volume, 20.3e-6, 20.3e-6, 0.35, load_kg, 920.0, 0.1); });
    EXPECT_EQ(e.where(), "load.payload_mass_kg");
    EXPECT_EQ(e.message().find("nan"), std::string::npos) << e.message();
    const auto at = e.message().find("at least ");
    ASSERT_NE(at, std::string::npos) << e.message();
    const double lightest_kg = std::stod(e.message().substr(at + 9));
    EXPECT_GT(lightest_kg, load_kg) << e.message();
    const NaturalShapeDesign d = design_natural_shape(volume, 20.3e-6, 20.3e-6, 0.35, lightest_kg, 920.0, 0.1);
    EXPECT_LE(d.sigma, 1.25);
    EXPECT_GT(d.sigma, 1.1);  // and it is close to the limit
    EXPECT_GT(d.balloon_mass_kg, 10 * lightest_kg);
  }
}

}  // namespace
}  // namespace ascent
