/* avx512.c -- the AVX-512 kernels: body.h over sixteen float lanes. */
#include "vec_avx512.h"
#define TMK_SUFFIX avx512
#include "body.h"
