#include "h5io.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"

static void quiet_hdf5(void) {
  /* selm reports its own errors; HDF5's stack dumps would only add noise. */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

int selm_h5_check_writable(const char *path, bool force) {
  if (!force && access(path, F_OK) == 0)
    return selm_fail(SELM_EINVAL,
                     "%s: the output file exists; choose another name or pass --force to "
                     "overwrite it",
                     path);
  return SELM_OK;
}

static void free_names(selm_h5 *h) {
  free(h->path);
  free(h->part);
  h->path = h->part = NULL;
}

/* h->path = path and h->part = path.part, or SELM_ENOMEM with neither. */
static int names(selm_h5 *h, const char *path) {
  h->path = strdup(path);
  h->part = malloc(strlen(path) + 6);
  if (!h->path || !h->part) {
    free_names(h);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  sprintf(h->part, "%s.part", path);
  return SELM_OK;
}

int selm_h5_create(selm_h5 *h, const char *path, bool force) {
  quiet_hdf5();
  memset(h, 0, sizeof *h);
  h->file = H5I_INVALID_HID;
  int rc = selm_h5_check_writable(path, force);
  if (rc) return rc;
  if ((rc = names(h, path))) return rc;
  /* Without force, not over a .part another run may have created meanwhile. */
  h->file =
      H5Fcreate(h->part, force ? H5F_ACC_TRUNC : H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
  if (h->file < 0) {
    free_names(h);
    return selm_fail(
        SELM_EIO,
        "%s.part: cannot create the file (HDF5 could not: no space or no permission?)",
        path);
  }
  return SELM_OK;
}

int selm_h5_flush(selm_h5 *h) {
  if (H5Fflush(h->file, H5F_SCOPE_GLOBAL) < 0)
    return selm_fail(SELM_EIO, "%s: flush failed", h->part);
  return SELM_OK;
}

int selm_h5_close(selm_h5 *h, selm_h5_end end) {
  int rc = SELM_OK;
  if (h->file >= 0 && H5Fclose(h->file) < 0)
    rc = selm_fail(SELM_EIO, "%s: close failed", h->part);
  h->file = H5I_INVALID_HID;
  if (h->part) {
    if (end == SELM_H5_DELETE) {
      unlink(h->part);
    } else if (end == SELM_H5_RENAME && !rc && rename(h->part, h->path)) {
      rc = selm_fail(SELM_EIO, "%s: cannot rename to %s: %s", h->part, h->path,
                     strerror(errno));
    } /* else (SELM_H5_LEAVE, or a failed close) the .part stays as it is */
  }
  free(h->path);
  free(h->part);
  h->path = h->part = NULL;
  return rc;
}

int selm_h5_group(selm_h5 *h, const char *path) {
  if (H5Lexists(h->file, path, H5P_DEFAULT) > 0) return SELM_OK; /* a continued file */
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t g = H5Gcreate2(h->file, path, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (g < 0) return selm_fail(SELM_EIO, "%s: cannot create group %s", h->part, path);
  H5Gclose(g);
  return SELM_OK;
}

/* Write an attribute of type and space on obj. */
static int write_attr(selm_h5 *h, const char *obj, const char *name, hid_t type,
                      hid_t space, const void *data) {
  int rc = SELM_OK;
  if (H5Aexists_by_name(h->file, obj, name, H5P_DEFAULT) > 0)
    H5Adelete_by_name(h->file, obj, name, H5P_DEFAULT);
  hid_t a = H5Acreate_by_name(h->file, obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT,
                              H5P_DEFAULT);
  if (a < 0 || H5Awrite(a, type, data) < 0)
    rc = selm_fail(SELM_EIO, "%s: cannot write attribute %s on %s", h->part, name, obj);
  if (a >= 0) H5Aclose(a);
  return rc;
}

int selm_h5_attr_string(selm_h5 *h, const char *obj, const char *name,
                        const char *value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, strlen(value) + 1);
  H5Tset_cset(type, H5T_CSET_UTF8);
  hid_t space = H5Screate(H5S_SCALAR);
  int rc = write_attr(h, obj, name, type, space, value);
  H5Sclose(space);
  H5Tclose(type);
  return rc;
}

/* A UTF-8 string dataset: one string of `size` bytes (n < 0: scalar), or n
 * variable-length ones (size 0); buf as H5Dwrite takes it. */
static int string_dataset(selm_h5 *h, const char *path, size_t size, long n,
                          const void *buf) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, size ? size : H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hsize_t dims[1] = {n < 0 ? 1 : (hsize_t)n};
  hid_t space = n < 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, NULL);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t d = H5Dcreate2(h->file, path, type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  int rc = SELM_OK;
  if (d < 0 || (n != 0 && H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0))
    rc = selm_fail(SELM_EIO, "%s: cannot write dataset %s", h->part, path);
  if (d >= 0) H5Dclose(d);
  H5Pclose(lcpl);
  H5Sclose(space);
  H5Tclose(type);
  return rc;
}

int selm_h5_dataset_string(selm_h5 *h, const char *path, const char *value) {
  return string_dataset(h, path, strlen(value) + 1, -1, value);
}

int selm_h5_dataset_strings(selm_h5 *h, const char *path, const char *const *values,
                            size_t n) {
  return string_dataset(h, path, 0, (long)n, values);
}

static int attr_vector(selm_h5 *h, const char *obj, const char *name, hid_t type,
                       const void *v, int n) {
  hsize_t dims[1] = {(hsize_t)n};
  hid_t space = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, NULL);
  int rc = write_attr(h, obj, name, type, space, v);
  H5Sclose(space);
  return rc;
}

int selm_h5_attr_double(selm_h5 *h, const char *obj, const char *name, double value) {
  return attr_vector(h, obj, name, H5T_NATIVE_DOUBLE, &value, 1);
}

int selm_h5_attr_long(selm_h5 *h, const char *obj, const char *name, long value) {
  return attr_vector(h, obj, name, H5T_NATIVE_LONG, &value, 1);
}

int selm_h5_attr_doubles(selm_h5 *h, const char *obj, const char *name, const double *v,
                         int n) {
  return attr_vector(h, obj, name, H5T_NATIVE_DOUBLE, v, n);
}

int selm_h5_attr_ints(selm_h5 *h, const char *obj, const char *name, const int *v,
                      int n) {
  return attr_vector(h, obj, name, H5T_NATIVE_INT, v, n);
}

/* An empty extendable dataset of frames with the given frame shape. */
static hid_t create_extendable(hid_t file, const char *path, int rank,
                               const hsize_t *dims, hsize_t chunk_frames) {
  hsize_t cur[7] = {0}, max[7] = {H5S_UNLIMITED}, chunk[7] = {chunk_frames};
  for (int i = 0; i < rank; i++) {
    cur[i + 1] = max[i + 1] = chunk[i + 1] = dims[i];
  }
  hid_t space = H5Screate_simple(rank + 1, cur, max);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, rank + 1, chunk);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t d = H5Dcreate2(file, path, H5T_NATIVE_DOUBLE, space, lcpl, dcpl, H5P_DEFAULT);
  H5Pclose(lcpl);
  H5Pclose(dcpl);
  H5Sclose(space);
  return d;
}

