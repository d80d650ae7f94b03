/* Checked access to a YAML document for the scene parser (libyaml document API).
 *
 * Every accessor knows the dotted path and source line of what it reads, so any
 * rejection reads "FILE:LINE: path.key: reason" and is recorded with selm_fail().
 * Accessors return SELM_OK, SELM_EINVAL (message recorded) or, for optional keys
 * that are absent, SELM_YAML_ABSENT (nothing recorded, output untouched). */
#ifndef SELM_YAMLDOC_H
#define SELM_YAMLDOC_H

#include <stdbool.h>
#include <stddef.h>
#include <yaml.h>

#include "scene.h"

enum { SELM_YAML_ABSENT = -1 };

typedef struct {
  const char *file;
  const char *text; /* the source, while the document is read */
  size_t len;
  size_t *byte_of; /* libyaml's marks count characters: their bytes (NULL: ASCII) */
  size_t nchars;
  yaml_document_t doc;
  bool loaded;
  selm_scene_keyline *lines; /* every key read, with its line (handed to the scene) */
  int nlines, cap;
} selm_yaml;

/* A node and where it is. */
typedef struct {
  selm_yaml *y;
  yaml_node_t *node;
  char path[SELM_KEY_PATH]; /* dotted path; "" for the root */
} selm_ynode;

int selm_yaml_open(selm_yaml *y, const char *label, const char *text, size_t len);

/* The line (from 1) of byte offset in text (of len bytes). */
int selm_yaml_line_at(const char *text, size_t len, size_t offset);
void selm_yaml_close(selm_yaml *y);

/* The root, which must be a mapping. */
int selm_yaml_root(selm_yaml *y, selm_ynode *root);

/* Reject keys not in allowed (NULL-terminated), duplicates and non-string keys. */
int selm_yaml_keys(const selm_ynode *map, const char *const allowed[]);

bool selm_yaml_has(const selm_ynode *map, const char *key);

/* Report "FILE:LINE: path: reason" at node n (a mapping's key uses its own line). */
int selm_yaml_error(const selm_ynode *n, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Fail with "is required" unless map has key. */
int selm_yaml_require_key(const selm_ynode *map, const char *key);

/* child = map[key]; kind checks: mapping or sequence (0 for any). */
int selm_yaml_child(const selm_ynode *map, const char *key, yaml_node_type_t kind,
                    selm_ynode *child);

int selm_yaml_double(const selm_ynode *map, const char *key, double *out);
int selm_yaml_long(const selm_ynode *map, const char *key, long lo, long hi, long *out);
int selm_yaml_bool(const selm_ynode *map, const char *key, bool *out);
int selm_yaml_string(const selm_ynode *map, const char *key, char **out);
/* *out = index of the value in names (NULL-terminated). */
int selm_yaml_enum(const selm_ynode *map, const char *key, const char *const names[],
                   int *out);

/* The node at a dotted path below map, with list items as key[i] (for example
 * "structures[0].bond.K"); SELM_YAML_ABSENT, nothing recorded, if there is none. */
int selm_yaml_locate(const selm_ynode *map, const char *path, selm_ynode *out);

/* The bytes [start, end) of node n in the text (its anchor or tag included). */
void selm_yaml_node_span(const selm_ynode *n, size_t *start, size_t *end);

/* The bytes [start, end) of map's pair key: value in the text (key to value's end);
 * SELM_YAML_ABSENT if there is no such key. */
int selm_yaml_pair_span(const selm_ynode *map, const char *key, size_t *start,
                        size_t *end);

/* Scalar node access for sequence items: item i of seq (path "key[i]"). */
size_t selm_yaml_seq_len(const selm_ynode *seq);
void selm_yaml_seq_item(const selm_ynode *seq, size_t i, selm_ynode *item);
int selm_yaml_item_double(const selm_ynode *item, double *out);
int selm_yaml_item_long(const selm_ynode *item, long lo, long hi, long *out);

/* If rc is SELM_YAML_ABSENT and the key is required, turn it into an error. */
int selm_yaml_needed(const selm_ynode *map, const char *key, int rc);

/* Pass a failure up, treating an absent optional key (SELM_YAML_ABSENT) as success. */
#define SELM_YAML_TRY(expr)                                                              \
  do {                                                                                   \
    int rc_ = (expr);                                                                    \
    if (rc_ != SELM_OK && rc_ != SELM_YAML_ABSENT) return rc_;                           \
  } while (0)

#endif
