/* libktcriser: the 1D riser solver (riser.h) behind an opaque-handle API
 * (include/ktc/riser1d.h). A case is a dictionary of key=value entries, so
 * that setting a key by name goes through the case reader (case.c) with its
 * validation, messages and the cross-key rules applied after every key
 * (model.reduced, gasInStresses). No global mutable state except GSL's error
 * handler, switched off once (pthread_once). */
#include "alloc.h"
#include "case.h"
#include "ktc/ktc.h"
#include "ktc/reduced.h"
#include "ktc/riser1d.h"
#include "riser.h"

#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <gsl/gsl_errno.h>

#define MSG_LEN 1600

struct ktc_riser_case {
    dict *d;       /* the entries set (validated), line 0 */
    riser_case c;  /* the case built from d; valid when complete */
    int complete;  /* required keys present and the whole case valid */
    char msg[MSG_LEN];
};

struct ktc_riser {
    ktc_riser_case *kc;
    riser_solver *rs;
    riser_case grid; /* the case rs was created for */
    riser_result res;
    int have_result, have_profiles, warm;
    int pristine; /* rs is as riser_create made it for grid (not solved since) */
    /* predictor along a one-key sweep: the keys set since the last solve (one
     * numeric key, chg_key, from chg_old to chg_new, or chg_n > 1), and the
     * have_prev (0 to RISER_PRED_MAX) solutions before the current one
     * (prev_x[k] at prev_val[k], nearest first, of prev_key; the current one
     * is at cur_val); before: a spare buffer */
    int chg_n, chg_key, prev_key, have_prev;
    double chg_old, chg_new, prev_val[RISER_PRED_MAX], cur_val, *prev_x[RISER_PRED_MAX], *before;
    char msg[MSG_LEN];
};

/* ---------------------------------------------------------------- basics */

static pthread_once_t init_once = PTHREAD_ONCE_INIT;
static void init_gsl(void) { gsl_set_error_handler_off(); }
void ktc_riser_init(void) { pthread_once(&init_once, init_gsl); }

const char *ktc_riser_version(void) { return "0.1.0"; }

long ktc_riser_test_fail_allocation(long n) { return rs_alloc_fail_nth(n); }

const char *ktc_riser_status_name(int st)
{
    static const char *const names[] = {"KTC_RISER_OK",     "KTC_RISER_EINVAL",    "KTC_RISER_EIO",
                                        "KTC_RISER_ENOCONV", "KTC_RISER_ENOMEM",   "KTC_RISER_ENORESULT",
                                        "KTC_RISER_ESIZE",  "KTC_RISER_ESTOPPED"};
    if (st < 0)
        st = -st;
    return st < (int)(sizeof names / sizeof names[0]) ? names[st] : "KTC_RISER_UNKNOWN";
}

static void put(char *dst, size_t n, const char *src)
{
    if (dst && n)
        snprintf(dst, n, "%s", src);
}

/* the case reader names overrides "command line"; through the API the caller
 * knows where the key came from */
static void strip_location(char *m)
{
    static const char *const pre[] = {"command line: ", "case: "};
    for (size_t k = 0; k < sizeof pre / sizeof pre[0]; ++k) {
        size_t l = strlen(pre[k]);
        if (!strncmp(m, pre[k], l))
            memmove(m, m + l, strlen(m + l) + 1);
    }
}

/* an empty dictionary (the entries of a case: 400 kB, on the heap) */
static dict *dict_new(void)
{
    dict *d = rs_malloc(sizeof *d);
    if (d) {
        d->n = 0;
        snprintf(d->file, sizeof d->file, "case");
    }
    return d;
}

/* ------------------------------------------------------------------- keys */

int ktc_riser_key_count(void) { return (int)case_key_count(); }

int ktc_riser_key_info(int i, const char **name, const char **type, const char **def, char *range, size_t rangelen,
                       const char **help)
{
    if (i < 0 || case_key_info((size_t)i, name, type, def, range, rangelen, help))
        return KTC_RISER_EINVAL;
    return KTC_RISER_OK;
}

int ktc_riser_key_default(int i, const char *preset, const char **def, int *preset_set)
{
    if (i < 0 || (size_t)i >= case_key_count() || case_preset_index(preset) < 0)
        return KTC_RISER_EINVAL;
    if (def)
        *def = case_key_default((size_t)i, preset);
    if (preset_set)
        *preset_set = case_key_preset_set((size_t)i);
    return KTC_RISER_OK;
}

static int key_index(const char *key)
{
    const int n = ktc_riser_key_count();
    for (int i = 0; i < n; ++i) {
        const char *k;
        case_key_info((size_t)i, &k, NULL, NULL, NULL, 0, NULL);
        if (!strcmp(k, key))
            return i;
    }
    return -1;
}

/* ------------------------------------------------------------------- case */

static int has_required(const dict *d)
{
    const int n = ktc_riser_key_count();
    /* inventory mode: its mean solids fraction instead of G_s */
    const dict_entry *m = dict_find((dict *)d, "operating.mode");
    if (m && !strcmp(m->value, "inventory") && !dict_find((dict *)d, "operating.meanSolidsFraction"))
        return 0;
    for (int i = 0; i < n; ++i) {
        const char *k, *def;
        case_key_info((size_t)i, &k, NULL, &def, NULL, 0, NULL);
        if (!def && !dict_find((dict *)d, k)) {
            /* inventory mode solves for G_s */
            if (!strcmp(k, "operating.Gs") && m && !strcmp(m->value, "inventory"))
                continue;
            return 0;
        }
    }
    return 1;
}

/* rebuild kc->c from kc->d; 0 or -1 with the message in err */
static int rebuild(ktc_riser_case *kc, char *err, size_t errlen)
{
    riser_case c;
    if (case_from_dict(&c, kc->d, err, errlen)) {
        strip_location(err);
        return -1;
    }
    kc->c = c;
    kc->complete = 1;
    return 0;
}

int ktc_riser_case_new(ktc_riser_case **out)
{
    ktc_riser_init();
    *out = NULL;
    ktc_riser_case *kc = rs_calloc(1, sizeof *kc);
    if (!kc)
        return KTC_RISER_ENOMEM;
    kc->d = dict_new();
    if (!kc->d) {
        free(kc);
        return KTC_RISER_ENOMEM;
    }
    *out = kc;
    return KTC_RISER_OK;
}

int ktc_riser_case_read(ktc_riser_case **out, const char *path, const char *const *overrides, int n, char *err,
                        size_t errlen)
{
    char e[1024] = "", file[1100];
    *out = NULL;
    if (!path) {
        put(err, errlen, "no case path given");
        return KTC_RISER_EINVAL;
    }
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        snprintf(file, sizeof file, "%s/riserDict", path);
    else
        snprintf(file, sizeof file, "%s", path);
    ktc_riser_case *kc;
    if (ktc_riser_case_new(&kc)) {
        put(err, errlen, "out of memory");
        return KTC_RISER_ENOMEM;
    }
    const int rd = dict_read_file(kc->d, file, e, sizeof e);
    if (rd) {
        put(err, errlen, e);
        ktc_riser_case_free(kc);
        return rd == DICT_ENOMEM ? KTC_RISER_ENOMEM : KTC_RISER_EIO;
    }
    for (int i = 0; i < n; ++i)
        if (dict_override(kc->d, overrides[i], e, sizeof e)) {
            put(err, errlen, e);
            ktc_riser_case_free(kc);
            return KTC_RISER_EINVAL;
        }
    riser_case c;
    if (case_from_dict(&c, kc->d, e, sizeof e)) {
        put(err, errlen, e); /* riser1d's message: file:line or "command line" */
        ktc_riser_case_free(kc);
        return KTC_RISER_EINVAL;
    }
    kc->c = c;
    kc->complete = 1;
    /* from now on the entries are ours: messages name no file line */
    for (size_t i = 0; i < kc->d->n; ++i)
        kc->d->e[i].line = 0;
    snprintf(kc->d->file, sizeof kc->d->file, "case");
    *out = kc;
    return KTC_RISER_OK;
}

int ktc_riser_case_copy(ktc_riser_case **out, const ktc_riser_case *c)
{
    *out = NULL;
    ktc_riser_case *kc = rs_malloc(sizeof *kc);
    if (!kc)
        return KTC_RISER_ENOMEM;
    *kc = *c;
    kc->d = rs_malloc(sizeof *kc->d);
    if (!kc->d) {
        free(kc);
        return KTC_RISER_ENOMEM;
    }
    memcpy(kc->d, c->d, offsetof(dict, e) + c->d->n * sizeof(dict_entry));
    *out = kc;
    return KTC_RISER_OK;
}

