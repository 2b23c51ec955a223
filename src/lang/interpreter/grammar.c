/* A command's grammar (grammar.h) is read into a small tree, then walked word by word: every way
 * the typed words can be read is followed, and where one runs out of words, what it would take
 * next is offered. */
#include "fingerbench/lang/interpreter/grammar.h"

#include "fingerbench/base/strutil.h"
#include "fingerbench/lang/words/columns.h"
#include "fingerbench/lang/words/params.h"
#include "fingerbench/lang/outputs/plot_modes.h"
#include "fingerbench/lang/words/units.h"
#include "fingerbench/model/config.h"

#include <ctype.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef enum slot_kind {
    SLOT_NUMBER,       /* a unit may follow as its own word */
    SLOT_JOINT,        /* 1, 2 or 3 */
    SLOT_LIST,         /* one word of a list kept by its owner */
    SLOT_LISTED,       /* one word of a list its owner writes out (columns: several) */
    SLOT_PARAM,        /* a parameter's name */
    SLOT_KNOB,         /* what a rerun varies: a model's number parameter, power or force */
    SLOT_MODEL_PARAM,  /* model number parameters, joined by commas */
    SLOT_VALUE,        /* a value of the parameter named by the word before */
    SLOT_MATERIAL,     /* a material's name (materials: several, joined by commas) */
    SLOT_PATH,         /* a file */
    SLOT_WORD,         /* any one word */
    SLOT_WHAT,         /* a value to measure: one word, or two (peak q1) */
    SLOT_COMMAND_NAME, /* a command's name */
    SLOT_COMMAND,      /* a whole command follows */
    SLOT_TEXT          /* the rest of the line */
} slot_kind;

typedef struct slot_type {
    const char *name;
    slot_kind kind;
    bool several;     /* names joined by commas: taken as they come */
    fb_dim dim;       /* SLOT_NUMBER: the units offered after a bare number */
    const void *list; /* SLOT_LIST: records whose first member is the word, up to a NULL one */
    size_t stride;
    void (*names)(char *out, size_t len); /* SLOT_LISTED: writes "a, b, c" */
    const char *noun;                     /* SLOT_LISTED: what one is, for "no plot 'x'" */
} slot_type;

#define WORDS(list) (list), sizeof(list)[0]

static const slot_type TYPES[] = {
    {"number", SLOT_NUMBER, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"length", SLOT_NUMBER, false, FB_DIM_LENGTH, NULL, 0, NULL, NULL},
    {"angle", SLOT_NUMBER, false, FB_DIM_ANGLE, NULL, 0, NULL, NULL},
    {"angvel", SLOT_NUMBER, false, FB_DIM_ANGVEL, NULL, 0, NULL, NULL},
    {"time", SLOT_NUMBER, false, FB_DIM_TIME, NULL, 0, NULL, NULL},
    {"temp", SLOT_NUMBER, false, FB_DIM_TEMP, NULL, 0, NULL, NULL},
    {"celsius", SLOT_NUMBER, false, FB_DIM_CELSIUS, NULL, 0, NULL, NULL},
    {"freq", SLOT_NUMBER, false, FB_DIM_FREQ, NULL, 0, NULL, NULL},
    {"power", SLOT_NUMBER, false, FB_DIM_POWER, NULL, 0, NULL, NULL},
    {"force", SLOT_NUMBER, false, FB_DIM_FORCE, NULL, 0, NULL, NULL},
    {"ratio", SLOT_NUMBER, false, FB_DIM_RATIO, NULL, 0, NULL, NULL},
    {"stiffness", SLOT_NUMBER, false, FB_DIM_STIFFNESS, NULL, 0, NULL, NULL},
    {"contactstiffness", SLOT_NUMBER, false, FB_DIM_LIN_STIFFNESS, NULL, 0, NULL, NULL},
    {"contactdamping", SLOT_NUMBER, false, FB_DIM_LIN_DAMPING, NULL, 0, NULL, NULL},
    {"modulus", SLOT_NUMBER, false, FB_DIM_MODULUS, NULL, 0, NULL, NULL},
    {"density", SLOT_NUMBER, false, FB_DIM_DENSITY, NULL, 0, NULL, NULL},
    {"joint", SLOT_JOINT, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"param", SLOT_PARAM, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"knob", SLOT_KNOB, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"modelparams", SLOT_MODEL_PARAM, true, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"value", SLOT_VALUE, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"material", SLOT_MATERIAL, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"materials", SLOT_MATERIAL, true, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"path", SLOT_PATH, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"word", SLOT_WORD, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"what", SLOT_WHAT, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"cmdname", SLOT_COMMAND_NAME, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"command", SLOT_COMMAND, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"text", SLOT_TEXT, false, FB_DIM_NONE, NULL, 0, NULL, NULL},
    {"source", SLOT_LIST, false, FB_DIM_NONE, WORDS(config_stiffness_choices), NULL, NULL},
    {"preset", SLOT_LIST, false, FB_DIM_NONE, WORDS(config_preset_names), NULL, NULL},
    {"variant", SLOT_LIST, false, FB_DIM_NONE, WORDS(config_variant_names), NULL, NULL},
    {"musclemodel", SLOT_LIST, false, FB_DIM_NONE, WORDS(thermal_model_names), NULL, NULL},
    {"plotmode", SLOT_LISTED, false, FB_DIM_NONE, NULL, 0, plot_mode_list, "plot"},
    {"columns", SLOT_LISTED, true, FB_DIM_NONE, NULL, 0, columns_list, NULL},
};
enum { TYPE_COUNT = sizeof TYPES / sizeof TYPES[0] };

