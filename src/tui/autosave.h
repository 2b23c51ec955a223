/* autosave.h - the workbench's state folder: this session's own autosave (named by pid, with a
 * lock held while it runs, so two workbenches on one account never share one), and the
 * autosaves other sessions left behind, offered until restored or removed. */
#ifndef FINGERBENCH_TUI_AUTOSAVE_H
#define FINGERBENCH_TUI_AUTOSAVE_H

#include <stddef.h>
#include <time.h>

enum { FB_MAX_ORPHANS = 32 };

typedef struct fb_autosave {
    char dir[1024];  /* "" when there is no state folder */
    char path[1100]; /* this session's autosave scene */
    char lock[1100];
    int lock_fd;
} fb_autosave;

/* An autosave whose session is gone. */
typedef struct fb_orphan {
    char path[1100];
    time_t when; /* its last write */
} fb_orphan;

/* Finds and makes the state folder ($XDG_STATE_HOME/fingerbench, ~/.local/state/fingerbench)
 * and claims this session's autosave. -1 with the reason in `why` when there is none. */
int autosave_claim(fb_autosave *a, char *why, size_t len);

/* Drops the lock (the autosave itself stays or goes with loop_stop). */
void autosave_release(fb_autosave *a);

/* The autosaves no running session holds, newest first; returns how many. */
int autosave_orphans(const fb_autosave *a, fb_orphan *out, int max);

#endif
