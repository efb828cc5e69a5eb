#pragma once
// EN 1991-4:2006 Annex E, Table E.1: mean properties and conversion factors
// of particulate solids. The rows are compiled into the program (a user's
// `material.name = wheat` must not depend on a data file being found at run
// time); tests/material checks them against tests/data/en1991-4_table_e1.csv.

#include <span>
#include <string_view>

namespace silo::material {

struct En1991Row {
  std::string_view name;
  double gamma_l_kN_m3;  // lower characteristic unit weight
  double gamma_u_kN_m3;  // upper characteristic unit weight
  double phi_r_deg;      // angle of repose
  double phi_im_deg;     // mean angle of internal friction
  double a_phi;          // conversion factor for phi_i
  double K_m;            // mean lateral pressure ratio
  double a_K;            // conversion factor for K
  double mu_m_D1;        // mean wall friction coefficient, wall class D1 (slippery)
  double mu_m_D2;        // D2 (smooth)
  double mu_m_D3;        // D3 (rough)
  double a_mu;           // conversion factor for mu
  double C_op;           // patch load solid reference factor
};

std::span<const En1991Row> en1991_rows();
// nullptr if `name` is not a row of the table.
const En1991Row* find_en1991_row(std::string_view name);

}  // namespace silo::material
