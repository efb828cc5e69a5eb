#pragma once
// Text helpers every module's messages and parsers share, so that a value
// reads the same in every error message.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"

namespace silo {

// A number for a message. Ten significant digits by default: enough to tell
// two nearly equal values apart in a "must be smaller than" message, short
// enough to read.
inline std::string number_text(double v, int significant_digits = 10) {
  std::ostringstream os;
  os.precision(significant_digits);
  os << v;
  return os.str();
}

// "(x, y)", a plan point in a message.
inline std::string point_text(const Vec2& p) {
  return "(" + number_text(p.x()) + ", " + number_text(p.y()) + ")";
}

// `s` without leading and trailing blanks (space, tab, CR, LF).
inline std::string trim(std::string_view s) {
  constexpr std::string_view blanks = " \t\r\n";
  const auto b = s.find_first_not_of(blanks);
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(blanks);
  return std::string(s.substr(b, e - b + 1));
}

// The whole of a file's bytes, or InputError(`unreadable`): every input a
// command reads whole (a config, a checkpoint, a run's CSV, a dump).
inline std::string read_whole_file(const std::filesystem::path& path, const std::string& unreadable) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(unreadable);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace silo