void ktc_riser_case_free(ktc_riser_case *c)
{
    if (!c)
        return;
    free(c->d);
    free(c);
}

/* 1 (with kc->msg set) if key cannot name a case key at all, or the value
 * is missing (value_given 0) */
static int bad_key(ktc_riser_case *kc, const char *key, int value_given)
{
    if (value_given && key && key[0] && !strchr(key, '=') && strlen(key) < DICT_MAX_KEY)
        return 0;
    snprintf(kc->msg, sizeof kc->msg, "'%.200s' is not a case key", key ? key : "(null)");
    return 1;
}

/* a case reader's message (err) as kc's message, without the location */
static int rejected(ktc_riser_case *kc, char *err)
{
    strip_location(err);
    snprintf(kc->msg, sizeof kc->msg, "%s", err);
    return KTC_RISER_EINVAL;
}

/* A checked value (text) into the case: the entry replaced or added, then,
 * once the case is complete, the whole case rebuilt (the cross-key rules).
 * On failure the case is as before. */
static int store(ktc_riser_case *kc, const char *key, const char *value)
{
    char kv[DICT_MAX_KEY + DICT_MAX_VALUE + 2], err[1024];
    snprintf(kv, sizeof kv, "%s=%s", key, value);
    dict_entry *e = dict_find(kc->d, key), old;
    const int existed = e != NULL;
    if (e)
        old = *e;
    if (dict_override(kc->d, kv, err, sizeof err))
        return rejected(kc, err);
    if (has_required(kc->d) && rebuild(kc, err, sizeof err)) {
        if (existed)
            *dict_find(kc->d, key) = old;
        else
            kc->d->n--; /* dict_override appended it */
        snprintf(kc->msg, sizeof kc->msg, "%s", err);
        if (has_required(kc->d))
            rebuild(kc, err, sizeof err);
        return KTC_RISER_EINVAL;
    }
    if (!has_required(kc->d))
        kc->complete = 0;
    return KTC_RISER_OK;
}

int ktc_riser_case_set(ktc_riser_case *kc, const char *key, const char *value)
{
    kc->msg[0] = 0;
    if (bad_key(kc, key, value != NULL))
        return KTC_RISER_EINVAL;
    if (strlen(value) >= DICT_MAX_VALUE || !value[0]) {
        snprintf(kc->msg, sizeof kc->msg, "key '%s': %s value", key, value[0] ? "too long a" : "empty");
        return KTC_RISER_EINVAL;
    }
    /* the key and its value on their own first, so that the message is about
     * this key even while the case is incomplete */
    char err[1024];
    if (case_check_entry(key, value, err, sizeof err))
        return rejected(kc, err);
    return store(kc, key, value);
}

/* ktc_riser_case_set_number; *numeric: 1 if key is a number or int key
 * (then the case holds v exactly) */
static int set_number_checked(ktc_riser_case *kc, const char *key, double v, int *numeric)
{
    kc->msg[0] = 0;
    *numeric = 0;
    if (bad_key(kc, key, 1))
        return KTC_RISER_EINVAL;
    char err[1024], text[64];
    /* the case's entries are text (what ktc_riser_case_get and a copy show):
     * "%.17g" reads back as v exactly */
    snprintf(text, sizeof text, "%.17g", v);
    const int st = case_check_number(key, v, err, sizeof err);
    if (st == 1)
        return ktc_riser_case_set(kc, key, text); /* a bool or word key: v's text decides ("1" is on) */
    if (st)
        return rejected(kc, err);
    *numeric = 1;
    return store(kc, key, text);
}

int ktc_riser_case_set_number(ktc_riser_case *kc, const char *key, double v)
{
    int numeric;
    return set_number_checked(kc, key, v, &numeric);
}

int ktc_riser_case_unset(ktc_riser_case *kc, const char *key)
{
    kc->msg[0] = 0;
    if (!key || key_index(key) < 0) {
        snprintf(kc->msg, sizeof kc->msg, "'%.200s' is not a case key", key ? key : "(null)");
        return KTC_RISER_EINVAL;
    }
    dict_entry *e = dict_find(kc->d, key);
    if (e) {
        size_t i = (size_t)(e - kc->d->e);
        memmove(e, e + 1, (kc->d->n - i - 1) * sizeof *e);
        kc->d->n--;
    }
    char err[1024];
    if (has_required(kc->d))
        rebuild(kc, err, sizeof err);
    else
        kc->complete = 0;
    return KTC_RISER_OK;
}

int ktc_riser_case_get(const ktc_riser_case *kc, const char *key, char *buf, size_t len)
{
    int i = key ? key_index(key) : -1;
    if (i < 0)
        return KTC_RISER_EINVAL;
    const dict_entry *e = dict_find(kc->d, key);
    /* an unset key: the default of the case's own preset */
    const dict_entry *pe = dict_find(kc->d, "model.preset");
    const char *def = case_key_default((size_t)i, pe ? pe->value : NULL);
    const char *v = e ? e->value : def ? def : "";
    if (!buf || len == 0)
        return KTC_RISER_ESIZE;
    int w = snprintf(buf, len, "%s", v);
    return (size_t)w >= len ? KTC_RISER_ESIZE : KTC_RISER_OK;
}

int ktc_riser_case_check(ktc_riser_case *kc)
{
    char err[1024];
    kc->msg[0] = 0;
    if (rebuild(kc, err, sizeof err)) {
        snprintf(kc->msg, sizeof kc->msg, "%s", err);
        return KTC_RISER_EINVAL;
    }
    return KTC_RISER_OK;
}

const char *ktc_riser_case_message(const ktc_riser_case *c) { return c->msg; }

/* ----------------------------------------------------------------- solver */

static int same_grid(const riser_case *a, const riser_case *b)
{
    return a->phys.geometry == b->phys.geometry && a->phys.R == b->phys.R && a->grid.cells == b->grid.cells &&
           a->grid.clustering == b->grid.clustering;
}

/* a fresh riser_solver for the current case (cold start) */
static int recreate(ktc_riser *s)
{
    riser_free(s->rs);
    s->rs = riser_create(&s->kc->c);
    s->warm = 0;
    s->have_prev = 0;
    for (int k = 0; k < RISER_PRED_MAX; ++k) {
        free(s->prev_x[k]);
        s->prev_x[k] = NULL; /* the state length may change */
    }
    free(s->before);
    s->before = NULL;
    s->have_profiles = 0;
    if (!s->rs) {
        snprintf(s->msg, sizeof s->msg, "cannot allocate the solver for %d cells", s->kc->c.grid.cells);
        return KTC_RISER_ENOMEM;
    }
    s->grid = s->kc->c;
    s->pristine = 1;
    return KTC_RISER_OK;
}

int ktc_riser_new(ktc_riser **out, const ktc_riser_case *c, char *err, size_t errlen)
{
    ktc_riser_init();
    *out = NULL;
    ktc_riser *s = rs_calloc(1, sizeof *s);
    if (!s) {
        put(err, errlen, "out of memory");
        return KTC_RISER_ENOMEM;
    }
    if (ktc_riser_case_copy(&s->kc, c)) {
        put(err, errlen, "out of memory");
        free(s);
        return KTC_RISER_ENOMEM;
    }
    int st = ktc_riser_case_check(s->kc);
    if (st) {
        put(err, errlen, s->kc->msg);
        ktc_riser_free(s);
        return st;
    }
    st = recreate(s);
    if (st) {
        put(err, errlen, s->msg);
        ktc_riser_free(s);
        return st;
    }
    *out = s;
    return KTC_RISER_OK;
}

void ktc_riser_free(ktc_riser *s)
{
    if (!s)
        return;
    riser_free(s->rs);
    ktc_riser_case_free(s->kc);
    for (int k = 0; k < RISER_PRED_MAX; ++k)
        free(s->prev_x[k]);
    free(s->before);
    free(s);
}

const ktc_riser_case *ktc_riser_get_case(const ktc_riser *s) { return s->kc; }

/* the numeric value of key in the case, NAN if it has none */
static double number_of(const ktc_riser_case *kc, const char *key)
{
    char buf[DICT_MAX_VALUE], *end;
    if (ktc_riser_case_get(kc, key, buf, sizeof buf))
        return NAN;
    const double v = strtod(buf, &end);
    return end != buf && *end == 0 ? v : NAN;
}

