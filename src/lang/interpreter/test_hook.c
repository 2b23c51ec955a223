/* The hook acts on the samples the rerun makes (session.c hands them over only when it is
 * armed), so an unset variable costs nothing and changes no output. A hold gives up after
 * HOLD_MAX_S: a test whose cancel never comes fails slowly instead of hanging. */
#include "test_hook.h"

#include "fingerbench/base/clock.h"
#include "fingerbench/lang/words/units.h"

#include <stdlib.h>
#include <time.h>

static const double HOLD_MAX_S = 60.0;

static int read_time(const char *name, bool *armed, double *t, fb_error *err)
{
    const char *value = getenv(name);
    *armed = value && *value;
    if (!*armed)
        return 0;
    if (unit_parse(value, NULL, FB_DIM_TIME, t, err)) {
        fb_error_prefix(err, "%s='%s': ", name, value);
        return -1;
    }
    return *t < 0.0 ? fb_fail(err, "%s='%s': a model time is not negative", name, value) : 0;
}

int test_hook_read(fb_test_hook *h, fb_error *err)
{
    *h = (fb_test_hook){0};
    return read_time("FINGERBENCH_CANCEL_AT", &h->cancel, &h->cancel_at, err) ||
                   read_time("FINGERBENCH_HOLD_AT", &h->hold, &h->hold_at, err)
               ? -1
               : 0;
}

void test_hook_sample(fb_test_hook *h, double t, fb_cancel_flag *cancel)
{
    if (!cancel)
        return; /* nothing could end a hold, nor see a raise */
    if (h->hold && !h->held && t >= h->hold_at) {
        const struct timespec tick = {0, 5000000};
        for (double until = clock_now() + HOLD_MAX_S;
             !cancel_raised(cancel) && clock_now() < until;)
            nanosleep(&tick, NULL);
        h->held = true;
    }
    if (h->cancel && t >= h->cancel_at)
        cancel_raise(cancel);
}
