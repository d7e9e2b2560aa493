/* noalloc.c -- evaluation calls never allocate, lock or print: interposes the allocator, locks and output functions and counts calls while armed. */
/*
 * The executable defines malloc, pthread_mutex_lock, write, fputs, ... itself; ELF interposition
 * makes every caller in the process -- libtmk static or shared, and libc's own internal calls --
 * reach these definitions, which forward to libc (__libc_malloc & co., or dlsym(RTLD_NEXT)) and,
 * while armed, count. The test first proves the interposition works (a direct malloc, lock and
 * write while armed are seen, and so are the allocations inside tmk_lut_create), then arms around:
 *   - the very first tmk call of the process (first-use resolution, getenv and cpuid included),
 *     also in forked children with TMK_ISA naming an ISA and naming junk;
 *   - every evaluation entry point on every available ISA, general and specialised kinds, small,
 *     tail and streaming sizes, batched layouts that take the overlap checks' slow path, and
 *     refused calls (an error must not print either);
 *   - tmk_curve_eval_f32/f64 on curves of every kind and ends (made before arming: create may
 *     allocate), every nderiv, separate and interleaved outputs, and refused calls.
 * Only plain builds register it (sanitizers interpose the same functions themselves).
 */
#define _GNU_SOURCE /* RTLD_NEXT, memalign, pvalloc */
#include <dlfcn.h>
#include <malloc.h>
#include <pthread.h>
#include <semaphore.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tmk.h"

/* ---- Interposers ---------------------------------------------------------------------------- */

enum { C_ALLOC, C_LOCK, C_PRINT, C_COUNT };
static const char *const cat_names[C_COUNT] = {"allocation", "lock", "output"};
static atomic_int armed;
static atomic_long counts[C_COUNT];
static const char *last_name[C_COUNT];

static void seen(int cat, const char *name)
{
    if (atomic_load_explicit(&armed, memory_order_relaxed)) {
        atomic_fetch_add_explicit(&counts[cat], 1, memory_order_relaxed);
        last_name[cat] = name;
    }
}

void *__libc_malloc(size_t);
void *__libc_calloc(size_t, size_t);
void *__libc_realloc(void *, size_t);
void __libc_free(void *);
void *__libc_memalign(size_t, size_t);
void *__libc_valloc(size_t);
void *__libc_pvalloc(size_t);

void *malloc(size_t n) { seen(C_ALLOC, "malloc"); return __libc_malloc(n); }
void *calloc(size_t a, size_t b) { seen(C_ALLOC, "calloc"); return __libc_calloc(a, b); }
void *realloc(void *p, size_t n) { seen(C_ALLOC, "realloc"); return __libc_realloc(p, n); }
void free(void *p) { seen(C_ALLOC, "free"); __libc_free(p); }
void *aligned_alloc(size_t a, size_t n) { seen(C_ALLOC, "aligned_alloc"); return __libc_memalign(a, n); }
void *memalign(size_t a, size_t n) { seen(C_ALLOC, "memalign"); return __libc_memalign(a, n); }
void *valloc(size_t n) { seen(C_ALLOC, "valloc"); return __libc_valloc(n); }
void *pvalloc(size_t n) { seen(C_ALLOC, "pvalloc"); return __libc_pvalloc(n); }
int posix_memalign(void **p, size_t a, size_t n)
{
    seen(C_ALLOC, "posix_memalign");
    void *q = __libc_memalign(a, n);
    if (!q) return 12; /* ENOMEM */
    *p = q;
    return 0;
}