/* after key changed from old to v (NAN: not a number): the history of the
 * secant predictor (one numeric key changed, or more) and the grid */
static void note_change(ktc_riser *s, const char *key, double old, double v)
{
    const int ki = key_index(key);
    if (s->chg_n == 0 && isfinite(old) && isfinite(v)) {
        s->chg_n = 1, s->chg_key = ki, s->chg_old = old, s->chg_new = v;
    } else if (s->chg_n == 1 && ki == s->chg_key && isfinite(v)) {
        s->chg_new = v;
    } else if (old != v) {
        s->chg_n = 2;
    }
    if (!same_grid(&s->kc->c, &s->grid))
        s->warm = 0; /* a new grid: the next solve starts cold on it */
}

int ktc_riser_set(ktc_riser *s, const char *key, const char *value)
{
    s->msg[0] = 0;
    const double old = key ? number_of(s->kc, key) : NAN;
    int st = ktc_riser_case_set(s->kc, key, value);
    if (st) {
        snprintf(s->msg, sizeof s->msg, "%s", s->kc->msg);
        return st;
    }
    note_change(s, key, old, number_of(s->kc, key));
    return KTC_RISER_OK;
}

int ktc_riser_set_number(ktc_riser *s, const char *key, double v)
{
    s->msg[0] = 0;
    const double old = key ? number_of(s->kc, key) : NAN;
    int numeric;
    int st = set_number_checked(s->kc, key, v, &numeric);
    if (st) {
        snprintf(s->msg, sizeof s->msg, "%s", s->kc->msg);
        return st;
    }
    /* a numeric key holds v itself; another's value is what its text reads as */
    note_change(s, key, old, numeric ? v : number_of(s->kc, key));
    return KTC_RISER_OK;
}

/* Along a one-key sweep, the extrapolation through the last solutions
 * predicts the next: Lagrange's polynomial through the current one (at p0)
 * and the have_prev before it (at p1, p2, p3): the secant, the parabola, or
 * the cubic when there are three. As x + sum_k w_k (x - x_k): w_k = -L_k(p),
 * L_k the Lagrange basis polynomials (the cubic saves iterations over the
 * lower orders: docs/solver-choices.md). */
static void set_predictor(ktc_riser *s)
{
    double nodes[RISER_PRED_MAX + 1] = {s->cur_val};
    int m = 0; /* earlier solutions used: the nodes must be distinct */
    for (int k = 0; k < s->have_prev; ++k) {
        int distinct = 1;
        for (int j = 0; j <= m; ++j)
            distinct = distinct && s->prev_val[k] != nodes[j];
        if (!distinct)
            break;
        nodes[++m] = s->prev_val[k];
    }
    double w[RISER_PRED_MAX];
    for (int k = 1; k <= m; ++k) {
        double L = 1.0;
        for (int j = 0; j <= m; ++j)
            if (j != k)
                L *= (s->chg_new - nodes[j]) / (nodes[k] - nodes[j]);
        w[k - 1] = -L;
    }
    riser_set_predictor(s->rs, (const double *const *)s->prev_x, w, m);
}

/* the buffers of the predictor's history (the solution a solve starts from,
 * and RISER_PRED_MAX earlier ones) for states of n values; 0, or -1 if one
 * cannot be allocated (those allocated are kept for the next try) */
static int history_buffers(ktc_riser *s, int n)
{
    const size_t bytes = (size_t)n * sizeof(double);
    if (!s->before && !(s->before = rs_malloc(bytes)))
        return -1;
    for (int k = 0; k < RISER_PRED_MAX; ++k)
        if (!s->prev_x[k] && !(s->prev_x[k] = rs_malloc(bytes)))
            return -1;
    return 0;
}

/* After a converged solve that continued a history of hist solutions:
 * before (the solution the solve started from) becomes prev_x[0], the
 * history moves one place, and the buffer that falls off is the next spare. */
static void push_history(ktc_riser *s, int hist)
{
    const int kept = hist < RISER_PRED_MAX ? hist : RISER_PRED_MAX - 1;
    double *spare = s->prev_x[kept];
    for (int k = kept; k > 0; --k) {
        s->prev_x[k] = s->prev_x[k - 1];
        s->prev_val[k] = s->prev_val[k - 1];
    }
    s->prev_x[0] = s->before;
    s->before = spare;
    s->prev_key = s->chg_key, s->prev_val[0] = s->chg_old, s->cur_val = s->chg_new;
    s->have_prev = kept + 1;
}

/* one solve; fresh: a cold start gets a new riser_solver for the current case
 * (else the built-in guess of the last case solved, as riser1d's sweeps do) */
static int solve(ktc_riser *s, int fresh)
{
    /* (a solver not used since it was created for this very case is the new
     * one a cold start would make: ktc_riser_new then solve creates one) */
    const int unused = s->rs && s->pristine && !memcmp(&s->kc->c, &s->grid, sizeof s->grid);
    if (((!s->warm && fresh) || !same_grid(&s->kc->c, &s->grid) || !s->rs) && !unused) {
        int st = recreate(s);
        if (st)
            return st;
    }
    const int one_key = s->warm && s->chg_n == 1 && s->chg_new != s->chg_old;
    int n = 0;
    const double *x = riser_state(s->rs, &n);
    const int keep = one_key && x;
    if (keep && history_buffers(s, n)) {
        snprintf(s->msg, sizeof s->msg, "out of memory: the predictor's history of %d values", n);
        return KTC_RISER_ENOMEM; /* nothing changed: a retry solves the same */
    }
    const int chain = one_key && s->have_prev && s->chg_key == s->prev_key && s->chg_old == s->cur_val &&
                      s->cur_val != s->prev_val[0];
    if (chain)
        set_predictor(s);
    if (keep)
        memcpy(s->before, x, (size_t)n * sizeof(double));
    const int hist = chain ? s->have_prev : 0; /* the history this solve continues */
    s->have_prev = 0;
    s->pristine = 0;
    int st = riser_solve(s->rs, &s->kc->c, &s->res);
    s->have_result = 1;
    if (!st && keep)
        push_history(s, hist);
    s->chg_n = 0;
    if (st) {
        s->have_profiles = 0;
        s->warm = 0;
        riser_reset(s->rs); /* the next solve starts fresh */
        if (st == RISER_ENOMEM) {
            snprintf(s->msg, sizeof s->msg, "%s", s->res.message);
            return KTC_RISER_ENOMEM;
        }
        snprintf(s->msg, sizeof s->msg, "no converged solution for Vs = %g m/s, Gs = %g kg/m2/s: %s (tried %s, %d "
                 "Newton iterations, %.3g s)", s->kc->c.op.Vs, s->kc->c.op.Gs, s->res.message, s->res.strategy,
                 s->res.newton_iterations, s->res.wall_time_s);
        return KTC_RISER_ENOCONV;
    }
    s->have_profiles = 1;
    s->warm = 1;
    snprintf(s->msg, sizeof s->msg, "%s", s->res.message);
    return KTC_RISER_OK;
}

int ktc_riser_solve(ktc_riser *s)
{
    s->msg[0] = 0;
    return solve(s, 1);
}

int ktc_riser_continue(ktc_riser *s, const char *key, double value)
{
    int st = ktc_riser_set_number(s, key, value);
    return st ? st : ktc_riser_solve(s);
}

void ktc_riser_reset(ktc_riser *s)
{
    s->warm = 0;
    s->have_prev = 0;
    if (s->rs)
        riser_reset(s->rs);
}

int ktc_riser_sweep(ktc_riser *s, const char *key, double from, double to, int points, int log_spacing,
                    ktc_riser_sweep_cb cb, void *ctx)
{
    s->msg[0] = 0;
    int ki = key ? key_index(key) : -1;
    const char *type = "";
    if (ki >= 0)
        case_key_info((size_t)ki, NULL, &type, NULL, NULL, 0, NULL);
    if (ki < 0 || strcmp(type, "number")) {
        snprintf(s->msg, sizeof s->msg, "sweep: '%.200s' is not a numeric key", key ? key : "(null)");
        return -KTC_RISER_EINVAL;
    }
    if (points < 1) {
        snprintf(s->msg, sizeof s->msg, "sweep: points = %d must be >= 1", points);
        return -KTC_RISER_EINVAL;
    }
    if (log_spacing && !(from > 0 && to > 0)) {
        snprintf(s->msg, sizeof s->msg, "sweep.spacing log needs sweep.from and sweep.to > 0 (got %g, %g)", from, to);
        return -KTC_RISER_EINVAL;
    }
    int nfail = 0;
    for (int k = 0; k < points; ++k) {
        const double frac = points > 1 ? (double)k / (points - 1) : 0.0;
        const double v = log_spacing ? from * pow(to / from, frac) : from + (to - from) * frac;
        if (ktc_riser_set_number(s, key, v)) {
            char tmp[MSG_LEN];
            snprintf(tmp, sizeof tmp, "sweep: %.1300s", s->msg);
            snprintf(s->msg, sizeof s->msg, "%s", tmp);
            return -KTC_RISER_EINVAL;
        }
        int st = solve(s, 0);
        if (st == KTC_RISER_ENOMEM)
            return -st;
        nfail += st != 0;
        if (cb && cb(s, k, v, st, ctx))
            return -KTC_RISER_ESTOPPED;
    }
    return nfail;
}

