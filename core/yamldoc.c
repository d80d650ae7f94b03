#include "yamldoc.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

static int line_of(const yaml_node_t *n) {
  return n ? (int)n->start_mark.line + 1 : 1;
}

static void join_path(char *dst, size_t cap, const char *parent, const char *key) {
  if (parent[0])
    snprintf(dst, cap, "%s.%s", parent, key);
  else
    snprintf(dst, cap, "%s", key);
}

static int vfail_at(const selm_yaml *y, int line, const char *path, const char *fmt,
                    va_list ap) {
  char reason[1024];
  vsnprintf(reason, sizeof reason, fmt, ap);
  if (path && path[0])
    return selm_fail(SELM_EINVAL, "%s:%d: %s: %s", y->file, line, path, reason);
  return selm_fail(SELM_EINVAL, "%s:%d: %s", y->file, line, reason);
}

static int fail_at(const selm_yaml *y, int line, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static int fail_at(const selm_yaml *y, int line, const char *path, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int rc = vfail_at(y, line, path, fmt, ap);
  va_end(ap);
  return rc;
}

/* The line where flow collections ([ and {) nest deeper than max, or 0. libyaml's
 * scanner takes time quadratic in the nesting (its simple-key stack), so a scene
 * nested absurdly deep is refused before it is parsed. Quoted scalars and comments
 * are skipped; a bracket inside a plain scalar can only count too much. */
static int flow_too_deep(const char *text, size_t len, int max) {
  int depth = 0, line = 1;
  char quote = 0, prev = ' ';
  for (size_t i = 0; i < len; prev = text[i++]) {
    const char c = text[i];
    if (c == '\n') line++;
    if (quote) {
      if (quote == '"' && c == '\\')
        i++;
      else if (c == quote)
        quote = 0;
    } else if (c == '#' && (prev == ' ' || prev == '\t' || prev == '\n' || i == 0)) {
      while (i + 1 < len && text[i + 1] != '\n') i++;
    } else if ((c == '"' || c == '\'') && strchr(" \t\n:,[{", prev)) {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++depth > max) return line;
    } else if ((c == ']' || c == '}') && depth > 0) {
      depth--;
    }
  }
  return 0;
}

/* The byte offset of a mark: libyaml counts characters, so a text with multi-byte
 * UTF-8 gets a table of the characters' first bytes. */
static size_t byte_at(const selm_yaml *y, yaml_mark_t m) {
  if (!y->byte_of) return m.index;
  return m.index <= y->nchars ? y->byte_of[m.index] : y->len;
}

static int index_characters(selm_yaml *y) {
  size_t n = 0;
  bool ascii = true;
  for (size_t i = 0; i < y->len; i++) {
    ascii &= (unsigned char)y->text[i] < 0x80;
    n += ((unsigned char)y->text[i] & 0xC0) != 0x80;
  }
  if (ascii) return SELM_OK;
  if (!(y->byte_of = malloc(sizeof *y->byte_of * (n + 1))))
    return selm_fail(SELM_ENOMEM, "out of memory");
  y->nchars = 0;
  for (size_t i = 0; i < y->len; i++)
    if (((unsigned char)y->text[i] & 0xC0) != 0x80) y->byte_of[y->nchars++] = i;
  y->byte_of[y->nchars] = y->len;
  return SELM_OK;
}

/* The line of a parser error: the reader's (invalid UTF-8, a control character)
 * carry a byte offset, not a mark. */
int selm_yaml_line_at(const char *text, size_t len, size_t offset) {
  int line = 1;
  for (size_t i = 0; i < offset && i < len; i++) line += text[i] == '\n';
  return line;
}

static int error_line(const selm_yaml *y, const yaml_parser_t *parser) {
  return parser->error == YAML_READER_ERROR
             ? selm_yaml_line_at(y->text, y->len, parser->problem_offset)
             : (int)parser->problem_mark.line + 1;
}

static int syntax_error(const selm_yaml *y, const yaml_parser_t *parser,
                        const char *where) {
  return selm_fail(SELM_EINVAL, "%s:%d: YAML syntax error%s: %s%s%s", y->file,
                   error_line(y, parser), where, parser->problem ? parser->problem : "?",
                   parser->context ? " " : "", parser->context ? parser->context : "");
}

