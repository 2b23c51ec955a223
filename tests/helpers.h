/* helpers.h - what the test programs share: cmocka, a sim run to a time with one input, and a
 * session whose printed lines are kept. Kept small on purpose; each test file says what it checks.
 */
#ifndef FINGERBENCH_TEST_HELPERS_H
#define FINGERBENCH_TEST_HELPERS_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/lang/outputs/shard.h"
#include "fingerbench/model/sim.h"

/* Asserts |actual - expected| <= tol, printing both on failure. */
#define assert_near(actual, expected, tol)                                                         \
    assert_near_at((actual), (expected), (tol), #actual, __FILE__, __LINE__)

void assert_near_at(double actual, double expected, double tol, const char *what, const char *file,
                    int line);

/* A sim on cfg with a constant input, run to t_end; fails the test on any error. */
fb_sim *run_constant(const fb_config *cfg, fb_input_mode mode, double level, double t_end);

/* What a session printed, a line after a line, and how many lines. */
typedef struct output {
    char text[16384];
    int lines;
} output;

/* A new session printing into *out (cleared); fails the test if it cannot be made. */
fb_session *new_session(output *out);

/* Runs a line as typed at the command line; fails the test with its message if it fails. */
void run(fb_session *s, const char *line);
/* Runs the lines of a `;`-separated list in order, each as run does. */
void run_lines(fb_session *s, const char *lines);

/* A new session (as new_session) whose sweeps run shard k of n (k < 0: all their cases) on
 * `threads` threads. */
fb_session *new_sweep_session(output *out, int k, int n, int threads);

/* The whole of a (small) file, allocated; fails the test if it cannot be read. */
char *file_text(const char *path);

/* Removes a scratch folder and all in it; fails the test if it cannot. */
void remove_tree(const char *dir);

/* Runs a line from `where` (NULL: the command line) that must fail with a message holding
 * `want`; fails the test, saying what it said, otherwise. */
void assert_refused(fb_session *s, const fb_source *where, const char *line, const char *want);

#endif
