#include "pins.h"

#include "fingerbench/base/strutil.h"

#include <stdio.h>
#include <string.h>

void pins_free(fb_pins *p)
{
    for (int i = 0; i < PINS_MAX; i++)
        history_free(&p->slot[i].trace);
    memset(p, 0, sizeof *p);
}

int pins_count(const fb_pins *p)
{
    int n = 0;
    for (int i = 0; i < PINS_MAX; i++)
        n += p->slot[i].used;
    return n;
}

void pins_default_label(const fb_config *cfg, char *out, size_t len)
{
    char t[3][32];
    /* Four digits, as the knobs step: a legend is read, not replayed. */
    for (int i = 0; i < 3; i++)
        snprintf(t[i], sizeof t[i], "%.4g", cfg->thickness_m[i] * 1e3);
    bool same = strcmp(t[0], t[1]) == 0 && strcmp(t[1], t[2]) == 0;
    if (same)
        snprintf(out, len, "%s %smm", cfg->material.name, t[0]);
    else
        snprintf(out, len, "%s %s/%s/%smm", cfg->material.name, t[0], t[1], t[2]);
}

static int find(const fb_pins *p, const char *label)
{
    for (int i = 0; i < PINS_MAX; i++)
        if (p->slot[i].used && strcmp(p->slot[i].label, label) == 0)
            return i;
    return -1;
}

/* The default label, with " #2", " #3" ... until it is free. */
static void free_default_label(const fb_pins *p, const fb_config *cfg, char *out, size_t len)
{
    char base[PIN_LABEL_LEN];
    pins_default_label(cfg, base, sizeof base);
    snprintf(out, len, "%s", base);
    for (int n = 2; n <= PINS_MAX + 1 && find(p, out) >= 0; n++)
        snprintf(out, len, "%.*s #%d", PIN_LABEL_LEN - 6, base, n);
}

static bool label_ok(const char *label, char *msg, size_t msglen)
{
    size_t n = strlen(label);
    if (n >= PIN_LABEL_LEN) {
        snprintf(msg, msglen, "pin: a label is at most %d characters", PIN_LABEL_LEN - 1);
        return false;
    }
    if (strcmp(label, "all") == 0) {
        snprintf(msg, msglen, "pin: 'all' names every pin in unpin; choose another label");
        return false;
    }
    if (str_unprintable(label)) {
        snprintf(msg, msglen, "pin: the label holds a control character or invalid UTF-8");
        return false;
    }
    return true;
}

int pins_add(fb_pins *p, const char *label, const fb_config *cfg, const fb_history *trace,
             char *msg, size_t msglen)
{
    char name[PIN_LABEL_LEN];
    if (label && *label) {
        if (!label_ok(label, msg, msglen))
            return -1;
        snprintf(name, sizeof name, "%s", label);
    } else {
        free_default_label(p, cfg, name, sizeof name);
    }
    int slot = find(p, name);
    for (int i = 0; slot < 0 && i < PINS_MAX; i++)
        if (!p->slot[i].used)
            slot = i;
    if (slot < 0) {
        snprintf(msg, msglen, "pin: all %d pins are in use; unpin LABEL or unpin all first",
                 PINS_MAX);
        return -1;
    }
    fb_pin *pin = &p->slot[slot];
    if (history_copy(&pin->trace, trace)) {
        snprintf(msg, msglen, "pin: out of memory");
        pin->used = false;
        return -1;
    }
    pin->used = true;
    pin->order = ++p->pinned;
    snprintf(pin->label, sizeof pin->label, "%s", name);
    msg[0] = '\0';
    return slot;
}

int pins_remove(fb_pins *p, const char *label)
{
    int n = 0;
    for (int i = 0; i < PINS_MAX; i++) {
        fb_pin *pin = &p->slot[i];
        if (pin->used && (strcmp(label, "all") == 0 || strcmp(pin->label, label) == 0)) {
            pin->used = false;
            history_clear(&pin->trace);
            n++;
        }
    }
    return n;
}

int pins_newest(const fb_pins *p)
{
    int best = -1;
    for (int i = 0; i < PINS_MAX; i++)
        if (p->slot[i].used && (best < 0 || p->slot[i].order > p->slot[best].order))
            best = i;
    return best;
}

int pins_traces(const fb_pins *p, const fb_history *out[PINS_MAX], int slots[PINS_MAX])
{
    int n = 0;
    for (int i = 0; i < PINS_MAX; i++)
        if (p->slot[i].used) {
            out[n] = &p->slot[i].trace;
            slots[n++] = i;
        }
    return n;
}
