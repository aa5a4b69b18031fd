#include "ascent/text_file.hpp"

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
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot be read");
  return text.str();
}

}  // namespace ascent