typedef struct arc_tramp {
    ktc_riser_branch_cb cb;
    void *ctx;
} arc_tramp;

static void arc_point(const riser_branch_point *p, void *v)
{
    const arc_tramp *a = v;
    ktc_riser_branch_point q = {p->p, p->dpdz, p->mean_eps, p->dp_ds, p->newton_iterations, p->turning};
    if (a->cb)
        a->cb(&q, a->ctx);
}

int ktc_riser_arclength(ktc_riser *s, const char *key, double p_end, int max_points, ktc_riser_branch_cb cb,
                        void *ctx)
{
    s->msg[0] = 0;
    const int k = key && !strcmp(key, "operating.Gs") ? 1 : key && !strcmp(key, "operating.Vs") ? 2 : 0;
    if (!k) {
        snprintf(s->msg, sizeof s->msg,
                 "sweep.method arclength needs sweep.key operating.Gs or operating.Vs (got '%.200s')",
                 key ? key : "(null)");
        return -KTC_RISER_EINVAL;
    }
    if (max_points < 2) {
        snprintf(s->msg, sizeof s->msg, "arclength: max_points = %d must be >= 2", max_points);
        return -KTC_RISER_EINVAL;
    }
    if (!s->warm || !same_grid(&s->kc->c, &s->grid)) {
        int st = recreate(s);
        if (st)
            return -st;
    }
    arc_tramp a = {cb, ctx};
    char msg[1024];
    s->pristine = 0;
    int n = riser_arclength(s->rs, &s->kc->c, k, p_end, max_points, arc_point, &a, msg, sizeof msg);
    snprintf(s->msg, sizeof s->msg, "%s", msg);
    /* the state is the last branch point, with the continuation parameter set */
    s->warm = 0;
    s->have_profiles = 0;
    s->have_result = 0;
    riser_reset(s->rs);
    return n == -RISER_ENOMEM ? -KTC_RISER_ENOMEM : n < 0 ? -KTC_RISER_ENOCONV : n;
}

const char *ktc_riser_message(const ktc_riser *s) { return s->msg; }

const char *ktc_riser_reason(const ktc_riser *s)
{
    return s->have_result && !s->res.converged && s->res.reason[0] ? s->res.reason : "";
}
const char *ktc_riser_strategy(const ktc_riser *s) { return s->have_result ? s->res.strategy : ""; }
int ktc_riser_ncells(const ktc_riser *s) { return s->kc->c.grid.cells; }


/* --------------------------------------------------------------- profiles */

typedef double (*col_fn)(const riser_profiles *p, const riser_case *c, int i);

#define FIELD(f)                                                                                                 \
    static double col_##f(const riser_profiles *p, const riser_case *c, int i)                                 \
    {                                                                                                          \
        (void)c;                                                                                               \
        return p->f[i];                                                                                        \
    }
FIELD(r)
FIELD(epsk)
FIELD(eps)
FIELD(U)
FIELD(V)
FIELD(T)
FIELD(Ps)
FIELD(nu_s)
FIELD(kappa)
FIELD(mu_t)
FIELD(beta)
FIELD(Gr)
FIELD(prod)
FIELD(src)
FIELD(diss_coll)
FIELD(diss_drag)
FIELD(t12x)
FIELD(stokes)
FIELD(re_p)
FIELD(coll_ratio)
FIELD(cond)
FIELD(k)
FIELD(k_prod)
FIELD(k_diss)
FIELD(k_sink)
static double col_r_over_R(const riser_profiles *p, const riser_case *c, int i) { return p->r[i] / c->phys.R; }
static double col_Gr_over_Gs(const riser_profiles *p, const riser_case *c, int i)
{
    (void)c;
    return p->Gr[i] / p->Gs;
}
static double col_t2c(const riser_profiles *p, const riser_case *c, int i)
{
    (void)c;
    return isfinite(p->t2c[i]) ? p->t2c[i] : -1.0;
}
static double col_t_eddy(const riser_profiles *p, const riser_case *c, int i)
{
    (void)c;
    return isfinite(p->t_eddy[i]) ? p->t_eddy[i] : -1.0;
}

/* what every profile column and summary value is called (the first member of
 * col_spec and sum_spec) */
typedef struct field_names {
    const char *name, *shortname, *unit, *help;
} field_names;

/* the names of entry i of a table of count entries of size bytes each, whose
 * first member is a field_names; NULL outside the table */
static const field_names *names_of(const void *table, size_t size, int count, int i)
{
    return i >= 0 && i < count ? (const field_names *)((const char *)table + (size_t)i * size) : NULL;
}

static int names_info(const field_names *f, const char **name, const char **shortname, const char **unit,
                      const char **help)
{
    if (!f)
        return KTC_RISER_EINVAL;
    if (name)
        *name = f->name;
    if (shortname)
        *shortname = f->shortname;
    if (unit)
        *unit = f->unit;
    if (help)
        *help = f->help;
    return KTC_RISER_OK;
}

/* the entry called name (full or short) of such a table, or -1 */
static int names_index(const void *table, size_t size, int count, const char *name)
{
    for (int i = 0; name && i < count; ++i) {
        const field_names *f = names_of(table, size, count, i);
        if (!strcmp(f->name, name) || !strcmp(f->shortname, name))
            return i;
    }
    return -1;
}

typedef struct col_spec {
    field_names id;
    col_fn f;
} col_spec;

/* the columns of profiles.csv, in its order */
static const col_spec COLS[] = {
    {{"r_m", "r", "m", "radius of the cell centre"}, col_r},
    {{"r_over_R", "r_over_R", "-", "radius over the pipe radius"}, col_r_over_R},
    {{"eps", "eps", "-", "solids volume fraction"}, col_eps},
    {{"U_m_per_s", "U", "m/s", "solids axial velocity"}, col_U},
    {{"V_m_per_s", "V", "m/s", "gas axial velocity"}, col_V},
    {{"T_m2_per_s2", "T", "m2/s2", "granular temperature"}, col_T},
    {{"Ps_Pa", "Ps", "Pa", "particle pressure"}, col_Ps},
    {{"nu_s_m2_per_s", "nu_s", "m2/s", "solids kinematic viscosity"}, col_nu_s},
    {{"kappa_m2_per_s", "kappa", "m2/s", "granular conductivity (kinematic)"}, col_kappa},
    {{"mu_t_Pa_s", "mu_t", "Pa s", "gas eddy viscosity (with psi)"}, col_mu_t},
    {{"beta_kg_per_m3_s", "beta", "kg/m3/s", "drag coefficient"}, col_beta},
    {{"Gr_kg_per_m2_s", "Gr", "kg/m2/s", "local solids mass flux rho_s eps U"}, col_Gr},
    {{"Gr_over_Gs", "Gr_over_Gs", "-", "local solids flux over G_s"}, col_Gr_over_Gs},
    {{"shear_production_W_per_m3", "shear_production", "W/m3", "shear production of granular energy"}, col_prod},
    {{"gas_source_W_per_m3", "gas_source", "W/m3", "gas-turbulence source of granular energy"}, col_src},
    {{"collisional_dissipation_W_per_m3", "collisional_dissipation", "W/m3", "inelastic collisional dissipation"},
     col_diss_coll},
    {{"drag_dissipation_W_per_m3", "drag_dissipation", "W/m3", "drag dissipation 3 beta T"}, col_diss_drag},
    {{"t12x_s", "t12x", "s", "particle relaxation time t12_x"}, col_t12x},
    {{"t2c_s", "t2c", "s", "time between collisions t2_c (-1: infinite)"}, col_t2c},
    {{"t_eddy_s", "t_eddy", "s", "eddy time 1/|dV/dr| (-1: infinite)"}, col_t_eddy},
    {{"stokes", "stokes", "-", "Stokes number t12_x / t_eddy"}, col_stokes},
    {{"Re_p", "Re_p", "-", "particle Reynolds number"}, col_re_p},
    {{"nu_c_over_nu_t", "nu_c_over_nu_t", "-", "collisional over kinetic viscosity"}, col_coll_ratio},
    {{"conduction_W_per_m3", "conduction", "W/m3", "conduction of granular energy"}, col_cond},
    {{"k_m2_per_s2", "k", "m2/s2", "gas turbulent kinetic energy (k-l or k-epsilon model; 0 otherwise)"}, col_k},
    {{"k_production_W_per_m3", "k_production", "W/m3", "production of k by the mean shear"}, col_k_prod},
    {{"k_dissipation_W_per_m3", "k_dissipation", "W/m3", "dissipation of k"}, col_k_diss},
    {{"k_particle_sink_W_per_m3", "k_particle_sink", "W/m3", "particle sink of k"}, col_k_sink},
    {{"epsilon_m2_per_s3", "epsilon", "m2/s3", "gas turbulence dissipation rate (k-epsilon model; 0 otherwise)"},
     col_epsk},
};
#define NCOLS ((int)(sizeof COLS / sizeof COLS[0]))

