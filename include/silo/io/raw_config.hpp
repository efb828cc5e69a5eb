#pragma once
// A config as text: every "section.key" with its value and where it came
// from ("configs/default.ini:12" or "--set"). The CLI fills it (Boost parses
// the file there, at the edge); io::build_config turns it into typed,
// validated structs. Tests build RawConfigs directly.

#include <map>
#include <string>
#include <vector>

namespace silo::io {

struct RawValue {
  std::string value;
  std::string origin;  // "file:line" or "--set"
};

struct RawConfig {
  std::string file;                        // the config file's path as given
  std::map<std::string, RawValue> values;  // "section.key" -> value

  const RawValue* find(const std::string& key) const {
    auto it = values.find(key);
    return it == values.end() ? nullptr : &it->second;
  }
  void set(const std::string& key, std::string value, std::string origin = "--set") {
    values[key] = RawValue{std::move(value), std::move(origin)};
  }
};

// One row per accepted key: the table that `silo --help`, the parser and the
// error messages share. Adding a key means one row here and its reader in
// config.cpp.
struct KeyInfo {
  const char* key;  // "section.key"
  std::string help;
};
const std::vector<KeyInfo>& known_keys();
// The sections of known_keys(), in order of first appearance.
std::vector<std::string> known_sections();

}  // namespace silo::io
