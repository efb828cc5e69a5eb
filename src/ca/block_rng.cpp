#include "block_rng.hpp"

#include <cstring>

#include "silo/common/rng.hpp"
#include "silo/common/target_clones.hpp"

namespace silo::ca {

BlockRng::BlockRng(std::uint64_t seed) {
  // A different splitmix64 start than Rng(seed), so that the lanes are not
  // the run's scalar stream
  std::uint64_t sm = seed ^ 0x6a09e667f3bcc909ULL;
  for (int l = 0; l < lanes; ++l)
    for (auto& w : s_) w[l] = splitmix64(sm);
}

namespace {

using u64x4 = std::uint64_t __attribute__((vector_size(32)));
using f64x4 = double __attribute__((vector_size(32)));

// Vector extensions lower to the clone's instruction set (two SSE2 halves
// in the default clone); every clone makes the same integers.
SILO_TARGET_CLONES("avx512f", "avx2", "default")
void fill_block(std::uint64_t (&state)[4][4], double* r0, double* r1, double* r2, int n) {
  u64x4 s[4];
  std::memcpy(s, state, sizeof s);
  double* r[3] = {r0, r1, r2};
  const u64x4 one_bits = {0x3FF0000000000000ULL, 0x3FF0000000000000ULL, 0x3FF0000000000000ULL,
                          0x3FF0000000000000ULL};
  for (int i = 0; i < n; i += 4) {
    const u64x4 five = (s[1] << 2) + s[1];
    const u64x4 rot = (five << 7) | (five >> 57);  // (no helper: a vector return warns in the default clone)
    const u64x4 bits = (rot << 3) + rot;           // rotl(s1 * 5, 7) * 9
    const u64x4 t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = (s[3] << 45) | (s[3] >> 19);
    // Field m (bits 21 m .. 21 m + 20) moved straight to the top of the
    // mantissa (bits 31 .. 51) and masked there: one shift a field, not
    // two (Zen 1 has one vector shift unit, and the shifts bound this loop).
    const u64x4 field[3] = {bits << 31, bits << 10, bits >> 11};
    for (int m = 0; m < 3; ++m) {
      // 1 + k 2^-21 is exact (k < 2^21 fills the top of the mantissa), and
      // so is subtracting 1: the result is unit21's k 2^-21, bit for bit.
      const u64x4 mantissa = field[m] & (0x1FFFFFULL << 31);
      f64x4 x;
      const u64x4 with_exponent = mantissa | one_bits;
      std::memcpy(&x, &with_exponent, sizeof x);
      x -= 1.0;
      std::memcpy(r[m] + i, &x, sizeof x);
    }
  }
  std::memcpy(state, s, sizeof s);
}

}  // namespace

void BlockRng::fill(double* r0, double* r1, double* r2, int n) { fill_block(s_, r0, r1, r2, n); }

}  // namespace silo::ca