/* The rest forward through dlsym, resolved once before anything is armed. */
static int (*real_mutex_lock)(pthread_mutex_t *);
static int (*real_mutex_trylock)(pthread_mutex_t *);
static int (*real_rwlock_rdlock)(pthread_rwlock_t *);
static int (*real_rwlock_wrlock)(pthread_rwlock_t *);
static int (*real_spin_lock)(pthread_spinlock_t *);
static int (*real_once)(pthread_once_t *, void (*)(void));
static int (*real_sem_wait)(sem_t *);
static ssize_t (*real_write)(int, const void *, size_t);
static ssize_t (*real_writev)(int, const struct iovec *, int);
static size_t (*real_fwrite)(const void *, size_t, size_t, FILE *);
static int (*real_fputs)(const char *, FILE *);
static int (*real_puts)(const char *);
static int (*real_fputc)(int, FILE *);
static int (*real_putc)(int, FILE *);
static int (*real_putchar)(int);
static int (*real_vfprintf)(FILE *, const char *, va_list);
static int (*real_vdprintf)(int, const char *, va_list);
static void (*real_perror)(const char *);
static int (*real_fflush)(FILE *);

static void *need(const char *name)
{
    void *f = dlsym(RTLD_NEXT, name);
    if (!f) {
        static const char msg[] = "noalloc: dlsym failed\n";
        if (real_write) real_write(2, msg, sizeof msg - 1);
        _exit(2);
    }
    return f;
}

static void resolve_reals(void)
{
    *(void **)&real_write = need("write");
    *(void **)&real_mutex_lock = need("pthread_mutex_lock");
    *(void **)&real_mutex_trylock = need("pthread_mutex_trylock");
    *(void **)&real_rwlock_rdlock = need("pthread_rwlock_rdlock");
    *(void **)&real_rwlock_wrlock = need("pthread_rwlock_wrlock");
    *(void **)&real_spin_lock = need("pthread_spin_lock");
    *(void **)&real_once = need("pthread_once");
    *(void **)&real_sem_wait = need("sem_wait");
    *(void **)&real_writev = need("writev");
    *(void **)&real_fwrite = need("fwrite");
    *(void **)&real_fputs = need("fputs");
    *(void **)&real_puts = need("puts");
    *(void **)&real_fputc = need("fputc");
    *(void **)&real_putc = need("putc");
    *(void **)&real_putchar = need("putchar");
    *(void **)&real_vfprintf = need("vfprintf");
    *(void **)&real_vdprintf = need("vdprintf");
    *(void **)&real_perror = need("perror");
    *(void **)&real_fflush = need("fflush");
}

int pthread_mutex_lock(pthread_mutex_t *m) { seen(C_LOCK, "pthread_mutex_lock"); return real_mutex_lock(m); }
int pthread_mutex_trylock(pthread_mutex_t *m) { seen(C_LOCK, "pthread_mutex_trylock"); return real_mutex_trylock(m); }
int pthread_rwlock_rdlock(pthread_rwlock_t *l) { seen(C_LOCK, "pthread_rwlock_rdlock"); return real_rwlock_rdlock(l); }
int pthread_rwlock_wrlock(pthread_rwlock_t *l) { seen(C_LOCK, "pthread_rwlock_wrlock"); return real_rwlock_wrlock(l); }
int pthread_spin_lock(pthread_spinlock_t *l) { seen(C_LOCK, "pthread_spin_lock"); return real_spin_lock(l); }
int pthread_once(pthread_once_t *o, void (*f)(void)) { seen(C_LOCK, "pthread_once"); return real_once(o, f); }
int sem_wait(sem_t *s) { seen(C_LOCK, "sem_wait"); return real_sem_wait(s); }