static const char *list_word(const slot_type *type, int i)
{
    return *(const char *const *)((const char *)type->list + (size_t)i * type->stride);
}

/* ---- the tree ---- */

typedef enum node_kind {
    NODE_KEYWORD,
    NODE_SLOT,
    NODE_SEQ,
    NODE_ALT,
    NODE_OPT,
    NODE_PLUS,
    NODE_ANY_ORDER /* KEY=VALUE slots side by side: in any order, each once */
} node_kind;

typedef struct node {
    node_kind kind;
    const char *text; /* a keyword, or a slot's label */
    int len;
    int key; /* a KEY=VALUE slot: the length of the "KEY=" its word starts with (label KEY) */
    const slot_type *type;
    int first, count; /* children, in tree.kid */
} node;

enum { MAX_NODES = 192, MAX_KIDS = 256, MAX_ITEMS = 48 };

typedef struct tree {
    node node[MAX_NODES];
    int kid[MAX_KIDS];
    int nodes, kids;
    char text[FB_GRAMMAR_LEN]; /* a grammar built for the walk (commands_grammar) */
    const char *p;             /* the parser's place in the grammar */
    const char *fault;
} tree;

static int add_node(tree *t, node_kind kind, const int *kids, int count)
{
    if (t->nodes >= MAX_NODES || t->kids + count > MAX_KIDS) {
        t->fault = "too long";
        return 0;
    }
    node *n = &t->node[t->nodes];
    memset(n, 0, sizeof *n);
    n->kind = kind;
    n->first = t->kids;
    n->count = count;
    for (int i = 0; i < count; i++)
        t->kid[t->kids++] = kids[i];
    return t->nodes++;
}

static bool ends_piece(char c)
{
    return c == '\0' || c == ' ' || c == '|' || c == '[' || c == ']' || c == '(' || c == ')';
}

static const slot_type *type_named(const char *name, int len)
{
    for (int i = 0; i < TYPE_COUNT; i++)
        if ((int)strlen(TYPES[i].name) == len && strncmp(TYPES[i].name, name, (size_t)len) == 0)
            return &TYPES[i];
    return NULL;
}

fb_dim grammar_type_dim(const char *type)
{
    const slot_type *t = type_named(type, (int)strlen(type));
    return t && t->kind == SLOT_NUMBER ? t->dim : FB_DIM_NONE;
}

/* One keyword or slot. */
static int parse_piece(tree *t)
{
    const char *start = t->p, *colon = NULL;
    while (!ends_piece(*t->p)) {
        if (*t->p == ':' && !colon)
            colon = t->p;
        t->p++;
    }
    int id = add_node(t, colon ? NODE_SLOT : NODE_KEYWORD, NULL, 0);
    node *n = &t->node[id];
    n->text = start;
    n->len = (int)((colon ? colon : t->p) - start);
    if (t->p == start)
        t->fault = "an empty word";
    if (colon && !(n->type = type_named(colon + 1, (int)(t->p - colon - 1))))
        t->fault = "an unknown type";
    const char *eq = colon ? memchr(start, '=', (size_t)(colon - start)) : NULL;
    if (eq) { /* E=VALUE:modulus: the word is "E=2.3GPa", the slot's label E */
        n->len = (int)(eq - start);
        n->key = n->len + 1;
        if (n->len == 0 || (n->type && n->type->kind != SLOT_NUMBER))
            t->fault = "a KEY=VALUE slot without its key or a number's type";
    }
    /* One capital letter alone is a symbol people type as such (`spread E 10%`). */
    for (int i = 0; !colon && n->len > 1 && i < n->len; i++)
        if (isupper((unsigned char)start[i]))
            t->fault = "a keyword in capitals (a placeholder needs its :type)";
    return id;
}

/* A slot labelled "+DURATION" takes a number written with a '+' (a span from now), one
 * labelled "P%" a number written with a '%'. */
static bool marked(const node *nd, char mark)
{
    return nd->kind == NODE_SLOT && nd->len > 0 &&
           (mark == '+' ? nd->text[0] : nd->text[nd->len - 1]) == mark;
}

/* The part of a word that is the slot's value: after its "KEY=" (the key as people write it:
 * e=2GPa too) or a '+' mark; NULL when the word does not start with the slot's key. */
static const char *value_of(const node *nd, const char *word)
{
    if (nd->key)
        return strncasecmp(word, nd->text, (size_t)nd->key) == 0 ? word + nd->key : NULL;
    return word + (marked(nd, '+') ? 1 : 0);
}

