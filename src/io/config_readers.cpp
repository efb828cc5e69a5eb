// Typed readers for RawConfig values. Every failure names the key, the value
// as written and where it came from, so the user can find it.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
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

namespace {

// A whole word as one finite number: a stream's >> would take "0.002x" as 0.002.
bool finite_number(const std::string& w, double& v) {
  const auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  return ec == std::errc() && ptr == w.data() + w.size() && std::isfinite(v);
}

}  // namespace

std::vector<double> read_number_list(const RawConfig& raw, const std::string& key,
                                     const std::vector<double>& fallback) {
  if (!has_key(raw, key)) return fallback;
  std::vector<double> out;
  std::stringstream ss(read_word(raw, key, ""));
  for (std::string item; std::getline(ss, item, ',');) {
    double v = 0.0;
    if (!finite_number(trim(item), v))
      throw InputError(describe(raw, key) + ": '" + trim(item) +
                       "' is not a number (expected \"a, b, ...\")");
    out.push_back(v);
  }
  if (out.empty()) throw InputError(describe(raw, key) + ": empty list");
  return out;
}

std::vector<RadiusClass> parse_radius_list(const RawConfig& raw, const std::string& key) {
  std::vector<RadiusClass> out;
  std::stringstream ss(read_word(raw, key, ""));
  std::string item;
  while (std::getline(ss, item, ',')) {
    // One or two whole numbers: a stream's >> would take "0.002 w" as the
    // radius with weight 1.
    std::istringstream in(item);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    if (words.empty()) throw InputError(describe(raw, key) + ": expected \"r1 w1, r2 w2, ...\"");
    RadiusClass c;
    if (words.size() > 2 || !finite_number(words[0], c.radius_m) ||
        (words.size() == 2 && !finite_number(words[1], c.weight)) || !(c.radius_m > 0.0) || !(c.weight > 0.0))
      throw InputError(describe(raw, key) + ": '" + trim(item) +
                       "' is not 'radius weight' with both positive numbers");
    out.push_back(c);
  }
  if (out.empty()) throw InputError(describe(raw, key) + ": empty list");
  double sum = 0.0;
  for (const auto& c : out) sum += c.weight;
  if (!std::isfinite(sum))
    throw InputError(describe(raw, key) + ": the weights sum to " + number_text(sum) +
                     "; they are relative, give smaller ones");
  return out;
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
  out.radii = parse_radius_list(raw, list_key);
  return out;
}

}  // namespace silo::io