ssize_t write(int fd, const void *b, size_t n) { seen(C_PRINT, "write"); return real_write(fd, b, n); }
ssize_t writev(int fd, const struct iovec *v, int n) { seen(C_PRINT, "writev"); return real_writev(fd, v, n); }
size_t fwrite(const void *p, size_t s, size_t n, FILE *f) { seen(C_PRINT, "fwrite"); return real_fwrite(p, s, n, f); }
int fputs(const char *s, FILE *f) { seen(C_PRINT, "fputs"); return real_fputs(s, f); }
int puts(const char *s) { seen(C_PRINT, "puts"); return real_puts(s); }
int fputc(int c, FILE *f) { seen(C_PRINT, "fputc"); return real_fputc(c, f); }
int putc(int c, FILE *f) { seen(C_PRINT, "putc"); return real_putc(c, f); }
int putchar(int c) { seen(C_PRINT, "putchar"); return real_putchar(c); }
int vfprintf(FILE *f, const char *fmt, va_list ap) { seen(C_PRINT, "vfprintf"); return real_vfprintf(f, fmt, ap); }
int vprintf(const char *fmt, va_list ap) { seen(C_PRINT, "vprintf"); return real_vfprintf(stdout, fmt, ap); }
int vdprintf(int fd, const char *fmt, va_list ap) { seen(C_PRINT, "vdprintf"); return real_vdprintf(fd, fmt, ap); }
void perror(const char *s) { seen(C_PRINT, "perror"); real_perror(s); }
int fflush(FILE *f) { seen(C_PRINT, "fflush"); return real_fflush(f); }
int fprintf(FILE *f, const char *fmt, ...)
{
    seen(C_PRINT, "fprintf");
    va_list ap;
    va_start(ap, fmt);
    const int r = real_vfprintf(f, fmt, ap);
    va_end(ap);
    return r;
}
int printf(const char *fmt, ...)
{
    seen(C_PRINT, "printf");
    va_list ap;
    va_start(ap, fmt);
    const int r = real_vfprintf(stdout, fmt, ap);
    va_end(ap);
    return r;
}
int dprintf(int fd, const char *fmt, ...)
{
    seen(C_PRINT, "dprintf");
    va_list ap;
    va_start(ap, fmt);
    const int r = real_vdprintf(fd, fmt, ap);
    va_end(ap);
    return r;
}

/* ---- Arming --------------------------------------------------------------------------------- */

static void arm(void)
{
    for (int c = 0; c < C_COUNT; c++) atomic_store(&counts[c], 0);
    atomic_store(&armed, 1);
}

/* Disarms; returns how many calls of any category were seen, after reporting them. */
static long disarm(const char *what, int expect_some)
{
    atomic_store(&armed, 0);
    long total = 0;
    for (int c = 0; c < C_COUNT; c++) {
        const long k = atomic_load(&counts[c]);
        total += k;
        if (k && !expect_some)
            fprintf(stderr, "FAIL %s: %ld %s call(s), the last %s\n", what, k, cat_names[c],
                    last_name[c]);
    }
    return total;
}

static int failures;
#define CHECK(cond, ...)                                                                           \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "FAIL: " __VA_ARGS__);                                                 \
            fprintf(stderr, "\n");                                                                 \
            failures++;                                                                            \
        }                                                                                          \
    } while (0)

/* ---- The interposers work --------------------------------------------------------------------- */

static void self_test(void)
{
    void *(*volatile mp)(size_t) = malloc;
    void (*volatile fp)(void *) = free;
    int (*volatile lp)(pthread_mutex_t *) = pthread_mutex_lock;
    ssize_t (*volatile wp)(int, const void *, size_t) = write;
    static pthread_mutex_t mu = PTHREAD_MUTEX_INITIALIZER;

    arm();
    fp(mp(24));
    atomic_store(&armed, 0);
    CHECK(atomic_load(&counts[C_ALLOC]) >= 2, "the malloc/free interposers saw nothing");
    arm();
    lp(&mu);
    pthread_mutex_unlock(&mu);
    atomic_store(&armed, 0);
    CHECK(atomic_load(&counts[C_LOCK]) >= 1, "the lock interposer saw nothing");
    arm();
    wp(1, "", 0);
    atomic_store(&armed, 0);
    CHECK(atomic_load(&counts[C_PRINT]) >= 1, "the write interposer saw nothing");
}