static bool is_marked(const node *nd)
{
    return marked(nd, '+') || marked(nd, '%');
}

/* "TIME:time|+DURATION:time": "+5s" is read as the span, so a marked slot is tried first. */
static void put_marked_first(const tree *t, int *items, int n)
{
    int sorted[MAX_ITEMS], m = 0;
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < n; i++)
            if (is_marked(&t->node[items[i]]) == (pass == 0))
                sorted[m++] = items[i];
    memcpy(items, sorted, sizeof *items * (size_t)n);
}

/* Words joined by '|' without spaces: one word of several. */
static int parse_word_choice(tree *t)
{
    int items[MAX_ITEMS], n = 0;
    items[n++] = parse_piece(t);
    while (*t->p == '|' && !ends_piece(t->p[1]) && n < MAX_ITEMS) {
        t->p++;
        items[n++] = parse_piece(t);
    }
    put_marked_first(t, items, n);
    return n == 1 ? items[0] : add_node(t, NODE_ALT, items, n);
}

static int parse_alternatives(tree *t);

static bool at_repeat(const char *p)
{
    return p[0] == '.' && p[1] == '.' && ends_piece(p[2]);
}

/* `..`: the optional items just before repeat, or else those since the last keyword. */
static int wrap_repeat(tree *t, int *items, const bool *optional, int n)
{
    int start = n;
    if (n > 0 && optional[n - 1])
        while (start > 0 && optional[start - 1])
            start--;
    else
        while (start > 0 && t->node[items[start - 1]].kind != NODE_KEYWORD)
            start--;
    if (start == n) {
        t->fault = "'..' with nothing to repeat";
        return n;
    }
    int seq = add_node(t, NODE_SEQ, items + start, n - start);
    items[start] = add_node(t, NODE_PLUS, &seq, 1);
    return start + 1;
}

static int parse_group(tree *t, bool *optional)
{
    char open = *t->p++;
    int inner = parse_alternatives(t);
    char close = open == '[' ? ']' : ')';
    if (*t->p != close)
        t->fault = "an unclosed bracket";
    else
        t->p++;
    *optional = open == '[';
    return *optional ? add_node(t, NODE_OPT, &inner, 1) : inner;
}

/* The node an optional or a group of one item holds ([yield=VALUE:modulus]: the slot). */
static int inside(const tree *t, int id)
{
    while ((t->node[id].kind == NODE_OPT || t->node[id].kind == NODE_SEQ) && t->node[id].count == 1)
        id = t->kid[t->node[id].first];
    return id;
}

/* A KEY=VALUE slot, or an optional one. */
static bool keyed(const tree *t, int id)
{
    const node *nd = &t->node[inside(t, id)];
    return nd->kind == NODE_SLOT && nd->key;
}

/* "E=VALUE:modulus rho=VALUE:density" takes "rho=1.1 E=2GPa" too: each run of KEY=VALUE slots
 * (optional ones among them) becomes one node read in any order. How many items are left. */
static int group_keyed(tree *t, int *items, int n)
{
    int m = 0;
    for (int i = 0; i < n;) {
        int run = 0;
        while (i + run < n && run < 16 && keyed(t, items[i + run]))
            run++;
        if (run > 1) {
            items[m++] = add_node(t, NODE_ANY_ORDER, items + i, run);
            i += run;
        } else
            items[m++] = items[i++];
    }
    return m;
}

static int parse_sequence(tree *t)
{
    int items[MAX_ITEMS], n = 0;
    bool optional[MAX_ITEMS];
    while (!t->fault && n < MAX_ITEMS) {
        while (*t->p == ' ')
            t->p++;
        char c = *t->p;
        if (c == '\0' || c == '|' || c == ']' || c == ')')
            break;
        optional[n] = false;
        if (at_repeat(t->p)) {
            t->p += 2;
            n = wrap_repeat(t, items, optional, n);
            continue;
        }
        items[n] = c == '[' || c == '(' ? parse_group(t, &optional[n]) : parse_word_choice(t);
        n++;
    }
    return add_node(t, NODE_SEQ, items, group_keyed(t, items, n));
}

static int parse_alternatives(tree *t)
{
    int items[MAX_ITEMS], n = 0;
    items[n++] = parse_sequence(t);
    while (!t->fault && *t->p == '|' && n < MAX_ITEMS) {
        t->p++;
        items[n++] = parse_sequence(t);
    }
    return n == 1 ? items[0] : add_node(t, NODE_ALT, items, n);
}

/* The root's index, or -1 with t->fault saying what is wrong. */
static int parse(tree *t, const char *grammar)
{
    t->nodes = t->kids = 0;
    t->fault = NULL;
    t->p = grammar;
    int root = parse_alternatives(t);
    if (!t->fault && *t->p)
        t->fault = "a closing bracket too many";
    return t->fault ? -1 : root;
}

/* ---- what may come next ---- */

enum { MAX_TODO = 64, STEP_BUDGET = 20000 };

typedef struct step {
    int node;
    int since;     /* >= 0: the end of one round of a repeat begun at this word */
    unsigned done; /* NODE_ANY_ORDER: the kids taken so far, a bit each */
} step;