/* Append one frame at index n of an extendable dataset. */
static int append_frame(hid_t d, int rank, const hsize_t *dims, hsize_t n,
                        const double *data) {
  hsize_t size[7] = {n + 1}, start[7] = {n}, count[7] = {1};
  for (int i = 0; i < rank; i++) {
    size[i + 1] = count[i + 1] = dims[i];
    start[i + 1] = 0;
  }
  if (H5Dset_extent(d, size) < 0) return -1;
  hid_t fs = H5Dget_space(d);
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
  hid_t ms = H5Screate_simple(rank + 1, count, NULL);
  herr_t e = H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, data);
  H5Sclose(ms);
  H5Sclose(fs);
  return e < 0 ? -1 : 0;
}

int selm_h5_series_open(selm_h5 *h, const char *group, int ncol,
                        const char *const names[], const char *const units[],
                        selm_h5_series *s) {
  memset(s, 0, sizeof *s);
  int rc = selm_h5_group(h, group);
  if (rc) return rc;
  s->dsets = calloc((size_t)ncol, sizeof *s->dsets);
  if (!s->dsets) return selm_fail(SELM_ENOMEM, "out of memory");
  s->ncol = ncol;
  for (int i = 0; i < ncol; i++) {
    char path[256];
    snprintf(path, sizeof path, "%s/%s", group, names[i]);
    s->dsets[i] = create_extendable(h->file, path, 0, NULL, 1024);
    if (s->dsets[i] < 0) {
      s->ncol = i;
      selm_h5_series_close(s);
      return selm_fail(SELM_EIO, "%s: cannot create dataset %s", h->part, path);
    }
    if (units && units[i] && (rc = selm_h5_attr_string(h, path, "units", units[i]))) {
      s->ncol = i + 1;
      selm_h5_series_close(s);
      return rc;
    }
  }
  return SELM_OK;
}

