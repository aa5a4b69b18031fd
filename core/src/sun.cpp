#include "ascent/sun.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "ascent/atmosphere.hpp"
#include "ascent/error.hpp"
#include "ascent/units.hpp"

namespace ascent {

using units::rad_per_deg;

double seed_solar_constant_Wpm2() { return 96.0 * units::Wpm2_per_ftlbf_s_ft2; }

// FROUDE: SX and CX, the sines and cosines of latitude and declination.
void SolarClock::prepare() {
  const double lat = latitude_deg * rad_per_deg;
  const double dec = declination_deg * rad_per_deg;
  sin_product_ = std::sin(lat) * std::sin(dec);  // SX
  cos_product_ = std::cos(lat) * std::cos(dec);  // CX
  prepared_ = true;
  segment_ = std::numeric_limits<double>::quiet_NaN();
}

namespace {
constexpr double sun_node_interval_s = 6.0 * 3600.0;
}

SolarClock::Node SolarClock::node_at(double t) const {
  const SunAngles sun = sun_angles_at(*release_unix_s + t);
  const double lat = latitude_deg * rad_per_deg;
  const double dec = sun.declination_deg * rad_per_deg;
  return {std::sin(lat) * std::sin(dec), std::cos(lat) * std::cos(dec),
          std::remainder(sun.greenwich_hour_angle_deg - greenwich_hour_angle_deg - t / 240.0, 360.0)};
}

// FROUDE: QA = SX + CX*COS(C(1)*(GH-XG+T/240.)), XG west-positive; from a
// release time, SX, CX and the hour angle follow the calendar.
double SolarClock::cos_zenith(double t) const {
  if (!prepared_) {
    SolarClock copy = *this;
    copy.prepare();
    return copy.cos_zenith(t);
  }
  double sx = sin_product_, cx = cos_product_, drift_deg = 0.0;
  if (release_unix_s) {
    const double u = t / sun_node_interval_s;
    const double k = std::floor(u);
    if (!(k == segment_)) {
      segment_ = k;
      first_ = node_at(k * sun_node_interval_s);
      last_ = node_at((k + 1.0) * sun_node_interval_s);
    }
    const double f = u - k;
    sx = first_.sin_product + f * (last_.sin_product - first_.sin_product);
    cx = first_.cos_product + f * (last_.cos_product - first_.cos_product);
    drift_deg = first_.hour_angle_drift_deg + f * (last_.hour_angle_drift_deg - first_.hour_angle_drift_deg);
  }
  const double local_hour_angle = (greenwich_hour_angle_deg + longitude_east_deg + t / 240.0 + drift_deg) * rad_per_deg;
  return sx + cx * std::cos(local_hour_angle);
}

namespace {
// Days from 1970-01-01 to a proleptic Gregorian date (H. Hinnant's days_from_civil).
long days_from_civil(long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long>(doe) - 719468;
}
}  // namespace

double unix_seconds_from_iso8601(const std::string& text, const std::string& field) {
  const auto bad = [&]() {
    return InputError(field, "must be a UTC date-time like 2026-06-21T05:30:00Z (got " + quoted(text) + ")");
  };
  // Digits only, as ISO 8601 writes them (QA: "20:40:nan" was read as a NaN
  // second by a %lf, and "T 2:40" and "0x1p4" passed too).
  std::size_t pos = 0;
  const auto is_digit = [&] { return pos < text.size() && text[pos] >= '0' && text[pos] <= '9'; };
  const auto digits = [&](std::size_t fewest, std::size_t most) {
    int value = 0;
    std::size_t n = 0;
    for (; n < most && is_digit(); ++n, ++pos) value = value * 10 + (text[pos] - '0');
    if (n < fewest) throw bad();
    return value;
  };
  const auto expect = [&](std::string_view any_of) {
    if (pos >= text.size() || any_of.find(text[pos]) == std::string_view::npos) throw bad();
    ++pos;
  };
  const int year = digits(4, 4);
  expect("-");
  const int month = digits(1, 2);
  expect("-");
  const int day = digits(1, 2);
  expect("T ");
  const int hour = digits(1, 2);
  expect(":");
  const int minute = digits(2, 2);
  double second = 0.0;
  if (pos < text.size() && text[pos] == ':') {
    ++pos;
    second = digits(1, 2);
    if (pos < text.size() && text[pos] == '.') {
      ++pos;
      if (!is_digit()) throw bad();
      for (double place = 0.1; is_digit(); ++pos, place /= 10.0) second += place * (text[pos] - '0');
    }
  }
  const std::string zone = text.substr(pos);
  if (!(zone.empty() || zone == "Z" || zone == "z" || zone == "+00:00" || zone == "UTC")) throw bad();
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  static const int month_days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12 || hour < 0 || hour > 23 || minute < 0 || minute > 59 || second < 0.0 ||
      second >= 61.0)
    throw bad();
  if (day < 1 || day > month_days[month - 1] + (month == 2 && leap ? 1 : 0)) throw bad();
  const long days = days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day));
  return static_cast<double>(days) * 86400.0 + hour * 3600.0 + minute * 60.0 + second;
}

std::string iso8601_from_unix_seconds(double unix_seconds) {
  const double whole_days = std::floor(unix_seconds / 86400.0);
  long z = static_cast<long>(whole_days) + 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned d = doy - (153 * mp + 2) / 5 + 1;
  const unsigned m = mp < 10 ? mp + 3 : mp - 9;
  const long y = static_cast<long>(yoe) + era * 400 + (m <= 2);
  const double seconds_of_day = unix_seconds - whole_days * 86400.0;
  const int h = static_cast<int>(seconds_of_day / 3600.0);
  const int mi = static_cast<int>((seconds_of_day - h * 3600.0) / 60.0);
  const double s = seconds_of_day - h * 3600.0 - mi * 60.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%04ld-%02u-%02uT%02d:%02d:%02.0fZ", y, m, d, h, mi, std::floor(s));
  return buffer;
}

