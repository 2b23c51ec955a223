/* pins.h - traces pinned to compare against: up to four, each kept in a slot of its own (its
 * style stays while others come and go) under a label, "abs 0.4mm" unless one is given. */
#ifndef FINGERBENCH_TUI_PINS_H
#define FINGERBENCH_TUI_PINS_H

#include "fingerbench/lang/interpreter/session.h"
#include "fingerbench/model/config.h"
#include "history.h"

#include <stdbool.h>
#include <stddef.h>

enum { PINS_MAX = FB_PINS_MAX, PIN_LABEL_LEN = FB_LABEL_LEN };

typedef struct fb_pin {
    bool used;
    char label[PIN_LABEL_LEN];
    fb_history trace;
    long order; /* when it was pinned, for the newest */
} fb_pin;

typedef struct fb_pins {
    fb_pin slot[PINS_MAX];
    long pinned; /* pins made so far */
} fb_pins;

void pins_free(fb_pins *p);
int pins_count(const fb_pins *p);

/* "abs 0.4mm", or "abs 0.4/0.6/0.4mm" when the joints differ. */
void pins_default_label(const fb_config *cfg, char *out, size_t len);

/* Pins a copy of the trace. Without a label (NULL or "") the default one, numbered if taken
 * ("abs 0.4mm #2"); a given label that is taken replaces that pin. Returns the slot, or -1
 * with the reason in msg (all four in use, a bad label, no memory). */
int pins_add(fb_pins *p, const char *label, const fb_config *cfg, const fb_history *trace,
             char *msg, size_t msglen);

/* Drops the pin with this label, or every one for "all"; the number dropped. */
int pins_remove(fb_pins *p, const char *label);

/* The most recently pinned slot, or -1. */
int pins_newest(const fb_pins *p);

/* The used slots' traces in slot order, and their slots; returns how many. */
int pins_traces(const fb_pins *p, const fb_history *out[PINS_MAX], int slots[PINS_MAX]);

#endif
