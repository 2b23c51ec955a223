/* The grammar is the parser: lines are generated from every command's grammar (each alternative,
 * each option, a repeat twice, a sample value of each slot type) and run in a session that
 * writes nothing. Every generated line must be taken: it may fail for what it means (no such
 * file, a value out of range, no law running), never with a usage line. Each mutation of one (a
 * word removed, a unit swapped for one of another dimension) that the grammar does not take must
 * be refused with the command's usage line.
 *
 * Whether a mutated line is outside the grammar is decided here by a reference reading of the
 * grammar that takes more than the parser does (a list slot takes any word, a number slot any
 * number), so a line it refuses is surely outside. */
#include "helpers.h"

#include "fingerbench/lang/interpreter/commands.h"
#include "fingerbench/lang/interpreter/grammar.h"
#include "fingerbench/lang/words/lexer.h"

#include <ctype.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the grammar as a tree, read here on its own ---- */

typedef enum kind { KEYWORD, SLOT, SEQ, ALT, OPT, PLUS } kind;

enum { MAX_NODES = 256, MAX_KIDS = 48, MAX_TOKENS = 64 };

typedef struct node {
    kind kind;
    char text[48]; /* a keyword, or a slot's label */
    char type[24]; /* a slot's type */
    int kid[MAX_KIDS], kids;
} node;

typedef struct tree {
    node n[MAX_NODES];
    int count;
    const char *p;
} tree;

static int add(tree *t, kind k)
{
    assert_true(t->count < MAX_NODES);
    memset(&t->n[t->count], 0, sizeof t->n[0]);
    t->n[t->count].kind = k;
    return t->count++;
}

static void put_kid(tree *t, int parent, int kid)
{
    assert_true(t->n[parent].kids < MAX_KIDS);
    t->n[parent].kid[t->n[parent].kids++] = kid;
}

static bool piece_end(char c)
{
    return c == '\0' || c == ' ' || c == '|' || c == '[' || c == ']' || c == '(' || c == ')';
}

static int piece(tree *t)
{
    const char *start = t->p;
    while (!piece_end(*t->p))
        t->p++;
    int len = (int)(t->p - start);
    const char *colon = memchr(start, ':', (size_t)len);
    int id = add(t, colon ? SLOT : KEYWORD);
    node *n = &t->n[id];
    snprintf(n->text, sizeof n->text, "%.*s", colon ? (int)(colon - start) : len, start);
    if (colon)
        snprintf(n->type, sizeof n->type, "%.*s", (int)(t->p - colon - 1), colon + 1);
    return id;
}

static int alternatives(tree *t);

/* `..`: the optional items just before repeat, or else those since the last keyword. */
static void repeat(tree *t, int seq)
{
    node *s = &t->n[seq];
    int start = s->kids;
    bool optional = start > 0 && t->n[s->kid[start - 1]].kind == OPT;
    while (start > 0 && (optional ? t->n[s->kid[start - 1]].kind == OPT
                                  : t->n[s->kid[start - 1]].kind != KEYWORD))
        start--;
    int inner = add(t, SEQ), plus = add(t, PLUS);
    s = &t->n[seq];
    for (int i = start; i < s->kids; i++)
        put_kid(t, inner, s->kid[i]);
    put_kid(t, plus, inner);
    s->kids = start;
    put_kid(t, seq, plus);
}

static int sequence(tree *t)
{
    int seq = add(t, SEQ);
    for (;;) {
        while (*t->p == ' ')
            t->p++;
        char c = *t->p;
        if (c == '\0' || c == '|' || c == ']' || c == ')')
            return seq;
        if (c == '.' && t->p[1] == '.') {
            t->p += 2;
            repeat(t, seq);
        } else if (c == '[' || c == '(') {
            t->p++;
            int inner = alternatives(t);
            t->p++;
            int item = inner;
            if (c == '[') {
                item = add(t, OPT);
                put_kid(t, item, inner);
            }
            put_kid(t, seq, item);
        } else {
            int first = piece(t);
            if (*t->p != '|' || piece_end(t->p[1])) {
                put_kid(t, seq, first);
                continue;
            }
            int choice = add(t, ALT);
            put_kid(t, choice, first);
            while (*t->p == '|' && !piece_end(t->p[1])) {
                t->p++;
                put_kid(t, choice, piece(t));
            }
            put_kid(t, seq, choice);
        }
    }
}

