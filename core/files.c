#include "files.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"

int selm_file_read(const char *path, const char *what, char **text, size_t *len) {
  *text = NULL;
  *len = 0;
  FILE *fp = fopen(path, "rb");
  if (!fp)
    return selm_fail(SELM_EINVAL, "%s: cannot open %s: %s", path, what, strerror(errno));
  struct stat st;
  if (fstat(fileno(fp), &st) || !S_ISREG(st.st_mode)) {
    fclose(fp);
    return selm_fail(SELM_EINVAL, "%s: cannot read %s: %s", path, what,
                     S_ISDIR(st.st_mode) ? "it is a directory" : "not a regular file");
  }
  char *buf = malloc((size_t)st.st_size + 1);
  if (!buf) {
    fclose(fp);
    return selm_fail(SELM_ENOMEM, "%s: out of memory for %s of %lld bytes", path, what,
                     (long long)st.st_size);
  }
  const size_t got = fread(buf, 1, (size_t)st.st_size, fp);
  const bool bad = ferror(fp);
  fclose(fp);
  if (bad) {
    free(buf);
    return selm_fail(SELM_EIO, "%s: read error in %s", path, what);
  }
  buf[got] = '\0';
  *text = buf;
  *len = got;
  return SELM_OK;
}

/* The directory part of path ("." if none) into dir, the rest into *base. */
static void split(const char *path, char dir[PATH_MAX], const char **base) {
  const char *slash = strrchr(path, '/');
  if (!slash) {
    snprintf(dir, PATH_MAX, ".");
    *base = path;
  } else {
    snprintf(dir, PATH_MAX, "%.*s", slash == path ? 1 : (int)(slash - path), path);
    *base = slash + 1;
  }
}

bool selm_file_same(const char *a, const char *b) {
  struct stat sa, sb;
  const bool ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
  if (ea || eb) return ea && eb && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  char da[PATH_MAX], db[PATH_MAX], ra[PATH_MAX], rb[PATH_MAX];
  const char *na, *nb;
  split(a, da, &na);
  split(b, db, &nb);
  if (strcmp(na, nb)) return false;
  if (!realpath(da, ra) || !realpath(db, rb)) return !strcmp(da, db);
  return !strcmp(ra, rb);
}

int selm_file_check_writable(const char *path, const char *what) {
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
    return selm_fail(SELM_EINVAL, "%s: %s cannot be %s; it must be a regular file", path,
                     what,
                     S_ISDIR(st.st_mode) ? "a directory" : "a device or special file");
  char dir[PATH_MAX];
  const char *base;
  split(path, dir, &base);
  if (!*base) return selm_fail(SELM_EINVAL, "%s: %s names no file", path, what);
  if (stat(dir, &st) || !S_ISDIR(st.st_mode))
    return selm_fail(SELM_EINVAL, "%s: the directory of %s, %s, does not exist", path,
                     what, dir);
  if (access(dir, W_OK | X_OK))
    return selm_fail(SELM_EINVAL, "%s: cannot write %s in %s: %s", path, what, dir,
                     strerror(errno));
  return SELM_OK;
}
