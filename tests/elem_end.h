/* elem_end.h -- undefines what elem_tmpl.h defined, at the end of a test template. */
#undef R
#undef SFX
#undef R_STR
#undef R_PREC
#undef R_NEXT
#undef R_TRUE_MIN
#undef R_MIN
#undef R_EPSILON
#undef R_MANT
#undef RC
#undef TH_CAT_
#undef TH_CAT
#undef F
#undef API
#undef RK
