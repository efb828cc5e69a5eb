// RawConfig -> Config: the [silo], [material], [reference] and [output]
// sections. Model sections are checked for unknown keys here and read by
// their own readers.

#include "silo/io/config.hpp"

#include <cctype>

#include "silo/io/output.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "silo/common/error.hpp"
#include "silo/common/vec.hpp"
#include "silo/io/config_words.hpp"

namespace silo::io {
namespace {

// Optimal-string-alignment distance: Levenshtein plus the swap of two
// neighbours, the commonest typing slip (diamter, heigth).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// "did you mean X?" for the candidate nearest `word`, if near enough to be a
// slip rather than another word: within 2 edits or a third of `length`.
std::string nearest_hint(const std::string& word, std::size_t length,
                         const std::vector<std::string>& candidates, const std::string& open = "",
                         const std::string& close = "") {
  const std::string* best = nullptr;
  std::size_t best_d = std::max<std::size_t>(2, length / 3) + 1;
  for (const auto& c : candidates)
    if (const std::size_t d = edit_distance(word, c); d < best_d) best = &c, best_d = d;
  return best ? "did you mean " + open + *best + close + "?" : "";
}

// A key known in another section ("[silo] grain_diameter"), else the nearest key.
std::string key_hint(const std::string& key, const std::vector<std::string>& keys) {
  const std::string name = key.substr(key.find('.'));
  for (const auto& k : keys)
    if (k.size() > name.size() && k.compare(k.size() - name.size(), name.size(), name) == 0)
      return "did you mean " + k + "?";
  return nearest_hint(key, name.size() - 1, keys);
}

// "; HINT " or "; " before the list of what is known.
std::string with_hint(const std::string& hint) { return hint.empty() ? "; " : "; " + hint + " "; }

void check_known_keys(const RawConfig& raw) {
  std::vector<std::string> keys;
  for (const auto& k : known_keys()) keys.emplace_back(k.key);
  const auto sections = known_sections();
  for (const auto& [key, v] : raw.values) {
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    const std::string section = key.substr(0, key.find('.'));
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
      std::string list;
      for (const auto& s : sections) list += (list.empty() ? "" : ", ") + s;
      throw InputError("unknown section [" + section + "] (" + v.origin + ")" +
                       with_hint(nearest_hint(section, section.size(), sections, "[", "]")) +
                       "sections are: " + list);
    }
    std::string list;
    for (const auto& k : keys)
      if (k.rfind(section + ".", 0) == 0) list += (list.empty() ? "" : ", ") + k.substr(section.size() + 1);
    throw InputError("unknown key " + key + " (" + v.origin + ")" + with_hint(key_hint(key, keys)) + "[" +
                     section + "] keys are: " + list);
  }
}

double required_positive(const RawConfig& raw, const std::string& key, const char* unit) {
  if (!has_key(raw, key)) throw InputError(key + " is required (" + unit + ")");
  const double v = read_double(raw, key, 0.0);
  if (v <= 0.0) throw InputError(describe(raw, key) + ": must be positive (" + unit + ")");
  return v;
}

// Keys that only make sense for some shapes: rejecting the others catches a
// `diameter` left in a rectangle's config that the user thinks is in effect.
void reject_unused_shape_keys(const RawConfig& raw, const std::string& shape,
                              std::initializer_list<const char*> used) {
  static const char* shape_keys[] = {"silo.diameter", "silo.segments", "silo.circle_mode", "silo.width",
                                     "silo.depth",    "silo.side",     "silo.vertices"};
  for (const char* key : shape_keys) {
    if (!has_key(raw, key)) continue;
    if (std::find_if(used.begin(), used.end(), [&](const char* u) { return std::string(u) == key; }) ==
        used.end())
      throw InputError(describe(raw, key) + ": not used by silo.shape = " + shape);
  }
}

geometry::SiloSection circle_section(const RawConfig& raw) {
  const double d = required_positive(raw, "silo.diameter", "m");
  const int n = read_int(raw, "silo.segments", 64);
  if (n < 3 || n > 100000) throw InputError(describe(raw, "silo.segments") + ": must be in [3, 100000]");
  return geometry::make_circle(
      d, n, read_keyword(raw, "silo.circle_mode", circle_mode_words, geometry::CircleMode::area_preserving));
}

geometry::SiloSection rectangle_section(const RawConfig& raw) {
  return geometry::make_rectangle(required_positive(raw, "silo.width", "m"),
                                  required_positive(raw, "silo.depth", "m"));
}

geometry::SiloSection square_section(const RawConfig& raw) {
  return geometry::make_square(required_positive(raw, "silo.side", "m"));
}

geometry::SiloSection hexagon_section(const RawConfig& raw) {
  return geometry::make_hexagon(required_positive(raw, "silo.diameter", "m"));
}

geometry::SiloSection polygon_section(const RawConfig& raw) {
  if (!has_key(raw, "silo.vertices")) throw InputError("silo.vertices is required for silo.shape = polygon");
  const RawValue& v = *raw.find("silo.vertices");
  const std::string where = "silo.vertices (" + v.origin + ")";
  return geometry::SiloSection::from_vertices(
      geometry::parse_vertex_list(read_word(raw, "silo.vertices", ""), where), where);
}

// silo.shape: the word, the keys that shape reads, its builder (STYLE §5).
struct ShapeRow {
  const char* word;
  std::initializer_list<const char*> keys;
  geometry::SiloSection (*build)(const RawConfig&);
};
const ShapeRow shape_table[] = {
    {"circle", {"silo.diameter", "silo.segments", "silo.circle_mode"}, circle_section},
    {"rectangle", {"silo.width", "silo.depth"}, rectangle_section},
    {"square", {"silo.side"}, square_section},
    {"hexagon", {"silo.diameter"}, hexagon_section},
    {"polygon", {"silo.vertices"}, polygon_section},
};

geometry::SiloSection build_section(const RawConfig& raw, std::string& shape) {
  if (!has_key(raw, "silo.shape"))
    throw InputError("silo.shape is required (" + word_list(shape_table, "|") + ")");
  shape = read_word(raw, "silo.shape", "");
  const ShapeRow* row = find_word(shape_table, shape);
  if (!row)
    throw InputError(describe(raw, "silo.shape") +
                     ": unknown shape (expected one of: " + word_list(shape_table) + ")");
  reject_unused_shape_keys(raw, shape, row->keys);
  return row->build(raw);
}

geometry::SiloGeometry build_geometry(const RawConfig& raw, std::string& shape) {
  geometry::SiloGeometry g{build_section(raw, shape), 0.0, {}, 0.0, 0.0};
  g.height_m = required_positive(raw, "silo.height", "m");
  g.outlet.shape = read_keyword(raw, "silo.outlet_shape", outlet_shape_words, geometry::OutletShape::none);
  if (g.outlet.shape == geometry::OutletShape::none) {
    for (const char* key : {"silo.outlet_size", "silo.outlet_depth", "silo.outlet_x", "silo.outlet_y"})
      if (has_key(raw, key))
        throw InputError(describe(raw, key) + ": not used with silo.outlet_shape = none");
  } else {
    g.outlet.size_m = required_positive(raw, "silo.outlet_size", "m");
    if (g.outlet.shape == geometry::OutletShape::circle && has_key(raw, "silo.outlet_depth"))
      throw InputError(describe(raw, "silo.outlet_depth") + ": only for silo.outlet_shape = rectangle");
    g.outlet.depth_m = read_double(raw, "silo.outlet_depth", g.outlet.size_m);
    if (g.outlet.depth_m <= 0.0) throw InputError(describe(raw, "silo.outlet_depth") + ": must be positive");
    const Vec2 centre = g.section.central_point();
    g.outlet.centre =
        Vec2(read_double(raw, "silo.outlet_x", centre.x()), read_double(raw, "silo.outlet_y", centre.y()));
  }
  g.hopper_height_m = read_double(raw, "silo.hopper_height", 0.0);
  if (g.hopper_height_m < 0.0) throw InputError(describe(raw, "silo.hopper_height") + ": must be >= 0");
  if (g.has_hopper()) {
    g.hopper_outlet_m = required_positive(raw, "silo.hopper_outlet", "m");
    if (g.outlet.shape == geometry::OutletShape::none) g.outlet.centre = g.section.central_point();
  } else if (has_key(raw, "silo.hopper_outlet")) {
    throw InputError(describe(raw, "silo.hopper_outlet") + ": needs silo.hopper_height > 0");
  }
  try {
    geometry::validate(g);
  } catch (const InputError& e) {
    throw with_origin(raw, e);
  }
  return g;
}

material::Material build_material(const RawConfig& raw) {
  material::Material m;
  m.name = read_word(raw, "material.name", "");
  if (!m.name.empty()) {
    m.en1991 = material::find_en1991_row(m.name);
    if (!m.en1991) {
      std::string list;
      for (const auto& r : material::en1991_rows()) list += (list.empty() ? "" : ", ") + std::string(r.name);
      throw InputError(describe(raw, "material.name") + ": not in EN 1991-4 Table E.1 (known: " + list + ")");
    }
  }
  m.wall_class = material::parse_wall_class(read_word(raw, "material.wall_class", "D2"));
  if (has_key(raw, "material.wall_class") && !m.en1991)
    throw InputError(describe(raw, "material.wall_class") +
                     ": only used with a named material (material.name)");
  m.grain_diameter_m = required_positive(raw, "material.grain_diameter", "m");
  const material::En1991Row* row = m.en1991;
  if (row) {
    const double mu_m = m.wall_class == material::WallClass::D1   ? row->mu_m_D1
                        : m.wall_class == material::WallClass::D2 ? row->mu_m_D2
                                                                  : row->mu_m_D3;
    m.friction_angle_deg = read_double(raw, "material.friction_angle", row->phi_im_deg);
    m.wall_friction_angle_deg = read_double(raw, "material.wall_friction_angle", rad_to_deg(std::atan(mu_m)));
    m.repose_angle_deg = read_double(raw, "material.repose_angle", row->phi_r_deg);
    const double gamma_mean = 0.5 * (row->gamma_l_kN_m3 + row->gamma_u_kN_m3) * 1e3;
    m.density_kg_m3 = read_double(raw, "material.density", gamma_mean / (gravity_m_s2 * 0.6));
  } else {
    for (const char* key : {"material.friction_angle", "material.wall_friction_angle"})
      if (!has_key(raw, key))
        throw InputError(std::string(key) + " is required when material.name is not given");
    m.friction_angle_deg = read_double(raw, "material.friction_angle", 0.0);
    m.wall_friction_angle_deg = read_double(raw, "material.wall_friction_angle", 0.0);
    m.repose_angle_deg = read_double(raw, "material.repose_angle", m.friction_angle_deg);
    m.density_kg_m3 = required_positive(raw, "material.density", "kg/m^3");
  }
  if (has_key(raw, "material.K")) m.K = read_double(raw, "material.K", 0.0);
  if (has_key(raw, "material.unit_weight"))
    m.unit_weight_N_m3 = read_double(raw, "material.unit_weight", 0.0);
  try {
    material::validate(m);
  } catch (const InputError& e) {
    // name the origin of the value where the user wrote it
    const std::string msg = e.what();
    const std::string key = msg.substr(0, msg.find(' '));
    const RawValue* v = raw.find(key);
    throw InputError(v ? msg + " (" + v->origin + ")" : msg + " (value from material.name = " + m.name + ")");
  }
  return m;
}

}  // namespace

