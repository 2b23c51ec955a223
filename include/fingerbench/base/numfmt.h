/* numfmt.h - numbers to text without printf, for the writers that print millions of them (CSV
 * traces, STL meshes, SVG polylines): printf's characters at a fraction of its cost. */
#ifndef FINGERBENCH_NUMFMT_H
#define FINGERBENCH_NUMFMT_H

/* Room one number may take: printf's %.9f of the largest double. */
enum { NUMFMT_ROOM = 330 };

/* Each writes one number at p (no terminating NUL) and returns the end. p has NUMFMT_ROOM
 * bytes, unless the caller knows the number is smaller (the fast path takes at most 32). */

/* As printf("%.*f", decimals, v), decimals 0 .. 9, the same characters for every double. */
char *numfmt_fixed(char *p, double v, int decimals);

/* As printf("%.*e", digits, v), digits 0 .. 9, the same characters for every double. */
char *numfmt_sci(char *p, double v, int digits);

/* The trace's numbers: v * 1e9 rounded half away from zero, as up to 9 decimals with trailing
 * zeros dropped ("0.01", "45", "-1.228533", "0" for anything that rounds to it); printf's
 * %.10g from 1e9 on and for inf and nan. At most 25 bytes. */
char *numfmt_trace(char *p, double v);

#endif