int ktc_riser_profile_count(void) { return NCOLS; }
const char *ktc_riser_profile_name(int i) { return i >= 0 && i < NCOLS ? COLS[i].id.name : NULL; }

int ktc_riser_profile_info(int i, const char **name, const char **shortname, const char **unit, const char **help)
{
    return names_info(names_of(COLS, sizeof COLS[0], NCOLS, i), name, shortname, unit, help);
}

int ktc_riser_profile_index(const char *name) { return names_index(COLS, sizeof COLS[0], NCOLS, name); }

int ktc_riser_profile(const ktc_riser *s, int i, double *out, size_t n)
{
    if (i < 0 || i >= NCOLS || !out)
        return KTC_RISER_EINVAL;
    if (!s->have_profiles)
        return KTC_RISER_ENORESULT;
    int N;
    const riser_profiles *p = riser_get_profiles(s->rs, &N);
    if (n < (size_t)N)
        return KTC_RISER_ESIZE;
    for (int k = 0; k < N; ++k)
        out[k] = COLS[i].f(p, &s->kc->c, k);
    return KTC_RISER_OK;
}

int ktc_riser_profiles_all(const ktc_riser *s, double *out, size_t n)
{
    if (!out)
        return KTC_RISER_EINVAL;
    if (!s->have_profiles)
        return KTC_RISER_ENORESULT;
    int N;
    const riser_profiles *p = riser_get_profiles(s->rs, &N);
    if (n < (size_t)NCOLS * (size_t)N)
        return KTC_RISER_ESIZE;
    for (int i = 0; i < NCOLS; ++i)
        for (int k = 0; k < N; ++k)
            out[(size_t)i * (size_t)N + (size_t)k] = COLS[i].f(p, &s->kc->c, k);
    return KTC_RISER_OK;
}

int ktc_riser_profile_by_name(const ktc_riser *s, const char *name, double *out, size_t n)
{
    return ktc_riser_profile(s, ktc_riser_profile_index(name), out, n);
}

/* ---------------------------------------------------------------- summary */

/* Where a summary entry's value is: a field of the result (S_RD double,
 * S_RI int) or of the case (S_CD, S_CI), the word of a case key (S_WORD), or
 * a function (S_FN) */
typedef enum { S_RD, S_RI, S_CD, S_CI, S_WORD, S_FN } sum_kind;

enum {
    F_PUB = 1,      /* a numeric summary value (ktc_riser_summary()) */
    F_NULL = 2,     /* JSON null where the value is not finite (a budget, an infinite ratio) */
    F_BOOL = 4,     /* an int written true / false */
    F_UNSIGNED = 8, /* an int written with an unsigned format (bit flags) */
    F_JSON = 16,    /* S_FN writes a JSON value itself (an array) */
    F_NUMBER = 32   /* S_FN writes a number */
};

/* an S_FN entry's value as text (raw: summary_entry quotes a text entry) */
typedef void (*sum_fn)(const ktc_riser *s, char *buf, size_t n);

typedef struct sum_spec {
    field_names id;  /* name: the summary.json key, nested names joined with '.' */
    sum_kind kind;
    size_t off;      /* S_R*, S_C*: offset of the field */
    const char *fmt; /* printf format of a number as summary.json writes it; NULL: a text */
    int flags;
    const char *key; /* S_WORD: the case key */
    sum_fn fn;       /* S_FN */
} sum_spec;

#define RD(f) S_RD, offsetof(riser_result, f)
#define RI(f) S_RI, offsetof(riser_result, f)
#define CD(f) S_CD, offsetof(riser_case, f)
#define CI(f) S_CI, offsetof(riser_case, f)
#define WORD(k) S_WORD, 0, NULL, 0, k, NULL
#define FN(f) S_FN, 0, NULL, 0, NULL, f

static void e_message(const ktc_riser *s, char *b, size_t n) { snprintf(b, n, "%s", s->res.message); }
static void e_reason(const ktc_riser *s, char *b, size_t n) { snprintf(b, n, "%s", ktc_riser_reason(s)); }
static void e_strategy(const ktc_riser *s, char *b, size_t n) { snprintf(b, n, "%s", s->res.strategy); }
static void e_gas_in_stresses(const ktc_riser *s, char *b, size_t n)
{
    snprintf(b, n, "%d", s->kc->c.model.gas_in_stresses);
}
static void e_radial(const ktc_riser *s, char *b, size_t n)
{
    snprintf(b, n, "%s", ktc_radial_model_name((ktc_radial_model)s->kc->c.model.radial));
}
static void e_drag(const ktc_riser *s, char *b, size_t n)
{
    snprintf(b, n, "%s", ktc_drag_model_name((ktc_drag_model)s->kc->c.model.drag));
}
static void e_closures(const ktc_riser *s, char *b, size_t n)
{
    (void)s;
    snprintf(b, n, "ktc %s", ktc_version());
}
static void e_warnings(const ktc_riser *s, char *b, size_t n);

/* Every entry of riser1d's summary.json, in its order: the one list of its
 * keys. The numeric ones marked F_PUB are the summary values of the API
 * (ktc_riser_summary(), in this order); every entry is readable as text
 * (ktc_riser_summary_entry()), from which riser1d writes the file. */