/* A word or words the reading being followed has taken, by keyword or slot. */
typedef struct taken {
    const node *nd;
    int at, words;
} taken;

typedef struct walker {
    const fb_grammar_book *book;
    const fb_words *w;
    int n; /* the words typed before the one asked about */
    const char *materials;
    fb_candidates *out;
    int steps;
    bool reached;  /* some reading takes all n words and would take more */
    bool complete; /* some reading takes all n words and ends there */
    /* Reading a line (grammar_parse): the reading kept so far (reading_ends says which wins). */
    fb_args *args;
    int depth, quiet;   /* taken[0..depth-1]; quiet inside a command a slot takes whole */
    bool command_taken; /* quiet: some reading of that command takes the rest of the line */
    taken path[FB_MAX_WORDS];
    int furthest; /* the most words a reading took */
    int keywords; /* of the reading kept */
    int budget;
    const slot_type *types[FB_MAX_WORDS]; /* of the kept reading's args (NULL: a keyword) */
} walker;

static void offer_text(fb_candidates *out, const char *text, int len)
{
    for (int i = 0; i < out->count; i++)
        if ((int)strlen(out->word[i]) == len && strncmp(out->word[i], text, (size_t)len) == 0)
            return;
    size_t used = 0;
    if (out->count > 0)
        used = (size_t)(out->word[out->count - 1] - out->store) +
               strlen(out->word[out->count - 1]) + 1;
    if (out->count >= FB_MAX_CANDIDATES || used + (size_t)len + 1 > sizeof out->store)
        return;
    memcpy(out->store + used, text, (size_t)len);
    out->store[used + (size_t)len] = '\0';
    out->word[out->count++] = out->store + used;
}

static void offer(fb_candidates *out, const char *word)
{
    offer_text(out, word, (int)strlen(word));
}

/* The words of a list written "a, b, c". */
static void offer_listed(fb_candidates *out, const char *m)
{
    while (*m) {
        size_t len = strcspn(m, ", ");
        if (len)
            offer_text(out, m, (int)len);
        m += len;
        m += strspn(m, ", ");
    }
}

/* What a list's writer (columns_list, ..) gives, whole however long the list grows; NULL when
 * out of memory. */
static char *names_text(void (*names)(char *out, size_t len))
{
    for (size_t len = 1024; len < ((size_t)1 << 24); len *= 2) {
        char *text = malloc(len);
        if (!text)
            return NULL;
        names(text, len);
        if (strlen(text) + 1 < len)
            return text;
        free(text);
    }
    return NULL;
}

static void offer_named(fb_candidates *out, void (*names)(char *out, size_t len))
{
    char *text = names_text(names);
    offer_listed(out, text ? text : "");
    free(text);
}

/* Whether word is one of a list written "a, b, c". */
static bool is_listed(const char *word, void (*names)(char *out, size_t len))
{
    char *text = names_text(names);
    size_t len = strlen(word);
    bool found = false;
    for (const char *m = text ? text : ""; *m && !found; m += strspn(m, ", ")) {
        size_t n = strcspn(m, ", ");
        found = n == len && strncmp(m, word, len) == 0;
        m += n;
    }
    free(text);
    return found;
}

static void offer_materials(walker *k)
{
    offer_listed(k->out, k->materials ? k->materials : "");
}

/* After a bare number as the last word typed: the units of its dimension. */
static void offer_units(walker *k, const char *word, int i, fb_dim dim)
{
    char *end = NULL, units[512];
    strtod(word, &end);
    if (i + 1 != k->n || dim == FB_DIM_NONE || end == word || *end)
        return;
    unit_list(dim, units, sizeof units);
    offer_listed(k->out, units);
}

static bool any_param(const fb_param *p)
{
    (void)p;
    return true;
}

static bool number_param(const fb_param *p)
{
    return p->kind == FB_PARAM_NUMBER;
}

static void offer_params(fb_candidates *out, bool (*wanted)(const fb_param *p))
{
    int n = 0;
    const fb_param *table = params_table(&n);
    for (int i = 0; i < n; i++)
        if (wanted(&table[i]))
            offer(out, table[i].name);
}

static void offer_what(walker *k)
{
    offer_named(k->out, k->book->what_words);
    offer_params(k->out, number_param);
}

/* What a value to measure may start with: a column, a summary, a control figure, a number
 * parameter. */
static bool what_known(const walker *k, const char *word)
{
    const fb_param *p = params_find(word);
    return (p && number_param(p)) || is_listed(word, k->book->what_words);
}

static void offer_commands(const fb_grammar_book *book, fb_candidates *out)
{
    for (int i = 0; book->command_at(i); i++)
        offer(out, book->command_at(i));
}

static void offer_values_of(walker *k, const char *name)
{
    const fb_param *p = params_find(name);
    if (!p)
        return;
    if (p->kind == FB_PARAM_SWITCH) {
        offer(k->out, "on");
        offer(k->out, "off");
    }
    for (int i = 0; p->kind == FB_PARAM_CHOICE && p->choices[i]; i++)
        offer(k->out, p->choices[i]);
    if (p->kind == FB_PARAM_MATERIAL)
        offer_materials(k);
}

