/* avx2.c -- the AVX2 + FMA kernels: body.h over eight float lanes. */
#include "vec_avx2.h"
#define TMK_SUFFIX avx2
#include "body.h"