static int alternatives(tree *t)
{
    int first = sequence(t);
    if (*t->p != '|')
        return first;
    int alt = add(t, ALT);
    put_kid(t, alt, first);
    while (*t->p == '|') {
        t->p++;
        put_kid(t, alt, sequence(t));
    }
    return alt;
}

/* ---- lines from the tree ---- */

typedef struct token {
    char word[48];
    const node *from; /* the keyword or slot that made it */
} token;

typedef struct line {
    token tok[MAX_TOKENS];
    int count;
} line;

/* A KEY=VALUE slot's word starts with its "KEY=" (E=VALUE:modulus): its length, or 0. */
static int key_length(const node *n)
{
    const char *eq = n->kind == SLOT ? strchr(n->text, '=') : NULL;
    return eq ? (int)(eq - n->text) + 1 : 0;
}

/* What a slot's word starts with before its value: a '+' (+DURATION), its "KEY=", or nothing. */
static void value_prefix(const node *n, const char *word, char *out, size_t len)
{
    int key = key_length(n);
    snprintf(out, len, "%.*s", key ? key : word[0] == '+', key ? n->text : word);
}

/* A value of each slot type the grammar knows (grammar.h), as one word or two. */
static const char *typed_sample(const node *n)
{
    static const char *const SAMPLES[][2] = {{"number", "1"},
                                             {"length", "0.4mm"},
                                             {"angle", "10deg"},
                                             {"angvel", "10deg/s"},
                                             {"time", "0.01s"},
                                             {"freq", "10Hz"},
                                             {"power", "1W/cm"},
                                             {"force", "1N"},
                                             {"ratio", "50%"},
                                             {"stiffness", "1e-4Nm/deg"},
                                             {"contactstiffness", "200N/m"},
                                             {"contactdamping", "0.05Ns/m"},
                                             {"modulus", "1GPa"},
                                             {"density", "1.1g/cm3"},
                                             {"joint", "2"},
                                             {"param", "damping"},
                                             {"knob", "k1"},
                                             {"modelparams", "k1"},
                                             {"value", "1e-3"},
                                             {"material", "abs"},
                                             {"materials", "abs,nylon"},
                                             {"path", "nosuch.csv"},
                                             {"word", "w"},
                                             {"what", "q1"},
                                             {"cmdname", "echo"},
                                             {"command", "echo hi"},
                                             {"text", "hi"},
                                             {"source", "paper"},
                                             {"preset", "paper"},
                                             {"variant", "full"},
                                             {"temp", "5K"},
                                             {"celsius", "25C"},
                                             {"musclemodel", "thermal"},
                                             {"plotmode", "angles"},
                                             {"columns", "q1,q2"}};
    if (n->text[0] == '+')
        return "+0.01s";
    if (n->text[0] && n->text[strlen(n->text) - 1] == '%')
        return "5%";
    for (size_t i = 0; i < sizeof SAMPLES / sizeof SAMPLES[0]; i++)
        if (strcmp(SAMPLES[i][0], n->type) == 0)
            return SAMPLES[i][1];
    fail_msg("no sample for the type '%s'", n->type);
    return "";
}

static const char *sample(const node *n)
{
    static char keyed[40];
    int key = key_length(n);
    if (!key)
        return typed_sample(n);
    snprintf(keyed, sizeof keyed, "%.*s%s", key, n->text, typed_sample(n));
    return keyed;
}

