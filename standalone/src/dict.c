/* OpenFOAM-syntax dictionary reader: see dict.h. */
#include "dict.h"

#include "alloc.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DICT_MAX_FILE (1u << 20)
#define DICT_MAX_DEPTH 8

typedef struct lexer {
    const char *s;
    size_t len, pos;
    int line;
} lexer;

enum { T_EOF, T_WORD, T_LBRACE, T_RBRACE, T_SEMI, T_ERR };

/* past white space and comments; 0, or T_ERR for an unterminated comment */
static int skip_blank(lexer *L, char *err, size_t errlen, const char *name)
{
    for (;;) {
        while (L->pos < L->len && isspace((unsigned char)L->s[L->pos])) {
            if (L->s[L->pos] == '\n')
                L->line++;
            L->pos++;
        }
        if (L->pos >= L->len)
            return 0;
        if (L->s[L->pos] == '/' && L->pos + 1 < L->len && L->s[L->pos + 1] == '/') {
            while (L->pos < L->len && L->s[L->pos] != '\n')
                L->pos++;
            continue;
        }
        if (L->s[L->pos] == '/' && L->pos + 1 < L->len && L->s[L->pos + 1] == '*') {
            int start = L->line;
            L->pos += 2;
            while (L->pos + 1 < L->len && !(L->s[L->pos] == '*' && L->s[L->pos + 1] == '/')) {
                if (L->s[L->pos] == '\n')
                    L->line++;
                L->pos++;
            }
            if (L->pos + 1 >= L->len) {
                snprintf(err, errlen, "%s:%d: unterminated /* comment", name, start);
                return T_ERR;
            }
            L->pos += 2;
            continue;
        }
        return 0;
    }
}

static int lex_next(lexer *L, char *tok, size_t toklen, char *err, size_t errlen, const char *name)
{
    if (skip_blank(L, err, errlen, name))
        return T_ERR;
    if (L->pos >= L->len)
        return T_EOF;
    char c = L->s[L->pos];
    if (c == '{') {
        L->pos++;
        return T_LBRACE;
    }
    if (c == '}') {
        L->pos++;
        return T_RBRACE;
    }
    if (c == ';') {
        L->pos++;
        return T_SEMI;
    }
    size_t n = 0;
    if (c == '"') {
        L->pos++;
        while (L->pos < L->len && L->s[L->pos] != '"' && L->s[L->pos] != '\n') {
            if (n + 1 >= toklen) {
                snprintf(err, errlen, "%s:%d: string longer than %zu characters", name, L->line,
                         toklen - 1);
                return T_ERR;
            }
            tok[n++] = L->s[L->pos++];
        }
        if (L->pos >= L->len || L->s[L->pos] != '"') {
            snprintf(err, errlen, "%s:%d: unterminated string", name, L->line);
            return T_ERR;
        }
        L->pos++;
        tok[n] = 0;
        return T_WORD;
    }
    while (L->pos < L->len) {
        c = L->s[L->pos];
        if (isspace((unsigned char)c) || c == '{' || c == '}' || c == ';')
            break;
        if (c == '/' && L->pos + 1 < L->len && (L->s[L->pos + 1] == '/' || L->s[L->pos + 1] == '*'))
            break;
        if (!isprint((unsigned char)c)) {
            snprintf(err, errlen, "%s:%d: unexpected byte 0x%02x (not a text dictionary?)", name,
                     L->line, (unsigned char)c);
            return T_ERR;
        }
        if (n + 1 >= toklen) {
            snprintf(err, errlen, "%s:%d: word longer than %zu characters", name, L->line,
                     toklen - 1);
            return T_ERR;
        }
        tok[n++] = c;
        L->pos++;
    }
    tok[n] = 0;
    return T_WORD;
}

static int add_entry(dict *d, const char *key, const char *value, int line, char *err,
                     size_t errlen)
{
    dict_entry *e = dict_find(d, key);
    if (e && line > 0) {
        snprintf(err, errlen, "%.300s:%d: duplicate key '%s' (first on line %d)", d->file, line, key,
                 e->line);
        return -1;
    }
    if (!e) {
        if (d->n >= DICT_MAX_ENTRIES) {
            snprintf(err, errlen, "%s:%d: more than %d entries", d->file, line, DICT_MAX_ENTRIES);
            return -1;
        }
        e = &d->e[d->n++];
        memset(e, 0, sizeof *e);
        snprintf(e->key, sizeof e->key, "%s", key);
    }
    snprintf(e->value, sizeof e->value, "%s", value);
    e->line = line;
    return 0;
}

/* full (n bytes) = prefix.key, or key where prefix is NULL; -1 if it does not fit */
static int join_key(char *full, size_t n, const char *prefix, const char *key)
{
    const size_t lp = prefix ? strlen(prefix) : 0, lk = strlen(key);
    if (lp + lk + 2 > n)
        return -1;
    if (prefix) {
        memcpy(full, prefix, lp);
        full[lp] = '.';
        memcpy(full + lp + 1, key, lk + 1);
    } else
        memcpy(full, key, lk + 1);
    return 0;
}

/* The value words of key full (line kline) up to its ';', t the first token
 * after the key (in tok): joined with single spaces into value. 0, or -1
 * with the message in err. */
