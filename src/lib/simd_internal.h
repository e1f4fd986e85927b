/* simd_internal.h: short vectors for the library's hot loops (GCC's and
 * clang's vector extensions: SSE2 or NEON for 16 bytes, AVX where a
 * function is built for it, portable code elsewhere).  Each does the
 * operations of the scalar loop it replaces in the same order, so the
 * same numbers. */
#ifndef WC_SIMD_INTERNAL_H
#define WC_SIMD_INTERNAL_H

#include <stddef.h>
#include <string.h>

typedef double v2d __attribute__((vector_size(2 * sizeof(double))));
typedef double v4d __attribute__((vector_size(4 * sizeof(double))));
typedef long long v2l __attribute__((vector_size(2 * sizeof(long long))));
typedef long long v4l __attribute__((vector_size(4 * sizeof(long long))));

/* Loads and stores at any alignment (macros, not functions: a 32-byte
 * vector passed by value changes the ABI without AVX). */
#define V2_LOAD(p) __extension__({ v2d v_; memcpy(&v_, (p), sizeof v_); v_; })
#define V2_STORE(p, v) __extension__({ v2d w_ = (v); memcpy((p), &w_, sizeof w_); })
#define V4_LOAD(p) __extension__({ v4d v_; memcpy(&v_, (p), sizeof v_); v_; })
#define V4_STORE(p, v) __extension__({ v4d w_ = (v); memcpy((p), &w_, sizeof w_); })

/* x where the mask m (v4l, all ones or zeros per lane) is set, else y. */
#define V4_SELECT(m, x, y) ((v4d) (((v4l) (x) & (m)) | ((v4l) (y) & ~(m))))

/* Whether any lane of the mask m (v4l) is set. */
#define V4L_ANY(m)                                                                  \
    __extension__({                                                                 \
        v4l m_ = (m);                                                               \
        v2l o_ = __builtin_shufflevector(m_, m_, 0, 1) | __builtin_shufflevector(m_, m_, 2, 3); \
        (o_[0] | o_[1]) != 0;                                                       \
    })

/* d[j] += x[j] c y[j] for j < n (x c first, as the scalar loop). */
static inline void wci_add_products(double *d, double c, const double *x, const double *y,
                                    size_t n)
{
    const v2d vc = {c, c};
    size_t j = 0;
    for (; j + 2 <= n; j += 2)
        V2_STORE(d + j, V2_LOAD(d + j) + V2_LOAD(x + j) * vc * V2_LOAD(y + j));
    for (; j < n; j++)
        d[j] += x[j] * c * y[j];
}

#endif
