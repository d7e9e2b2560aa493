/* neon.c -- the AArch64 Advanced SIMD kernels: body.h over four float lanes, fused multiply-add. */
#include "vec_neon.h"
#define TMK_SUFFIX neon
#include "body.h"
