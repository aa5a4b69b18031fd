// Errors that reach the user. Every message names the field (a JSON path
// such as "balloon.max_volume_m3") or the file and line, and what is allowed.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ascent {

class InputError : public std::runtime_error {
 public:
  InputError(std::string where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what), where_(std::move(where)), message_(what) {}
  // The field path or "file:line" the error refers to ("" when global).
  const std::string& where() const { return where_; }
  // What is wrong and what is allowed, without the field: what() is "where: message".
  const std::string& message() const { return message_; }
  // Other fields refused in the same pass (InputErrors), after this one.
  const std::vector<InputError>& others() const { return others_; }
  void add_other(const InputError& other);
  // The same errors named at a file: "day.json: launch.elevation_m: ...".
  // A field read from a line of it (`origins`, by field path: a deck's
  // "deck.fly:6 VTM (maximum volume, ft3) = 1000") is named at that line:
  // "deck.fly:6 VTM (...) = 1000: balloon.max_volume_m3: ...".
  InputError at_file(const std::string& name, const std::map<std::string, std::string>& origins = {}) const;

 private:
  std::string where_;
  std::string message_;
  std::vector<InputError> others_;
};

// Collects the refusals of independent checks, so that every field refused
// is named at once (QA: the page marked one value the core refused at a
// time, and a new one wiped out the mark of one still refused): the first
// is thrown, with the others on it.
class InputErrors {
 public:
  template <typename Check>
  void check(Check&& run) {
    try {
      run();
    } catch (const InputError& e) {
      add(e);
    }
  }
  // e and the others on it, each field once (the first refusal of it).
  void add(const InputError& e);
  bool any() const { return !found_.empty(); }
  void throw_if_any() const;

 private:
  std::vector<InputError> found_;
};

// A numeric failure of the model itself (NaN state, step size underflow).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An error partway through a computation, with what was computed up to it
// (the flight, the comparison), so that it can still be shown and written:
// an Error (ModelError, InputError) to all who need only the message.
template <typename Error, typename Partial>
class WithPartial : public Error {
 public:
  WithPartial(const Error& error, std::shared_ptr<const Partial> partial) : Error(error), partial_(std::move(partial)) {}
  const Partial& partial() const { return *partial_; }

 private:
  std::shared_ptr<const Partial> partial_;
};

// Formats a number for messages without trailing noise ("0.3", "1e+06").
std::string format_number(double value);
// A range's end as format_number writes it, rounded into the range, so that
// the value printed is one the range takes: 2 pi as an upper end is
// "6.28318", not "6.28319" (QA: the printed ends were refused).
enum class RangeEnd { lower, upper };
std::string format_range_end(double value, RangeEnd end);
// A count in words' order: "1st", "2nd", "3rd", "4th", "11th", "21st".
std::string ordinal(int n);

// A fitted value and its standard error as a measurement is written: the
// error to two significant digits and the value to the same decimal place
// ("1.964" and "0.019", "-1975" and "21", "6020" and "130"). An error that is
// not positive and finite, or outside 1e-9..1e6, leaves both as format_number
// gives them (the error to two significant digits).
struct ValueWithError {
  std::string value;
  std::string error;
};
ValueWithError format_with_error(double value, double sigma);

// Text from an input, quoted for a message: whole up to 40 characters, else
// its first 40 then its length ("1111..."... (5000000 characters)), so that a
// 5 MB cell is not echoed whole.
std::string quoted(const std::string& text);
// The same without the quotation marks (a list of header names).
std::string shortened(const std::string& text);

// Throws InputError unless lo <= value <= hi (and value is finite).
void require_range(const std::string& field, double value, double lo, double hi, const char* unit = "");
// Throws InputError unless value > lo (and finite).
void require_above(const std::string& field, double value, double lo, const char* unit = "");

}  // namespace ascent
