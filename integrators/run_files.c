/* The files of a run, checked before any work (docs/output-format.md, "Status and
 * file life cycle"): what it writes — the output and the checkpoint, each through a
 * .part — and what it reads — the scene, its structure files, its initial snapshot,
 * the checkpoint it resumes. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "files.h"
#include "h5io.h"
#include "run.h"

enum { NAME_CAP = 4200 };

typedef struct {
  char path[NAME_CAP];
  const char *what; /* "the output file", ... */
  const char *key;  /* the scene key that named it; NULL: the command line */
} named_file;

/* Report msg about file f: with the scene's file, line and key if the scene named it. */
static int refuse(const selm_scene *sc, const named_file *f, const char *msg) {
  return f->key ? selm_scene_error(sc, f->key, "%s", msg)
                : selm_fail(SELM_EINVAL, "%s", msg);
}

enum { STATUS_UNKNOWN, STATUS_COMPLETED, STATUS_UNFINISHED };

/* Whether an earlier output at path completed (its status attribute, "completed") or
 * did not ("interrupted at ...", "failed: ...", "running": killed); unknown if it is
 * not a selm output that can be read. */
static int output_status(const char *path) {
  hid_t file;
  char *status = NULL;
  if (selm_h5_open_read(path, &file)) return STATUS_UNKNOWN;
  const int rc = selm_h5_read_attr_string(file, "/", "status", &status);
  H5Fclose(file);
  const int kind = rc                             ? STATUS_UNKNOWN
                   : !strcmp(status, "completed") ? STATUS_COMPLETED
                                                  : STATUS_UNFINISHED;
  free(status);
  return kind;
}

/* The checks of selm_run_check_files; named_only: only where the scene named the file
 * (selm check: the default output's directory is the run's business). */
static int check_files(const selm_scene *sc, const char *output, bool force,
                       const char *resume, bool append, bool named_only) {
  const char *out_key = !output && sc->output.file_given ? "output.file" : NULL;
  named_file w[4] = {
      {"", "the output file", out_key},
      {"", "the output's temporary file", out_key},
      {"", "the checkpoint file", sc->checkpoint.file ? "checkpoint.file" : NULL},
      {"", "the checkpoint's temporary file",
       sc->checkpoint.file ? "checkpoint.file" : NULL}};
  const char *out = output ? output : sc->output.file;
  snprintf(w[0].path, NAME_CAP, "%s", out);
  snprintf(w[1].path, NAME_CAP, "%s.part", out);
  if (sc->checkpoint.file)
    snprintf(w[2].path, NAME_CAP, "%s", sc->checkpoint.file);
  else
    snprintf(w[2].path, NAME_CAP, "%s.ckpt", out);
  snprintf(w[3].path, NAME_CAP, "%s.part", w[2].path);
  char msg[4 * NAME_CAP];
  for (int i = 0; i < 4; i++)
    if ((w[i].key || !named_only) && selm_file_check_writable(w[i].path, w[i].what)) {
      snprintf(msg, sizeof msg, "%s", selm_last_error());
      return refuse(sc, &w[i], msg);
    }

  /* No file is written over another the run uses. The checkpoint may be the one it
   * resumes (it is replaced atomically, after it was read). */
  for (int i = 0; i < 2; i++)
    for (int j = 2; j < 4; j++)
      if (selm_file_same(w[i].path, w[j].path)) {
        snprintf(msg, sizeof msg, "%s: %s would also be %s", w[j].path, w[j].what,
                 w[i].what);
        return refuse(sc, &w[j], msg);
      }
  static const char *const reads[3] = {"the scene file", "the initial snapshot",
                                       "the checkpoint it resumes"};
  const char *r[3] = {sc->file ? sc->file : "", sc->initial.file ? sc->initial.file : "",
                      resume ? resume : ""};
  for (int i = 0; i < 4; i++) {
    const char *hit = NULL;
    for (int j = 0; j < 3 && !hit; j++)
      if (r[j][0] && !(i == 2 && j == 2) && selm_file_same(w[i].path, r[j]))
        hit = reads[j];
    for (int k = 0; k < sc->nstructures && !hit; k++)
      if (sc->structures[k].path && selm_file_same(w[i].path, sc->structures[k].path))
        hit = "a structure file";
    if (hit) {
      snprintf(msg, sizeof msg, "%s: %s would overwrite %s", w[i].path, w[i].what, hit);
      return refuse(sc, &w[i], msg);
    }
  }

  /* Nothing an earlier run left is replaced without --force: its output, the .part a
   * killed run leaves (continued by --resume), or a checkpoint other than the one
   * being resumed. */
  if (force || append) return SELM_OK;
  const named_file *f = NULL;
  const bool own_checkpoint =
      access(w[2].path, F_OK) == 0 && !(resume && selm_file_same(w[2].path, resume));
  if (access(w[0].path, F_OK) == 0) {
    f = &w[0];
    const int status = own_checkpoint ? output_status(w[0].path) : STATUS_UNKNOWN;
    if (status == STATUS_UNFINISHED) /* --force would start it again */
      snprintf(msg, sizeof msg,
               "%s: %s exists, with its checkpoint %s; continue that run with --resume "
               "%s, or choose another name, or pass --force to start again (overwriting "
               "both)",
               f->path, f->what, w[2].path, w[2].path);
    else if (status == STATUS_COMPLETED)
      snprintf(msg, sizeof msg,
               "%s: %s of a completed run exists, with its checkpoint %s; choose another "
               "name, or pass --force to overwrite both (or extend the run: a longer "
               "run.duration with --resume %s)",
               f->path, f->what, w[2].path, w[2].path);
    else
      snprintf(msg, sizeof msg,
               "%s: %s exists; choose another name or pass --force to overwrite it",
               f->path, f->what);
  } else if (access(w[1].path, F_OK) == 0) {
    f = &w[1];
    if (access(w[2].path, F_OK) == 0)
      snprintf(msg, sizeof msg,
               "%s: left by a run that was killed; continue it with --resume %s, or "
               "pass --force to start again",
               f->path, w[2].path);
    else
      snprintf(msg, sizeof msg,
               "%s: left by a run that was killed (without a checkpoint); pass --force "
               "to start again",
               f->path);
  } else if (own_checkpoint) {
    f = &w[2];
    snprintf(msg, sizeof msg,
             "%s: %s of an earlier run exists; continue that run with --resume %s, or "
             "pass --force to start again",
             f->path, f->what, f->path);
  }
  return f ? refuse(sc, f, msg) : SELM_OK;
}

int selm_run_check_files(const selm_scene *sc, const char *output, bool force,
                         const char *resume, bool append) {
  return check_files(sc, output, force, resume, append, false);
}

int selm_run_check_scene_files(const selm_scene *sc) {
  /* a sweep writes its points to its directory, not to these */
  return sc->sweep.parameter ? SELM_OK : check_files(sc, NULL, true, NULL, false, true);
}
