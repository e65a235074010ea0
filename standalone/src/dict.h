/* A small reader for OpenFOAM-syntax dictionaries:
 *   keyword value;   keyword { ... }   // line comments   block comments
 * Entries are flattened to dotted keys ("particles.d"). Every entry keeps its
 * line so errors can name file:line. Limits (each exceeded one is a one-line
 * error): file size 1 MiB, depth 8, one keyword 63 characters
 * (DICT_MAX_WORD - 1), a dotted key 127 (DICT_MAX_KEY - 1), a value 254 in a
 * file and 255 on the command line (DICT_MAX_VALUE - 2 and - 1), 1024
 * entries (DICT_MAX_ENTRIES). */
#ifndef RISER_DICT_H
#define RISER_DICT_H

#include <stddef.h>

#define DICT_MAX_ENTRIES 1024
#define DICT_MAX_WORD 64 /* one keyword, with its NUL */
#define DICT_MAX_KEY 128  /* a dotted key, with its NUL */
#define DICT_MAX_VALUE 256

typedef struct dict_entry {
    char key[DICT_MAX_KEY];
    char value[DICT_MAX_VALUE];
    int line;     /* 0 for command-line overrides */
    int used;     /* set when the schema reads it */
} dict_entry;

typedef struct dict {
    char file[512];
    size_t n;
    dict_entry e[DICT_MAX_ENTRIES];
} dict;

/* dict_read_file's status when its buffer cannot be allocated */
#define DICT_ENOMEM (-2)

/* Parse a file into d. Returns 0, or -1 with a one-line message in err
 * (DICT_ENOMEM, with the message, if out of memory). */
int dict_read_file(dict *d, const char *path, char *err, size_t errlen);

/* Parse text (for tests and fuzzing). */
int dict_read_text(dict *d, const char *name, const char *text, size_t len, char *err,
                   size_t errlen);

/* Apply a "dotted.key=value" override (replaces or adds). Returns 0 or -1. */
int dict_override(dict *d, const char *kv, char *err, size_t errlen);

/* Find an entry or NULL. */
dict_entry *dict_find(dict *d, const char *key);

#endif