static void offer_slot(walker *k, const node *nd, int i)
{
    switch (nd->type->kind) {
    case SLOT_LIST:
        for (int j = 0; list_word(nd->type, j); j++)
            offer(k->out, list_word(nd->type, j));
        break;
    case SLOT_LISTED:
        offer_named(k->out, nd->type->names);
        break;
    case SLOT_PARAM:
        offer_params(k->out, any_param);
        break;
    case SLOT_KNOB:
        offer_params(k->out, params_is_model_number);
        offer(k->out, "power");
        offer(k->out, "force");
        break;
    case SLOT_MODEL_PARAM:
        offer_params(k->out, params_is_model_number);
        break;
    case SLOT_WHAT:
        offer_what(k);
        break;
    case SLOT_VALUE:
        offer_values_of(k, k->w->word[i - 1]);
        break;
    case SLOT_MATERIAL:
        offer_materials(k);
        break;
    case SLOT_PATH:
        k->out->paths = true;
        break;
    case SLOT_COMMAND_NAME:
    case SLOT_COMMAND:
        offer_commands(k->book, k->out);
        break;
    default:
        break;
    }
}

static bool looks_numeric(const char *word)
{
    char *end = NULL;
    strtod(word, &end);
    return end != word || word[0] == '$';
}

static bool in_list(const slot_type *type, const char *word)
{
    for (int j = 0; list_word(type, j); j++)
        if (strcmp(list_word(type, j), word) == 0)
            return true;
    return false;
}

static void walk(walker *k, const tree *t, const step *todo, int count, int i);

/* Follows the nodes `first` (then, if mark.node >= 0, the end-of-round mark), then the rest. */
static void then(walker *k, const tree *t, const int *first, int firsts, step mark,
                 const step *rest, int count, int i)
{
    step next[MAX_TODO];
    int n = 0;
    if (firsts + 1 + count > MAX_TODO)
        return;
    for (int j = 0; j < firsts; j++)
        next[n++] = (step){first[j], -1, 0};
    if (mark.node >= 0)
        next[n++] = mark;
    memcpy(next + n, rest, (size_t)count * sizeof *next);
    walk(k, t, next, n + count, i);
}

/* Every line is read with its command's grammar, and the grammars do not change: each is read
 * into its tree once (a line of `at` cost five times as much before), under a lock, since
 * sweeps read lines on several threads. A tree stays until the program ends. */
enum { MAX_CACHED = 128 };
static struct cached {
    const fb_grammar_book *book;
    tree *t;
    int root;
} cache[MAX_CACHED];
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;

/* The tree of the command `name`'s grammar and its root, or NULL when there is no such command. */
static const tree *command_tree(const fb_grammar_book *book, const char *name, int *root)
{
    int i = 0;
    while (book->command_at(i) && strcmp(book->command_at(i), name) != 0)
        i++;
    if (!book->command_at(i) || i >= MAX_CACHED)
        return NULL;
    pthread_mutex_lock(&cache_lock);
    struct cached *c = &cache[i];
    if (c->book != book) {
        free(c->t);
        c->t = malloc(sizeof *c->t);
        c->root = -1;
        c->book = book;
        if (c->t && book->grammar_of(name, c->t->text, sizeof c->t->text))
            c->root = parse(c->t, c->t->text);
    }
    const tree *t = c->root >= 0 ? c->t : NULL;
    *root = c->root;
    pthread_mutex_unlock(&cache_lock);
    return t;
}

static void walk_command(walker *k, int i)
{
    int root = -1;
    const tree *sub = command_tree(k->book, k->w->word[i], &root);
    if (sub) {
        step start = {root, -1, 0};
        walk(k, sub, &start, 1, i + 1);
    }
}

/* Words i..i+words-1 taken by nd, then the rest; the reading being followed remembers them. */
static void take(walker *k, const tree *t, const node *nd, int words, const step *rest, int count,
                 int i)
{
    bool kept = k->args && !k->quiet && k->depth < FB_MAX_WORDS;
    if (kept)
        k->path[k->depth++] = (taken){nd, i, words};
    walk(k, t, rest, count, i + words);
    if (kept)
        k->depth--;
}

static bool takes_number(const node *nd, const char *word)
{
    if (marked(nd, '+'))
        return word[0] == '+' && looks_numeric(word + 1);
    if (marked(nd, '%'))
        return word[0] && word[strlen(word) - 1] == '%' && looks_numeric(word);
    return looks_numeric(word);
}

/* A whole number: a joint's, checked against 1..3 once the reading is chosen. */
static bool whole_number(const char *word)
{
    char *end = NULL;
    strtol(word, &end, 10);
    return end != word && *end == '\0';
}

/* Some reading takes every word. The line's (grammar_parse) is the one that takes the most
 * words as keywords ("material list" is the list, not a material named "list"), the first
 * of those. */