int selm_yaml_open(selm_yaml *y, const char *label, const char *text, size_t len) {
  memset(y, 0, sizeof *y);
  y->file = label;
  y->text = text;
  y->len = len;
  SELM_TRY(index_characters(y));
  enum { MAX_FLOW_DEPTH = 256 };
  const int deep = flow_too_deep(text, len, MAX_FLOW_DEPTH);
  if (deep)
    return selm_fail(SELM_EINVAL,
                     "%s:%d: lists and mappings nested deeper than %d levels", label,
                     deep, MAX_FLOW_DEPTH);
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser))
    return selm_fail(SELM_ENOMEM, "%s: yaml parser", label);
  yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
  int rc = SELM_OK;
  if (!yaml_parser_load(&parser, &y->doc)) {
    rc = syntax_error(y, &parser, "");
  } else {
    y->loaded = true;
    yaml_document_t second;
    if (!yaml_document_get_root_node(&y->doc)) {
      /* empty: the caller reports it */
    } else if (!yaml_parser_load(&parser, &second)) {
      /* what follows the first document must parse too (a broken second one is not
       * "no second document") */
      rc = syntax_error(y, &parser, " after the scene's document");
    } else {
      const yaml_node_t *r2 = yaml_document_get_root_node(&second);
      if (r2)
        rc =
            fail_at(y, line_of(r2), NULL, "a scene is one YAML document; found a second");
      yaml_document_delete(&second);
    }
  }
  yaml_parser_delete(&parser);
  return rc;
}

void selm_yaml_close(selm_yaml *y) {
  if (y->loaded) yaml_document_delete(&y->doc);
  y->loaded = false;
  free(y->lines);
  y->lines = NULL;
  free(y->byte_of);
  y->byte_of = NULL;
  y->nlines = y->cap = 0;
}

static const char *kind_name(yaml_node_type_t t) {
  switch (t) {
  case YAML_SCALAR_NODE:
    return "a scalar";
  case YAML_SEQUENCE_NODE:
    return "a list";
  case YAML_MAPPING_NODE:
    return "a mapping";
  default:
    return "empty";
  }
}

int selm_yaml_root(selm_yaml *y, selm_ynode *root) {
  root->y = y;
  root->node = yaml_document_get_root_node(&y->doc);
  root->path[0] = '\0';
  if (!root->node) return fail_at(y, 1, NULL, "the scene is empty");
  if (root->node->type != YAML_MAPPING_NODE)
    return fail_at(y, line_of(root->node), NULL,
                   "a scene must be a mapping of keys, not %s",
                   kind_name(root->node->type));
  return SELM_OK;
}

static const char *scalar(const yaml_node_t *n) {
  return n && n->type == YAML_SCALAR_NODE ? (const char *)n->data.scalar.value : NULL;
}

/* The key node and value node of map[key], or NULL. */
static yaml_node_pair_t *find_pair(const selm_ynode *map, const char *key) {
  yaml_node_t *m = map->node;
  for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top;
       p++) {
    const char *k = scalar(yaml_document_get_node(&map->y->doc, p->key));
    if (k && !strcmp(k, key)) return p;
  }
  return NULL;
}

static void record_line(selm_yaml *y, const char *path, int line) {
  if (y->nlines == y->cap) {
    int cap = y->cap ? 2 * y->cap : 64;
    selm_scene_keyline *l = realloc(y->lines, sizeof *l * (size_t)cap);
    if (!l) return; /* lines only improve messages */
    y->lines = l;
    y->cap = cap;
  }
  snprintf(y->lines[y->nlines].path, sizeof y->lines[0].path, "%s", path);
  y->lines[y->nlines++].line = line;
}