static const sum_spec SUMS[] = {
    {{"converged", "converged", "-", "1 if converged"}, RI(converged), "%d", F_PUB | F_BOOL, NULL, NULL},
    {{"message", "message", "", "why the solve stopped, with what the solver tried"}, FN(e_message)},
    {{"reason", "reason", "", "a failure in one line of engineering terms (\"\" when converged)"}, FN(e_reason)},
    {{"strategy", "strategy", "", "globalisation used"}, FN(e_strategy)},
    {{"dpdz_Pa_per_m", "dpdz", "Pa/m", "pressure drop per length -dP/dz"}, RD(dpdz), "%.10g", F_PUB, NULL, NULL},
    {{"mean_solids_fraction", "mean_eps", "-", "area-mean solids fraction"}, RD(mean_eps), "%.10g", F_PUB, NULL, NULL},
    {{"flux_error_solids_rel", "flux_error_solids", "-", "relative error of the solids flux"},
     RD(flux_error_solids),
     "%.3e",
     F_PUB,
     NULL,
     NULL},
    {{"flux_error_gas_rel", "flux_error_gas", "-", "relative error of the gas flux"},
     RD(flux_error_gas),
     "%.3e",
     F_PUB,
     NULL,
     NULL},
    {{"max_scaled_residual", "max_scaled_residual", "-", "max scaled residual"},
     RD(max_scaled_residual),
     "%.3e",
     F_PUB,
     NULL,
     NULL},
    {{"newton_iterations", "newton_iterations", "-",
      "Newton iterations (with grid sequencing, those of the coarser grids included)"},
     RI(newton_iterations),
     "%d",
     F_PUB,
     NULL,
     NULL},
    {{"jacobians", "jacobians", "-", "Jacobian evaluations (coarser grids included)"},
     RI(jacobians),
     "%d",
     F_PUB,
     NULL,
     NULL},
    {{"cells", "cells", "-", "radial cells"}, CI(grid.cells), "%d", F_PUB, NULL, NULL},
    {{"wall_time_s", "wall_time", "s", "wall time of the solve"}, RD(wall_time_s), "%.6f", F_PUB, NULL, NULL},
    {{"particle_pressure_Pa", "particle_pressure", "Pa", "particle pressure level P0"},
     RD(P0),
     "%.10g",
     F_PUB,
     NULL,
     NULL},
    {{"u_tau_m_per_s", "u_tau", "m/s", "gas friction velocity"}, RD(u_tau), "%.10g", F_PUB, NULL, NULL},
    {{"first_cell_yplus", "first_cell_yplus", "-", "y+ of the first cell centre"},
     RD(first_cell_yplus),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"wall_shear_gas_Pa", "wall_shear_gas", "Pa", "gas wall shear stress"},
     RD(wall_shear_gas),
     "%.10g",
     F_PUB,
     NULL,
     NULL},
    {{"wall_shear_solids_Pa", "wall_shear_solids", "Pa", "solids wall shear stress"},
     RD(wall_shear_solids),
     "%.10g",
     F_PUB,
     NULL,
     NULL},
    {{"energy_balance_W_per_m.shear_production", "energy_balance.shear_production", "W/m",
      "integrated shear production (pipe: per radian)"},
     RD(energy_production),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"energy_balance_W_per_m.gas_source", "energy_balance.gas_source", "W/m", "integrated gas-turbulence source"},
     RD(energy_source),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"energy_balance_W_per_m.collisional_dissipation", "energy_balance.collisional_dissipation", "W/m",
      "integrated collisional dissipation"},
     RD(energy_diss_coll),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"energy_balance_W_per_m.drag_dissipation", "energy_balance.drag_dissipation", "W/m",
      "integrated drag dissipation"},
     RD(energy_diss_drag),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"energy_balance_W_per_m.wall_flux_in", "energy_balance.wall_flux_in", "W/m",
      "granular energy flux in at the wall"},
     RD(energy_wall_flux),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"energy_balance_W_per_m.relative_imbalance", "energy_balance.relative_imbalance", "-",
      "relative imbalance of the energy balance"},
     RD(energy_imbalance),
     "%.3e",
     F_PUB,
     NULL,
     NULL},
    {{"energy_balance_W_per_m.imbalance_bound_from_tolerance", "energy_balance.imbalance_bound_from_tolerance", "-",
      "imbalance bound implied by the tolerance"},
     RD(energy_imbalance_bound),
     "%.3e",
     F_PUB,
     NULL,
     NULL},
    {{"regime.t2c_over_t12x_median", "regime.t2c_over_t12x_median", "-", "median t2_c / t12_x"},
     RD(t2c_over_t12x_median),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"regime.t2c_over_t12x_max", "regime.t2c_over_t12x_max", "-", "max t2_c / t12_x"},
     RD(t2c_over_t12x_max),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"regime.stokes_median", "regime.stokes_median", "-", "median Stokes number"},
     RD(stokes_median),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"regime.stokes_max", "regime.stokes_max", "-", "max Stokes number"}, RD(stokes_max), "%.4g", F_PUB, NULL, NULL},
    {{"regime.Re_p_max", "regime.Re_p_max", "-", "max particle Reynolds number"},
     RD(re_p_max),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"regime.nu_c_over_nu_t_median", "regime.nu_c_over_nu_t_median", "-", "median nu_c / nu_t"},
     RD(coll_ratio_median),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"regime.share_gas_in_stresses", "regime.share_gas_in_stresses", "-", "share of the gas in the stresses"},
     RD(share_gas_in_stresses),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"regime.share_collisional_viscosity", "regime.share_collisional_viscosity", "-",
      "share of the collisional viscosity"},
     RD(share_collisional_viscosity),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"regime.share_conduction", "regime.share_conduction", "-", "share of conduction in the energy balance"},
     RD(share_conduction),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"regime.share_gas_source", "regime.share_gas_source", "-", "share of the gas source in the production"},
     RD(share_gas_source),
     "%.4g",
     F_PUB,
     NULL,
     NULL},
    {{"k_balance_W_per_m.production", "k_balance.production", "W/m", "integrated production of k (k-l)"},
     RD(k_production),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"k_balance_W_per_m.dissipation", "k_balance.dissipation", "W/m", "integrated dissipation of k"},
     RD(k_dissipation),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"k_balance_W_per_m.particle_sink", "k_balance.particle_sink", "W/m", "integrated particle sink of k"},
     RD(k_particle_sink),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"k_balance_W_per_m.flux_in", "k_balance.flux_in", "W/m", "diffusive flux of k into the transported region"},
     RD(k_wall_flux),
     "%.6g",
     F_PUB,
     NULL,
     NULL},
    {{"k_balance_W_per_m.relative_imbalance", "k_balance.relative_imbalance", "-",
      "relative imbalance of the k budget"},
     RD(k_imbalance),
     "%.3e",
     F_PUB,
     NULL,
     NULL},
    {{"k_balance_W_per_m.imbalance_bound_from_tolerance", "k_balance.imbalance_bound_from_tolerance", "-",
      "imbalance bound implied by the tolerance"},
     RD(k_imbalance_bound),
     "%.3e",
     F_PUB,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.pressure_work", "energy_budget.pressure_work", "W/m",
      "two-phase mechanical energy budget: pressure work supplied, (-dP/dz) integral(eps_g V + eps U) dA"},
     RD(mech_pressure_work),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.lifting", "energy_budget.lifting", "W/m",
      "work lifting the solids, g integral(eps rho_s U) dA"},
     RD(mech_lifting),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.drag_work", "energy_budget.drag_work", "W/m", "drag work, integral(beta (V - U)^2) dA"},
     RD(mech_drag_work),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.gas_stress_work", "energy_budget.gas_stress_work", "W/m",
      "gas-stress work, integral(eps_g (mu + mu_t) (dV/dr)^2) dA"},
     RD(mech_gas_stress_work),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.solids_shear", "energy_budget.solids_shear", "W/m",
      "solids shear work, integral(mu_s (dU/dr)^2) dA"},
     RD(mech_solids_shear),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.solids_wall_work", "energy_budget.solids_wall_work", "W/m",
      "solids wall work: wall shear x solids slip x perimeter"},
     RD(mech_solids_wall_work),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.relative_imbalance", "energy_budget.relative_imbalance", "-",
      "|supplied - spent| / (supplied + spent)"},
     RD(mech_imbalance),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.imbalance_bound_from_tolerance", "energy_budget.imbalance_bound_from_tolerance", "-",
      "imbalance bound implied by the tolerance"},
     RD(mech_imbalance_bound),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.granular_source", "energy_budget.granular_source", "W/m",
      "the gas-turbulence source of granular energy (as energy_balance.gas_source)"},
     RD(energy_source),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.gas_available", "energy_budget.gas_available", "W/m",
      "what the gas can give the particles' fluctuations: the k equation's particle sink (k-l), else drag work + "
      "gas-stress work"},
     RD(gas_available),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.granular_gain", "energy_budget.granular_gain", "W/m",
      "what the particles' fluctuations gain from the gas: the source; with Simonin's pair (a transported k) the "
      "source less the drag dissipation"},
     RD(granular_gain),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"energy_budget_W_per_m.source_over_available", "source_over_available", "-",
      "granular gain / gas available (> 1: the model set creates energy)"},
     RD(source_over_available),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"dpdz_split_Pa_per_m.weight", "dpdz_weight", "Pa/m", "-dP/dz: suspension weight, rho_s g mean(eps)"},
     RD(dpdz_weight),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"dpdz_split_Pa_per_m.solids_wall_friction", "dpdz_solids_wall", "Pa/m",
      "-dP/dz: solids wall friction, perimeter x shear / area"},
     RD(dpdz_solids_wall),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"dpdz_split_Pa_per_m.gas_wall_friction", "dpdz_gas_wall", "Pa/m",
      "-dP/dz: gas wall friction, perimeter x shear / area"},
     RD(dpdz_gas_wall),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"validity.flags", "validity_flags", "-", "bits of the validity checks that failed (0: none; ktc_riser_check)"},
     RI(validity),
     "%u",
     F_PUB | F_UNSIGNED,
     NULL,
     NULL},
    {{"validity.terminal_velocity_m_per_s", "terminal_velocity", "m/s", "single-particle terminal velocity"},
     RD(terminal_velocity),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"validity.max_eps_over_packing", "max_eps_over_packing", "-", "largest solids fraction over eps_max"},
     RD(max_eps_over_packing),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"validity.mean_free_path_over_R", "mean_free_path_over_R", "-",
      "mean free path at the mean solids fraction over R"},
     RD(mfp_over_R),
     "%.10g",
     F_PUB | F_NULL,
     NULL,
     NULL},
    {{"validity.warnings", "warnings", "", "the failed checks: [{\"check\": name, \"message\": warning}, ...]"},
     S_FN,
     0,
     NULL,
     F_JSON,
     NULL,
     e_warnings},
    {{"operating.Vs", "Vs", "m/s", "superficial gas velocity"}, CD(op.Vs), "%.10g", F_PUB, NULL, NULL},
    {{"operating.Gs", "Gs", "kg/m2/s", "solids mass flux (inventory mode: the one solved for)"},
     RD(Gs),
     "%.10g",
     F_PUB,
     NULL,
     NULL},
    {{"operating.mode", "mode", "", "flux or inventory"}, WORD("operating.mode")},
    {{"operating.meanSolidsFraction", "operating.meanSolidsFraction", "-",
      "the mean solids fraction of the solution (inventory mode: held at the value given)"},
     RD(mean_eps),
     "%.10g",
     F_PUB,
     NULL,
     NULL},
    {{"operating.inventoryIterations", "inventory_iterations", "-",
      "inventory mode: flux-mode solves of the G_s iteration (0 in flux mode)"},
     RI(inventory_iterations),
     "%d",
     F_PUB,
     NULL,
     NULL},
    /* the model choices of the case solved (the switches as the reduced model left them) */
    {{"model.geometry", "model.geometry", "", "geometry"}, WORD("geometry")},
    {{"model.gas_wall", "model.gas_wall", "", "wall.gas"}, WORD("wall.gas")},
    {{"model.gasSource", "model.gasSource", "-", "model.gasSource"}, CI(model.gas_source), "%d", 0, NULL, NULL},
    {{"model.psi", "model.psi", "-", "model.psi"}, CI(model.psi), "%d", 0, NULL, NULL},
    {{"model.collisionalStresses", "model.collisionalStresses", "-", "model.collisionalStresses"},
     CI(model.collisional_stresses),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.collisionalDissipation", "model.collisionalDissipation", "-", "model.collisionalDissipation"},
     CI(model.collisional_dissipation),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.dragDissipation", "model.dragDissipation", "-", "model.dragDissipation"},
     CI(model.drag_dissipation),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.shearProduction", "model.shearProduction", "-", "model.shearProduction"},
     CI(model.shear_production),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.conduction", "model.conduction", "-", "model.conduction"}, CI(model.conduction), "%d", 0, NULL, NULL},
    {{"model.dragFluctuations", "model.dragFluctuations", "-", "model.dragFluctuations"},
     CI(model.drag_fluctuations),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.sourceFluctuations", "model.sourceFluctuations", "-", "model.sourceFluctuations"},
     CI(model.source_fluctuations),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.psiInSource", "model.psiInSource", "-", "model.psiInSource"},
     CI(model.psi_in_source),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.gasInStresses", "model.gasInStresses", "-", "model.gasInStresses"},
     S_FN,
     0,
     NULL,
     F_NUMBER,
     NULL,
     e_gas_in_stresses},
    {{"model.eddyViscosity", "model.eddyViscosity", "", "model.eddyViscosity"}, WORD("model.eddyViscosity")},
    {{"model.reduced", "model.reduced", "", "model.reduced"}, WORD("model.reduced")},
    {{"model.cSource", "model.cSource", "-", "model.cSource"}, CD(model.c_source), "%.6g", 0, NULL, NULL},
    {{"model.radial", "model.radial", "", "model.radial (closures-c's name)"}, FN(e_radial)},
    {{"model.drag", "model.drag", "", "model.drag (closures-c's name)"}, FN(e_drag)},
    {{"model.e", "model.e", "-", "particles.e"}, CD(phys.e), "%.6g", 0, NULL, NULL},
    {{"model.e_w", "model.e_w", "-", "wall.e_w"}, CD(phys.e_w), "%.6g", 0, NULL, NULL},
    {{"model.specularity", "model.specularity", "-", "wall.specularity"}, CD(phys.phi), "%.6g", 0, NULL, NULL},
    {{"model.d", "model.d", "m", "particles.d"}, CD(phys.d), "%.6g", 0, NULL, NULL},
    {{"model.rho_s", "model.rho_s", "kg/m3", "particles.rho"}, CD(phys.rho_s), "%.6g", 0, NULL, NULL},
    {{"model.eps_max", "model.eps_max", "-", "particles.eps_max"}, CD(phys.eps_max), "%.6g", 0, NULL, NULL},
    {{"model.R", "model.R", "m", "R"}, CD(phys.R), "%.6g", 0, NULL, NULL},
    {{"model.clustering", "model.clustering", "-", "grid.clustering"}, CD(grid.clustering), "%.6g", 0, NULL, NULL},
    {{"model.tolerance", "model.tolerance", "-", "solver.tolerance"}, CD(ctl.tol), "%.3g", 0, NULL, NULL},
    {{"model.preset", "model.preset", "", "model.preset"}, WORD("model.preset")},
    {{"model.wallModel", "model.wallModel", "", "wall.model"}, WORD("wall.model")},
    {{"model.friction", "model.friction", "-", "wall.friction"}, CD(phys.mu_w), "%.6g", 0, NULL, NULL},
    {{"model.freePath", "model.freePath", "", "model.freePath"}, WORD("model.freePath")},
    {{"model.sourceForm", "model.sourceForm", "", "model.sourceForm"}, WORD("model.sourceForm")},
    {{"model.klParticleSink", "model.klParticleSink", "-", "model.klParticleSink"},
     CI(model.kl_sink),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.particleStresses", "model.particleStresses", "-", "model.particleStresses"},
     CI(model.particle_stresses),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.radialMomentum", "model.radialMomentum", "-", "model.radialMomentum"},
     CI(model.radial_momentum),
     "%d",
     0,
     NULL,
     NULL},
    {{"model.kineticTheory", "model.kineticTheory", "", "model.kineticTheory"}, WORD("model.kineticTheory")},
    {{"model.gasWeight", "model.gasWeight", "-", "model.gasWeight"}, CI(model.gas_weight), "%d", 0, NULL, NULL},
    {{"model.kFaceDiffusivity", "model.kFaceDiffusivity", "", "model.kFaceDiffusivity"}, WORD("model.kFaceDiffusivity")},
    {{"closures", "closures", "", "the closures library and its version"}, FN(e_closures)},
};
#define NSUMS ((int)(sizeof SUMS / sizeof SUMS[0]))