static void push(line *l, const char *word, const node *from)
{
    assert_true(l->count < MAX_TOKENS);
    snprintf(l->tok[l->count].word, sizeof l->tok[0].word, "%s", word);
    l->tok[l->count++].from = from;
}

/* What to take: an alternative of each ALT node, whether each OPT node is taken, how many
 * rounds a repeat makes. */
typedef struct choice {
    int alt[MAX_NODES];
    bool opt_on[MAX_NODES];
    int rounds;
} choice;

static void emit(const tree *t, int id, const choice *c, line *l)
{
    const node *n = &t->n[id];
    switch (n->kind) {
    case KEYWORD:
        push(l, n->text, n);
        return;
    case SLOT: {
        char words[48];
        snprintf(words, sizeof words, "%s", sample(n));
        char *space = strchr(words, ' ');
        if (space)
            *space++ = '\0';
        push(l, words, n);
        if (space)
            push(l, space, n);
        return;
    }
    case ALT:
        emit(t, n->kid[c->alt[id] < n->kids ? c->alt[id] : 0], c, l);
        return;
    case OPT:
        if (c->opt_on[id])
            emit(t, n->kid[0], c, l);
        return;
    case PLUS:
        for (int r = 0; r < c->rounds; r++)
            emit(t, n->kid[0], c, l);
        return;
    case SEQ:
        for (int i = 0; i < n->kids; i++)
            emit(t, n->kid[i], c, l);
        return;
    }
}

/* ---- the reference reading ---- */

static bool numeric(const char *w)
{
    char *end = NULL;
    strtod(w[0] == '+' ? w + 1 : w, &end);
    return end != w || w[0] == '$';
}

/* Types whose slot takes any word here (the parser checks some of them after choosing). */
static bool takes_any(const char *type)
{
    static const char *const ANY[] = {"word",   "path",    "material", "materials", "modelparams",
                                      "knob",   "value",   "plotmode", "columns",   "source",
                                      "preset", "variant", "param",    "cmdname",   "musclemodel"};
    for (size_t i = 0; i < sizeof ANY / sizeof ANY[0]; i++)
        if (strcmp(type, ANY[i]) == 0)
            return true;
    return false;
}

typedef struct todo {
    int id[MAX_TOKENS * 4];
    int count;
} todo;

static bool reads(const tree *t, const line *l, int i, const todo *rest, int depth);

/* The mark in a todo list that ends a round of the repeat `plus` begun at token `since`. */
static int round_end(int plus, int since)
{
    return -(1 + since * MAX_NODES + plus);
}

static bool reads_then(const tree *t, const line *l, int i, const int *first, int firsts,
                       const todo *rest, int depth)
{
    todo next;
    if (firsts + rest->count > (int)(sizeof next.id / sizeof next.id[0]) || depth > 400)
        return true; /* too deep to tell: taken, so never a false refusal */
    next.count = 0;
    for (int k = 0; k < firsts; k++)
        next.id[next.count++] = first[k];
    memcpy(next.id + next.count, rest->id, sizeof rest->id[0] * (size_t)rest->count);
    next.count += rest->count;
    return reads(t, l, i, &next, depth + 1);
}

