#include "ascent/text_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ascent/error.hpp"

namespace ascent {

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be opened");
  return read_text_stream(in, path);
}

std::string read_text_stream(std::istream& in, const std::string& name) {
  // Read in pieces, each checked as it comes: a device that never ends
  // (QA: /dev/zero as FILE) was read until the memory ran out and the
  // process was killed. Its first NUL byte is refused at once, and text
  // without end at max_text_file_bytes.
  std::string whole;
  char piece[1 << 16];
  while (in) {
    in.read(piece, sizeof piece);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    whole.append(piece, got);
    if (std::memchr(piece, '\0', got)) check_text(whole, name);
    if (whole.size() > max_text_file_bytes)
      throw InputError(name, "is larger than " + std::to_string(max_text_file_bytes >> 20) +
                                 " MiB: no scenario, deck or flight log is that long (is it the right file?)");
  }
  if (in.bad()) throw InputError(name, "cannot be read");
  check_text(whole, name);
  return whole;
}

void check_text(std::string_view text, const std::string& name) {
  const auto starts = [&](std::string_view mark) { return text.substr(0, mark.size()) == mark; };
  const char* encoding = starts(std::string_view("\xFF\xFE\0\0", 4))   ? "UTF-32"
                         : starts(std::string_view("\0\0\xFE\xFF", 4)) ? "UTF-32"
                         : starts("\xFF\xFE") || starts("\xFE\xFF")    ? "UTF-16"
                                                                       : nullptr;
  if (encoding)
    throw InputError(name, std::string("is ") + encoding + " text (it starts with a " + encoding +
                               " byte-order mark): the file must be UTF-8 or ASCII text (save it as UTF-8)");
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return;
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n'));
  throw InputError(name + ":" + std::to_string(line),
                   "holds a NUL byte, as UTF-16 text or a binary file does: the file must be UTF-8 or ASCII text");
}

std::string lf_line_endings(std::string text) {
  if (text.find('\r') == std::string::npos) return text;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') out += text[i];
    else if (i + 1 >= text.size() || text[i + 1] != '\n') out += '\n';  // CR alone; CR LF keeps the LF
  }
  return out;
}

bool parse_decimal(const std::string& text, double& out) {
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(out);
}

}  // namespace ascent
