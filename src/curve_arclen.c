/* curve_arclen.c -- arc-length tables (placeholder during development). */
#include "curve.h"
tmk_status tmk_curve_arclen_build(tmk_curve *curve) { (void)curve; return TMK_OK; }
void tmk_curve_arclen_free(tmk_curve *curve) { (void)curve; }