int selm_h5_series_append(selm_h5_series *s, const double *row) {
  for (int i = 0; i < s->ncol; i++)
    if (append_frame(s->dsets[i], 0, NULL, s->nrows, &row[i]))
      return selm_fail(SELM_EIO, "cannot append to a time series");
  s->nrows++;
  return SELM_OK;
}

void selm_h5_series_close(selm_h5_series *s) {
  for (int i = 0; i < s->ncol; i++)
    if (s->dsets[i] >= 0) H5Dclose(s->dsets[i]);
  free(s->dsets);
  memset(s, 0, sizeof *s);
}

int selm_h5_frames_open(selm_h5 *h, const char *path, int rank, const hsize_t *dims,
                        selm_h5_frames *f) {
  memset(f, 0, sizeof *f);
  f->rank = rank;
  for (int i = 0; i < rank; i++) f->dims[i] = dims[i];
  f->dset = create_extendable(h->file, path, rank, dims, 1);
  if (f->dset < 0)
    return selm_fail(SELM_EIO, "%s: cannot create dataset %s", h->part, path);
  return SELM_OK;
}

int selm_h5_frames_append(selm_h5_frames *f, const double *frame) {
  if (append_frame(f->dset, f->rank, f->dims, f->nframes, frame))
    return selm_fail(SELM_EIO, "cannot append a frame");
  f->nframes++;
  return SELM_OK;
}

void selm_h5_frames_close(selm_h5_frames *f) {
  if (f->dset > 0) H5Dclose(f->dset);
  f->dset = 0;
}

int selm_h5_read_last_frame(const char *path, const char *dset, int rank,
                            const hsize_t *dims, double *frame, hsize_t *index) {
  quiet_hdf5();
  int rc = SELM_OK;
  hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return selm_fail(SELM_EIO, "%s: not an HDF5 file", path);
  hid_t d = H5Dopen2(file, dset, H5P_DEFAULT);
  if (d < 0) {
    H5Fclose(file);
    return selm_fail(SELM_EIO, "%s: has no dataset %s", path, dset);
  }
  hid_t fs = H5Dget_space(d);
  hsize_t have[7];
  const int r = H5Sget_simple_extent_ndims(fs);
  if (r != rank + 1) {
    rc = selm_fail(SELM_EIO, "%s: %s has rank %d, expected %d", path, dset, r, rank + 1);
  } else {
    H5Sget_simple_extent_dims(fs, have, NULL);
    for (int i = 0; i < rank && !rc; i++)
      if (have[i + 1] != dims[i])
        rc = selm_fail(SELM_EIO, "%s: %s frame dimension %d is %llu, expected %llu", path,
                       dset, i, (unsigned long long)have[i + 1],
                       (unsigned long long)dims[i]);
    if (!rc && have[0] == 0) rc = selm_fail(SELM_EIO, "%s: %s has no frames", path, dset);
  }
  if (!rc) {
    hsize_t start[7] = {have[0] - 1}, count[7] = {1};
    for (int i = 0; i < rank; i++) count[i + 1] = dims[i];
    H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
    hid_t ms = H5Screate_simple(rank + 1, count, NULL);
    if (H5Dread(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, frame) < 0)
      rc = selm_fail(SELM_EIO, "%s: cannot read %s", path, dset);
    H5Sclose(ms);
    *index = have[0] - 1;
  }
  H5Sclose(fs);
  H5Dclose(d);
  H5Fclose(file);
  return rc;
}

