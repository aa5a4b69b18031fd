// Text files read at the edge (scenario documents, the seed's files, flight
// logs), with errors that name the file.
#pragma once

#include <string>
#include <string_view>

namespace ascent {

// The UTF-8 byte-order mark some editors put before a text file's first
// line; every reader skips it.
inline constexpr std::string_view utf8_bom = "\xEF\xBB\xBF";

// The whole file. InputError naming the path if it is a directory or cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace ascent
