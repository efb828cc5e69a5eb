// Typed readers for RawConfig values. Every failure names the key, the value
// as written and where it came from, so the user can find it.

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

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

RadiusDistribution read_radius_distribution(const RawConfig& raw, const std::string& section,
                                            double r_min_default_m, double r_max_default_m) {
  const std::string list_key = section + ".radii", min_key = section + ".r_min", max_key = section + ".r_max";
  RadiusDistribution out;
  if (!has_key(raw, list_key)) {
    out.r_min_m = read_double(raw, min_key, r_min_default_m);
    out.r_max_m = read_double(raw, max_key, std::max(r_max_default_m, out.r_min_m));
    if (!(out.r_min_m > 0.0)) throw InputError(describe(raw, min_key) + ": must be positive (m)");
    if (out.r_max_m < out.r_min_m)
      throw InputError(describe(raw, max_key) + ": below " + describe(raw, min_key));
    return out;
  }
  for (const std::string& k : {min_key, max_key})
    if (has_key(raw, k)) throw InputError(describe(raw, k) + ": not used together with " + list_key);
  std::stringstream ss(read_word(raw, list_key, ""));
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::istringstream in(item);
    RadiusClass c;
    if (!(in >> c.radius_m)) throw InputError(describe(raw, list_key) + ": expected \"r1 w1, r2 w2, ...\"");
    if (!(in >> c.weight)) c.weight = 1.0;
    std::string rest;
    if (in >> rest || !(c.radius_m > 0.0) || !(c.weight > 0.0) || !std::isfinite(c.radius_m) ||
        !std::isfinite(c.weight))
      throw InputError(describe(raw, list_key) + ": '" + trim(item) +
                       "' is not 'radius weight' with both positive");
    out.radii.push_back(c);
  }
  if (out.radii.empty()) throw InputError(describe(raw, list_key) + ": empty list");
  return out;
}

}  // namespace silo::io