/* tmk_lut_create allocates (that is allowed): seeing it proves the library's own calls reach the
 * interposers, whether it is linked statically or shared. Not an evaluation call, and it does not
 * resolve the active ISA. */
static void library_self_test(void)
{
    const tmk_basis b = tmk_basis_bspline();
    tmk_lut *lut = NULL;
    arm();
    const tmk_status s = tmk_lut_create(&b, 64, &lut);
    tmk_lut_destroy(lut);
    atomic_store(&armed, 0);
    CHECK(s == TMK_OK, "tmk_lut_create");
    CHECK(atomic_load(&counts[C_ALLOC]) >= 2,
          "tmk_lut_create's allocations were not seen: the interposition does not reach libtmk");
}

/* ---- Evaluation calls ------------------------------------------------------------------------- */

#define NBIG (((size_t)1 << 21) + 7) /* past the streaming threshold of the direct kernels */
#define NCH 6

static float *tf, *kf[4], *of, *chan_out[NCH];
static double *td, *kd[4], *od;
static float pts_f[40], uf[300], sample_f[300];
static double pts_d[40], ud[300], sample_d[300];
static tmk_lut *lut;
static tmk_curve *arc; /* a curve with TMK_CURVE_ARC_LENGTH, for the arc-length calls */
static float arc_out_f[3 * 300];
static double arc_out_d[3 * 300];
static int bad_status; /* calls that returned another status than they should (counted silently) */

static void setup_inputs(void)
{
    tf = malloc(NBIG * sizeof *tf);
    of = malloc(NBIG * sizeof *of);
    td = malloc(NBIG * sizeof *td);
    od = malloc(NBIG * sizeof *od);
    for (int j = 0; j < 4; j++) {
        kf[j] = malloc(NBIG * sizeof *kf[j]);
        kd[j] = malloc(NBIG * sizeof *kd[j]);
    }
    for (int c = 0; c < NCH; c++) chan_out[c] = malloc(1000 * sizeof(float));
    if (!tf || !of || !td || !od) exit(2);
    for (size_t i = 0; i < NBIG; i++) {
        tf[i] = (float)(i % 1000) / 999.0f;
        td[i] = (double)(i % 1000) / 999.0;
        for (int j = 0; j < 4; j++) {
            kf[j][i] = (float)((i * (j + 3)) % 17) - 8.0f;
            kd[j][i] = kf[j][i];
        }
    }
    for (int i = 0; i < 40; i++) pts_f[i] = (float)(pts_d[i] = (i * 7) % 11 - 5.0);
    for (int i = 0; i < 300; i++) uf[i] = (float)(ud[i] = (double)(i % 37) * 0.25 - 0.5);
    const tmk_basis b = tmk_basis_catmull_rom();
    if (tmk_lut_create(&b, 257, &lut) != TMK_OK) exit(2);
    const tmk_curve_spec sp = {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, NULL, 1, 3, TMK_CURVE_ARC_LENGTH};
    static float kp[3 * 13];
    for (int i = 0; i < 3 * 13; i++) kp[i] = (float)((i * 7) % 11) + 0.25f * (float)i; /* no repeats */
    if (tmk_curve_create_f32(&sp, kp, 13, 3, &arc) != TMK_OK) exit(2);
}

/* Every evaluation entry point once per size and layout, plus a few calls that are refused;
 * with big, also the streaming size of the direct calls (seconds under emulation: once per ISA
 * and kind setting is enough). */
