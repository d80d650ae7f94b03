#include "initial.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "h5io.h"

static int from_snapshot(const selm_scene *sc, selm_fluid *f, selm_fft *fft, double t0,
                         double complex *w) {
  const selm_lattice *lat = &f->lat;
  const hsize_t dims[4] = {3, (hsize_t)lat->n[0], (hsize_t)lat->n[1], (hsize_t)lat->n[2]};
  double *frame = malloc(sizeof *frame * 3 * lat->nreal);
  if (!frame) return selm_fail(SELM_ENOMEM, "out of memory");
  hsize_t index = 0;
  double strain = 0;
  int rc = selm_h5_read_last_frame(sc->initial.file, "/fields/velocity", 4, dims, frame,
                                   &index);
  if (!rc)
    rc = selm_h5_read_element(sc->initial.file, "/fields/strain_lattice", index, &strain);
  if (rc) {
    free(frame);
    return selm_scene_error(sc, "initial.file", "%s", selm_last_error());
  }
  /* The snapshot is a field on the q-lattice at its strain; it seeds this run only if
   * the lattice maps to the same lab points, i.e. at the same strain. */
  const double s0 = selm_fluid_strain(f, t0);
  if (fabs(strain - s0) > 1e-12) {
    free(frame);
    return selm_scene_error(sc, "initial.file",
                            "the snapshot's lattice strain %.6g differs from this run's "
                            "initial strain %.6g",
                            strain, s0);
  }
  selm_lattice_from_xyz(lat, frame, fft->real, 3);
  free(frame);
  selm_fft_forward(fft, 3);
  memcpy(w, fft->spec, sizeof *w * 3 * lat->nspec);
  return SELM_OK;
}

/* The scene key behind each kind of initial field (at rest: the shear's start). */
static const char *const initial_key[] = {
    [SELM_INIT_ZERO] = "shear.start",
    [SELM_INIT_MODES] = "initial.modes",
    [SELM_INIT_SNAPSHOT] = "initial.file",
};

int selm_initial_fluid(const selm_scene *sc, selm_fluid *f, selm_fft *fft, double t0,
                       double complex *w) {
  memset(w, 0, sizeof *w * 3 * f->lat.nspec);
  switch (sc->initial.kind) {
  case SELM_INIT_ZERO:
    break;
  case SELM_INIT_MODES:
    for (int i = 0; i < sc->initial.nmodes; i++) {
      const selm_scene_mode *md = &sc->initial.modes[i];
      double complex a[3];
      for (int c = 0; c < 3; c++) a[c] = md->amplitude[c] * cexp(I * md->phase);
      selm_fluid_add_mode(f, w, md->m, a);
    }
    break;
  case SELM_INIT_SNAPSHOT: {
    int rc = from_snapshot(sc, f, fft, t0, w);
    if (rc) return rc;
    break;
  }
  }
  if (sc->start_at_rest) selm_fluid_add_rest(f, t0, w);
  selm_fluid_project(f, selm_fluid_strain(f, t0), w);
  /* A field whose energy overflows a double (modes of amplitude 1e200; a snapshot
   * written by a run that blew up) would fail in the first step as "not finite";
   * refuse it here, where the scene's key can be named. */
  const double energy = selm_fluid_kinetic_energy(f, w);
  if (!isfinite(energy))
    return selm_scene_error(sc, initial_key[sc->initial.kind],
                            "the initial fluid velocity's kinetic energy is %g: not "
                            "finite (an amplitude too large for a double, or a NaN)",
                            energy);
  return SELM_OK;
}
