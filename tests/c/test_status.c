/* Tests of ktc/status.h. */
#include "ktc_test.h"

int main(void)
{
    ktc_test_suite = "status";
    int all = 1;
    for (int s = KTC_OK; s <= KTC_ERANGE; ++s)
        if (!ktc_strerror(s) || strcmp(ktc_strerror(s), "unknown status code") == 0 ||
            strncmp(ktc_status_name(s), "KTC_", 4) != 0)
            all = 0;
    check_true("every_status_has_text", all);
    check_true("unknown_status_text", strcmp(ktc_strerror(999), "unknown status code") == 0);
    check_true("negative_status_text", strcmp(ktc_status_name(-1), "KTC_UNKNOWN") == 0);
    check_true("version", strcmp(ktc_version(), "0.1.0") == 0);
    return ktc_test_done();
}