static void evaluate_all(const tmk_basis *m, int big)
{
    const tmk_knots_f32 k = {{kf[0], kf[1], kf[2], kf[3]}};
    const tmk_knots_f64 kk = {{kd[0], kd[1], kd[2], kd[3]}};
    static const size_t sizes[] = {1, 3, 17, 130, 1000, NBIG};
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        const size_t n = sizes[s];
        if (n == NBIG && !big) continue;
        bad_status += tmk_eval_f32(m, tf, k, of, n) != TMK_OK;
        bad_status += tmk_eval_f64(m, td, kk, od, n) != TMK_OK;
        if (n > 1000) continue;
        bad_status += tmk_eval_reference_f32(m, tf, k, of, n) != TMK_OK;
        bad_status += tmk_eval_reference_f64(m, td, kk, od, n) != TMK_OK;
        bad_status += tmk_eval_lut_f32(lut, tf, k, of, n) != TMK_OK;
        bad_status += tmk_eval_lut_f64(lut, td, kk, od, n) != TMK_OK;
        /* Outputs in decreasing address order (malloc gave them increasing): the overlap checks
         * take their pairwise path. */
        tmk_knots_f32 ch[NCH];
        float *outs[NCH];
        for (int c = 0; c < NCH; c++) {
            ch[c] = k;
            outs[c] = chan_out[NCH - 1 - c];
        }
        bad_status += tmk_eval_batched_f32(m, tf, ch, outs, NCH, n) != TMK_OK;
        tmk_knots_f64 chd[1] = {kk};
        double *outd[1] = {od};
        bad_status += tmk_eval_batched_f64(m, td, chd, outd, 1, n) != TMK_OK;
    }
    /* Splines: 40 points, step 1 (37 segments) and step 3 (13 segments). */
    bad_status += tmk_spline_eval_f32(m, 1, pts_f, 40, uf, of, 300) != TMK_OK;
    bad_status += tmk_spline_eval_f64(m, 3, pts_d, 40, ud, od, 300) != TMK_OK;
    const float *pp[2] = {pts_f, pts_f};
    float *po[2] = {chan_out[0], chan_out[1]};
    bad_status += tmk_spline_eval_batched_f32(m, 1, pp, 40, uf, po, 2, 300) != TMK_OK;
    const double *ppd[1] = {pts_d};
    double *pod[1] = {od};
    bad_status += tmk_spline_eval_batched_f64(m, 1, ppd, 40, ud, pod, 1, 300) != TMK_OK;
    bad_status += tmk_spline_sample_f32(m, 1, pts_f, 40, 8, sample_f, 37 * 8 + 1) != TMK_OK;
    bad_status += tmk_spline_sample_f64(m, 3, pts_d, 40, 16, sample_d, 13 * 16 + 1) != TMK_OK;
    /* Arc length: the length, both ways, constant-speed sampling, and a refused overlap. */
    float *aof[2] = {arc_out_f, arc_out_f + 3};
    double *aod[1] = {arc_out_d};
    (void)tmk_curve_length(arc);
    bad_status += tmk_curve_length_at_f32(arc, uf, sample_f, 300) != TMK_OK;
    bad_status += tmk_curve_length_at_f64(arc, ud, sample_d, 300) != TMK_OK;
    bad_status += tmk_curve_u_at_length_f32(arc, uf, sample_f, 300) != TMK_OK;
    bad_status += tmk_curve_u_at_length_f64(arc, ud, ud, 300) != TMK_OK; /* in place */
    bad_status += tmk_curve_sample_by_length_f32(arc, 150, 1, aof, 6) != TMK_OK;
    bad_status += tmk_curve_sample_by_length_f64(arc, 300, 0, aod, 3) != TMK_OK;
    bad_status += tmk_curve_u_at_length_f32(arc, uf, uf + 1, 100) == TMK_OK; /* must be refused */
    for (int i = 0; i < 300; i++) ud[i] = (double)(i % 37) * 0.25 - 0.5;     /* (restored) */
    /* Refused calls: partial overlap, NULL, a bad shape. */
    bad_status += tmk_eval_f32(m, tf, k, tf + 1, 100) == TMK_OK; /* must be refused */
    bad_status += tmk_eval_f64(m, NULL, kk, od, 100) == TMK_OK; /* must be refused */
    bad_status += tmk_spline_sample_f32(m, 1, pts_f, 40, 8, sample_f, 5) == TMK_OK; /* must be refused */
    /* The small queries an evaluation loop might make. */
    (void)tmk_isa_active();
    (void)tmk_isa_name(tmk_isa_active());
    (void)tmk_status_string(TMK_ERR_OVERLAP);
}