int selm_yaml_keys(const selm_ynode *map, const char *const allowed[]) {
  yaml_node_t *m = map->node;
  for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top;
       p++) {
    yaml_node_t *kn = yaml_document_get_node(&map->y->doc, p->key);
    const char *k = scalar(kn);
    if (!k)
      return fail_at(map->y, line_of(kn), map->path, "keys must be plain names, not %s",
                     kind_name(kn->type));
    char path[SELM_KEY_PATH];
    join_path(path, sizeof path, map->path, k);
    bool known = false;
    for (int i = 0; allowed[i]; i++) known |= !strcmp(allowed[i], k);
    if (!known) {
      char list[512] = "";
      for (int i = 0; allowed[i]; i++) {
        strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, allowed[i], sizeof list - strlen(list) - 1);
      }
      return fail_at(map->y, line_of(kn), path, "unknown key (expected one of: %s)",
                     list);
    }
    for (yaml_node_pair_t *q = m->data.mapping.pairs.start; q < p; q++) {
      const char *k2 = scalar(yaml_document_get_node(&map->y->doc, q->key));
      if (k2 && !strcmp(k, k2))
        return fail_at(map->y, line_of(kn), path,
                       "duplicate key (first given on line %d)",
                       line_of(yaml_document_get_node(&map->y->doc, q->key)));
    }
    record_line(map->y, path, line_of(kn));
  }
  return SELM_OK;
}

bool selm_yaml_has(const selm_ynode *map, const char *key) {
  return find_pair(map, key) != NULL;
}

/* The line of node n: that of the key it is the value of, if recorded (a block
 * mapping's own mark is its first key, which would misplace "is required"). */
static int node_line(const selm_ynode *n) {
  for (int i = 0; n->path[0] && i < n->y->nlines; i++)
    if (!strcmp(n->y->lines[i].path, n->path)) return n->y->lines[i].line;
  return line_of(n->node);
}

int selm_yaml_error(const selm_ynode *n, const char *key, const char *fmt, ...) {
  char path[SELM_KEY_PATH];
  int line = node_line(n);
  if (key) {
    join_path(path, sizeof path, n->path, key);
    yaml_node_pair_t *p = find_pair(n, key);
    if (p) line = line_of(yaml_document_get_node(&n->y->doc, p->key));
  } else {
    snprintf(path, sizeof path, "%s", n->path);
  }
  va_list ap;
  va_start(ap, fmt);
  int rc = vfail_at(n->y, line, path, fmt, ap);
  va_end(ap);
  return rc;
}

int selm_yaml_require_key(const selm_ynode *map, const char *key) {
  if (selm_yaml_has(map, key)) return SELM_OK;
  return selm_yaml_error(map, key, "is required");
}

int selm_yaml_needed(const selm_ynode *map, const char *key, int rc) {
  if (rc == SELM_YAML_ABSENT) return selm_yaml_error(map, key, "is required");
  return rc;
}

/* Locate map[key] as a value node with its path; SELM_YAML_ABSENT if missing. */
static int value_of(const selm_ynode *map, const char *key, selm_ynode *v) {
  yaml_node_pair_t *p = find_pair(map, key);
  if (!p) return SELM_YAML_ABSENT;
  v->y = map->y;
  v->node = yaml_document_get_node(&map->y->doc, p->value);
  join_path(v->path, sizeof v->path, map->path, key);
  return SELM_OK;
}

int selm_yaml_child(const selm_ynode *map, const char *key, yaml_node_type_t kind,
                    selm_ynode *child) {
  int rc = value_of(map, key, child);
  if (rc) return rc;
  if (kind && child->node->type != kind)
    return fail_at(map->y, line_of(child->node), child->path, "must be %s, not %s",
                   kind_name(kind), kind_name(child->node->type));
  return SELM_OK;
}

int selm_yaml_locate(const selm_ynode *map, const char *path, selm_ynode *out) {
  *out = *map;
  const char *p = path;
  while (*p) {
    const size_t n = strcspn(p, ".[");
    char key[64];
    if (n == 0 || n >= sizeof key || out->node->type != YAML_MAPPING_NODE)
      return SELM_YAML_ABSENT;
    memcpy(key, p, n);
    key[n] = '\0';
    selm_ynode v;
    if (value_of(out, key, &v)) return SELM_YAML_ABSENT;
    *out = v;
    p += n;
    while (*p == '[') { /* key[i][j]... */
      char *end;
      const long i = strtol(p + 1, &end, 10);
      if (end == p + 1 || *end != ']' || out->node->type != YAML_SEQUENCE_NODE || i < 0 ||
          (size_t)i >= selm_yaml_seq_len(out))
        return SELM_YAML_ABSENT;
      selm_ynode item;
      selm_yaml_seq_item(out, (size_t)i, &item);
      *out = item;
      p = end + 1;
    }
    if (*p == '.') {
      if (!*++p) return SELM_YAML_ABSENT;
    } else if (*p) {
      return SELM_YAML_ABSENT;
    }
  }
  return p == path ? SELM_YAML_ABSENT : SELM_OK;
}