int selm_h5_read_element(const char *path, const char *dset, hsize_t index,
                         double *value) {
  quiet_hdf5();
  hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return selm_fail(SELM_EIO, "%s: not an HDF5 file", path);
  int rc = SELM_OK;
  hid_t d = H5Dopen2(file, dset, H5P_DEFAULT);
  if (d < 0) {
    rc = selm_fail(SELM_EIO, "%s: has no dataset %s", path, dset);
  } else {
    hid_t fs = H5Dget_space(d);
    hsize_t one = 1;
    if (H5Sselect_hyperslab(fs, H5S_SELECT_SET, &index, NULL, &one, NULL) < 0) {
      rc = selm_fail(SELM_EIO, "%s: %s has no element %llu", path, dset,
                     (unsigned long long)index);
    } else {
      hid_t ms = H5Screate_simple(1, &one, NULL);
      if (H5Dread(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, value) < 0)
        rc = selm_fail(SELM_EIO, "%s: cannot read %s", path, dset);
      H5Sclose(ms);
    }
    H5Sclose(fs);
    H5Dclose(d);
  }
  H5Fclose(file);
  return rc;
}

int selm_h5_dataset_doubles(selm_h5 *h, const char *path, const double *v, size_t n) {
  const hsize_t dims[1] = {n};
  hid_t space = H5Screate_simple(1, dims, NULL);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t d =
      H5Dcreate2(h->file, path, H5T_NATIVE_DOUBLE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  int rc = SELM_OK;
  if (d < 0 || H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0)
    rc = selm_fail(SELM_EIO, "%s: cannot write dataset %s", h->part, path);
  if (d >= 0) H5Dclose(d);
  H5Pclose(lcpl);
  H5Sclose(space);
  return rc;
}

int selm_h5_open_read(const char *path, hid_t *file) {
  quiet_hdf5();
  *file = H5I_INVALID_HID;
  if (access(path, R_OK)) return selm_fail(SELM_EIO, "%s: %s", path, strerror(errno));
  *file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (*file < 0) return selm_fail(SELM_EIO, "%s: cannot open as an HDF5 file", path);
  return SELM_OK;
}

int selm_h5_read_doubles(hid_t file, const char *path, double *v, size_t n) {
  hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return selm_fail(SELM_EIO, "no dataset %s", path);
  hid_t sp = H5Dget_space(d);
  const hssize_t have = H5Sget_simple_extent_npoints(sp);
  int rc = SELM_OK;
  if (have != (hssize_t)n)
    rc = selm_fail(SELM_EIO, "dataset %s has %lld values, expected %zu", path,
                   (long long)have, n);
  else if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0)
    rc = selm_fail(SELM_EIO, "cannot read dataset %s", path);
  H5Sclose(sp);
  H5Dclose(d);
  return rc;
}

/* An attribute of exactly n values of type (1 for a scalar), read into v: a count
 * that differs is an error, so a scalar read never overruns on an array attribute. */
