// The heat terms Q1..Q11 of Section 2.2 against a hand evaluation of the
// seed's formulas (written out here, in SI, from the equations and the FROUDE
// listing), one cross-check against a row of the oracle's output, the Nusselt
// correlations of Tables 1-3, PRGR against the oracle's component value, and
// the gas-absorption and gas-emissivity options.
#include "ascent/heat_transfer.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "ascent/atmosphere.hpp"
#include "ascent/error.hpp"
#include "ascent/scenario.hpp"
#include "ascent/sun.hpp"
#include "core/oracle_units.hpp"

namespace ascent {
namespace {

using namespace ascent::test;

constexpr double g0 = units::standard_gravity_mps2;
// BZ/3.6995E-10/ ft*lbf/(s*ft^2*R^4) in W/(m^2*K^4).
const double bz = 3.6995e-10 * units::J_per_ftlbf / units::m2_per_ft2 * std::pow(1.8, 4);

// FROUDE's DATA (seed L2080-2090): film and gas constants in the seed's units.
constexpr double AYV = .001, RYV = .114, TYV = .885, EYR = .031, RYR = .127, TYR = .842, AYRG = .0028;
constexpr double ALF = 1.83e-7, BET = .682, GAM = 1443.;

HeatTransferOptions seed_options() {
  HeatTransferOptions o;
  o.gas_film = nusselt_preset(ConvectionKind::gas_film_free, "dwyer_1985", "f");
  o.film_air_free = nusselt_preset(ConvectionKind::film_air_free, "dwyer_1985", "f");
  o.film_air_forced = nusselt_preset(ConvectionKind::film_air_forced, "dwyer_1985", "f");
  return o;
}

// Section 2.2 and the FROUDE listing (L2437-2540), evaluated independently in SI.
std::array<double, 11> hand_heat(const HeatInputs& in, const HeatTransferOptions& o) {
  const auto& cq = o.correction;
  const double tg = in.gas_temperature_K, tf = in.film_temperature_K, ta = in.air_temperature_K;
  // Gas viscosity VSG = ALF*Tg(R)**BET (lbm/ft/s) and conductivity CG = GAM*VSG (lbf/s/R).
  const double vsg = lbm_per_ft_s(ALF * std::pow(1.8 * tg, BET));
  const double cg = lbf_per_s_R(GAM * ALF * std::pow(1.8 * tg, BET));
  // Carlson's effective optical properties (FROUDE "SEE REF. 19, EQ. 24").
  const double ayrg = o.gas_absorption ? AYRG : 0.0;
  const double av = AYV * (1.0 + TYV * (1.0 - ayrg) / (1.0 - RYV * (1.0 - ayrg)));
  const double ag = ayrg * TYV / (1.0 - RYV * (1.0 - ayrg));
  const double eyrg = o.gas_absorption ? 3.42e-6 * std::pow(tg, .8152) : 0.0;  // (Y(6)/1.8)**.8152
  const double er = EYR * (1.0 + TYR * (1.0 - eyrg) / (1.0 - RYR * (1.0 - eyrg)));
  const double ei = eyrg * EYR / (1.0 - RYR * (1.0 - eyrg));
  const double eg = eyrg * TYR / (o.seed_gas_emissivity ? 1.0 + RYR * (1.0 - eyrg) : 1.0 - RYR * (1.0 - eyrg));
  std::array<double, 11> q{};
  // Q1 = CQ1*CG*GN1*Nu*(Tg-Tf)*SA/DM, Nu = 2+.6*GP**.25 (GP <= 1.5E8) or .13*GP**(1/3),
  // GP = Pr*Gr = .67*G*DM*(DM*SWG/VSG)**2*ABS(Tf-Tg)/Tg.
  const double dm = in.diameter_m;
  const double gp = 0.67 * g0 * dm * std::pow(dm * in.gas_density_kgpm3 / vsg, 2) * std::abs(tf - tg) / tg;
  const double nu1 = gp <= 1.5e8 ? 2.0 + 0.6 * std::pow(gp, 0.25) : 0.13 * std::cbrt(gp);
  q[0] = cq[0] * cg * o.gas_film_nusselt_factor * nu1 * (tg - tf) * in.surface_area_m2 / dm;
  // Q2 = CQ2*AV*FV*HC.
  q[1] = cq[1] * av * in.direct_solar_Wpm2 * in.cross_section_m2;
  // Q3 = CQ3*AR*BZ*SR*TI**4, AR = ER.
  q[2] = cq[2] * er * bz * in.ir_area_m2 * std::pow(in.ir_temperature_K, 4);
  // Q4 = CQ4*CA*GN#*Nu*(Ta-Tf)*SA/DM: free, Nu = 2+.6*GP**.25 with Pr = .67 (as printed) and
  // Gr = G*(DM*SW/VS)**2*DM*ABS(Tf-Ta)/Ta; forced, Nu = .37*RN**.6 with RN = DM*SW*|v|/VS.
  double nu4;
  if (in.film_air_free_convection) {
    const double gpa =
        0.67 * g0 * dm * std::pow(dm * in.air_density_kgpm3 / in.air_viscosity_Pa_s, 2) * std::abs(tf - ta) / ta;
    nu4 = o.film_air_free_nusselt_factor * (2.0 + 0.6 * std::pow(gpa, 0.25));
  } else {
    const double rn = dm * in.air_density_kgpm3 * std::abs(in.convection_speed_mps) / in.air_viscosity_Pa_s;
    nu4 = o.film_air_forced_nusselt_factor * 0.37 * std::pow(rn, 0.6);
  }
  q[3] = cq[3] * in.air_conductivity_WpmK * nu4 * (ta - tf) * in.surface_area_m2 / dm;
  // Q5 = CQ5*ER*BZ*SA*Tf**4.
  q[4] = cq[4] * er * bz * in.surface_area_m2 * std::pow(tf, 4);
  // Q6 = CQ6*AV*(2*HC)*[GS*FF*RL*QA*f(AL,RE)].
  q[5] = cq[5] * av * 2.0 * in.cross_section_m2 * in.reflected_solar_Wpm2;
  if (o.gas_absorption) {
    q[6] = cq[6] * ei * bz * in.surface_area_m2 * (std::pow(tg, 4) - std::pow(tf, 4));  // Q7
    q[7] = cq[7] * ag * in.direct_solar_Wpm2 * in.cross_section_m2;                     // Q8
    q[8] = cq[8] * ag * 2.0 * in.cross_section_m2 * in.reflected_solar_Wpm2;             // Q9
    q[9] = cq[9] * eg * bz * in.surface_area_m2 * std::pow(tg, 4);                       // Q10
    q[10] = cq[10] * eg * bz * in.ir_area_m2 * std::pow(in.ir_temperature_K, 4);         // Q11
  }
  return q;
}

// A daytime state near 60,000 ft: a 60 m bubble rising at 4 m/s.
HeatInputs day_state() {
  HeatInputs in{};
  in.gas_temperature_K = 230.0;
  in.film_temperature_K = 225.0;
  in.gas_density_kgpm3 = 0.02;
  in.air_temperature_K = 216.65;
  in.air_density_kgpm3 = 0.1;
  in.air_viscosity_Pa_s = air_viscosity_Pa_s(216.65);
  in.air_conductivity_WpmK = air_conductivity_WpmK(216.65);
  in.ir_temperature_K = 205.0;
  in.convection_speed_mps = 4.0;
  in.film_air_free_convection = false;
  in.diameter_m = 60.0;
  in.cross_section_m2 = 2800.0;
  in.surface_area_m2 = 13000.0;
  in.ir_area_m2 = 5000.0;
  in.direct_solar_Wpm2 = 1300.0;
  in.reflected_solar_Wpm2 = 80.0;
  return in;
}

// A small bubble at rest at night: free convection both sides, GP below 1.5E8.
HeatInputs night_state() {
  HeatInputs in = day_state();
  in.gas_temperature_K = 280.0;
  in.film_temperature_K = 279.99;
  in.air_temperature_K = 280.5;
  in.gas_density_kgpm3 = 0.15;
  in.air_density_kgpm3 = 1.0;
  in.air_viscosity_Pa_s = air_viscosity_Pa_s(280.5);
  in.air_conductivity_WpmK = air_conductivity_WpmK(280.5);
  in.ir_temperature_K = 275.0;
  in.convection_speed_mps = 0.001;
  in.film_air_free_convection = true;
  in.diameter_m = 0.5;
  in.cross_section_m2 = 0.2;
  in.surface_area_m2 = 0.8;
  in.ir_area_m2 = 0.8;
  in.direct_solar_Wpm2 = 0.0;
  in.reflected_solar_Wpm2 = -30.0;
  return in;
}

void expect_terms(const HeatRates& r, const std::array<double, 11>& q, double rel) {
  for (std::size_t i = 0; i < 11; ++i)
    EXPECT_TRUE(near_rel(r.q[i], q[i], rel, 1e-300)) << "Q" << i + 1;
  EXPECT_TRUE(near_rel(r.film_W(), q[0] + q[1] + q[2] + q[3] - q[4] + q[5] + q[6], 1e-12, 1e-9));  // Eq. (4)
  EXPECT_TRUE(near_rel(r.gas_W(), -q[0] - q[6] + q[7] + q[8] - q[9] + q[10], 1e-12, 1e-9));        // Eq. (6)
}

TEST(HeatTransfer, EachTermMatchesHandEvaluationByDayWithGasAbsorption) {
  HeatTransferOptions o = seed_options();
  o.gas_absorption = true;
  for (std::size_t i = 0; i < 11; ++i) o.correction[i] = 1.0 + 0.1 * static_cast<double>(i + 1);
  o.gas_film_nusselt_factor = 2.5;
  o.film_air_forced_nusselt_factor = 1.2;
  const HeatInputs in = day_state();
  const std::array<double, 11> q = hand_heat(in, o);
  // The state is in the large-GP branch of Q1 and every term is non-zero.
  const double vsg = lbm_per_ft_s(ALF * std::pow(1.8 * in.gas_temperature_K, BET));
  EXPECT_GT(prandtl_grashof(0.67, in.diameter_m, in.gas_density_kgpm3, vsg, in.film_temperature_K,
                            in.gas_temperature_K),
            1.5e8);
  for (double x : q) EXPECT_NE(x, 0.0);
  expect_terms(heat_rates(in, seed_gas_properties(), seed_film_properties(), o), q, 1e-9);
}

TEST(HeatTransfer, EachTermMatchesHandEvaluationAtRestWithoutGasAbsorption) {
  HeatTransferOptions o = seed_options();
  o.film_air_free_nusselt_factor = 1.5;
  const HeatInputs in = night_state();
  const std::array<double, 11> q = hand_heat(in, o);
  // Small-GP branch of Q1: GP < 1.5E8 here.
  const double vsg = lbm_per_ft_s(ALF * std::pow(1.8 * in.gas_temperature_K, BET));
  const double gp = prandtl_grashof(0.67, in.diameter_m, in.gas_density_kgpm3, vsg, in.film_temperature_K,
                                    in.gas_temperature_K);
  EXPECT_LT(gp, 1.5e8);
  const HeatRates r = heat_rates(in, seed_gas_properties(), seed_film_properties(), o);
  expect_terms(r, q, 1e-9);
  // Q7..Q11 are zero without gas absorption (AGAS = 0: EYRG = 0, so EI = 0 and FROUDE skips them).
  for (std::size_t i = 6; i < 11; ++i) EXPECT_EQ(r.q[i], 0.0) << "Q" << i + 1;
  EXPECT_LT(r.q[5], 0.0);  // reflected solar with QA < 0 (seed reading)
  // Section 2.2.4.1 gives Pr = 0.72 for air where both listings print .67: the option reaches Q4 only.
  HeatTransferOptions pr72 = o;
  pr72.air_prandtl_number = 0.72;
  const HeatRates r72 = heat_rates(in, seed_gas_properties(), seed_film_properties(), pr72);
  const double gpa = prandtl_grashof(0.67, in.diameter_m, in.air_density_kgpm3, in.air_viscosity_Pa_s,
                                     in.film_temperature_K, in.air_temperature_K);
  EXPECT_REL(r72.q[3] / r.q[3], (2.0 + 0.6 * std::pow(gpa * 0.72 / 0.67, 0.25)) / (2.0 + 0.6 * std::pow(gpa, 0.25)),
             1e-12);
  EXPECT_EQ(r72.q[0], r.q[0]);
}

TEST(HeatTransfer, TermsMatchOracleRow) {
  // shared/oracle/cases/out/a_night_constcd.csv, first row (phase 0, t_s = -592.00, before
  // release, so the film-air convection is forced by the ground wind SPD = 1.69*3 kt = 5.07 ft/s):
  //   tgas_R 5.040499740E+02, tfilm_R 5.038464494E+02, tair_R 5.040514854E+02,
  //   vol_ft3 6.640236751E+04, wgas_lb 6.213646508E+02, dm_ft 6.788505158E+01,
  //   hc_ft2 3.619413421E+03, sa_ft2 3.008741774E+04, sr_ft2 2.928074418E+04, qa -6.222953717E-01,
  //   q1 2.451360949E+02, q2 0, q3 4.073826660E+04, q4 6.221259150E+02, q5 4.368499917E+04,
  //   q6 -1.373901597E+02, q7..q11 0 (ft*lbf/s).
  // Air at 4100 ft from components.txt "# VIRON": SW 6.771473507389E-02 lb/ft3,
  // VS 1.175874633867E-05 lbm/ft/s, CA 3.082996619965E-03 lb/s/R, TI 4.985014861535E+02 R.
  HeatInputs in{};
  in.gas_temperature_K = rankine(5.040499740E+02);
  in.film_temperature_K = rankine(5.038464494E+02);
  in.air_temperature_K = rankine(5.040514854E+02);
  in.gas_density_kgpm3 = lb_per_ft3(6.213646508E+02 / 6.640236751E+04);
  in.air_density_kgpm3 = lb_per_ft3(6.771473507389E-02);
  in.air_viscosity_Pa_s = lbm_per_ft_s(1.175874633867E-05);
  in.air_conductivity_WpmK = lbf_per_s_R(3.082996619965E-03);
  in.ir_temperature_K = rankine(4.985014861535E+02);
  in.convection_speed_mps = ft(1.69 * 3.0);
  in.film_air_free_convection = false;
  in.diameter_m = ft(6.788505158E+01);
  in.cross_section_m2 = ft2(3.619413421E+03);
  in.surface_area_m2 = ft2(3.008741774E+04);
  in.ir_area_m2 = ft2(2.928074418E+04);
  // The sun 51 deg below the horizon: no direct flux; the reflected factor from solar_environment.
  const SolarEnvironment sun =
      solar_environment(-6.222953717E-01, ft(4100.0), 87188.306243, 87188.306243, albedo_for_latitude(32.85),
                        Atmosphere::us_standard_1962(), {seed_solar_constant_Wpm2(), 1.0, false, true});
  in.direct_solar_Wpm2 = sun.direct_flux_Wpm2;
  in.reflected_solar_Wpm2 = sun.reflected_flux_Wpm2;
  EXPECT_EQ(in.direct_solar_Wpm2, 0.0);
  const HeatRates r = heat_rates(in, seed_gas_properties(), seed_film_properties(), seed_options());
  // The CSV has 10 digits; Q1 and Q4 scale with a 0.2 R temperature difference (2.5E-7), and the
  // core's g (9.80665) is 1.5E-6 above PRGR's 32.174 ft/s^2: 2E-6.
  const double oracle_q[11] = {2.451360949E+02, 0.0, 4.073826660E+04, 6.221259150E+02, 4.368499917E+04,
                               -1.373901597E+02, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 11; ++i)
    EXPECT_TRUE(near_rel(r.q[i], ftlbf_per_s(oracle_q[i]), 2e-6, 1e-12)) << "Q" << i + 1;
}

TEST(HeatTransfer, StefanBoltzmannIsTheSeedsBz) {
  // BZ = 3.6995E-10 ft*lbf/(s*ft^2*R^4) = 5.6676E-8 W/(m^2 K^4), 0.05 % below CODATA 2018's 5.670374419E-8.
  EXPECT_REL(stefan_boltzmann_Wpm2K4, bz, 1e-14);
  EXPECT_NEAR(stefan_boltzmann_Wpm2K4 / 5.670374419e-8 - 1.0, -0.0005, 0.0001);
}

TEST(HeatTransfer, PrandtlGrashofMatchesOraclePrgr) {
  // components.txt "# PRGR(GP, Pr=.67, DM=100, SW=.01, T1=400, T2=410, VS=1E-5)": 5.257702439024E+11,
  // i.e. 32.174*.67*100*(100*.01/1E-5)**2*ABS(400-410)/410. In SI the same number (dimensionless)
  // to the 1.5E-6 by which 9.80665 m/s^2 exceeds 32.174 ft/s^2.
  EXPECT_REL(32.174 * .67 * 100.0 * std::pow(100.0 * .01 / 1e-5, 2) * 10.0 / 410.0, 5.257702439024E+11, 1e-12);
  const double gp = prandtl_grashof(0.67, ft(100.0), lb_per_ft3(0.01), lbm_per_ft_s(1e-5), rankine(400.0),
                                    rankine(410.0));
  EXPECT_REL(gp, 5.257702439024E+11, 3e-6);
  // Symmetric in the sign of the temperature difference, relative to the reference temperature.
  EXPECT_DOUBLE_EQ(prandtl_grashof(0.67, 30.0, 0.16, 1.5e-5, 230.0, 220.0),
                   prandtl_grashof(0.67, 30.0, 0.16, 1.5e-5, 210.0, 220.0));
}

TEST(HeatTransfer, NusseltPresetsAreTables1To3) {
  // Seed Tables 1-3: Nu = a*(b + c*X**d). Kreith & Kreider's and Carlson's two pieces switch at
  // Pr*Gr = 1E9 and 1.5E8 (notes 2-5); Carlson's c is 0.60 (OCR 6.60, oracle README reading 15);
  // Dwyer puts Carlson's a in GN1/GN2 (a = 1). Carlson's exponent .33 is 1/3 in FROUDE.
  struct Row {
    ConvectionKind kind;
    const char* name;
    double x, a, b, c, d;
  };
  using K = ConvectionKind;
  const Row rows[] = {
      {K::gas_film_free, "germeles_1966", 1e10, 1, 0, 0.13, 0.33},
      {K::gas_film_free, "fujii_1973", 1e10, 1, 0, 0.65, 0.25},
      {K::gas_film_free, "kreith_kreider_1974", 1e8, 3, 0, 0.58, 0.25},
      {K::gas_film_free, "kreith_kreider_1974", 1e10, 3, 0, 0.13, 0.33},
      {K::gas_film_free, "balis_crema_1978", 1e10, 1, 0, 0.12, 0.33},
      {K::gas_film_free, "carlson_horn_1981", 1e7, 2.5, 2, 0.60, 0.25},
      {K::gas_film_free, "carlson_horn_1981", 1e10, 2.5, 0, 0.13, 1.0 / 3.0},
      {K::gas_film_free, "dwyer_1985", 1e7, 1, 2, 0.60, 0.25},
      {K::gas_film_free, "dwyer_1985", 1e10, 1, 0, 0.13, 1.0 / 3.0},
      {K::film_air_free, "hall_1952", 1e9, 1, 0, 0.50, 0.25},
      {K::film_air_free, "germeles_1966", 1e9, 1, 0, 0.13, 0.33},
      {K::film_air_free, "fujii_1973", 1e9, 1, 0, 0.65, 0.25},
      {K::film_air_free, "kreith_kreider_1974", 1e9, 1, 2, 0.60, 0.25},
      {K::film_air_free, "balis_crema_1978", 1e9, 1, 0, 0.56, 0.25},
      {K::film_air_free, "carlson_horn_1981", 1e9, 1, 2, 0.60, 0.25},
      {K::film_air_free, "dwyer_1985", 1e9, 1, 2, 0.60, 0.25},
      {K::film_air_forced, "germeles_1966", 1e6, 1, 0, 0.37, 0.60},
      {K::film_air_forced, "fujii_1973", 1e6, 1, 0, 0.52, 0.50},
      {K::film_air_forced, "kreith_kreider_1974", 1e4, 1, 2, 0.30, 0.57},
      {K::film_air_forced, "kreith_kreider_1974", 1e5, 1, 2, 0.41, 0.55},
      {K::film_air_forced, "kreith_kreider_1974", 1e6, 1, 0, 0.03, 0.80},
      {K::film_air_forced, "carlson_horn_1981", 1e6, 1, 0, 0.37, 0.60},
      {K::film_air_forced, "carlson_horn_1981_large", 1e6, 1, 0, 0.74, 0.60},
      {K::film_air_forced, "dwyer_1985", 1e6, 1, 0, 0.37, 0.60},
  };
  for (const Row& r : rows) {
    const NusseltCorrelation n = nusselt_preset(r.kind, r.name, "f");
    EXPECT_EQ(n.name, r.name);
    EXPECT_REL(n.evaluate(r.x), r.a * (r.b + r.c * std::pow(r.x, r.d)), 1e-12);
  }
  const auto names = [](ConvectionKind k) { return nusselt_preset_names(k); };
  EXPECT_EQ(names(K::gas_film_free), (std::vector<std::string>{"dwyer_1985", "carlson_horn_1981", "germeles_1966",
                                                                "fujii_1973", "kreith_kreider_1974",
                                                                "balis_crema_1978"}));
  EXPECT_EQ(names(K::film_air_free).size(), 7u);
  EXPECT_EQ(names(K::film_air_forced).size(), 6u);
  for (K k : {K::gas_film_free, K::film_air_free, K::film_air_forced})
    for (const std::string& name : names(k)) EXPECT_EQ(nusselt_preset(k, name, "f").name, name);
}

TEST(HeatTransfer, CarlsonPiecesNearlyMeetAt1Point5E8) {
  // Oracle README reading 15: 2.+.6*GP**0.25 = 68.4 and .13*GP**(1/3) = 69.1 at GP = 1.5E8
  // (with the OCR's "6*" it would be 666). FROUDE takes the first form up to and including 1.5E8.
  const NusseltCorrelation dwyer = nusselt_preset(ConvectionKind::gas_film_free, "dwyer_1985", "f");
  EXPECT_NEAR(dwyer.evaluate(1.5e8), 68.4, 0.05);
  EXPECT_NEAR(dwyer.evaluate(std::nextafter(1.5e8, 2e8)), 69.1, 0.05);
  const NusseltCorrelation carlson = nusselt_preset(ConvectionKind::gas_film_free, "carlson_horn_1981", "f");
  EXPECT_NEAR(carlson.evaluate(1.5e8), 2.5 * 68.4, 0.1);
  EXPECT_NEAR(carlson.evaluate(1.6e8), 2.5 * 0.13 * std::cbrt(1.6e8), 1e-9);
}

TEST(HeatTransfer, UnknownNusseltPresetNamesFieldAndChoices) {
  const InputError e = input_error([] {
    nusselt_preset(ConvectionKind::film_air_forced, "carlsen", "model.heat_transfer.correlations.film_air_forced");
  });
  EXPECT_EQ(e.where(), "model.heat_transfer.correlations.film_air_forced");
  const std::string what = e.what();
  EXPECT_NE(what.find("\"carlsen\""), std::string::npos) << what;
  EXPECT_NE(what.find("carlson_horn_1981_large"), std::string::npos) << what;
}

TEST(HeatTransfer, GasAbsorptionSwitchesQ7ToQ11) {
  const HeatInputs in = day_state();
  HeatTransferOptions off = seed_options();
  HeatTransferOptions on = seed_options();
  on.gas_absorption = true;
  const HeatRates a = heat_rates(in, seed_gas_properties(), seed_film_properties(), off);
  const HeatRates b = heat_rates(in, seed_gas_properties(), seed_film_properties(), on);
  for (std::size_t i = 6; i < 11; ++i) {
    EXPECT_EQ(a.q[i], 0.0) << "Q" << i + 1;
    EXPECT_NE(b.q[i], 0.0) << "Q" << i + 1;
  }
  // Without the gas the film's effective properties lose the gas-reflection terms:
  // AV = AYV*(1+TYV/(1-RYV)) and ER = EYR*(1+TYR/(1-RYR)).
  EXPECT_REL(a.q[1], AYV * (1.0 + TYV / (1.0 - RYV)) * in.direct_solar_Wpm2 * in.cross_section_m2, 1e-12);
  EXPECT_REL(a.q[4], EYR * (1.0 + TYR / (1.0 - RYR)) * bz * in.surface_area_m2 * std::pow(in.film_temperature_K, 4),
             1e-12);
}

// The gas_ir effect's factor scales the gas's absorptivity and emissivity:
// at 0 every term is AGAS = 0's, the film's Q2, Q5 and Q6 too, and a small
// factor is close to it (a factor on Q7-Q11 alone left Q2 and Q6 at AGAS = 1's).
TEST(HeatTransfer, TheGasAbsorptionFactorGoesSmoothlyToNoAbsorption) {
  const HeatInputs in = day_state();
  HeatTransferOptions off = seed_options();
  HeatTransferOptions on = seed_options();
  on.gas_absorption = true;
  const HeatRates none = heat_rates(in, seed_gas_properties(), seed_film_properties(), off);
  const HeatRates full = heat_rates(in, seed_gas_properties(), seed_film_properties(), on);
  on.gas_absorption_factor = 0.0;
  const HeatRates zero = heat_rates(in, seed_gas_properties(), seed_film_properties(), on);
  on.gas_absorption_factor = 1e-6;
  const HeatRates tiny = heat_rates(in, seed_gas_properties(), seed_film_properties(), on);
  for (std::size_t i = 0; i < 11; ++i) {
    EXPECT_EQ(zero.q[i], none.q[i]) << "Q" << i + 1;
    EXPECT_NEAR(tiny.q[i], none.q[i], 1e-5 * std::abs(full.q[i] - none.q[i]) + 1e-12) << "Q" << i + 1;
  }
  EXPECT_NE(full.q[1], none.q[1]);  // the film's direct solar differs with the gas absorbing
}

TEST(HeatTransfer, SeedGasEmissivityReadingScalesQ10AndQ11) {
  // Oracle README section 8 item 4: EG = EYRG*TYR/(1.+RYR*EYRG1) as printed (both copies), where
  // AG, ER and EI use "1.-". The printed form makes Q10 and Q11 (1-RYR*EYRG1)/(1+RYR*EYRG1) times
  // the "-" form: with RYR = .127 and EYRG1 = 1 - 3.42E-6*Tg**.8152 (0.99967 at 230 K) that is
  // 0.87304/1.12696 = 0.7747, the README's "0.775". Nothing else changes.
  const HeatInputs in = day_state();
  HeatTransferOptions printed = seed_options();
  printed.gas_absorption = true;
  HeatTransferOptions consistent = printed;
  consistent.seed_gas_emissivity = false;
  const HeatRates p = heat_rates(in, seed_gas_properties(), seed_film_properties(), printed);
  const HeatRates c = heat_rates(in, seed_gas_properties(), seed_film_properties(), consistent);
  const double eyrg1 = 1.0 - 3.42e-6 * std::pow(in.gas_temperature_K, 0.8152);
  const double ratio = (1.0 - RYR * eyrg1) / (1.0 + RYR * eyrg1);
  EXPECT_NEAR(ratio, 0.7747, 0.0001);
  EXPECT_REL(p.q[9] / c.q[9], ratio, 1e-12);
  EXPECT_REL(p.q[10] / c.q[10], ratio, 1e-12);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(p.q[i], c.q[i]) << "Q" << i + 1;
}

TEST(HeatTransfer, SeedGasPropertiesAreFroudeData) {
  // ALF/1.83E-07/ lbm/(ft s R^BET), BET/.682/, GAM/1443./ ft/R, CV/586.73/ ft/R, RG/386.076/ ft/R.
  const GasProperties g = seed_gas_properties();
  EXPECT_REL(g.viscosity_Pa_s(rankine(400.0)), lbm_per_ft_s(1.83e-7 * std::pow(400.0, 0.682)), 1e-12);
  EXPECT_REL(g.conductivity_WpmK(rankine(400.0)), lbf_per_s_R(1443.0 * 1.83e-7 * std::pow(400.0, 0.682)), 1e-12);
  EXPECT_REL(g.cv_JpkgK, 586.73 * units::Jpkg_K_per_ft_R, 1e-12);
  // RG = 386.076 ft/R is helium's 2077 J/(kg K); CV = 586.73 ft/R is 3157 J/(kg K) (3/2 R = 3116).
  EXPECT_NEAR(g.gas_constant_JpkgK, 2077.0, 1.0);
  EXPECT_NEAR(g.cv_JpkgK, 3157.0, 1.0);
  // CF/428./ ft/R = 0.55 Btu/lb/R (oracle README reading 1): 2303 J/(kg K).
  EXPECT_NEAR(seed_film_properties().specific_heat_JpkgK, 0.55 * 4186.8, 5.0);
}

}  // namespace
}  // namespace ascent