int selm_yaml_pair_span(const selm_ynode *map, const char *key, size_t *start,
                        size_t *end) {
  yaml_node_pair_t *p = find_pair(map, key);
  if (!p) return SELM_YAML_ABSENT;
  *start = byte_at(map->y, yaml_document_get_node(&map->y->doc, p->key)->start_mark);
  *end = byte_at(map->y, yaml_document_get_node(&map->y->doc, p->value)->end_mark);
  return SELM_OK;
}

void selm_yaml_node_span(const selm_ynode *n, size_t *start, size_t *end) {
  *start = byte_at(n->y, n->node->start_mark);
  *end = byte_at(n->y, n->node->end_mark);
}

/* A plain (unquoted), non-null scalar's text, or an error. */
static int plain_text(const selm_ynode *v, const char *what, const char **text) {
  const yaml_node_t *n = v->node;
  if (n->type != YAML_SCALAR_NODE)
    return fail_at(v->y, line_of(n), v->path, "must be %s, not %s", what,
                   kind_name(n->type));
  const char *s = scalar(n);
  if (n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
    return fail_at(v->y, line_of(n), v->path, "must be %s, not the quoted string \"%s\"",
                   what, s);
  if (!s[0] || !strcmp(s, "~") || !strcmp(s, "null"))
    return fail_at(v->y, line_of(n), v->path, "has no value (expected %s)", what);
  /* A tag (!!str 1.5, !custom 2) makes the scalar something other than it reads as:
   * the loader leaves no trace of !!str, but the node then starts at its '!' (or at
   * an anchor before it: &a !!str 1.5). */
  const char *src = v->y->text;
  size_t at = byte_at(v->y, n->start_mark);
  if (at < v->y->len && src[at] == '&') {
    while (at < v->y->len && !strchr(" \t\r\n", src[at])) at++;
    while (at < v->y->len && strchr(" \t\r\n", src[at])) at++;
  }
  if (at < v->y->len && src[at] == '!') {
    const char *tag = (const char *)n->tag, *core = "tag:yaml.org,2002:";
    const bool short_form = !strncmp(tag, core, strlen(core));
    return fail_at(v->y, line_of(n), v->path, "must be %s without a tag, not %s%s", what,
                   short_form ? "!!" : "", short_form ? tag + strlen(core) : tag);
  }
  *text = s;
  return SELM_OK;
}

int selm_yaml_item_double(const selm_ynode *v, double *out) {
  const char *s = NULL; /* set by plain_text; -O3 cannot see it */
  int rc = plain_text(v, "a number", &s);
  if (rc) return rc;
  /* YAML's spellings of infinity and NaN (.inf, -.Inf, .NAN, ...). */
  const char *u = s + (s[0] == '+' || s[0] == '-');
  static const char *const nonfinite[] = {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"};
  for (size_t i = 0; i < sizeof nonfinite / sizeof nonfinite[0]; i++)
    if (!strcmp(u, nonfinite[i]))
      return fail_at(v->y, line_of(v->node), v->path, "\"%s\" is not a finite number", s);
  char *end;
  errno = 0;
  double x = strtod(s, &end);
  if (end == s || *end)
    return fail_at(v->y, line_of(v->node), v->path, "\"%s\" is not a number", s);
  if (!isfinite(x)) /* nan, inf, or overflow to HUGE_VAL */
    return fail_at(v->y, line_of(v->node), v->path, "\"%s\" is not a finite number", s);
  if (errno == ERANGE)
    return fail_at(v->y, line_of(v->node), v->path,
                   "\"%s\" is too small in magnitude to represent (underflow)", s);
  *out = x;
  return SELM_OK;
}

int selm_yaml_item_long(const selm_ynode *v, long lo, long hi, long *out) {
  const char *s = NULL; /* set by plain_text; -O3 cannot see it */
  int rc = plain_text(v, "an integer", &s);
  if (rc) return rc;
  char *end;
  errno = 0;
  long x = strtol(s, &end, 10);
  if (end == s || *end)
    return fail_at(v->y, line_of(v->node), v->path, "\"%s\" is not an integer", s);
  if (errno == ERANGE) /* an integer, but beyond a long */
    return fail_at(v->y, line_of(v->node), v->path, "%s is out of range [%ld, %ld]", s,
                   lo, hi);
  if (x < lo || x > hi)
    return fail_at(v->y, line_of(v->node), v->path, "%ld is out of range [%ld, %ld]", x,
                   lo, hi);
  *out = x;
  return SELM_OK;
}

int selm_yaml_double(const selm_ynode *map, const char *key, double *out) {
  selm_ynode v;
  int rc = value_of(map, key, &v);
  return rc ? rc : selm_yaml_item_double(&v, out);
}

int selm_yaml_long(const selm_ynode *map, const char *key, long lo, long hi, long *out) {
  selm_ynode v;
  int rc = value_of(map, key, &v);
  return rc ? rc : selm_yaml_item_long(&v, lo, hi, out);
}

int selm_yaml_bool(const selm_ynode *map, const char *key, bool *out) {
  selm_ynode v;
  const char *s = NULL; /* set by plain_text; -O3 cannot see it */
  int rc = value_of(map, key, &v);
  if (!rc) rc = plain_text(&v, "true or false", &s);
  if (rc) return rc;
  if (!strcmp(s, "true") || !strcmp(s, "True") || !strcmp(s, "TRUE")) {
    *out = true;
  } else if (!strcmp(s, "false") || !strcmp(s, "False") || !strcmp(s, "FALSE")) {
    *out = false;
  } else {
    return fail_at(v.y, line_of(v.node), v.path, "\"%s\" is not true or false", s);
  }
  return SELM_OK;
}

int selm_yaml_string(const selm_ynode *map, const char *key, char **out) {
  selm_ynode v;
  int rc = value_of(map, key, &v);
  if (rc) return rc;
  const char *s = scalar(v.node);
  if (!s)
    return fail_at(v.y, line_of(v.node), v.path, "must be a string, not %s",
                   kind_name(v.node->type));
  if (!s[0] || (v.node->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
                (!strcmp(s, "~") || !strcmp(s, "null"))))
    return fail_at(v.y, line_of(v.node), v.path, "must not be empty");
  char *copy = strdup(s);
  if (!copy) return selm_fail(SELM_ENOMEM, "out of memory");
  free(*out);
  *out = copy;
  return SELM_OK;
}

int selm_yaml_enum(const selm_ynode *map, const char *key, const char *const names[],
                   int *out) {
  selm_ynode v;
  int rc = value_of(map, key, &v);
  if (rc) return rc;
  const char *s = scalar(v.node);
  if (s)
    for (int i = 0; names[i]; i++)
      if (!strcmp(names[i], s)) {
        *out = i;
        return SELM_OK;
      }
  char list[256] = "";
  for (int i = 0; names[i]; i++) {
    strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
    strncat(list, names[i], sizeof list - strlen(list) - 1);
  }
  if (!s)
    return fail_at(v.y, line_of(v.node), v.path, "must be one of: %s (not %s)", list,
                   kind_name(v.node->type));
  return fail_at(v.y, line_of(v.node), v.path, "\"%s\" is not one of: %s", s, list);
}

size_t selm_yaml_seq_len(const selm_ynode *seq) {
  return (size_t)(seq->node->data.sequence.items.top -
                  seq->node->data.sequence.items.start);
}

void selm_yaml_seq_item(const selm_ynode *seq, size_t i, selm_ynode *item) {
  item->y = seq->y;
  item->node =
      yaml_document_get_node(&seq->y->doc, seq->node->data.sequence.items.start[i]);
  snprintf(item->path, sizeof item->path, "%s[%zu]", seq->path, i);
}