/* Whether tokens i.. of l can be read as the nodes of rest, in order. */
static bool reads(const tree *t, const line *l, int i, const todo *rest, int depth)
{
    if (rest->count == 0)
        return i == l->count;
    todo tail = *rest;
    int id = tail.id[0];
    memmove(tail.id, tail.id + 1, sizeof tail.id[0] * (size_t)--tail.count);
    if (id < 0) { /* a round of repeat `plus` begun at token `since` ends: on, or (if it took
                     tokens) again */
        int plus = (-id - 1) % MAX_NODES, since = (-id - 1) / MAX_NODES;
        return reads(t, l, i, &tail, depth + 1) ||
               (i > since && reads_then(t, l, i, &plus, 1, &tail, depth));
    }
    const node *n = &t->n[id];
    switch (n->kind) {
    case SEQ:
        return reads_then(t, l, i, n->kid, n->kids, &tail, depth);
    case ALT:
        for (int k = 0; k < n->kids; k++)
            if (reads_then(t, l, i, &n->kid[k], 1, &tail, depth))
                return true;
        return false;
    case OPT:
        return reads(t, l, i, &tail, depth + 1) || reads_then(t, l, i, n->kid, 1, &tail, depth);
    case PLUS: { /* one round, then the mark that ends it */
        int round[2] = {n->kid[0], round_end(id, i)};
        return reads_then(t, l, i, round, 2, &tail, depth);
    }
    case KEYWORD:
        return i < l->count && strcmp(l->tok[i].word, n->text) == 0 &&
               reads(t, l, i + 1, &tail, depth + 1);
    case SLOT:
        break;
    }
    if (i >= l->count)
        return false;
    if (strcmp(n->type, "command") == 0 || strcmp(n->type, "text") == 0)
        return true;
    int key = key_length(n);
    if (key && strncmp(l->tok[i].word, n->text, (size_t)key) != 0)
        return false;
    bool number = strcmp(n->type, "what") != 0 && !takes_any(n->type);
    if (number && !numeric(l->tok[i].word + key))
        return false;
    /* a number may take a unit word after it; a summary (peak) a column */
    bool two = i + 1 < l->count && (strcmp(n->type, "what") == 0 || number || takes_any(n->type));
    return reads(t, l, i + 1, &tail, depth + 1) || (two && reads(t, l, i + 2, &tail, depth + 1));
}

static bool in_grammar(const tree *t, int root, const line *l)
{
    todo start = {{root}, 1};
    return reads(t, l, 1, &start, 0);
}

/* ---- running lines ---- */

static void join(const line *l, char *out, size_t len)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < l->count && used < len; i++)
        used += (size_t)snprintf(out + used, len - used, "%s%s", i ? " " : "", l->tok[i].word);
}

static void quiet(void *user, fb_output_kind kind, const char *text)
{
    (void)user, (void)kind, (void)text;
}

/* Runs the line in a fresh session that writes nothing; its error (empty when it ran). */
static int run_line(const char *text, fb_error *err)
{
    fb_error made = {{0}, 0};
    fb_session *s = session_create(&made);
    assert_non_null(s);
    session_set_output(s, quiet, NULL);
    session_set_no_writes(s, true);
    memset(err, 0, sizeof *err);
    int rc = session_execute(s, text, NULL, err);
    session_destroy(s);
    return rc;
}

typedef struct tally {
    int lines, mutations, refusals;
} tally;

static void taken(const char *text)
{
    fb_error err;
    if (run_line(text, &err) != 0 && strstr(err.msg, "usage: "))
        fail_msg("the grammar's own line '%s' was refused: %s", text, err.msg);
}

static void refused(const char *text, const char *usage, tally *n)
{
    fb_error err;
    char want[FB_GRAMMAR_LEN + 16];
    snprintf(want, sizeof want, "usage: %s)", usage);
    if (run_line(text, &err) == 0 || !strstr(err.msg, want))
        fail_msg("'%s' is outside the grammar but was %s%s", text,
                 err.msg[0] ? "refused without its usage line: " : "taken", err.msg);
    n->refusals++;
}