Config build_config(const RawConfig& raw) {
  check_known_keys(raw);
  std::string shape;
  geometry::SiloGeometry silo = build_geometry(raw, shape);
  material::Material mat = build_material(raw);
  const double d_c = silo.section.inscribed_diameter_m();
  if (mat.grain_diameter_m >= d_c)
    throw InputError(describe(raw, "material.grain_diameter") +
                     ": a grain larger than the section (d_c = " + std::to_string(d_c) +
                     " m, its largest inscribed circle): not one grain fits across, no model applies");
  ReferenceConfig ref;
  ref.K_rule = reference::parse_k_rule(read_word(raw, "reference.K_rule", "jaky"));
  if (ref.K_rule == reference::KRule::given && !mat.K)
    throw InputError(describe(raw, "reference.K_rule") + ": needs material.K");
  if (mat.K && ref.K_rule != reference::KRule::given)
    throw InputError(describe(raw, "material.K") + ": only used with reference.K_rule = given");
  ref.packing_fraction = read_double(raw, "reference.packing_fraction", 0.6);
  if (ref.packing_fraction <= 0.0 || ref.packing_fraction > 0.7405)
    throw InputError(describe(raw, "reference.packing_fraction") +
                     ": must be in (0, 0.7405] (0.7405 = densest sphere packing)");
  ref.points = read_int(raw, "reference.points", 41);
  if (ref.points < 2 || ref.points > 100000)
    throw InputError(describe(raw, "reference.points") + ": must be in [2, 100000]");
  OutputConfig out;
  out.vtk = read_bool(raw, "output.vtk", false);
  out.plot = read_bool(raw, "output.plot", false);
  return Config{raw, shape, std::move(silo), std::move(mat), ref, out};
}

