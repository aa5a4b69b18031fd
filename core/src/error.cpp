#include "ascent/error.hpp"

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <utility>
#include <vector>

namespace ascent {

// Kept flat: an error added with others of its own brings them along.
void InputError::add_other(const InputError& other) {
  others_.emplace_back(other.where_, other.message_);
  for (const InputError& more : other.others_) others_.push_back(more);
}

InputError InputError::at_file(const std::string& name, const std::map<std::string, std::string>& origins) const {
  const auto origin = origins.find(where_);
  InputError named = origin != origins.end() ? InputError(origin->second, where_ + ": " + message_)
                     : where_.empty()        ? InputError(name, message_)
                                             : InputError(name + ": " + where_, message_);
  for (const InputError& o : others_) named.add_other(o.at_file(name, origins));
  return named;
}

// A value refused by two checks (the payload's range, then its being above 0
// for the balloon) is named once, by the first.
void InputErrors::add(const InputError& e) {
  const auto keep = [&](const InputError& one) {
    for (const InputError& f : found_)
      if (f.where() == one.where()) return;
    found_.emplace_back(one.where(), one.message());
  };
  keep(e);
  for (const InputError& o : e.others()) keep(o);
}

void InputErrors::throw_if_any() const {
  if (found_.empty()) return;
  InputError first = found_.front();
  for (std::size_t i = 1; i < found_.size(); ++i) first.add_other(found_[i]);
  throw first;
}

std::string format_number(double value) {
  char buffer[32];
  // A whole number under a billion in all its digits: a stop time of up to
  // "2592000 s", as the page writes it, not "2.592e+06 s" (QA).
  if (std::isfinite(value) && std::abs(value) < 1e9 && value == std::round(value))
    std::snprintf(buffer, sizeof buffer, "%.0f", value == 0.0 ? 0.0 : value);
  else
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string format_range_end(double value, RangeEnd end) {
  std::string s = format_number(value);
  const double shown = std::strtod(s.c_str(), nullptr);
  if (!std::isfinite(value) || value == 0.0 || (end == RangeEnd::lower ? shown >= value : shown <= value)) return s;
  // One step of the sixth significant digit inwards: that decimal lies
  // strictly inside, so the double read from it does too.
  const double step = std::pow(10.0, std::floor(std::log10(std::abs(value))) - 5.0);
  const double inward = end == RangeEnd::lower ? std::ceil(value / step) * step : std::floor(value / step) * step;
  return format_number(inward);
}

std::string ordinal(int n) {
  const int tens = n % 100, ones = n % 10;
  const char* suffix = (tens >= 11 && tens <= 13) ? "th" : ones == 1 ? "st" : ones == 2 ? "nd" : ones == 3 ? "rd" : "th";
  return std::to_string(n) + suffix;
}

ValueWithError format_with_error(double value, double sigma) {
  char value_text[64];
  char error_text[64];
  if (!std::isfinite(value) || !std::isfinite(sigma) || !(sigma >= 1e-9 && sigma < 1e6) || !(std::abs(value) < 1e12)) {
    std::snprintf(error_text, sizeof error_text, "%.2g", sigma);
    return {format_number(value), error_text};
  }
  // The decimal place of the error's second significant digit, after its
  // rounding (0.0996 is 0.10, to two decimals, not 0.100).
  int decimals = 1 - static_cast<int>(std::floor(std::log10(sigma)));
  if (std::round(sigma * std::pow(10.0, decimals)) >= 100.0) --decimals;
  if (decimals >= 0) {
    std::snprintf(value_text, sizeof value_text, "%.*f", decimals, value);
    std::snprintf(error_text, sizeof error_text, "%.*f", decimals, sigma);
  } else {
    const double unit = std::pow(10.0, -decimals);
    std::snprintf(value_text, sizeof value_text, "%.0f", std::round(value / unit) * unit);
    std::snprintf(error_text, sizeof error_text, "%.0f", std::round(sigma / unit) * unit);
  }
  // A value that rounds to zero is "0.00", not "-0.00".
  std::string shown = value_text;
  if (shown.front() == '-' && shown.find_first_not_of("-0.") == std::string::npos) shown.erase(0, 1);
  return {shown, error_text};
}

namespace {

constexpr std::size_t quoted_characters = 40;

// Characters of UTF-8 text (bytes that do not continue a sequence).
std::size_t characters(const std::string& text) {
  std::size_t n = 0;
  for (unsigned char c : text) n += (c & 0xC0) != 0x80;
  return n;
}

// The first quoted_characters characters, not cut inside a UTF-8 sequence.
std::string prefix(const std::string& text) {
  std::size_t end = 0, n = 0;
  while (end < text.size() && n < quoted_characters) {
    ++end;
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
    ++n;
  }
  return text.substr(0, end);
}

// Control characters written as \xNN, so that a quoted value shows what the
// file holds (QA: "1.00000000E-02^Z" printed as a number that looked valid).
std::string visible(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7F) {
      out += c;
      continue;
    }
    char code[8];
    std::snprintf(code, sizeof code, "\\x%02X", byte);
    out += code;
  }
  return out;
}

}  // namespace

std::string quoted(const std::string& text) {
  const std::size_t n = characters(text);
  if (n <= quoted_characters) return "\"" + visible(text) + "\"";
  return "\"" + visible(prefix(text)) + "\"... (" + std::to_string(n) + " characters)";
}

std::string shortened(const std::string& text) {
  const std::size_t n = characters(text);
  if (n <= quoted_characters) return text;
  return prefix(text) + "... (" + std::to_string(n) + " characters)";
}

static std::string with_unit(std::string s, const char* unit) {
  if (unit && *unit) s += std::string(" ") + unit;
  return s;
}

// The refused value with as many digits as it takes not to read as a bound
// as printed (QA: "between 1 s and 2.592e+06 s (got 2.592e+06 s)" for 2592001).
static std::string refused_with_unit(double v, const std::vector<std::pair<double, std::string>>& ends, const char* unit) {
  if (!std::isfinite(v)) return "a non-number";
  std::string s = format_number(v);
  const auto reads_as_an_end = [&] {
    for (const auto& [end, text] : ends)
      if (v != end && s == text) return true;
    return false;
  };
  for (int digits = 7; digits <= 17 && reads_as_an_end(); ++digits) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    s = buffer;
  }
  if (unit && *unit) s += std::string(" ") + unit;
  return s;
}

void require_range(const std::string& field, double value, double lo, double hi, const char* unit) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    const std::string lo_text = format_range_end(lo, RangeEnd::lower), hi_text = format_range_end(hi, RangeEnd::upper);
    throw InputError(field, "must be between " + with_unit(lo_text, unit) + " and " + with_unit(hi_text, unit) +
                                " (got " + refused_with_unit(value, {{lo, lo_text}, {hi, hi_text}}, unit) + ")");
  }
}

void require_above(const std::string& field, double value, double lo, const char* unit) {
  if (!std::isfinite(value) || value <= lo) {
    const std::string lo_text = format_number(lo);
    throw InputError(field, "must be greater than " + with_unit(lo_text, unit) + " (got " +
                                refused_with_unit(value, {{lo, lo_text}}, unit) + ")");
  }
}

}  // namespace ascent
