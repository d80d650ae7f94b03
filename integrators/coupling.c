#include "coupling.h"

#include <stdlib.h>
#include <string.h>

#include "error.h"

int selm_coupling_init(selm_coupling *c, selm_structures *st, int kernel_width,
                       selm_fft *fft) {
  memset(c, 0, sizeof *c);
  c->st = st;
  c->fft = fft;
  int rc = selm_kernel_init(&c->kernel, kernel_width);
  if (rc) return rc;
  /* where it pays, spreading and gathering ask for the nodes of a particle a few
   * places ahead (selm_kernel_prefetch) */
  c->ahead = selm_kernel_prefetch_pays(&c->kernel, fft->lat, st->np)
                 ? SELM_KERNEL_PREFETCH_AHEAD
                 : 0;
  c->forces_on = selm_structures_interactions(st) > 0;
  for (size_t i = 0; i < 3 * st->np; i++) c->forces_on |= st->fext[i] != 0;
  const int n1 = fft->lat->n[0];
  c->nslabs = (n1 / c->kernel.support) & ~1;
  if (c->nslabs < 4) c->nslabs = 1; /* fewer than 4: no two slabs could spread at once */
  c->forces = calloc(3 * st->np, sizeof *c->forces);
  c->stencil = malloc(sizeof *c->stencil * st->np);
  c->slab_start = malloc(sizeof *c->slab_start * (size_t)(c->nslabs + 1));
  c->slab_member = malloc(sizeof *c->slab_member * (st->np ? st->np : 1));
  if (!c->forces || !c->stencil || !c->slab_start || !c->slab_member) {
    selm_coupling_free(c);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  return SELM_OK;
}

void selm_coupling_free(selm_coupling *c) {
  free(c->forces);
  free(c->stencil);
  free(c->slab_start);
  free(c->slab_member);
  c->forces = NULL;
  c->stencil = NULL;
  c->slab_start = NULL;
  c->slab_member = NULL;
}

void selm_coupling_gather(selm_coupling *c, const selm_fluid *f, double *V) {
  const size_t np = c->st->np;
#pragma omp parallel for schedule(static) if (np > 256)
  for (size_t j = 0; j < np; j++) {
    if (c->ahead && j + c->ahead < np)
      selm_kernel_prefetch(&c->kernel, &f->lat, &c->stencil[j + c->ahead],
                           &c->stencil[j + c->ahead - 1], c->fft->real, 3, false);
    selm_kernel_interpolate(&c->kernel, &f->lat, &c->stencil[j], c->fft->real, 3,
                            V + 3 * j);
  }
}

/* V = the node field c->fft->real (3 components) interpolated at X. */
static void gather(selm_coupling *c, const selm_fluid *f, double s, const double *X,
                   double *V) {
  selm_coupling_stencils(c, f, s, X);
  selm_coupling_gather(c, f, V);
}

void selm_coupling_stencils(selm_coupling *c, const selm_fluid *f, double s,
                            const double *X) {
  const size_t np = c->st->np;
#pragma omp parallel for schedule(static) if (np > 256)
  for (size_t j = 0; j < np; j++) {
    double Q[3];
    selm_kernel_qcoords(&f->lat, s, X + 3 * j, Q);
    selm_kernel_stencil_at(&c->kernel, &f->lat, Q, &c->stencil[j]);
  }
}

void selm_coupling_clear(selm_coupling *c, const selm_fluid *f) {
  enum { CHUNK = 1 << 14 }; /* doubles: 128 KB */
  const size_t n = 3 * f->lat.nreal;
  double *r = c->fft->real;
#pragma omp parallel for schedule(static) if (n >= 4 * CHUNK)
  for (size_t i = 0; i < n; i += CHUNK)
    memset(r + i, 0, sizeof *r * (n - i < CHUNK ? n - i : CHUNK));
}

/* The particles by slab of their stencils' first x node (a counting sort: each slab
 * keeps index order). Slab b holds the nodes [b n1 / nslabs, (b + 1) n1 / nslabs). */
static void sort_into_slabs(selm_coupling *c, const selm_lattice *lat) {
  const size_t np = c->st->np;
  const int ns = c->nslabs, n1 = lat->n[0];
  size_t *start = c->slab_start;
  memset(start, 0, sizeof *start * (size_t)(ns + 1));
  for (size_t j = 0; j < np; j++) start[(long)c->stencil[j].node[0][0] * ns / n1 + 1]++;
  for (int b = 0; b < ns; b++) start[b + 1] += start[b];
  for (size_t j = 0; j < np; j++) {
    const int b = (int)((long)c->stencil[j].node[0][0] * ns / n1);
    c->slab_member[start[b]++] = j;
  }
  for (int b = ns; b > 0; b--) start[b] = start[b - 1]; /* back to the slabs' starts */
  start[0] = 0;
}

static void spread_slab(selm_coupling *c, const selm_lattice *lat, const double *F,
                        double sign, int b) {
  const size_t lo = c->slab_start[b], hi = c->slab_start[b + 1];
  for (size_t k = lo; k < hi; k++) {
    const size_t j = c->slab_member[k];
    if (c->ahead && k + c->ahead < hi)
      selm_kernel_prefetch(&c->kernel, lat, &c->stencil[c->slab_member[k + c->ahead]],
                           &c->stencil[c->slab_member[k + c->ahead - 1]], c->fft->real, 3,
                           true);
    const double G[3] = {sign * F[3 * j], sign * F[3 * j + 1], sign * F[3 * j + 2]};
    selm_kernel_spread(&c->kernel, lat, &c->stencil[j], G, 3, c->fft->real);
  }
}

void selm_coupling_spread(selm_coupling *c, const selm_fluid *f, const double *F,
                          double sign) {
  sort_into_slabs(c, &f->lat);
  const int ns = c->nslabs;
  for (int parity = 0; parity < (ns > 1 ? 2 : 1); parity++) {
#pragma omp parallel for schedule(dynamic) if (ns > 1 && c->st->np > 256)
    for (int b = parity; b < ns; b += 2) spread_slab(c, &f->lat, F, sign, b);
  }
}

/* The field (3 components of a half spectrum) on the nodes, then at the particles. */
static void interpolate(selm_coupling *c, const selm_fluid *f, double s,
                        const double complex *field, const double *X, double *V) {
  selm_fft_backward(c->fft, field, 3);
  gather(c, f, s, X, V);
}

void selm_coupling_interpolate(selm_coupling *c, const selm_fluid *f, double s,
                               const double complex *field, const double *X, double *V) {
  interpolate(c, f, s, field, X, V);
}

int selm_coupling_forces(selm_coupling *c, const selm_fluid *f, double s,
                         const double *X) {
  c->violation.hit = false;
  return selm_structures_forces(c->st, &f->lat, s, X, c->forces, c->energy, c->virial,
                                &c->violation);
}

int selm_coupling_rhs(selm_coupling *c, const selm_fluid *f, double t,
                      const double complex *w, const double *X, double *Xdot,
                      double complex *wdot) {
  const double s = selm_fluid_strain(f, t), rate = selm_shear_rate(&f->shear, t);
  const size_t np = c->st->np;
  interpolate(c, f, s, w, X, Xdot);
  for (size_t j = 0; j < np; j++) Xdot[3 * j] += rate * X[3 * j + 2]; /* U */
  if (!c->forces_on) return SELM_OK;
  const int rc = selm_coupling_forces(c, f, s, X);
  if (rc) return rc;
  /* Lambda F on the nodes (the stencils of the interpolation above), then P f / rho */
  selm_coupling_clear(c, f);
  selm_coupling_spread(c, f, c->forces, 1.0);
  selm_fft_forward_unscaled(c->fft, 3); /* its N^{-1/2} folded into the scale */
  selm_fluid_add_projected(f, s, c->fft->spec, c->fft->norm / f->rho, wdot);
  return SELM_OK;
}
