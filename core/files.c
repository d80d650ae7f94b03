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
  /* a terminal is read (a scene typed or pasted into selm check /dev/stdin, ended by
   * ^D); other devices would not end (/dev/zero) */
  if (fstat(fileno(fp), &st) == 0 &&
      (S_ISDIR(st.st_mode) || (S_ISCHR(st.st_mode) && !isatty(fileno(fp))) ||
       S_ISBLK(st.st_mode))) {
    fclose(fp);
    return selm_fail(SELM_EINVAL, "%s: cannot read %s: it is a %s", path, what,
                     S_ISDIR(st.st_mode) ? "directory" : "device");
  }
  /* To the end, not to st_size: a pipe (selm check <(...), /dev/stdin) has none. A
   * pipe can also be endless, hence the cap. */
  char *buf = NULL;
  size_t n = 0, cap = 0;
  for (;;) {
    if (n > SELM_FILE_READ_MAX) {
      free(buf);
      fclose(fp);
      return selm_fail(SELM_EINVAL, "%s: cannot read %s: it is longer than %d MiB", path,
                       what, SELM_FILE_READ_MAX >> 20);
    }
    if (n + 4096 > cap) {
      cap = cap ? 2 * cap : 8192;
      char *b = realloc(buf, cap + 1);
      if (!b) {
        free(buf);
        fclose(fp);
        return selm_fail(SELM_ENOMEM, "%s: out of memory reading %s", path, what);
      }
      buf = b;
    }
    const size_t got = fread(buf + n, 1, cap - n, fp);
    n += got;
    if (got == 0) break;
  }
  const bool bad = ferror(fp);
  fclose(fp);
  if (bad) {
    free(buf);
    return selm_fail(SELM_EIO, "%s: read error in %s", path, what);
  }
  buf[n] = '\0';
  *text = buf;
  *len = n;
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
  /* A link would be replaced (FILE.part is renamed to FILE), or written through (a
   * link left at FILE.part), neither what its owner meant. */
  if (lstat(path, &st) == 0 && S_ISLNK(st.st_mode)) {
    char target[PATH_MAX];
    const ssize_t n = readlink(path, target, sizeof target - 1);
    target[n > 0 ? n : 0] = '\0';
    return selm_fail(
        SELM_EINVAL,
        "%s: %s cannot be a symbolic link (to %s): selm writes FILE.part and "
        "renames it to FILE, which would write through or replace the link; "
        "remove the link, or give the path of the file it names",
        path, what, n > 0 ? target : "?");
  }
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
