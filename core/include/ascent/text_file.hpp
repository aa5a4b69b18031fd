// Text files read at the edge (scenario documents, the seed's files, flight
// logs), with errors that name the file.
#pragma once

#include <istream>
#include <string>
#include <string_view>

namespace ascent {

// The UTF-8 byte-order mark some editors put before a text file's first
// line; every reader skips it.
inline constexpr std::string_view utf8_bom = "\xEF\xBB\xBF";

// The longest file read_text_file takes: a 1 Hz flight log of a month is
// some 300 MB.
inline constexpr std::size_t max_text_file_bytes = std::size_t{1} << 30;

// The whole file. InputError naming the path if it is a directory or cannot
// be read, if it is not UTF-8 or ASCII text (check_text), or if it is longer
// than max_text_file_bytes.
std::string read_text_file(const std::string& path);
// The same for a stream (standard input), its messages naming it `name`.
std::string read_text_stream(std::istream& in, const std::string& name);

// InputError naming the file (and the line, for a NUL byte) unless the text
// can be UTF-8 or ASCII: a UTF-16 or UTF-32 byte-order mark, or a NUL byte
// (UTF-16 without a mark, a binary file), is refused with what to save it as.
// Every reader calls it on the text it is given.
void check_text(std::string_view text, const std::string& name);

// The text with CRLF and CR-only (old Mac) line endings made LF: every
// reader takes the three alike.
std::string lf_line_endings(std::string text);

// A decimal number ("12", "-1.5e3", "+.5"), finite; strtod alone also reads
// hexadecimal ("0x10"), "inf" and "nan". The CSV reader's cells, the decks'
// values and the CLI's numeric flags are read with it.
bool parse_decimal(const std::string& text, double& out);

}  // namespace ascent