static int read_attr(hid_t file, const char *obj, const char *name, hid_t type, void *v,
                     size_t n) {
  hid_t a = H5Aopen_by_name(file, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return selm_fail(SELM_EIO, "no attribute %s on %s", name, obj);
  hid_t sp = H5Aget_space(a);
  const hssize_t m = H5Sget_simple_extent_npoints(sp);
  H5Sclose(sp);
  int rc = m == (hssize_t)n
               ? SELM_OK
               : selm_fail(SELM_EIO, "attribute %s on %s has %lld values, not %zu", name,
                           obj, (long long)m, n);
  if (!rc && H5Aread(a, type, v) < 0)
    rc = selm_fail(SELM_EIO, "cannot read attribute %s", name);
  H5Aclose(a);
  return rc;
}

int selm_h5_read_attr_double(hid_t file, const char *obj, const char *name, double *v) {
  return read_attr(file, obj, name, H5T_NATIVE_DOUBLE, v, 1);
}

int selm_h5_read_attr_doubles(hid_t file, const char *obj, const char *name, double *v,
                              size_t n) {
  return read_attr(file, obj, name, H5T_NATIVE_DOUBLE, v, n);
}

int selm_h5_read_attr_long(hid_t file, const char *obj, const char *name, long *v) {
  return read_attr(file, obj, name, H5T_NATIVE_LONG, v, 1);
}

int selm_h5_read_string(hid_t file, const char *path, char **v) {
  *v = NULL;
  hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return selm_fail(SELM_EIO, "no dataset %s", path);
  hid_t t = H5Dget_type(d);
  const size_t n = H5Tget_size(t);
  int rc = SELM_OK;
  if (H5Tget_class(t) != H5T_STRING || H5Tis_variable_str(t) > 0)
    rc = selm_fail(SELM_EIO, "dataset %s is not a fixed-length string", path);
  else if (!(*v = calloc(n + 1, 1)))
    rc = selm_fail(SELM_ENOMEM, "out of memory");
  else if (H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, *v) < 0)
    rc = selm_fail(SELM_EIO, "cannot read dataset %s", path);
  H5Tclose(t);
  H5Dclose(d);
  if (rc) {
    free(*v);
    *v = NULL;
  }
  return rc;
}

bool selm_h5_exists(hid_t file, const char *path) {
  if (!path[0]) return false;
  char part[1024];
  snprintf(part, sizeof part, "%s", path);
  for (char *p = strchr(part + 1, '/');; p = strchr(p + 1, '/')) {
    if (p) *p = '\0';
    if (H5Lexists(file, part, H5P_DEFAULT) <= 0) return false;
    if (!p) return true;
    *p = '/';
  }
}

bool selm_h5_attr_exists(hid_t file, const char *path, const char *name) {
  return selm_h5_exists(file, path) &&
         H5Aexists_by_name(file, path, name, H5P_DEFAULT) > 0;
}

int selm_h5_read_column(hid_t file, const char *path, double **v, size_t *n) {
  *v = NULL;
  *n = 0;
  hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return selm_fail(SELM_EIO, "cannot open dataset %s", path);
  hid_t sp = H5Dget_space(d);
  const hssize_t have = H5Sget_simple_extent_npoints(sp);
  int rc = SELM_OK;
  if (have < 0 || H5Sget_simple_extent_ndims(sp) != 1)
    rc = selm_fail(SELM_EIO, "dataset %s is not one column", path);
  else if (have > 0 && !(*v = malloc((size_t)have * sizeof **v)))
    rc = selm_fail(SELM_ENOMEM, "out of memory");
  else if (have > 0 &&
           H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, *v) < 0)
    rc = selm_fail(SELM_EIO, "cannot read dataset %s", path);
  if (rc) {
    free(*v);
    *v = NULL;
  } else {
    *n = (size_t)have;
  }
  H5Sclose(sp);
  H5Dclose(d);
  return rc;
}

