/* cmd_spread.h - `spread`: how far printed parts stray, so that runs and sweeps also run drawn
 * parts; the figures a run's spread reports (`summary`, `expect p95 ...`) and how a row of drawn
 * cases is folded into them. */
#ifndef FINGERBENCH_CMD_SPREAD_H
#define FINGERBENCH_CMD_SPREAD_H

#include "../interpreter/cmd_util.h"
#include "../interpreter/quantity.h"

enum { SPREAD_FIGURES = 26 };

/* A run's spread: every summary figure (and k1..k3), nominal and at each percentile. */
typedef struct fb_spread_result {
    fb_spread spread;
    int count;
    fb_measure figure[SPREAD_FIGURES];
    double value[SPREAD_FIGURES][4]; /* SI: nominal, p5, p50, p95 */
} fb_spread_result;

int cmd_spread(fb_session *s, fb_call *c, fb_error *err);

/* "p5", "p50", "p95": the words of the percentiles, in spread_percentiles' order. */
extern const char *const spread_percentile_words[3];

/* The figures a run's spread reports, into out (SPREAD_FIGURES of them). */
int spread_figures(fb_measure *out);

/* The value of `m` at percentile word `which` ("p5", "p50", "p95") in the last run's spread. */
int spread_value(const fb_session *s, const fb_measure *m, const char *which, double *si,
                 fb_error *err);

/* The spread's lines of `summary`, if a run has one. */
void spread_print(fb_session *s);

/* The drawn cases of one row, folded as they come (draw 0 the nominal, 1..n the parts). */
typedef struct spread_acc {
    long n;
    int columns;
    double *values; /* column-major: columns x (n + 1) */
    double *scratch;
} spread_acc;

int spread_acc_init(spread_acc *a, long n, int columns);
void spread_acc_free(spread_acc *a);
/* Keeps draw d's values of the columns; true once the row's last draw is in. */
bool spread_acc_take(spread_acc *a, long d, const double *values);
/* Column k's nominal, p5, p50 and p95. */
void spread_acc_figures(spread_acc *a, int k, double out[4]);

#endif
