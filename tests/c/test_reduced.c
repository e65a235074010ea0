/* Tests of ktc/reduced.h: the table of the named reduced models. */
#include "ktc_test.h"

int main(void)
{
    ktc_test_suite = "reduced";
    const int n = ktc_reduced_count();
    check_true("count", n == 5);
    /* the full model first, dropping nothing */
    const ktc_reduced_model *full = ktc_reduced_get(0);
    check_true("full_first", full && !strcmp(full->name, "full") && full->drops == 0u && full->bound_factor == 0.0);
    /* the names and switches the 1D solver's case files and docs use */
    static const struct {
        const char *name;
        unsigned drops;
        const char *switch_name;
    } want[] = {{"jenkinsRichman", KTC_REDUCED_DROP_GAS_IN_STRESSES, "gasInStresses"},
                {"kineticStresses", KTC_REDUCED_DROP_COLLISIONAL_STRESSES, "collisionalStresses"},
                {"algebraicT", KTC_REDUCED_DROP_CONDUCTION, "conduction"},
                {"noGasSource", KTC_REDUCED_DROP_GAS_SOURCE, "gasSource"}};
    int ok = 1;
    for (int k = 0; k < 4; ++k) {
        const ktc_reduced_model *m = ktc_reduced_get(k + 1);
        ok = ok && m && !strcmp(m->name, want[k].name) && m->drops == want[k].drops &&
             !strcmp(ktc_reduced_drop_name(m->drops), want[k].switch_name) && m->bound_factor == 2.0 &&
             m->dropped[0] && m->estimate[0] && m->validity[0];
    }
    check_true("entries", ok);
    /* every entry reads back through its name; one switch per reduced model */
    ok = 1;
    for (int i = 0; i < n; ++i) {
        const ktc_reduced_model *m = ktc_reduced_get(i);
        ok = ok && ktc_reduced_index(m->name) == i && (m->drops & (m->drops - 1u)) == 0u;
    }
    check_true("lookup_by_name", ok);
    check_true("unknown_name", ktc_reduced_index("JenkinsRichman") == -1 && ktc_reduced_index("") == -1 &&
                                   ktc_reduced_index(NULL) == -1);
    check_true("out_of_range", ktc_reduced_get(-1) == NULL && ktc_reduced_get(n) == NULL);
    check_true("drop_name_not_a_bit", ktc_reduced_drop_name(0u) == NULL &&
                                          ktc_reduced_drop_name(KTC_REDUCED_DROP_CONDUCTION | KTC_REDUCED_DROP_GAS_SOURCE) == NULL);
    return ktc_test_done();
}
