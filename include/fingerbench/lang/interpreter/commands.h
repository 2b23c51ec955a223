/* commands.h - the command language's one table: name, grammar (grammar.h), summary, flags and
 * the function that runs it. Parsing, usage, help, completion and suggestions all read it. */
#ifndef FINGERBENCH_COMMANDS_H
#define FINGERBENCH_COMMANDS_H

#include "fingerbench/base/error.h"
#include "fingerbench/lang/words/args.h"
#include "fingerbench/lang/words/lexer.h"
#include "fingerbench/lang/interpreter/session.h"

#include <stdbool.h>

typedef struct fb_call fb_call;

enum {
    FB_CMD_RECORDED = 1,      /* changes the run: kept in the record that `save` writes */
    FB_CMD_NOT_IN_AT = 2,     /* makes no sense at a scheduled time (run, include ...) */
    FB_CMD_INPUT = 4,         /* takes an input schedule: its grammar is the forms of input_forms.h,
                                 levels in the dimension its name says (power, force) */
    FB_CMD_PLAYS_SCENE = 8,   /* reads a scene: a front end that plays scenes live plays it so */
    FB_CMD_KEYED_BY_ARG = 16, /* the record keeps one line per first argument (set NAME) */
    FB_CMD_INITIAL_STATE = 32, /* sets the state the run starts from (saved apart) */
    FB_CMD_HELP_PARAMS = 64,   /* `help` of it lists the parameter table too */
    FB_CMD_RESULT = 128,       /* what it prints is the answer asked for: --quiet keeps it */
    FB_CMD_WORKBENCH = 256,    /* acts in the workbench only: played headless, it is checked and
                                  says what it would do there (or why it cannot) */
    FB_CMD_VIEW = 512          /* changes only what a front end shows: a scene's line of it goes
                                  to the front end's hook too (a `plot` in a scene) */
    ,
    FB_CMD_REPLACES = 1024,    /* the ! form (save!): replaces a file that exists */
    FB_CMD_SCHEDULES = 2048,   /* puts its command at a model time: `save` writes "at 5s CMD" */
    FB_CMD_HELP_COLUMNS = 4096 /* `help` of it lists the sample columns and their summaries */
};

/* The commands a front end may carry out itself, by registering a hook for the id
 * (session_set_front_hook); an entry without one has FB_FRONT_NONE. */
typedef enum fb_front_id {
    FB_FRONT_NONE,
    FB_FRONT_THEME,
    FB_FRONT_WINDOW,
    FB_FRONT_PIN,
    FB_FRONT_UNPIN,
    FB_FRONT_PLOT,
    FB_FRONT_LOAD,
    FB_FRONT_REPLAY,
    FB_FRONT_RERUN,
    FB_FRONT_RESTORE,
    FB_FRONT_EXPORT,
    FB_FRONT_COUNT
} fb_front_id;

typedef struct fb_command {
    const char *name;
    const char *grammar; /* its words after the name, with their types: see grammar.h */
    const char *summary;
    unsigned flags;
    int (*exec)(fb_session *s, fb_call *call, fb_error *err);
    fb_front_id front; /* what a front end's hook for it is registered as */
} fb_command;

const fb_command *commands_table(int *count);
const fb_command *commands_find(const char *name);

/* The whole grammar of a command (its entry's, with the input forms for FB_CMD_INPUT). */
void commands_grammar(const fb_command *cmd, char *out, size_t outlen);

/* The usage line, from the grammar: "thickness [JOINT] VALUE". */
void commands_usage(const fb_command *cmd, char *out, size_t outlen);

/* The command a line starts with (read as the language reads it), or NULL. */
const fb_command *commands_of_line(const char *line);

/* What a grammar's walk reads of the table (grammar.h): every command's grammar and name. */
const struct fb_grammar_book *commands_book(void);

/* Reads the words (a command's name first) as its grammar into args (args.h), what its exec
 * gets; if they do not read, -1, *bad the word at fault and a message naming it, with the
 * usage line (and the word meant, when one is close). A word that names no command is left to
 * the caller: 0 and no args. */
int commands_parse(const fb_words *w, fb_args *args, int *bad, fb_error *err);

/* commands_parse for a line only checked: the workbench's view commands, typed or in a scene. */
int commands_check_words(const fb_words *w, int *bad, fb_error *err);

/* Whether a word that is no command is one people type to leave a program (quit, exit, :q):
 * the front end, not the language, says how. */
bool commands_means_leaving(const char *word);

/* The command name closest to a misspelt one, or NULL. */
const char *commands_closest(const char *name);

#endif
