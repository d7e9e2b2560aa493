/* sse2.c -- the SSE2 kernels: body.h over four float lanes. */
#include "vec_sse2.h"
#define TMK_SUFFIX sse2
#include "body.h"