static void reading_ends(walker *k)
{
    k->complete = true;
    k->command_taken = k->quiet > 0;
    if (!k->args)
        return;
    int keywords = 0;
    for (int j = 0; j < k->depth; j++)
        keywords += k->path[j].nd->kind == NODE_KEYWORD;
    if (k->args->count >= 0 && keywords <= k->keywords)
        return;
    k->keywords = keywords;
    fb_args *a = k->args;
    a->count = k->depth;
    for (int j = 0; j < k->depth; j++) {
        const taken *tk = &k->path[j];
        fb_arg *arg = &a->arg[j];
        const node *nd = tk->nd;
        const char *label = nd->len ? nd->text : nd->type->name;
        int len = nd->len ? nd->len : (int)strlen(label);
        snprintf(arg->label, sizeof arg->label, "%.*s", len, label);
        k->types[j] = nd->kind == NODE_SLOT ? nd->type : NULL;
        arg->at = tk->at;
        arg->words = tk->words;
        arg->word = value_of(nd, k->w->word[tk->at]);
        arg->next = tk->words == 2 ? k->w->word[tk->at + 1] : NULL;
        arg->has_si = false;
        arg->si = 0.0;
    }
}

/* A command (of `at`) or text to the end of the line: taken whole. */
static void take_rest(walker *k, const node *nd, int i)
{
    bool kept = k->args && !k->quiet && k->depth < FB_MAX_WORDS;
    if (kept)
        k->path[k->depth++] = (taken){nd, i, k->n - i};
    if (nd->type->kind == SLOT_TEXT) {
        reading_ends(k);
    } else { /* the command's own reading is its line's to keep: one is enough here */
        bool outer_taken = k->command_taken;
        k->command_taken = false;
        k->quiet++;
        walk_command(k, i);
        k->quiet--;
        k->command_taken = outer_taken;
    }
    if (kept)
        k->depth--;
}

/* Whether the word after word i is a unit ("0.4 mm"): a number may take it. No unit starts
 * with a digit or a sign, and the next word is most often a number: those are not looked up. */
static bool unit_next(const walker *k, int i)
{
    if (i + 1 >= k->n)
        return false;
    const char *next = k->w->word[i + 1];
    return !isdigit((unsigned char)next[0]) && !strchr("+-.", next[0]) && unit_is_known(next);
}

/* Word i read as the slot: each way it can be taken, followed by the rest. */
static void take_slot(walker *k, const tree *t, const node *nd, const step *rest, int count, int i)
{
    const char *word = nd->key ? value_of(nd, k->w->word[i]) : k->w->word[i];
    if (!word)
        return;
    bool offering = !k->args;
    const fb_param *p = NULL;
    switch (nd->type->kind) {
    case SLOT_NUMBER:
        if (!takes_number(nd, word))
            return;
        if (offering)
            offer_units(k, word, i, nd->type->dim);
        if (unit_next(k, i))
            take(k, t, nd, 2, rest, count, i);
        break;
    case SLOT_VALUE:
        if (offering && i > 0 && (p = params_find(k->w->word[i - 1])) && p->kind == FB_PARAM_NUMBER)
            offer_units(k, word, i, p->dim);
        if (unit_next(k, i))
            take(k, t, nd, 2, rest, count, i);
        break;
    case SLOT_WHAT: /* a summary takes a column after it: peak q1 */
        if (!what_known(k, word))
            return;
        if (!k->book->what_takes_column(word))
            break;
        if (offering && i + 1 == k->n)
            offer_named(k->out, columns_list);
        take(k, t, nd, 2, rest, count, i);
        return;
    case SLOT_JOINT:
        if (!whole_number(word))
            return;
        break;
    case SLOT_LIST:
        if (!in_list(nd->type, word))
            return;
        break;
    case SLOT_PARAM:
        if (!params_find(word))
            return;
        break;
    case SLOT_COMMAND_NAME:
        if (!k->book->grammar_of(word, NULL, 0))
            return;
        break;
    case SLOT_COMMAND:
    case SLOT_TEXT:
        take_rest(k, nd, i);
        return;
    default: /* a knob's name is the command's to look up, saying why it is none */
        break;
    }
    take(k, t, nd, 1, rest, count, i);
}

static void walk_word(walker *k, const tree *t, const node *nd, const step *rest, int count, int i)
{
    if (i == k->n) {
        if (k->args)
            return;
        if (nd->kind == NODE_KEYWORD || nd->key)
            offer_text(k->out, nd->text, nd->key ? nd->key : nd->len);
        else
            offer_slot(k, nd, i);
        return;
    }
    if (nd->kind == NODE_SLOT)
        take_slot(k, t, nd, rest, count, i);
    else if ((int)strlen(k->w->word[i]) == nd->len &&
             strncmp(k->w->word[i], nd->text, (size_t)nd->len) == 0)
        take(k, t, nd, 1, rest, count, i);
}

/* The KEY=VALUE slots not yet taken (s.done), each once, in any order; on when the required
 * ones are taken. An optional one is taken through its slot, so no word is read twice over. */
