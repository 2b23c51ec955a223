/* strutil.h - small string helpers the language needs in several places: close-match
 * suggestions, numbers that read back exactly or to the digits they support, printable text. */
#ifndef FINGERBENCH_STRUTIL_H
#define FINGERBENCH_STRUTIL_H

#include <stddef.h>

/* A macro's value as a string literal, so fixed help text prints the number the code checks. */
#define FB_STRINGIFY(x) FB_STRINGIFY_(x)
#define FB_STRINGIFY_(x) #x

/* Levenshtein distance, case-insensitive; large for words over 31 bytes. */
int str_edit_distance(const char *a, const char *b);

/* The candidate within edit distance 2 of `word`, sharing a character with it, that is
 * closest, or NULL. `names` is walked
 * as `count` records of `stride` bytes whose first member is a `const char *`. Of candidates as
 * far, the one with fewest characters the word lacks wins (`=` is closer to `==` than to `<`). */
const char *str_closest(const char *word, const void *names, int count, size_t stride);

/* All the candidates as close as the closest (as str_closest ranks them), the first `max` of
 * them into `best`, in the order of `names`; returns how many there are (0: none close). */
int str_closest_all(const char *word, const void *names, int count, size_t stride,
                    const char **best, int max);

/* The words of `list` (records of `stride` bytes whose first member is a `const char *`, up to
 * a NULL one) joined by ", ", with `last` before the last: "default, paper or physical". */
void str_join_words(const void *list, size_t stride, const char *last, char *out, size_t outlen);

/* The shortest %g form that strtod reads back as the same double. */
void format_exact(double v, char *out, size_t outlen);

/* An estimate with its standard error, to the digits the error supports: the error to two
 * significant digits and the value to the same place ("3.0930e-04 +- 8.0e-07", "0.27 +- 0.013"). */
void format_estimate(double v, double se, char *out, size_t outlen);

/* A value found to a tolerance: four significant digits, more where the tolerance is finer, and
 * the tolerance to one digit, rounded up ("0.4747 (+- 1e-04)"). */
void format_to_tolerance(double v, double tol, char *out, size_t outlen);

/* Copies s with control bytes and invalid UTF-8 shown as \xNN, so a message cannot upset a
 * terminal. */
void str_printable(const char *s, char *out, size_t outlen);

/* The first byte of s that is a control character (C0, DEL, C1) or not valid UTF-8, or NULL:
 * text that can go on one line of any file or terminal as it is. */
const char *str_unprintable(const char *s);

#endif
