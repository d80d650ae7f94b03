/* Files a run reads and writes: whole-file reads of regular files, whether two paths
 * name one file, and whether a path may be (over)written by an output. */
#ifndef SELM_FILES_H
#define SELM_FILES_H

#include <stdbool.h>
#include <stddef.h>

/* The most a file (or pipe) read whole may hold: 256 MiB, far above any scene or
 * structure file (a structure file of 10^6 particles is about 60 MB). */
#define SELM_FILE_READ_MAX (256 << 20)

/* Read the file (or pipe) at path to its end into a NUL-terminated *text of *len
 * bytes (free it). A path that cannot be opened, that is a directory or a device
 * (/dev/zero would never end), or that holds more than SELM_FILE_READ_MAX bytes, is
 * SELM_EINVAL with a message naming it and what (e.g. "the scene file"). */
int selm_file_read(const char *path, const char *what, char **text, size_t *len);

/* Do a and b name the same file? Existing files are compared by device and inode;
 * a path that does not exist yet by its resolved directory and its name. */
bool selm_file_same(const char *a, const char *b);

/* May path be written as an output? Not if it exists and is not a regular file
 * (a directory, a device: whatever the force), not if it is a symbolic link (the
 * rename of its .part would replace the link), not if its directory is missing or
 * not writable. On failure the message names path as what ("the output file") and
 * says why; the caller adds the scene's file, line and key where it has them. */
int selm_file_check_writable(const char *path, const char *what);

#endif