/* the i-th numeric summary value's entry (F_PUB), or NULL */
static const sum_spec *pub_entry(int i)
{
    for (int k = 0; i >= 0 && k < NSUMS; ++k)
        if ((SUMS[k].flags & F_PUB) && i-- == 0)
            return &SUMS[k];
    return NULL;
}

int ktc_riser_summary_count(void)
{
    int n = 0;
    for (int k = 0; k < NSUMS; ++k)
        n += (SUMS[k].flags & F_PUB) != 0;
    return n;
}

const char *ktc_riser_summary_name(int i)
{
    const sum_spec *q = pub_entry(i);
    return q ? q->id.name : NULL;
}

int ktc_riser_summary_info(int i, const char **name, const char **shortname, const char **unit, const char **help)
{
    const sum_spec *q = pub_entry(i);
    return names_info(q ? &q->id : NULL, name, shortname, unit, help);
}

int ktc_riser_summary_index(const char *name)
{
    for (int k = 0, i = 0; name && k < NSUMS; ++k) {
        if (!(SUMS[k].flags & F_PUB))
            continue;
        if (!strcmp(SUMS[k].id.name, name) || !strcmp(SUMS[k].id.shortname, name))
            return i;
        ++i;
    }
    return -1;
}

/* a number of the result or the case (q->kind S_RD, S_RI, S_CD or S_CI) */
static double sum_value(const ktc_riser *s, const sum_spec *q)
{
    const char *base = q->kind == S_RD || q->kind == S_RI ? (const char *)&s->res : (const char *)&s->kc->c;
    double v;
    if (q->kind == S_RD || q->kind == S_CD)
        memcpy(&v, base + q->off, sizeof v);
    else {
        int iv;
        memcpy(&iv, base + q->off, sizeof iv);
        v = iv;
    }
    return v;
}

int ktc_riser_summary(const ktc_riser *s, int i, double *v)
{
    const sum_spec *q = pub_entry(i);
    if (!q || !v)
        return KTC_RISER_EINVAL;
    if (!s->have_result)
        return KTC_RISER_ENORESULT;
    *v = sum_value(s, q);
    return KTC_RISER_OK;
}

