// Typed readers for RawConfig values. Every failure names the key, the value
// as written and where it came from, so the user can find it.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "silo/common/error.hpp"
#include "silo/common/text.hpp"
#include "silo/io/config.hpp"

namespace silo::io {
namespace {

// Boost's config parser keeps quotes; values like vertices = "0 0, 1 0" are
// documented with them, so one pair of surrounding quotes is removed.
std::string unquote(const std::string& s) {
  std::string t = trim(s);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = trim(t.substr(1, t.size() - 2));
  return t;
}

[[noreturn]] void bad_value(const std::string& key, const RawValue& v, const std::string& why) {
  throw InputError(key + " = '" + v.value + "' (" + v.origin + "): " + why);
}

}  // namespace

bool has_key(const RawConfig& raw, const std::string& key) { return raw.find(key) != nullptr; }

std::string describe(const RawConfig& raw, const std::string& key) {
  const RawValue* v = raw.find(key);
  if (!v) return key + " (default)";
  return key + " = " + unquote(v->value) + " (" + v->origin + ")";
}

InputError with_origin(const RawConfig& raw, const InputError& e) {
  const std::string msg = e.what();
  const std::string head = msg.substr(0, msg.find_first_of(" :"));  // "dem.dt", "silo.outlet_x/outlet_y"
  const auto dot = head.find('.');
  if (dot == std::string::npos) return e;
  const bool one_key = head.find('/') == std::string::npos;
  std::string origins;
  for (std::size_t start = dot + 1; start <= head.size();) {
    const std::size_t slash = std::min(head.find('/', start), head.size());
    const std::string key = head.substr(0, dot + 1) + head.substr(start, slash - start);
    if (const RawValue* v = raw.find(key))
      origins += (origins.empty() ? "" : ", ") + (one_key ? v->origin : key + ": " + v->origin);
    start = slash + 1;
  }
  return origins.empty() ? e : InputError(msg + " (" + origins + ")");
}

double read_double(const RawConfig& raw, const std::string& key, double fallback) {
  const RawValue* v = raw.find(key);
  if (!v) return fallback;
  const std::string t = unquote(v->value);
  double out = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) bad_value(key, *v, "not a number");
  if (!std::isfinite(out)) bad_value(key, *v, "not a finite number");
  return out;
}

int read_int(const RawConfig& raw, const std::string& key, int fallback) {
  const RawValue* v = raw.find(key);
  if (!v) return fallback;
  const std::string t = unquote(v->value);
  int out = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) bad_value(key, *v, "not an integer");
  return out;
}

std::uint64_t read_uint64(const RawConfig& raw, const std::string& key, std::uint64_t fallback) {
  const RawValue* v = raw.find(key);
  if (!v) return fallback;
  const std::string t = unquote(v->value);
  std::uint64_t out = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
    bad_value(key, *v, "not a non-negative integer");
  return out;
}

bool read_bool(const RawConfig& raw, const std::string& key, bool fallback) {
  const RawValue* v = raw.find(key);
  if (!v) return fallback;
  const std::string t = unquote(v->value);
  if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "0" || t == "no" || t == "off") return false;
  bad_value(key, *v, "not a boolean (expected true or false)");
}

std::string read_word(const RawConfig& raw, const std::string& key, const std::string& fallback) {
  const RawValue* v = raw.find(key);
  if (!v) return fallback;
  const std::string t = unquote(v->value);
  if (t.empty()) bad_value(key, *v, "empty value");
  return t;
}

}  // namespace silo::io
