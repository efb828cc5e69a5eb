#pragma once
// The [element] section of a config (issue 22) -> element::ElementParams, and
// what an element test writes: element_<test>.csv rows and the summary's
// part for the test. Errors name the key, the value and its origin
// (InputError, exit status 2).

#include <string>

#include <nlohmann/json.hpp>

#include "silo/element/element.hpp"
#include "silo/io/config.hpp"

namespace silo::io {

element::ElementParams read_element_params(const Config& c);

// CSV text (one row per level, or per sample of each run's curve) and the
// summary's object for one test. `phi_cs_deg`, when known (a triaxial of the
// same run), is the measured friction the oedometer's K0 is set beside
// (Jaky: 1 - sin phi_cs); the config's friction angle is given either way.
std::string oedometer_csv(const element::OedometerResult& r);
nlohmann::json oedometer_summary(const element::OedometerResult& r, double config_phi_deg,
                                 const double* phi_cs_deg);
std::string triaxial_csv(const element::TriaxialResult& r);
nlohmann::json triaxial_summary(const element::TriaxialResult& r, double config_phi_deg);
std::string wave_csv(const element::WaveResult& r);
nlohmann::json wave_summary(const element::WaveResult& r);

}  // namespace silo::io
