/* The slots a grammar matched, looked up by label: a line has at most FB_MAX_WORDS of them, so
 * a scan is as quick as any index. */
#include "fingerbench/lang/words/args.h"

#include <string.h>

const fb_arg *args_at(const fb_args *a, const char *label, int i)
{
    for (int k = 0; k < a->count; k++)
        if (strcmp(a->arg[k].label, label) == 0 && i-- == 0)
            return &a->arg[k];
    return NULL;
}

int args_count(const fb_args *a, const char *label)
{
    int n = 0;
    while (args_at(a, label, n))
        n++;
    return n;
}

bool args_has(const fb_args *a, const char *label)
{
    return args_at(a, label, 0) != NULL;
}

const char *args_word(const fb_args *a, const char *label)
{
    const fb_arg *arg = args_at(a, label, 0);
    return arg ? arg->word : NULL;
}

bool args_number(const fb_args *a, const char *label, double *si)
{
    const fb_arg *arg = args_at(a, label, 0);
    if (!arg || !arg->has_si)
        return false;
    *si = arg->si;
    return true;
}

const char *args_which(const fb_args *a, const char *choices)
{
    for (int k = 0; k < a->count; k++) {
        const fb_arg *arg = &a->arg[k];
        size_t len = strlen(arg->label);
        if (arg->kind != FB_ARG_KEYWORD)
            continue;
        for (const char *p = choices; (p = strstr(p, arg->label)); p += len)
            if ((p == choices || p[-1] == '|') && (p[len] == '|' || p[len] == '\0'))
                return arg->word;
    }
    return NULL;
}

int args_where(const fb_args *a, const char *label)
{
    const fb_arg *arg = args_at(a, label, 0);
    return arg ? arg->at : -1;
}

int arg_value(const fb_arg *arg, fb_dim dim, double *si, fb_error *err)
{
    if (arg->has_si) {
        *si = arg->si;
        return 0;
    }
    return unit_parse(arg->word, arg->next, dim, si, err);
}
