/* elem_tmpl.h -- a test template's element type, derived from TH_F64 (0: float, 1: double); elem_end.h undefines it all again. */
/* R the element, SFX its entry-point suffix, RK the knots struct, R_STR "f32"/"f64", R_PREC the
 * contract's precision, R_NEXT nextafter for R, R_TRUE_MIN the smallest subnormal, R_MIN the
 * smallest normal, R_EPSILON, R_MANT its significand bits, RC(1e-3) a constant of type R; F(name) a function of the template for
 * this type, API(name) a tmk entry point. */
#ifndef TH_F64
#error "define TH_F64 (0 or 1) before including a test template"
#endif
#if TH_F64
#define R double
#define SFX f64
#define R_STR "f64"
#define R_PREC TC_F64
#define R_NEXT nextafter
#define R_TRUE_MIN 0x1p-1074
#define R_MIN DBL_MIN
#define R_EPSILON DBL_EPSILON
#define R_MANT 53
#define RC(x) x
#else
#define R float
#define SFX f32
#define R_STR "f32"
#define R_PREC TC_F32
#define R_NEXT nextafterf
#define R_TRUE_MIN 0x1p-149f
#define R_MIN FLT_MIN
#define R_EPSILON FLT_EPSILON
#define R_MANT 24
#define RC(x) x##f
#endif
#define TH_CAT_(a, b) a##_##b
#define TH_CAT(a, b) TH_CAT_(a, b)
#define F(name) TH_CAT(name, SFX)
#define API(name) TH_CAT(tmk_##name, SFX)
#define RK TH_CAT(tmk_knots, SFX)
