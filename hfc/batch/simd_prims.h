// Vector primitives for one ISA, chosen by the flags of the translation unit that includes this
// (run_avx512.cpp: -mavx512f..., run_avx2.cpp: -mavx2 -mfma, run_generic.cpp: baseline x86-64).
// Vectors are GCC vector extensions of W floats; transcendental functions call glibc's libmvec
// (about 4 ulp) where the ISA has a variant, else the scalar libm per lane.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif

namespace hfc::batch::BATCH_ISA {

#if defined(__AVX512F__)
constexpr int W = 16;
#elif defined(__AVX2__)
constexpr int W = 8;
#else
constexpr int W = 4;
#endif

typedef float vf __attribute__((vector_size(W * 4)));
typedef int32_t vi __attribute__((vector_size(W * 4)));

inline vf ld(const float* p) { return *reinterpret_cast<const vf*>(p); }
inline void st(float* p, vf v) { *reinterpret_cast<vf*>(p) = v; }
inline vf ldu(const float* p) {
  vf v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline vi ldm(const int32_t* p) { return *reinterpret_cast<const vi*>(p); }
inline void stm(int32_t* p, vi v) { *reinterpret_cast<vi*>(p) = v; }
inline vf splat(float x) { return vf{} + x; }
inline vi splati(int32_t x) { return vi{} + x; }

inline vf vabs(vf x) { return (vf)((vi)x & splati(0x7fffffff)); }
inline vf b2f(vi m) { return (vf)(m & (vi)splat(1.0f)); }  // mask -> 1.0 / 0.0
inline vi truth(vf x) { return vabs(x) >= splat(hfc::kEpsF); }
inline vf blend(vi m, vf a, vf b) { return m ? a : b; }

#if defined(__AVX512F__)
inline bool any(vi m) { return _mm512_test_epi32_mask((__m512i)m, (__m512i)m) != 0; }
inline vf vmin(vf a, vf b) { return (vf)_mm512_min_ps((__m512)a, (__m512)b); }
inline vf vmax(vf a, vf b) { return (vf)_mm512_max_ps((__m512)a, (__m512)b); }
inline vf vfloor(vf x) {
  return (vf)_mm512_maskz_roundscale_ps(0xffff, (__m512)x,
                                        _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}
inline vf vceil(vf x) {
  return (vf)_mm512_maskz_roundscale_ps(0xffff, (__m512)x,
                                        _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC);
}
inline vf vtrunc(vf x) {
  return (vf)_mm512_maskz_roundscale_ps(0xffff, (__m512)x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
}
// sqrt from the 14-bit reciprocal square root and one Newton step (about 1 ulp): the hardware
// square root is several times slower per lane, and R-functions need one per operation.
inline vf vsqrt(vf x) {
  vf r = (vf)_mm512_maskz_rsqrt14_ps(0xffff, (__m512)x);
  vf y = x * r, h = 0.5f * r;
  vf e = 0.5f - y * h;
  y = y + y * e;
  vi special = (x == 0.f) | (x == splat(INFINITY));
  return special ? x : y;
}
#define HFB_MV1(name) _ZGVeN16v_##name##f
#define HFB_MV2(name) _ZGVeN16vv_##name##f
#define HFB_NATIVE __m512
#elif defined(__AVX2__)
inline bool any(vi m) { return _mm256_movemask_ps((__m256)m) != 0; }
inline vf vmin(vf a, vf b) { return (vf)_mm256_min_ps((__m256)a, (__m256)b); }
inline vf vmax(vf a, vf b) { return (vf)_mm256_max_ps((__m256)a, (__m256)b); }
inline vf vfloor(vf x) {
  return (vf)_mm256_round_ps((__m256)x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}
inline vf vceil(vf x) {
  return (vf)_mm256_round_ps((__m256)x, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC);
}
inline vf vtrunc(vf x) {
  return (vf)_mm256_round_ps((__m256)x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
}
inline vf vsqrt(vf x) { return (vf)_mm256_sqrt_ps((__m256)x); }
#define HFB_MV1(name) _ZGVdN8v_##name##f
#define HFB_MV2(name) _ZGVdN8vv_##name##f
#define HFB_NATIVE __m256
#else
inline bool any(vi m) {
  for (int k = 0; k < W; ++k)
    if (m[k]) return true;
  return false;
}
inline vf vmin(vf a, vf b) { return a < b ? a : b; }
inline vf vmax(vf a, vf b) { return a > b ? a : b; }
#define HFB_LANES(expr)         \
  vf r;                         \
  for (int k = 0; k < W; ++k) { \
    float v = x[k];             \
    r[k] = (expr);              \
  }                             \
  return r;
inline vf vfloor(vf x) { HFB_LANES(std::floor(v)) }
inline vf vceil(vf x) { HFB_LANES(std::ceil(v)) }
inline vf vtrunc(vf x) { HFB_LANES(std::trunc(v)) }
inline vf vsqrt(vf x) { HFB_LANES(std::sqrt(v)) }
#endif
inline bool all(vi m) { return !any(~m); }

// Macro rows that declare and define one function each, kept as written.
// clang-format off
#if defined(HFB_NATIVE)
#define HFB_DECL1(name) extern "C" HFB_NATIVE HFB_MV1(name)(HFB_NATIVE);
#define HFB_DECL2(name) extern "C" HFB_NATIVE HFB_MV2(name)(HFB_NATIVE, HFB_NATIVE);
HFB_DECL1(exp) HFB_DECL1(log) HFB_DECL1(log10) HFB_DECL1(sin) HFB_DECL1(cos) HFB_DECL1(tan)
HFB_DECL1(asin) HFB_DECL1(acos) HFB_DECL1(atan) HFB_DECL1(sinh) HFB_DECL1(cosh) HFB_DECL1(tanh)
HFB_DECL2(atan2) HFB_DECL2(pow)
#define HFB_F1(fn, name) inline vf fn(vf x) { return (vf)HFB_MV1(name)((HFB_NATIVE)x); }
#define HFB_F2(fn, name) \
  inline vf fn(vf x, vf y) { return (vf)HFB_MV2(name)((HFB_NATIVE)x, (HFB_NATIVE)y); }
#else
#define HFB_F1(fn, name) inline vf fn(vf x) { HFB_LANES(std::name(v)) }
#define HFB_F2(fn, name)                                  \
  inline vf fn(vf x, vf y) {                              \
    vf r;                                                 \
    for (int k = 0; k < W; ++k) r[k] = std::name(x[k], y[k]); \
    return r;                                             \
  }
#endif
HFB_F1(vexp, exp) HFB_F1(vlog, log) HFB_F1(vlog10, log10) HFB_F1(vsin, sin) HFB_F1(vcos, cos)
HFB_F1(vtan, tan) HFB_F1(vasin, asin) HFB_F1(vacos, acos) HFB_F1(vatan, atan)
HFB_F1(vsinh, sinh) HFB_F1(vcosh, cosh) HFB_F1(vtanh, tanh)
HFB_F2(vatan2, atan2) HFB_F2(vpowf, pow)
    // clang-format on

    // HF_round: round half up. x - floor(x) is exact in float, so no 0.49999997 + 0.5 rounding.
    inline vf vhfround(vf x) {
  vf f = vfloor(x);
  return (x - f >= 0.5f) ? f + 1.f : f;
}

}  // namespace hfc::batch::BATCH_ISA