static void walk_any_order(walker *k, const tree *t, step s, const step *rest, int count, int i)
{
    const node *nd = &t->node[s.node];
    const int *kid = &t->kid[nd->first];
    unsigned required = 0;
    for (int j = 0; j < nd->count; j++)
        required |= t->node[kid[j]].kind == NODE_OPT ? 0u : 1u << j;
    if ((s.done & required) == required)
        walk(k, t, rest, count, i);
    for (int j = 0; j < nd->count; j++) {
        int slot = inside(t, kid[j]);
        if (!(s.done & 1u << j))
            then(k, t, &slot, 1, (step){s.node, -1, s.done | 1u << j}, rest, count, i);
    }
}

static void walk(walker *k, const tree *t, const step *todo, int count, int i)
{
    if (i > k->n || ++k->steps > k->budget || (k->args && k->command_taken))
        return;
    if (i > k->furthest)
        k->furthest = i;
    if (count == 0) {
        if (i == k->n)
            reading_ends(k);
        return;
    }
    k->reached = k->reached || i == k->n;
    step s = *todo++;
    count--;
    const node *nd = &t->node[s.node];
    const int *kid = &t->kid[nd->first];
    const step none = {-1, -1, 0}, round = {s.node, i, 0};
    if (s.since >= 0) { /* one round of a repeat done: on, or (if it took words) again */
        walk(k, t, todo, count, i);
        if (i > s.since)
            then(k, t, kid, 1, round, todo, count, i);
        return;
    }
    switch (nd->kind) {
    case NODE_SEQ:
        then(k, t, kid, nd->count, none, todo, count, i);
        break;
    case NODE_ALT:
        for (int j = 0; j < nd->count; j++)
            then(k, t, &kid[j], 1, none, todo, count, i);
        break;
    case NODE_OPT:
        walk(k, t, todo, count, i);
        then(k, t, kid, 1, none, todo, count, i);
        break;
    case NODE_PLUS:
        then(k, t, kid, 1, round, todo, count, i);
        break;
    case NODE_ANY_ORDER:
        walk_any_order(k, t, s, todo, count, i);
        break;
    default:
        walk_word(k, t, nd, todo, count, i);
    }
}

void grammar_candidates(const fb_grammar_book *book, const fb_words *w, int n,
                        const char *materials, fb_candidates *out)
{
    memset(out, 0, sizeof *out);
    if (n == 0) {
        offer_commands(book, out);
        return;
    }
    walker k = {
        .book = book, .w = w, .n = n, .materials = materials, .out = out, .budget = STEP_BUDGET};
    walk_command(&k, 0);
}

/* "4" is no joint: the reading's slots checked as their types say, numbers made SI. */
static int convert(const slot_type *type, fb_arg *arg, fb_error *err)
{
    if (!type) {
        arg->kind = FB_ARG_KEYWORD;
        return 0;
    }
    arg->kind = type->kind == SLOT_NUMBER || type->kind == SLOT_JOINT   ? FB_ARG_NUMBER
                : type->kind == SLOT_COMMAND || type->kind == SLOT_TEXT ? FB_ARG_REST
                                                                        : FB_ARG_WORD;
    if (type->kind == SLOT_JOINT) {
        char shown[96];
        str_printable(arg->word, shown, sizeof shown);
        if (!(arg->word[0] >= '1' && arg->word[0] <= '3' && arg->word[1] == '\0'))
            return fb_fail(err, "the joint must be 1..3 (MCP, PIP, DIP), not '%s'", shown);
        arg->si = arg->word[0] - '0';
        arg->has_si = true;
    } else if (type->kind == SLOT_LISTED && !type->several && !is_listed(arg->word, type->names)) {
        char *names = names_text(type->names), shown[96];
        str_printable(arg->word, shown, sizeof shown);
        fb_fail(err, "no %s '%s' (%s)", type->noun, shown, names ? names : "");
        free(names);
        return -1;
    } else if (type->kind == SLOT_NUMBER && type->dim != FB_DIM_NONE) {
        if (unit_parse(arg->word, arg->next, type->dim, &arg->si, err))
            return -1;
        arg->has_si = true;
    }
    return 0;
}

int grammar_parse(const fb_grammar_book *book, const fb_words *w, fb_args *out, int *bad,
                  fb_error *err)
{
    walker *k = calloc(1, sizeof *k);
    out->line = w;
    out->count = -1;
    if (!k)
        return fb_fail(err, "out of memory");
    k->book = book;
    k->w = w;
    k->n = w->count;
    k->args = out;
    k->budget = STEP_BUDGET;
    walk_command(k, 0);
    int rc = 0;
    if (out->count < 0) {
        *bad = k->furthest < w->count ? k->furthest : w->count;
        char shown[96] = "";
        if (*bad < w->count)
            str_printable(w->word[*bad], shown, sizeof shown);
        rc = k->steps > k->budget ? fb_fail(err, "the line can be read in too many ways")
             : *bad < w->count    ? fb_fail(err, "unexpected '%s'", shown)
                                  : fb_fail(err, "a word is missing at the end");
    }
    for (int j = 0; rc == 0 && j < out->count; j++)
        if (convert(k->types[j], &out->arg[j], err)) {
            *bad = out->arg[j].at;
            rc = -1;
        }
    free(k);
    return rc;
}