static int read_value(lexer *L, int t, char *tok, size_t toklen, const char *full, int kline, char *value,
                      size_t valuelen, char *err, size_t errlen, const char *name)
{
    value[0] = 0;
    size_t vlen = 0;
    int nwords = 0;
    while (t == T_WORD) {
        size_t tl = strlen(tok);
        if (vlen + tl + 2 > valuelen) {
            snprintf(err, errlen, "%s:%d: value of '%s' too long", name, kline, full);
            return -1;
        }
        if (nwords++)
            value[vlen++] = ' ';
        memcpy(value + vlen, tok, tl + 1);
        vlen += tl;
        t = lex_next(L, tok, toklen, err, errlen, name);
        if (t == T_ERR)
            return -1;
    }
    if (t != T_SEMI) {
        snprintf(err, errlen, "%s:%d: missing ';' after '%s'", name, kline, full);
        return -1;
    }
    if (nwords == 0) {
        snprintf(err, errlen, "%s:%d: key '%s' has no value", name, kline, full);
        return -1;
    }
    return 0;
}

int dict_read_text(dict *d, const char *name, const char *text, size_t len, char *err,
                   size_t errlen)
{
    d->n = 0; /* entries are cleared as they are added (the table is 400 kB) */
    snprintf(d->file, sizeof d->file, "%s", name);
    if (len > DICT_MAX_FILE) {
        snprintf(err, errlen, "%s: file larger than %u bytes", name, DICT_MAX_FILE);
        return -1;
    }
    for (size_t i = 0; i < len; ++i)
        if (text[i] == '\0') {
            snprintf(err, errlen, "%s: contains a NUL byte (binary file?)", name);
            return -1;
        }
    lexer L = {text, len, 0, 1};
    char prefix[DICT_MAX_DEPTH + 1][DICT_MAX_KEY];
    int open_line[DICT_MAX_DEPTH + 1];
    int depth = 0;
    prefix[0][0] = 0;
    char tok[DICT_MAX_VALUE], key[DICT_MAX_KEY], full[DICT_MAX_KEY], value[DICT_MAX_VALUE];
    int nentries_here = 0;
    for (;;) {
        int t = lex_next(&L, tok, sizeof tok, err, errlen, name);
        if (t == T_ERR)
            return -1;
        if (t == T_EOF) {
            if (depth > 0) {
                snprintf(err, errlen, "%s:%d: unterminated dictionary opened on line %d (missing '}')",
                         name, L.line, open_line[depth]);
                return -1;
            }
            break;
        }
        if (t == T_RBRACE) {
            if (depth == 0) {
                snprintf(err, errlen, "%s:%d: '}' without matching '{'", name, L.line);
                return -1;
            }
            depth--;
            continue;
        }
        if (t != T_WORD) {
            snprintf(err, errlen, "%s:%d: expected a keyword, found '%c'", name, L.line,
                     t == T_SEMI ? ';' : '{');
            return -1;
        }
        if (strlen(tok) >= DICT_MAX_WORD) {
            snprintf(err, errlen, "%s:%d: keyword longer than %d characters", name, L.line,
                     DICT_MAX_WORD - 1);
            return -1;
        }
        snprintf(key, sizeof key, "%s", tok);
        int kline = L.line;
        if (join_key(full, sizeof full, depth ? prefix[depth] : NULL, key)) {
            snprintf(err, errlen, "%s:%d: key path too long", name, kline);
            return -1;
        }
        t = lex_next(&L, tok, sizeof tok, err, errlen, name);
        if (t == T_ERR)
            return -1;
        if (t == T_LBRACE) {
            if (depth >= DICT_MAX_DEPTH) {
                snprintf(err, errlen, "%s:%d: dictionaries nested deeper than %d", name, kline,
                         DICT_MAX_DEPTH);
                return -1;
            }
            depth++;
            snprintf(prefix[depth], sizeof prefix[depth], "%s", full);
            open_line[depth] = kline;
            continue;
        }
        if (read_value(&L, t, tok, sizeof tok, full, kline, value, sizeof value, err, errlen, name) ||
            add_entry(d, full, value, kline, err, errlen))
            return -1;
        nentries_here++;
    }
    return 0;
}

int dict_read_file(dict *d, const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open", path);
        return -1;
    }
    char *buf = rs_malloc(DICT_MAX_FILE + 1);
    if (!buf) {
        fclose(f);
        snprintf(err, errlen, "%s: out of memory", path);
        return DICT_ENOMEM;
    }
    size_t n = fread(buf, 1, DICT_MAX_FILE + 1, f);
    fclose(f);
    int rc;
    if (n > DICT_MAX_FILE) {
        snprintf(err, errlen, "%s: file larger than %u bytes", path, DICT_MAX_FILE);
        rc = -1;
    } else if (n == 0) {
        snprintf(err, errlen, "%s: empty file", path);
        rc = -1;
    } else {
        rc = dict_read_text(d, path, buf, n, err, errlen);
    }
    free(buf);
    return rc;
}

int dict_override(dict *d, const char *kv, char *err, size_t errlen)
{
    const char *eq = strchr(kv, '=');
    if (!eq || eq == kv || !eq[1]) {
        snprintf(err, errlen, "command line: override '%s' is not key=value", kv);
        return -1;
    }
    char key[DICT_MAX_KEY];
    size_t kl = (size_t)(eq - kv);
    if (kl >= sizeof key) {
        snprintf(err, errlen, "command line: key too long in '%s'", kv);
        return -1;
    }
    memcpy(key, kv, kl);
    key[kl] = 0;
    if (strlen(eq + 1) >= DICT_MAX_VALUE) {
        snprintf(err, errlen, "command line: value too long in '%s'", kv);
        return -1;
    }
    return add_entry(d, key, eq + 1, 0, err, errlen);
}

dict_entry *dict_find(dict *d, const char *key)
{
    for (size_t i = 0; i < d->n; ++i)
        if (strcmp(d->e[i].key, key) == 0)
            return &d->e[i];
    return NULL;
}
