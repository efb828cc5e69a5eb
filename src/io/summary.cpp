#include "silo/io/summary.hpp"

#include <fstream>
#include <string>

namespace silo::io {

nlohmann::json inputs_json(const RawConfig& raw) {
  nlohmann::json j;
  j["config_file"] = raw.file;
  nlohmann::json values = nlohmann::json::object();
  for (const auto& [key, v] : raw.values) values[key] = {{"value", v.value}, {"origin", v.origin}};
  j["values"] = values;
  return j;
}

nlohmann::json geometry_json(const Config& c) {
  const auto& s = c.silo.section;
  nlohmann::json j;
  j["shape"] = c.shape;
  j["vertices"] = s.vertices().size();
  j["area_m2"] = s.area_m2();
  j["perimeter_m"] = s.perimeter_m();
  j["hydraulic_radius_m"] = s.hydraulic_radius_m();
  j["inscribed_diameter_m"] = s.inscribed_diameter_m();
  j["convex"] = s.is_convex();
  j["bbox_m"] = {s.bbox_min().x(), s.bbox_min().y(), s.bbox_max().x(), s.bbox_max().y()};
  j["height_m"] = c.silo.height_m;
  j["hopper_height_m"] = c.silo.hopper_height_m;
  if (c.silo.has_hopper()) {
    j["hopper_outlet_m"] = c.silo.hopper_outlet_m;
    j["hopper_half_angle_deg"] = c.silo.hopper_half_angle_deg();
  }
  const char* outlet = c.silo.outlet.shape == geometry::OutletShape::none     ? "none"
                       : c.silo.outlet.shape == geometry::OutletShape::circle ? "circle"
                                                                              : "rectangle";
  j["outlet"] = {{"shape", outlet},
                 {"size_m", c.silo.outlet.size_m},
                 {"depth_m", c.silo.outlet.depth_m},
                 {"x_m", c.silo.outlet.centre.x()},
                 {"y_m", c.silo.outlet.centre.y()}};
  return j;
}

nlohmann::json material_json(const Config& c) {
  const auto& m = c.material;
  nlohmann::json j;
  j["name"] = m.name.empty() ? "custom" : m.name;
  j["grain_diameter_m"] = m.grain_diameter_m;
  j["density_kg_m3"] = m.density_kg_m3;
  j["friction_angle_deg"] = m.friction_angle_deg;
  j["wall_friction_angle_deg"] = m.wall_friction_angle_deg;
  j["repose_angle_deg"] = m.repose_angle_deg;
  j["mu"] = m.mu();
  j["mu_w"] = m.mu_w();
  if (m.en1991) j["wall_class"] = material::to_string(m.wall_class);
  return j;
}

nlohmann::json summary_header(const char* command, const Config& c, const ReferenceSetup& ref) {
  nlohmann::json s;
  s["command"] = command;
  s["inputs"] = inputs_json(c.raw);
  s["geometry"] = geometry_json(c);
  s["material"] = material_json(c);
  s["references"] = reference_summary(ref);
  return s;
}

nlohmann::json fit_json(const reference::JanssenFit& f) {
  nlohmann::json j = {{"status", reference::to_string(f.status)},
                      {"valid", f.determined()},
                      {"r2", f.r2},
                      {"points", f.points},
                      {"z_from_m", f.z_from_m},
                      {"z_to_m", f.z_to_m},
                      {"criteria",
                       {{"min_points", reference::kFitMinPoints},
                        {"min_r2", reference::kFitMinR2},
                        {"z0", "within the fitted depths"}}}};
  if (f.determined()) {
    j.update({{"p_sat_Pa", f.p_sat_Pa}, {"z0_m", f.z0_m}, {"K_eff", f.K_eff}});
  } else {
    j["reason"] = f.reason;
    if (f.status == reference::FitStatus::not_saturated) j["z0_lower_bound_m"] = f.z_to_m;
  }
  return j;
}

double peak_rss_MiB() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return 0.0;
}

}  // namespace silo::io