/* "'q1', 'q2' or 'q3'" */
static void quote_words(const char *const *word, int count, char *out, size_t len)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < count && used < len; i++)
        used += (size_t)snprintf(out + used, len - used, "%s'%s'",
                                 i == 0           ? ""
                                 : i == count - 1 ? " or "
                                                  : ", ",
                                 word[i]);
}

bool grammar_suggest(const fb_grammar_book *book, const fb_words *w, int n, const char *materials,
                     char *out, size_t len)
{
    enum { MOST_SHOWN = 4 };
    fb_candidates *c = malloc(sizeof *c);
    if (!c || n >= w->count) {
        free(c);
        return false;
    }
    grammar_candidates(book, w, n, materials, c);
    const char *close[MOST_SHOWN];
    int found = 0;
    bool taken = false;
    for (int i = 0; i < c->count; i++)
        taken = taken || strcmp(c->word[i], w->word[n]) == 0;
    if (!taken)
        found =
            str_closest_all(w->word[n], c->word, c->count, sizeof c->word[0], close, MOST_SHOWN);
    bool guessed = found > 0 && found <= MOST_SHOWN; /* a guess among many is none */
    if (guessed)
        quote_words(close, found, out, len);
    free(c);
    return guessed;
}

/* ---- usage ---- */

static size_t put_text(char *out, size_t len, size_t used, const char *text, int n)
{
    if (used + 1 < len)
        used += (size_t)snprintf(out + used, len - used, "%.*s", n, text);
    return used < len ? used : len - 1;
}

/* A list slot without a label shows its words: "paper|geometry|..". */
static size_t put_list(char *out, size_t len, size_t used, const slot_type *type)
{
    for (int j = 0; list_word(type, j); j++) {
        if (j)
            used = put_text(out, len, used, "|", 1);
        used = put_text(out, len, used, list_word(type, j), (int)strlen(list_word(type, j)));
    }
    return used;
}

void grammar_usage(const char *name, const char *grammar, char *out, size_t len)
{
    size_t used = put_text(out, len, 0, name, (int)strlen(name));
    if (*name && *grammar)
        used = put_text(out, len, used, " ", 1);
    for (const char *p = grammar; *p;) {
        const char *start = p;
        while (!ends_piece(*p))
            p++;
        if (p == start) {
            used = put_text(out, len, used, p++, 1);
            continue;
        }
        const char *colon = memchr(start, ':', (size_t)(p - start));
        const slot_type *type = colon ? type_named(colon + 1, (int)(p - colon - 1)) : NULL;
        if (type && type->kind == SLOT_LIST && colon == start)
            used = put_list(out, len, used, type);
        else
            used = put_text(out, len, used, start, (int)((colon ? colon : p) - start));
    }
}

/* The node whose kids hold `id`, or -1 for the root. */
static int parent_of(const tree *t, int id)
{
    for (int p = 0; p < t->nodes; p++)
        for (int k = 0; k < t->node[p].count; k++)
            if (t->kid[t->node[p].first + k] == id)
                return p;
    return -1;
}

/* Whether slots a and b can be in one reading: their nearest common node is no choice. */
static bool read_together(const tree *t, int a, int b)
{
    for (int x = a; x >= 0; x = parent_of(t, x))
        for (int y = b; y >= 0; y = parent_of(t, y))
            if (x == y)
                return t->node[x].kind != NODE_ALT;
    return true;
}

/* A label names one slot of a reading (args.h): the first slot whose label another of its
 * reading repeats, or whose label does not fit, else NULL. */
static const node *label_fault(const tree *t)
{
    for (int a = 0; a < t->nodes; a++) {
        const node *na = &t->node[a];
        if (na->kind != NODE_SLOT)
            continue;
        if (na->len >= FB_ARG_LABEL_LEN)
            return na;
        for (int b = a + 1; b < t->nodes; b++) {
            const node *nb = &t->node[b];
            if (nb->kind == NODE_SLOT && nb->len == na->len && na->len > 0 &&
                strncmp(na->text, nb->text, (size_t)na->len) == 0 && read_together(t, a, b))
                return nb;
        }
    }
    return NULL;
}

int grammar_check(const char *grammar, fb_error *err)
{
    tree *t = malloc(sizeof *t);
    if (!t)
        return fb_fail(err, "out of memory");
    int root = parse(t, grammar);
    int column = (int)(t->p - grammar) + 1;
    const char *fault = t->fault;
    const node *twice = root >= 0 ? label_fault(t) : NULL;
    if (twice) {
        column = (int)(twice->text - grammar) + 1;
        fault = twice->len >= FB_ARG_LABEL_LEN ? "a label too long"
                                               : "a label two slots of one reading share";
    }
    free(t);
    if (root < 0 || twice)
        return fb_fail(err, "grammar \"%s\", column %d: %s", grammar, column, fault);
    return 0;
}
