/* fuzz_eval.c -- libFuzzer target: every public evaluation entry point (and the curve objects' create and arc length) on every available ISA, checked against long double, the non-finite rules, each other and the bounds of its arrays. */
/*
 * One input decodes into one case: an entry point, an ISA to select, a basis (built-in, derived,
 * scaled or raw), n, a channel count, a table size, per-array offsets and value styles, in-place or
 * overlapping outputs, and the raw values (input.c); a driver decodes the rest of its entries'
 * cases (drive_*.c). Every case runs on every available ISA (and, for the reference, once) and
 * aborts when:
 *   - a call returns another status than the one tmk.h prescribes for the case (curves: a create
 *     or evaluation status other than the one curve_model.c and drive_curve.c derive; arc length:
 *     drive_arclen.c's);
 *   - a result leaves the accuracy contract of tmk.h where it applies (tests/contract.h, exact
 *     value in long double; oracle.c);
 *   - NaN in t, or in a knot whose column of M is not all zero, does not give NaN;
 *   - anything outside out[0..n) is written: arrays sit at the end of exactly-sized heap blocks
 *     (ASan catches the first element past them) behind an ASan-poisoned, canary-filled prefix
 *     (guard.c); inputs other than an in-place output must come back unchanged, and a refused call
 *     must write nothing at all;
 *   - an output element is left unwritten;
 *   - results tmk.h promises to be the same bits differ: batched and direct on the same ISA (same
 *     kernel kind), a spline result and the direct kernel on its gathered segment, a batched
 *     spline channel and the single-channel call, a quadratic or linear kind and the general
 *     kernel (finite t), two ISAs of one fusedness (two NaNs count as equal).
 *
 * Adding entry points: a new entry of an existing kind is a row in its driver's table (append:
 * the first byte of an input indexes the entries of every driver below, in order, so the seeds
 * keep their meaning only while rows are appended). A new kind of call is a new driver: a file
 * drive_NAME.c that defines `const fz_driver fz_NAME_driver` (its entries and their adapters, a
 * decode that starts with fz_decode_layout and fz_decode_t, a run that loops over fz_isas with
 * fz_select and checks with fz_expect / fz_check_results / fz_groups_check) and one line in
 * drivers[] below; 60-fuzz.sh compiles every .c file in fuzz/. A new precision is an fz_prec (input.c).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz.h"

/* ---- The dispatcher ------------------------------------------------------------------------- */

extern const fz_driver fz_eval_driver, fz_spline_driver, fz_curve_driver, fz_arclen_driver;

/* The order in which the first byte of an input indexes the entries: append only. */
static const fz_driver *const drivers[] = {&fz_eval_driver, &fz_spline_driver, &fz_curve_driver,
                                            &fz_arclen_driver};
#define NDRIVERS (sizeof drivers / sizeof drivers[0])

const fz_entry *fz_entry_at(uint8_t b, const fz_driver **drv)
{
    size_t total = 0;
    for (size_t d = 0; d < NDRIVERS; d++) total += drivers[d]->nentries;
    size_t i = b % total;
    for (size_t d = 0;; d++) {
        if (i < drivers[d]->nentries) {
            *drv = drivers[d];
            return &drivers[d]->entries[i];
        }
        i -= drivers[d]->nentries;
    }
}

/* ---- The run's state ------------------------------------------------------------------------ */

const fz_case *fz_cur;
const char *fz_cur_isa = "-";
int fz_isas[TMK_ISA_COUNT], fz_nisas;
int fz_verbose;

void fz_select(int isa)
{
    if (tmk_isa_select((tmk_isa)isa) != TMK_OK) fz_fail("cannot select %d", isa);
    fz_cur_isa = tmk_isa_name((tmk_isa)isa);
}

void fz_fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "\ntmk fuzz FAILURE: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    if (fz_cur) fz_print_case(fz_cur);
    abort();
}

/* ---- One input ------------------------------------------------------------------------------ */

static void check_isa_select(int req)
{
    const tmk_isa before = tmk_isa_active();
    const tmk_status s = tmk_isa_select((tmk_isa)req);
    const int avail = req >= 0 && req < TMK_ISA_COUNT && tmk_isa_available((tmk_isa)req);
    if (avail ? s != TMK_OK : s != TMK_ERR_UNSUPPORTED)
        fz_fail("tmk_isa_select(%d) returned %d", req, (int)s);
    const tmk_isa after = tmk_isa_active();
    if (after != (avail ? (tmk_isa)req : before))
        fz_fail("tmk_isa_select(%d) left %s active (was %s)", req, tmk_isa_name(after),
                tmk_isa_name(before));
}


int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    const char *verb = getenv("TMK_FUZZ_VERBOSE");
    fz_verbose = verb && *verb == '1';
    fz_literal_parse(getenv("TMK_FUZZ_LITERAL"));
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        if (tmk_isa_available((tmk_isa)i)) fz_isas[fz_nisas++] = i;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_src r;
    src_init(&r, data, size);
    fz_case c;
    fz_decode(&r, &c);
    fz_cur = &c;
    fz_cur_isa = "-";
    if (fz_verbose) fz_print_case(&c);
    check_isa_select(c.isa_req);
    tmk_specialize(c.spec);
    c.drv->run(&c);
    tmk_specialize(1);
    fz_free_case(&c);
    fz_cur = NULL;
    return 0;
}