int ktc_riser_summary_by_name(const ktc_riser *s, const char *name, double *v)
{
    return ktc_riser_summary(s, ktc_riser_summary_index(name), v);
}

int ktc_riser_summary_all(const ktc_riser *s, double *out, size_t n)
{
    if (!out)
        return KTC_RISER_EINVAL;
    if (!s->have_result)
        return KTC_RISER_ENORESULT;
    if (n < (size_t)ktc_riser_summary_count())
        return KTC_RISER_ESIZE;
    for (int k = 0, i = 0; k < NSUMS; ++k)
        if (SUMS[k].flags & F_PUB)
            out[i++] = sum_value(s, &SUMS[k]);
    return KTC_RISER_OK;
}

/* ------------------------------------------------------ summary entries */

int ktc_riser_summary_entry_count(void) { return NSUMS; }

static int entry_type(const sum_spec *q)
{
    if (q->flags & (F_BOOL | F_JSON))
        return KTC_RISER_ENTRY_JSON;
    if (q->fmt || (q->flags & F_NUMBER))
        return KTC_RISER_ENTRY_NUMBER;
    return KTC_RISER_ENTRY_TEXT;
}

int ktc_riser_summary_entry_info(int i, const char **name, int *type)
{
    if (i < 0 || i >= NSUMS)
        return KTC_RISER_EINVAL;
    if (name)
        *name = SUMS[i].id.name;
    if (type)
        *type = entry_type(&SUMS[i]);
    return KTC_RISER_OK;
}

int ktc_riser_summary_entry_index(const char *name)
{
    for (int k = 0; name && k < NSUMS; ++k)
        if (!strcmp(SUMS[k].id.name, name))
            return k;
    return -1;
}

/* src as a JSON string into dst (n bytes): quoted, '"' and '\\' escaped,
 * control characters left out (riser1d's summary.json); the length it
 * needs (without the 0), as snprintf */
static size_t json_quote(char *dst, size_t n, const char *src)
{
    size_t w = 0;
#define PUT(ch)                                                                                                  \
    do {                                                                                                       \
        if (w + 1 < n)                                                                                         \
            dst[w] = (ch);                                                                                     \
        ++w;                                                                                                   \
    } while (0)
    PUT('"');
    for (; *src; ++src) {
        if (*src == '"' || *src == '\\')
            PUT('\\');
        if ((unsigned char)*src >= 0x20)
            PUT(*src);
    }
    PUT('"');
#undef PUT
    if (n)
        dst[w < n ? w : n - 1] = 0;
    return w;
}

/* validity.warnings: the failed checks as a JSON array */
static void e_warnings(const ktc_riser *s, char *b, size_t n)
{
    size_t w = (size_t)snprintf(b, n, "[");
    for (int k = 0, first = 1; k < ktc_riser_check_count(); ++k) {
        char msg[600]; /* riser1d's line length for a warning */
        const char *name = ktc_riser_check(s, k, msg, sizeof msg);
        if (!msg[0])
            continue;
        w += (size_t)snprintf(b + (w < n ? w : n), w < n ? n - w : 0, "%s{\"check\": \"%s\", \"message\": ",
                              first ? "" : ", ", name);
        w += json_quote(b + (w < n ? w : n), w < n ? n - w : 0, msg);
        w += (size_t)snprintf(b + (w < n ? w : n), w < n ? n - w : 0, "}");
        first = 0;
    }
    snprintf(b + (w < n ? w : n), w < n ? n - w : 0, "]");
}

/* entry q's text (a number in its format, a text raw) into b, n bytes;
 * the length it needs */
static size_t entry_raw(const ktc_riser *s, const sum_spec *q, char *b, size_t n)
{
    if (q->kind == S_WORD)
        return (size_t)snprintf(b, n, "%s", case_word(&s->kc->c, q->key, (char[64]){0}, 64));
    if (q->kind == S_FN) {
        /* (the functions write into b; how much they needed is measured on a
         * full-size scratch so that a short b is reported as ESIZE) */
        char big[16384];
        q->fn(s, big, sizeof big);
        return (size_t)snprintf(b, n, "%s", big);
    }
    const double v = sum_value(s, q);
    if (q->kind == S_RD || q->kind == S_CD)
        return (size_t)((q->flags & F_NULL) && !isfinite(v) ? snprintf(b, n, "null") : snprintf(b, n, q->fmt, v));
    const int iv = (int)v;
    if (q->flags & F_BOOL)
        return (size_t)snprintf(b, n, "%s", iv ? "true" : "false");
    if (q->flags & F_UNSIGNED)
        return (size_t)snprintf(b, n, q->fmt, (unsigned)iv);
    return (size_t)snprintf(b, n, q->fmt, iv);
}

int ktc_riser_summary_entry(const ktc_riser *s, int i, int json, char *buf, size_t len)
{
    if (!s || i < 0 || i >= NSUMS || !buf || !len)
        return KTC_RISER_EINVAL;
    buf[0] = 0;
    if (!s->have_result)
        return KTC_RISER_ENORESULT;
    const sum_spec *q = &SUMS[i];
    size_t need;
    if (json && entry_type(q) == KTC_RISER_ENTRY_TEXT) {
        char raw[4096];
        need = entry_raw(s, q, raw, sizeof raw);
        if (need >= sizeof raw)
            return KTC_RISER_ESIZE;
        need = json_quote(buf, len, raw);
    } else
        need = entry_raw(s, q, buf, len);
    return need >= len ? KTC_RISER_ESIZE : KTC_RISER_OK;
}

/* ------------------------------------------------------------ recommend */

/* the regime share that sizes the term a reduced model's switch drops, and
 * whether the case still has that term; -1 for a switch without a share */
static int reduced_share(const ktc_riser *s, unsigned drop, double *share, int *applicable)
{
    const riser_case *c = &s->kc->c;
    const riser_result *r = &s->res;
    switch (drop) {
    case KTC_REDUCED_DROP_GAS_IN_STRESSES:
        *share = r->share_gas_in_stresses, *applicable = c->model.gas_in_stresses;
        return 0;
    case KTC_REDUCED_DROP_COLLISIONAL_STRESSES:
        *share = r->share_collisional_viscosity, *applicable = c->model.collisional_stresses;
        return 0;
    case KTC_REDUCED_DROP_CONDUCTION:
        *share = r->share_conduction, *applicable = c->model.conduction;
        return 0;
    case KTC_REDUCED_DROP_GAS_SOURCE:
        *share = r->share_gas_source, *applicable = c->model.gas_source;
        return 0;
    default:
        return -1;
    }
}

int ktc_riser_recommend(const ktc_riser *s, double tol, ktc_riser_reduced_estimate *out, size_t n, int *count,
                        int *best)
{
    if (count)
        *count = 0;
    if (best)
        *best = -1;
    if (!s || !(tol > 0.0) || !isfinite(tol) || (n && !out))
        return KTC_RISER_EINVAL;
    if (!s->have_result || !s->res.converged)
        return KTC_RISER_ENORESULT;
    int m = 0, b = -1;
    double bound = tol;
    for (int i = 0; i < ktc_reduced_count(); ++i) {
        const ktc_reduced_model *rm = ktc_reduced_get(i);
        double share;
        int applicable;
        if (!rm->drops || reduced_share(s, rm->drops, &share, &applicable))
            continue;
        const ktc_riser_reduced_estimate e = {rm->name, rm->estimate, share, rm->bound_factor * share, applicable};
        if ((size_t)m < n)
            out[m] = e;
        /* the smallest stated bound below tol; the first on a tie */
        if (applicable && e.bound < bound) {
            bound = e.bound;
            b = m;
        }
        ++m;
    }
    if (count)
        *count = m;
    if (best)
        *best = b;
    return (size_t)m > n ? KTC_RISER_ESIZE : KTC_RISER_OK;
}

/* ------------------------------------------------------------- validity */

int ktc_riser_check_count(void) { return RISER_VALID_NCHECKS; }

const char *ktc_riser_check(const ktc_riser *s, int k, char *buf, size_t len)
{
    if (buf && len)
        buf[0] = 0;
    if (!s || k < 0 || k >= RISER_VALID_NCHECKS)
        return NULL;
    if (!s->have_result)
        return riser_validity_check(k, &s->kc->c, &s->res, NULL, 0);
    return riser_validity_check(k, &s->kc->c, &s->res, buf, len);
}
