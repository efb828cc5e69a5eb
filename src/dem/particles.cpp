#include "silo/dem/particles.hpp"

namespace silo::dem {
namespace {

template <class T>
void permute_one(std::vector<T>& v, const std::vector<std::uint32_t>& new_to_old) {
  std::vector<T> out(new_to_old.size());
  for_each_grain(new_to_old.size(), [&](std::size_t s) { out[s] = v[new_to_old[s]]; });
  v.swap(out);
}

}  // namespace

void Particles::add(const Vec3& x, const Vec3& v, double r, double rho) {
  const double m = rho * 4.0 / 3.0 * pi * r * r * r;
  id.push_back(static_cast<std::uint32_t>(pos.size()));
  pos.push_back(x);
  vel.push_back(v);
  omega.push_back(Vec3::Zero());
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  diss_normal.push_back(0.0);
  diss_tangential.push_back(0.0);
  diss_damping.push_back(0.0);
  work.push_back(0.0);
}

void Particles::permute(const std::vector<std::uint32_t>& new_to_old) {
  for_each_array(*this, [&](auto& v) { permute_one(v, new_to_old); });
}

}  // namespace silo::dem
