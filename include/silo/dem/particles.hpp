#pragma once
// Per-grain state of the DEM core as a struct of arrays (STYLE §2): one array
// per quantity, indexed by the grain's current slot. Slots are permuted when
// the grains are re-sorted by cell; `id` is the stable identity (insertion
// order) that keys the contact history and the output.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <omp.h>

#include "silo/common/vec.hpp"

namespace silo::dem {

// Loops over fewer grains run on one thread: below this, OpenMP's fork/join
// costs more than the work (the result is the same either way).
inline constexpr std::ptrdiff_t kParallelMin = 512;

// Calls body(i) for i in [0, n): on the OpenMP team when n >= parallel_min
// (static schedule), else in a plain loop (no fork/join cost at all).
template <class Body>
void for_each_grain(std::size_t n, Body&& body, std::ptrdiff_t parallel_min = kParallelMin) {
  const auto sn = static_cast<std::ptrdiff_t>(n);
  if (sn < parallel_min) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < sn; ++i) body(static_cast<std::size_t>(i));
}

// Calls range(begin, end) once on every thread of the team with its share
// of [0, n), split by work as for_each_grain_balanced below, or once with [0, n) on one
// thread when n < parallel_min. Every thread calls it, also with an empty
// share, so `range` may hold a barrier (#pragma omp barrier).
template <class Work, class Range>
void for_each_thread_range(std::size_t n, Work&& work, Range&& range,
                           std::ptrdiff_t parallel_min = kParallelMin) {
  const auto sn = static_cast<std::ptrdiff_t>(n);
  if (sn < parallel_min) {
    range(std::size_t{0}, n);
    return;
  }
  const double total = double(work(n));
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    // First iteration whose preceding cost reaches share k of the total.
    const auto start = [&](int k) {
      if (k >= nt) return n;
      const double goal = total * double(k) / double(nt);
      std::size_t lo = 0, hi = n;
      while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (double(work(mid)) < goal)
          lo = mid + 1;
        else
          hi = mid;
      }
      return lo;
    };
    range(start(t), start(t + 1));
  }
}

// The same for loops whose iterations differ in work (the force passes):
// the grains are sorted by cell with z slowest, so an even split by count
// gives one thread the packed bottom of a bed and the other its falling top.
// `work(i)` (non-decreasing, work(0) = 0) is the cost of iterations [0, i);
// thread t of T takes the iterations whose cost lies in [t/T, (t+1)/T) of
// the total. A static split, not a dynamic schedule: each thread keeps its
// rows, and their data stays in its core's cache from step to step (a
// dynamic schedule made two threads slower than one). Each iteration writes
// only its own grain's results, so the result does not depend on the split.
template <class Work, class Body>
void for_each_grain_balanced(std::size_t n, Work&& work, Body&& body,
                             std::ptrdiff_t parallel_min = kParallelMin) {
  for_each_thread_range(
      n, work,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) body(i);
      },
      parallel_min);
}

struct Particles {
  std::vector<Vec3> pos;            // centre, m
  std::vector<Vec3> vel;            // m/s
  std::vector<Vec3> omega;          // angular velocity, rad/s
  std::vector<Vec3> force;          // total force of the last force stage, N
  std::vector<Vec3> torque;         // N m
  std::vector<double> radius;       // m
  std::vector<double> mass;         // kg
  std::vector<double> inv_mass;     // 1/kg
  std::vector<double> inv_inertia;  // 1/(kg m^2), solid sphere I = 2/5 m r^2
  std::vector<std::uint32_t> id;    // stable identity, 0..N-1
  // Energy dissipated so far by each grain's contacts (J); a grain-grain
  // contact is booked on the grain of lower id, so sums count it once.
  std::vector<double> diss_normal;      // normal dashpots
  std::vector<double> diss_tangential;  // tangential dashpots and Coulomb sliding
  std::vector<double> diss_damping;     // global viscous damping
  // Work done on the grain so far by every force but gravity (contacts, walls,
  // damping, their torques), J, by the trapezoid rule of the Verlet step
  // (Engine::energies: the ledger's second-order total).
  std::vector<double> work;

  std::size_t size() const { return pos.size(); }

  // Appends a solid sphere of radius r (m) and density rho (kg/m^3); id = size().
  void add(const Vec3& x, const Vec3& v, double r, double rho);
  // Reorders every array so that new slot s holds old slot new_to_old[s]
  // (slots not named are dropped).
  void permute(const std::vector<std::uint32_t>& new_to_old);
};

// Calls f(array) for every per-grain array of p (Particles or const
// Particles): permute, checkpoints and the memory count see an array added
// here without a change of their own.
template <class P, class F>
requires std::same_as<std::remove_const_t<P>, Particles>
void for_each_array(P& p, F&& f) {
  f(p.pos), f(p.vel), f(p.omega), f(p.force), f(p.torque), f(p.radius), f(p.mass), f(p.inv_mass);
  f(p.inv_inertia), f(p.id), f(p.diss_normal), f(p.diss_tangential), f(p.diss_damping), f(p.work);
}

}  // namespace silo::dem
