#include "silo/material/en1991_table.hpp"

#include <array>

namespace silo::material {
namespace {

// EN 1991-4:2006, Annex E, Table E.1 "Particulate solids properties" (mean
// values and conversion factors), as transcribed in
// tests/data/en1991-4_table_e1.csv.
// Columns: gamma_l, gamma_u (kN/m^3), phi_r, phi_im (deg), a_phi, K_m, a_K,
// mu_m for wall classes D1, D2, D3, a_mu, C_op.
constexpr std::array<En1991Row, 9> rows{{
    {"default", 6.0, 22.0, 40, 35, 1.3, 0.50, 1.5, 0.32, 0.39, 0.50, 1.40, 1.0},
    {"barley", 7.0, 8.0, 31, 28, 1.14, 0.59, 1.11, 0.24, 0.33, 0.48, 1.16, 0.5},
    {"cement", 13.0, 16.0, 36, 30, 1.22, 0.54, 1.20, 0.41, 0.46, 0.51, 1.07, 0.5},
    {"coal", 7.0, 10.0, 36, 31, 1.16, 0.52, 1.15, 0.44, 0.49, 0.59, 1.12, 0.6},
    {"flyash", 8.0, 15.0, 41, 35, 1.16, 0.46, 1.20, 0.51, 0.62, 0.72, 1.07, 0.5},
    {"iron_ore_pellets", 19.0, 22.0, 36, 31, 1.16, 0.52, 1.15, 0.49, 0.54, 0.59, 1.12, 0.5},
    {"maize", 7.0, 8.0, 35, 31, 1.14, 0.53, 1.14, 0.22, 0.36, 0.53, 1.24, 0.9},
    {"sand", 14.0, 16.0, 39, 36, 1.09, 0.45, 1.11, 0.38, 0.48, 0.57, 1.16, 0.4},
    {"wheat", 7.5, 9.0, 34, 30, 1.12, 0.54, 1.11, 0.24, 0.38, 0.57, 1.16, 0.5},
}};

}  // namespace

std::span<const En1991Row> en1991_rows() { return rows; }

const En1991Row* find_en1991_row(std::string_view name) {
  for (const auto& r : rows)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace silo::material