void require_flat_floor(const Config& c, const char* model) {
  if (!c.silo.has_hopper()) return;
  throw InputError(
      describe(c.raw, "silo.hopper_height") + ", " + describe(c.raw, "silo.hopper_outlet") + ": " + model +
      " models a flat floor only, not a hopper; run silo dem for the hopper, or remove "
      "silo.hopper_height and silo.hopper_outlet to compute the vertical walls over a flat floor");
}

RawConfig scale_lengths(const RawConfig& raw, double s) {
  static const char* const lengths[] = {
      "silo.diameter",       "silo.width",        "silo.depth",    "silo.side",          "silo.height",
      "silo.outlet_size",    "silo.outlet_depth", "silo.outlet_x", "silo.outlet_y",      "silo.hopper_height",
      "silo.hopper_outlet",  "ca.heap_x",         "ca.heap_y",     "deposit.fill_x",     "deposit.fill_y",
      "deposit.fill_height", "dem.fill_x",        "dem.fill_y",    "dem.inlet_diameter", "dem.insert_height",
      "dem.band_height"};
  RawConfig out = raw;
  const std::string why = " scaled by " + format_double(s) + " (the geometrically similar silo)";
  for (const char* key : lengths) {
    const RawValue* v = raw.find(key);
    if (!v) continue;
    out.set(key, format_double(s * read_double(raw, key, 0.0)), v->origin + why);
  }
  if (const RawValue* v = raw.find("silo.vertices")) {
    std::string text, number;
    for (char ch : v->value + ' ') {
      if (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '+' || ch == 'e' ||
          ch == 'E') {
        number += ch;
        continue;
      }
      if (!number.empty()) text += format_double(s * std::stod(number));
      number.clear();
      if (ch != '"') text += ch;
    }
    out.set("silo.vertices", text.substr(0, text.size() - 1), v->origin + why);
  }
  return out;
}

UnitWeight reference_unit_weight(const Config& c, double packing_fraction) {
  if (c.material.unit_weight_N_m3) return {*c.material.unit_weight_N_m3, "material.unit_weight"};
  if (c.material.en1991 && !has_key(c.raw, "material.density")) {
    const auto* r = c.material.en1991;
    return {0.5 * (r->gamma_l_kN_m3 + r->gamma_u_kN_m3) * 1e3,
            "EN 1991-4 Table E.1 mean of gamma_l and gamma_u (" + std::string(r->name) + ")"};
  }
  return {c.material.density_kg_m3 * gravity_m_s2 * packing_fraction,
          "rho_s g packing_fraction with packing_fraction = " + std::to_string(packing_fraction)};
}

}  // namespace silo::io
