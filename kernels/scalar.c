/* scalar.c -- the portable kernels: body.h over one float lane. */
#include "vec_scalar.h"
#define TMK_SUFFIX scalar
#include "body.h"