int selm_h5_read_attr_string(hid_t file, const char *obj, const char *name, char **v) {
  *v = NULL;
  hid_t a = H5Aopen_by_name(file, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return selm_fail(SELM_EIO, "no attribute %s on %s", name, obj);
  hid_t t = H5Aget_type(a);
  const size_t n = H5Tget_size(t);
  int rc = SELM_OK;
  *v = calloc(n + 1, 1);
  if (!*v)
    rc = selm_fail(SELM_ENOMEM, "out of memory");
  else if (H5Tget_class(t) != H5T_STRING || H5Tis_variable_str(t) > 0 ||
           H5Aread(a, t, *v) < 0)
    rc = selm_fail(SELM_EIO, "attribute %s is not a fixed-length string", name);
  H5Tclose(t);
  H5Aclose(a);
  if (rc) {
    free(*v);
    *v = NULL;
  }
  return rc;
}

int selm_h5_open_append(selm_h5 *h, const char *path) {
  quiet_hdf5();
  memset(h, 0, sizeof *h);
  h->file = H5I_INVALID_HID;
  int rc = names(h, path);
  if (rc) return rc;
  const bool moved = access(path, F_OK) == 0;
  if (moved && rename(path, h->part)) {
    rc = selm_fail(SELM_EIO, "%s: cannot reopen: %s", path, strerror(errno));
    free_names(h);
    return rc;
  }
  h->file = H5Fopen(h->part, H5F_ACC_RDWR, H5P_DEFAULT);
  if (h->file < 0) {
    /* the earlier output goes back under its own name, as it was */
    if (moved && rename(h->part, path)) {
      rc = selm_fail(SELM_EIO,
                     "%s: the earlier output cannot be reopened, and is left as %s: %s",
                     path, h->part, strerror(errno));
      free_names(h);
      return rc;
    }
    free_names(h);
    return selm_fail(SELM_EIO,
                     "%s: the earlier output cannot be reopened to continue it (a run "
                     "killed while writing may leave it damaged); write the continuation "
                     "to another file with -o",
                     path);
  }
  return SELM_OK;
}

/* Open dataset path and shrink its first dimension to n. */
static hid_t reopen_truncated(hid_t file, const char *path, hsize_t n, int *rank,
                              hsize_t *dims) {
  hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return d;
  hid_t sp = H5Dget_space(d);
  hsize_t cur[7];
  *rank = sp < 0 ? -1 : H5Sget_simple_extent_ndims(sp);
  const bool read =
      *rank >= 1 && *rank <= 7 && H5Sget_simple_extent_dims(sp, cur, NULL) >= 0;
  if (sp >= 0) H5Sclose(sp);
  if (!read) { /* not one of ours: no dataset selm writes has rank above 3 */
    H5Dclose(d);
    return H5I_INVALID_HID;
  }
  if (cur[0] < n) n = cur[0];
  cur[0] = n;
  if (H5Dset_extent(d, cur) < 0) {
    H5Dclose(d);
    return H5I_INVALID_HID;
  }
  for (int i = 1; i < *rank; i++) dims[i - 1] = cur[i];
  return d;
}

int selm_h5_series_reopen(selm_h5 *h, const char *group, int ncol,
                          const char *const names[], hsize_t rows, selm_h5_series *s) {
  memset(s, 0, sizeof *s);
  s->dsets = calloc((size_t)ncol, sizeof *s->dsets);
  if (!s->dsets) return selm_fail(SELM_ENOMEM, "out of memory");
  for (int i = 0; i < ncol; i++) {
    char path[256];
    int rank;
    hsize_t dims[6];
    snprintf(path, sizeof path, "%s/%s", group, names[i]);
    s->dsets[i] = reopen_truncated(h->file, path, rows, &rank, dims);
    s->ncol = i + 1;
    if (s->dsets[i] < 0) {
      s->ncol = i;
      selm_h5_series_close(s);
      return selm_fail(SELM_EIO, "%s: cannot continue %s", h->part, path);
    }
  }
  s->nrows = rows;
  return SELM_OK;
}

int selm_h5_frames_reopen(selm_h5 *h, const char *path, hsize_t frames,
                          selm_h5_frames *f) {
  memset(f, 0, sizeof *f);
  f->dset = reopen_truncated(h->file, path, frames, &f->rank, f->dims);
  if (f->dset < 0) return selm_fail(SELM_EIO, "%s: cannot continue %s", h->part, path);
  f->rank -= 1;
  f->nframes = frames;
  return SELM_OK;
}