/* The line with word i taken out, and with each number of a dimension given another's unit. */
static void mutate(const tree *t, int root, const line *l, const char *usage, tally *n)
{
    char text[FB_MAX_LINE];
    for (int i = 1; i < l->count; i++) {
        line cut = *l;
        memmove(&cut.tok[i], &cut.tok[i + 1], sizeof cut.tok[0] * (size_t)(l->count - i - 1));
        cut.count--;
        n->mutations++;
        if (!in_grammar(t, root, &cut)) {
            join(&cut, text, sizeof text);
            refused(text, usage, n);
        }
    }
    static const char *const DIMENSIONED[] = {
        "length", "angle",     "angvel",           "time",           "freq",    "power",  "force",
        "ratio",  "stiffness", "contactstiffness", "contactdamping", "modulus", "density"};
    for (int i = 1; i < l->count; i++)
        for (size_t d = 0; d < sizeof DIMENSIONED / sizeof DIMENSIONED[0]; d++)
            if (l->tok[i].from->kind == SLOT && strcmp(l->tok[i].from->type, DIMENSIONED[d]) == 0) {
                line swapped = *l;
                const char *other = strcmp(DIMENSIONED[d], "time") == 0 ? "1mm" : "1s";
                char prefix[16];
                value_prefix(l->tok[i].from, l->tok[i].word, prefix, sizeof prefix);
                snprintf(swapped.tok[i].word, sizeof swapped.tok[i].word, "%s%s", prefix, other);
                join(&swapped, text, sizeof text);
                n->mutations++;
                refused(text, usage, n);
            }
}

/* The choices that reach every alternative and every option: each alternative of each ALT with
 * no option and with all, each option alone, and all options with repeats twice. */
static int choices(const tree *t, choice *out, int max)
{
    int k = 0;
    memset(&out[k++], 0, sizeof out[0]);
    memset(&out[k], 0, sizeof out[0]);
    for (int i = 0; i < t->count; i++)
        out[k].opt_on[i] = true;
    out[k++].rounds = 2;
    for (int i = 0; i < t->count && k + 3 < max; i++) {
        if (t->n[i].kind == OPT) {
            memset(&out[k], 0, sizeof out[0]);
            out[k].opt_on[i] = true;
            out[k++].rounds = 1;
        }
        for (int j = 1; t->n[i].kind == ALT && j < t->n[i].kids && k + 2 < max; j++) {
            memset(&out[k], 0, sizeof out[0]);
            out[k].alt[i] = j;
            out[k++].rounds = 1;
            out[k] = out[k - 1];
            for (int o = 0; o < t->count; o++)
                out[k].opt_on[o] = true;
            k++;
        }
    }
    for (int i = 0; i < k; i++)
        out[i].rounds = out[i].rounds ? out[i].rounds : 1;
    return k;
}

static void check_command(const fb_command *cmd, tally *n)
{
    enum { MAX_CHOICES = 400 };
    char grammar[FB_GRAMMAR_LEN], usage[FB_GRAMMAR_LEN], text[FB_MAX_LINE];
    commands_grammar(cmd, grammar, sizeof grammar);
    commands_usage(cmd, usage, sizeof usage);
    tree *t = calloc(1, sizeof *t);
    choice *c = calloc(MAX_CHOICES, sizeof *c);
    assert_non_null(t);
    assert_non_null(c);
    t->p = grammar;
    int root = alternatives(t);
    assert_int_equal(*t->p, '\0');
    int count = choices(t, c, MAX_CHOICES);
    for (int i = 0; i < count; i++) {
        line l = {.count = 0};
        push(&l, cmd->name, NULL);
        emit(t, root, &c[i], &l);
        join(&l, text, sizeof text);
        assert_true(in_grammar(t, root, &l)); /* the reference reads what it made */
        taken(text);
        n->lines++;
        mutate(t, root, &l, usage, n);
    }
    free(c);
    free(t);
}

static void every_grammar_line_is_taken_and_every_mutation_refused(void **state)
{
    (void)state;
    int count = 0;
    const fb_command *table = commands_table(&count);
    tally n = {0, 0, 0};
    for (int i = 0; i < count; i++)
        check_command(&table[i], &n);
    print_message("%d commands: %d lines taken, %d mutations, %d refused with the usage line\n",
                  count, n.lines, n.mutations, n.refusals);
    assert_true(n.lines >= count);
    assert_true(n.refusals > n.lines);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_grammar_line_is_taken_and_every_mutation_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
