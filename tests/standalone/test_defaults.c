/* The listed defaults are the values a solve uses: for each preset, every
 * key's default as the API lists it (ktc_riser_key_info, ktc_riser_key_default)
 * is what ktc_riser_case_get returns for an unset key, and a solve with every
 * default set explicitly gives bit-identical results to one that leaves them
 * unset. Prints PASS/FAIL lines; exit status 1 on any failure. */
#include <stdio.h>
#include <string.h>

#include "ktc/riser1d.h"

static int fails;

static void check(int ok, const char *name, const char *detail)
{
    if (ok)
        printf("PASS standalone/defaults/%s\n", name);
    else {
        printf("FAIL standalone/defaults/%s: %s\n", name, detail);
        fails = 1;
    }
}

static ktc_riser_case *paper_case(const char *preset)
{
    ktc_riser_case *c;
    if (ktc_riser_case_new(&c))
        return NULL;
    if (ktc_riser_case_set(c, "R", "0.027") || ktc_riser_case_set(c, "operating.Vs", "10") ||
        ktc_riser_case_set(c, "operating.Gs", "300") ||
        (preset && ktc_riser_case_set(c, "model.preset", preset))) {
        ktc_riser_case_free(c);
        return NULL;
    }
    return c;
}

/* solve c; the summary values into v (n of them); 0 on a converged solve */
static int solve(const ktc_riser_case *c, double *v, int n)
{
    ktc_riser *s;
    char err[512];
    if (ktc_riser_new(&s, c, err, sizeof err))
        return -1;
    int st = ktc_riser_solve(s);
    for (int i = 0; !st && i < n; ++i)
        if (ktc_riser_summary(s, i, &v[i]))
            v[i] = -1.0;
    ktc_riser_free(s);
    return st;
}

static void one_preset(const char *preset)
{
    const char *pname = preset ? preset : "default";
    char name[160], detail[400], buf[256];
    ktc_riser_case *a = paper_case(preset), *b = paper_case(preset);
    if (!a || !b) {
        check(0, pname, "cannot make the paper case");
        ktc_riser_case_free(a);
        ktc_riser_case_free(b);
        return;
    }
    const int nk = ktc_riser_key_count();
    int listed_ok = 1, set_ok = 1;
    detail[0] = 0;
    for (int i = 0; i < nk; ++i) {
        const char *key, *info_def, *def;
        ktc_riser_key_info(i, &key, NULL, &info_def, NULL, 0, NULL);
        if (ktc_riser_key_default(i, preset, &def, NULL)) {
            listed_ok = 0;
            snprintf(detail, sizeof detail, "ktc_riser_key_default failed for '%s'", key);
            continue;
        }
        if (!preset && (!info_def) != (!def)) {
            listed_ok = 0;
            snprintf(detail, sizeof detail, "'%s': key_info and key_default disagree", key);
        }
        if (!preset && info_def && strcmp(info_def, def)) {
            listed_ok = 0;
            snprintf(detail, sizeof detail, "'%s': key_info lists %s, key_default %s", key, info_def, def);
        }
        if (!def || !strcmp(key, "model.preset"))
            continue;
        if (ktc_riser_case_get(a, key, buf, sizeof buf) || strcmp(buf, def)) {
            listed_ok = 0;
            snprintf(detail, sizeof detail, "'%s': listed default %s, case holds %s", key, def, buf);
        }
        if (ktc_riser_case_set(b, key, def)) {
            set_ok = 0;
            snprintf(detail, sizeof detail, "'%s' = %s rejected: %s", key, def, ktc_riser_case_message(b));
        }
    }
    snprintf(name, sizeof name, "%s_listed_equals_case", pname);
    check(listed_ok, name, detail);
    snprintf(name, sizeof name, "%s_every_default_settable", pname);
    check(set_ok, name, detail);
    enum { NS = 64 };
    double va[NS], vb[NS];
    const int ns = ktc_riser_summary_count() < NS ? ktc_riser_summary_count() : NS;
    const int sa = solve(a, va, ns), sb = solve(b, vb, ns);
    int same = !sa && !sb;
    snprintf(detail, sizeof detail, "solves: unset %d, explicit %d", sa, sb);
    for (int i = 0; same && i < ns; ++i) {
        const char *sname;
        ktc_riser_summary_info(i, &sname, NULL, NULL, NULL);
        if (strstr(sname, "time") || strstr(sname, "wall_time"))
            continue; /* the wall time differs from run to run */
        if (memcmp(&va[i], &vb[i], sizeof(double))) {
            same = 0;
            snprintf(detail, sizeof detail, "%s: %.17g with the defaults unset, %.17g set explicitly", sname,
                     va[i], vb[i]);
        }
    }
    snprintf(name, sizeof name, "%s_solve_uses_listed_defaults", pname);
    check(same, name, detail);
    ktc_riser_case_free(a);
    ktc_riser_case_free(b);
}

int main(void)
{
    one_preset(NULL);
    one_preset("asWritten");
    const char *def;
    check(ktc_riser_key_default(0, "noSuchPreset", &def, NULL) == KTC_RISER_EINVAL, "unknown_preset_rejected",
          "an unknown preset name was accepted");
    return fails;
}