/* Curves: every kind and ends at dims 1, 3, 4 and 7, made before arming (create allocates). */
#define NCURVES 40
static tmk_curve *curves[NCURVES];
static int ncurves;
static float curve_out_f[3 * 1000 * 8];
static double curve_out_d[3 * 1000 * 8];

static void setup_curves(void)
{
    static const size_t dims[] = {1, 3, 4, 7};
    static float pf[48 * 7];
    static double pd[48 * 7];
    for (int i = 0; i < 48 * 7; i++) pf[i] = (float)(pd[i] = (double)((i * 37) % 101) * 0.125 + (double)i * 0.01);
    const tmk_basis b = tmk_basis_cardinal(0.3);
    for (int kind = 0; kind <= TMK_CURVE_BASIS; kind++)
        for (int ends = 0; ends < 3; ends++) {
            if (ends == TMK_ENDS_THROUGH && kind >= TMK_CURVE_BEZIER) continue;
            const size_t dim = dims[ncurves % 4], N = kind == TMK_CURVE_BEZIER && ends == TMK_ENDS_OPEN ? 46 : 48;
            tmk_curve_spec sp = {(tmk_curve_kind)kind, (tmk_curve_ends)ends, 0.5, &b, 1, dim, 0};
            if (tmk_curve_create_f32(&sp, pf, N, dim, &curves[ncurves++]) != TMK_OK) exit(2);
            sp.dim = dims[(ncurves + 1) % 4];
            if (tmk_curve_create_f64(&sp, pd, N, sp.dim, &curves[ncurves++]) != TMK_OK) exit(2);
        }
}

/* Every curve through both evals, every nderiv, separate and interleaved outputs, small, tail
 * and larger sizes, and a few refused calls. */
static void evaluate_curves(void)
{
    static const size_t sizes[] = {1, 3, 17, 130, 1000};
    for (int c = 0; c < ncurves; c++) {
        const size_t dim = tmk_curve_dim(curves[c]);
        for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
            for (int nd = 0; nd <= 2; nd++) {
                const size_t n = sizes[s];
                float *of3[3] = {curve_out_f, curve_out_f + dim, curve_out_f + 2 * dim};
                double *od3[3] = {curve_out_d, curve_out_d + n * dim, curve_out_d + 2 * n * dim};
                bad_status += tmk_curve_eval_f32(curves[c], uf + s, n < 290 ? n : 290, nd, of3, 3 * dim) != TMK_OK;
                bad_status += tmk_curve_eval_f64(curves[c], td, n, nd, od3, dim) != TMK_OK;
            }
        float *in_place[1] = {uf};
        bad_status += tmk_curve_eval_f32(curves[c], uf, 100, 0, in_place, dim) == TMK_OK; /* must be refused */
        bad_status += tmk_curve_eval_f64(curves[c], NULL, 100, 0, NULL, dim) == TMK_OK;  /* must be refused */
        bad_status += tmk_curve_eval_f64(curves[c], ud, 100, 3, NULL, dim) == TMK_OK;    /* must be refused */
        (void)tmk_curve_segments(curves[c]);
    }
}

