#include "ray_walk.h"

#include <immintrin.h>

namespace viewpoint_selection {
namespace ray_walk {

namespace {

#define VS_AVX2 __attribute__((target("avx2")))

VS_AVX2 inline __m256i load(const int64_t* a) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(a)); }
VS_AVX2 inline void store(int64_t* a, __m256i v) { _mm256_store_si256(reinterpret_cast<__m256i*>(a), v); }

// Four rays in the lanes of AVX2 registers, stepped together without branches: the axis each one
// crosses next comes from compare masks, so there are no mispredictions (the one-ray loop's
// bottleneck). Cells are visited lane by lane in scalar code, so a cell two lanes reach in the same
// step is still counted once. A lane that reaches a stop cell takes the next ray; the other lanes
// then visit their current cells again in the next round, which changes nothing (stamped cells
// are not counted twice). When no ray is left, the remaining lanes finish one by one.
VS_AVX2 size_t walkFour(const std::vector<Ray>& rays, uint8_t stamp) {
  alignas(32) int64_t P[4], TX[4], TY[4], TZ[4], DX[4], DY[4], DZ[4], SX[4], SY[4], SZ[4];
  size_t next = 0, counted = 0;
  auto put = [&](int l, const Ray& r) {
    P[l] = reinterpret_cast<int64_t>(r.p);
    TX[l] = r.tx, TY[l] = r.ty, TZ[l] = r.tz, DX[l] = r.dx, DY[l] = r.dy, DZ[l] = r.dz;
    SX[l] = r.sx, SY[l] = r.sy, SZ[l] = r.sz;
  };
  for (int l = 0; l < 4; ++l) put(l, rays[next++]);
  __m256i p, tx, ty, tz, dx, dy, dz, sx, sy, sz;
  auto reload = [&]() VS_AVX2 {
    p = load(P), tx = load(TX), ty = load(TY), tz = load(TZ), dx = load(DX), dy = load(DY), dz = load(DZ);
    sx = load(SX), sy = load(SY), sz = load(SZ);
  };
  reload();
  const __m256i ones = _mm256_set1_epi64x(-1);
  while (true) {
    store(P, p);
    bool stop = false;
    for (int l = 0; l < 4; ++l) {
      uint8_t* c = reinterpret_cast<uint8_t*>(P[l]);
      const uint8_t k = *c;
      stop |= k == kStop;
      counted += k < stamp;
      *c = std::max(k, stamp);
    }
    if (stop) {
      store(TX, tx), store(TY, ty), store(TZ, tz);
      unsigned done = 0;
      for (int l = 0; l < 4; ++l)
        if (*reinterpret_cast<const uint8_t*>(P[l]) == kStop) {
          if (next < rays.size())
            put(l, rays[next++]);
          else
            done |= 1u << l;
        }
      if (done) {
        for (int l = 0; l < 4; ++l)
          if (!(done >> l & 1))
            counted += walk<false>({reinterpret_cast<uint8_t*>(P[l]), TX[l], TY[l], TZ[l], DX[l], DY[l], DZ[l], SX[l],
                                    SY[l], SZ[l]},
                                   stamp);
        return counted;
      }
      reload();
      continue;
    }
    // The one-ray loop's choice and ties: x where tx <= ty and tx <= tz, y where ty < tx and
    // ty <= tz, z where tz < tx and tz < ty.
    const __m256i gxy = _mm256_cmpgt_epi64(tx, ty), gxz = _mm256_cmpgt_epi64(tx, tz), gyz = _mm256_cmpgt_epi64(ty, tz);
    const __m256i mx = _mm256_andnot_si256(_mm256_or_si256(gxy, gxz), ones);
    const __m256i my = _mm256_andnot_si256(gyz, gxy);
    const __m256i mz = _mm256_and_si256(gxz, gyz);
    p = _mm256_add_epi64(p, _mm256_or_si256(_mm256_or_si256(_mm256_and_si256(sx, mx), _mm256_and_si256(sy, my)),
                                            _mm256_and_si256(sz, mz)));
    tx = _mm256_add_epi64(tx, _mm256_and_si256(dx, mx));
    ty = _mm256_add_epi64(ty, _mm256_and_si256(dy, my));
    tz = _mm256_add_epi64(tz, _mm256_and_si256(dz, mz));
  }
}

#undef VS_AVX2

}  // namespace

size_t walkAll(const std::vector<Ray>& rays, uint8_t stamp, bool vectorised) {
  if (vectorised && rays.size() >= 4) return walkFour(rays, stamp);
  size_t counted = 0;
  for (const Ray& r : rays) counted += walk<false>(r, stamp);
  return counted;
}

bool cpuHasAvx2() {
  __builtin_cpu_init();  // needed when called before main (a RayScorer in a static initialiser)
  return __builtin_cpu_supports("avx2");
}

}  // namespace ray_walk
}  // namespace viewpoint_selection