// Astronomical Almanac low-precision solar coordinates (about 0.01 degree, 1950-2050).
SunAngles sun_angles_at(double unix_seconds) {
  const double n = unix_seconds / 86400.0 + 2440587.5 - 2451545.0;  // days from J2000.0
  const double mean_longitude = 280.460 + 0.9856474 * n;
  const double mean_anomaly = (357.528 + 0.9856003 * n) * rad_per_deg;
  const double ecliptic_longitude =
      (mean_longitude + 1.915 * std::sin(mean_anomaly) + 0.020 * std::sin(2.0 * mean_anomaly)) * rad_per_deg;
  const double obliquity = (23.439 - 0.0000004 * n) * rad_per_deg;
  const double right_ascension =
      std::atan2(std::cos(obliquity) * std::sin(ecliptic_longitude), std::cos(ecliptic_longitude)) / rad_per_deg;
  const double declination = std::asin(std::sin(obliquity) * std::sin(ecliptic_longitude)) / rad_per_deg;
  const double sidereal = 280.46061837 + 360.98564736629 * n;
  double gha = std::fmod(sidereal - right_ascension, 360.0);
  if (gha < 0.0) gha += 360.0;
  return {gha, declination};
}

// FROUDE QB = -SQRT(1-(RE/(RE+AL))**2), the dip of the horizon at altitude AL.
double horizon_cos_zenith(double z) {
  const double r = earth_radius_m / (earth_radius_m + std::max(z, 0.0));
  return -std::sqrt(1.0 - r * r);
}

double solar_elevation_deg(double qa) { return 90.0 - std::acos(std::clamp(qa, -1.0, 1.0)) / rad_per_deg; }

SolarEnvironment solar_environment(double qa, double z, double air_pressure_Pa, double reference_pressure_Pa,
                                   double albedo, const Atmosphere& atmosphere, const SolarOptions& o) {
  SolarEnvironment s{};
  s.cos_zenith = qa;
  const double p_ref = o.air_mass_from_sea_level ? 101325.0 : reference_pressure_Pa;
  // FROUDE "SEE REF. 15, EQ. 38": ARMS=(BP/PO)*(SQRT(1228.6+376750.44*QA*QA)-613.8*ABS(QA)).
  const double air_mass =
      (air_pressure_Pa / p_ref) * (std::sqrt(1228.6 + 376750.44 * qa * qa) - 613.8 * std::abs(qa));
  // FROUDE "SEE REF. 12, EQ. 48": TRM1, the two-band transmittance.
  const double transmittance = 0.5 * (std::exp(-0.65 * air_mass) + std::exp(-0.095 * air_mass));
  const double gs = o.solar_constant_Wpm2 * o.radiation_factor;
  s.direct_flux_Wpm2 = gs * transmittance;
  if (qa < 0.0) {
    s.direct_flux_Wpm2 = 0.0;
    const double horizon = horizon_cos_zenith(z);  // QB
    if (horizon < qa) {
      // FROUDE "OPTICAL AIR MASS ALTITUDE [SEE REF. 12, EQ. 51]": ZZ, the tangent height of the ray.
      const double tangent_altitude = std::sqrt(1.0 - qa * qa) * (earth_radius_m + z) - earth_radius_m;
      const double tangent_air_mass = 35.1 * atmosphere.pressure_Pa(tangent_altitude) / p_ref;
      // FROUDE "SEE REF. 12, EQS. 48 & 52": FV=GS*CS*TRM2*TRM2/TRM1.
      const double t2 = 0.5 * (std::exp(-0.65 * tangent_air_mass) + std::exp(-0.095 * tangent_air_mass));
      s.direct_flux_Wpm2 = gs * t2 * t2 / transmittance;
    }
  }
  // FROUDE "DIRECTIONAL REFLECTIVITY FACTOR [SEE REF. 15, FIG. 15]": FF of the zenith angle ZS.
  // ZS = ATAN(SQRT((1-QA*QA)/(QA*QA))), the zenith angle folded into 0..90 degrees.
  s.zenith_deg = std::acos(std::min(std::abs(qa), 1.0)) / rad_per_deg;
  double ff = 1.0;
  if (s.zenith_deg > 77.2) ff = 0.09375 * s.zenith_deg - 5.4375;
  if (ff == 1.0 && s.zenith_deg > 25.0) ff = 0.0153 * s.zenith_deg + 0.6169;
  // Q6 factors GS*FF*RL*(1.-SQRT(AL/RE/2.))*QA (Kreith and Kreider Eq. 47).
  s.reflected_flux_Wpm2 =
      o.solar_constant_Wpm2 * ff * albedo * (1.0 - std::sqrt(std::max(z, 0.0) / earth_radius_m / 2.0)) * qa;
  if (qa < 0.0 && o.night_reflected_factor != 1.0) s.reflected_flux_Wpm2 *= o.night_reflected_factor;
  return s;
}

// FROUDE albedo model: RL by latitude bands (the southern hemisphere mirrors the northern).
double albedo_for_latitude(double latitude_deg) {
  const double xl = std::abs(latitude_deg);
  if (xl < 20.0) return -0.0025 * xl + 0.15;
  if (xl < 30.0) return 0.1;
  if (xl < 40.0) return 0.005 * xl - 0.05;
  return 0.0075 * xl - 0.15;
}

}  // namespace ascent