/* A fresh process's first call, with TMK_ISA as given (NULL: unset): exit 0 when nothing was seen. */
static int first_call_child(const char *env)
{
    fflush(NULL);
    const pid_t pid = fork();
    if (pid < 0) return 0;
    if (pid == 0) {
        if (env) setenv("TMK_ISA", env, 1);
        else unsetenv("TMK_ISA");
        const tmk_basis b = tmk_basis_bezier();
        const tmk_knots_f32 k = {{kf[0], kf[1], kf[2], kf[3]}};
        arm();
        const tmk_status s = tmk_eval_f32(&b, tf, k, of, 300);
        const long seen_calls = disarm(env ? env : "(unset)", 0);
        /* Asked only now, so that the armed call above was the process's first. */
        int want_ok = !env;
        for (int i = 0; env && i < TMK_ISA_COUNT; i++)
            if (!strcmp(env, tmk_isa_name((tmk_isa)i))) want_ok = tmk_isa_available((tmk_isa)i);
        if (want_ok ? s != TMK_OK : s != TMK_ERR_UNSUPPORTED) {
            fprintf(stderr, "FAIL: first call with TMK_ISA=%s returned %d\n", env ? env : "", s);
            _exit(1);
        }
        _exit(seen_calls ? 1 : 0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

int main(void)
{
    resolve_reals();
    self_test();
    setup_inputs(); /* no tmk call yet but tmk_lut_create, which does not resolve the ISA */

    /* The process's first dispatched call, and the children's with TMK_ISA set. */
    CHECK(first_call_child(NULL), "first call, TMK_ISA unset");
    CHECK(first_call_child("sse2"), "first call, TMK_ISA=sse2");
    CHECK(first_call_child("scalar"), "first call, TMK_ISA=scalar");
    CHECK(first_call_child("bogus"), "first call, TMK_ISA=bogus (refusing must not print)");
    unsetenv("TMK_ISA");
    {
        const tmk_basis b = tmk_basis_hermite();
        const tmk_knots_f32 k = {{kf[0], kf[1], kf[2], kf[3]}};
        arm();
        const tmk_status s = tmk_eval_f32(&b, tf, k, of, 1000);
        CHECK(disarm("the first call in this process", 0) == 0, "the first call in this process");
        CHECK(s == TMK_OK, "first call status %d", s);
    }
    library_self_test();
    setup_curves();

    /* Warm: every entry point on every available ISA, general and specialised kinds. */
    const tmk_basis bases[] = {tmk_basis_bezier(), tmk_basis_catmull_rom(), tmk_basis_bspline(),
                               tmk_basis_hermite(), tmk_basis_cardinal(0.3),
                               {{{0.5, -1.25, 2, 0.1}, {1, 0.3, -0.7, 2}, {0, 1, 0.25, -1}, {1, 0, 0.5, 0}}}};
    const int nb = (int)(sizeof bases / sizeof bases[0]);
    int isas = 0;
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        if (!tmk_isa_available((tmk_isa)i)) continue;
        isas++;
        if (tmk_isa_select((tmk_isa)i) != TMK_OK) failures++;
        for (int spec = 0; spec <= 1; spec++) {
            tmk_specialize(spec);
            for (int b = 0; b < nb; b++) {
                const tmk_basis d = tmk_basis_derivative(&bases[b]);
                arm();
                evaluate_all(&bases[b], b == 0);
                evaluate_all(&d, 0);
                char what[96];
                snprintf(what, sizeof what, "%s, basis %d, specialise %d", tmk_isa_name((tmk_isa)i), b,
                         spec);
                if (disarm(what, 0)) failures++;
            }
        }
        arm();
        evaluate_curves();
        char what[64];
        snprintf(what, sizeof what, "%s, curve evaluation", tmk_isa_name((tmk_isa)i));
        if (disarm(what, 0)) failures++;
    }
    for (int c = 0; c < ncurves; c++) tmk_curve_destroy(curves[c]);
    tmk_specialize(1);
    tmk_lut_destroy(lut);
    tmk_curve_destroy(arc);
    CHECK(bad_status == 0, "%d evaluation calls returned an unexpected status", bad_status);
    printf("noalloc: %d ISAs x %d bases (and their derivatives) x 2 kind settings, every entry "
           "point, and %d curves: %s\n", isas, nb, ncurves, failures ? "FAILED" : "no allocation, lock or output");
    return failures ? 1 : 0;
}
