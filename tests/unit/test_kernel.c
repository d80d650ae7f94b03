/* The Peskin 4-point kernel and the coupling operators (DESIGN.md §4, Appendix B):
 * the moment conditions of phi, Gamma = Lambda^T to roundoff at random positions and
 * strains (also for kernels straddling the periodic and Lees-Edwards boundaries, and
 * wider kernels), a constant field interpolated exactly, the stencils' weights against
 * phi and interpolation against the direct sum over the nodes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "kernel.h"
#include "testing.h"

static double urand(void) {
  return (double)rand() / RAND_MAX;
}

static void check_moments(void) {
  double worst[5] = {0};
  for (int k = 0; k < 1000; k++) {
    const double r = urand();
    double s0 = 0, s1 = 0, even = 0, odd = 0, sq = 0;
    for (int j = -3; j <= 3; j++) {
      const double p = selm_kernel_phi(r - j);
      s0 += p;
      s1 += (r - j) * p;
      sq += p * p;
      if (j % 2 == 0)
        even += p;
      else
        odd += p;
    }
    worst[0] = fmax(worst[0], fabs(s0 - 1));
    worst[1] = fmax(worst[1], fabs(s1));
    worst[2] = fmax(worst[2], fabs(even - 0.5));
    worst[3] = fmax(worst[3], fabs(odd - 0.5));
    worst[4] = fmax(worst[4], fabs(sq - 3.0 / 8));
  }
  printf("phi moments: |sum - 1| %.1e, |sum r phi| %.1e, |even - 1/2| %.1e, |odd - 1/2| "
         "%.1e, "
         "|sum phi^2 - 3/8| %.1e\n",
         worst[0], worst[1], worst[2], worst[3], worst[4]);
  for (int i = 0; i < 5; i++)
    CHECK(worst[i] < 1e-14, "moment condition %d fails by %.3e", i, worst[i]);
  CHECK(selm_kernel_phi(2.0) == 0 && selm_kernel_phi(-2.5) == 0,
        "phi has support |r| < 2");
}

/* The tests' 12 x 10 x 12 lattice (dx = 0.7), a kernel of the width and, in *w, a
 * random 3-component node field on it (malloc'ed). */
static int test_setup(int width, selm_lattice *lat, selm_kernel *k, double **w) {
  const int n[3] = {12, 10, 12};
  REQUIRE_OK(selm_lattice_init(lat, n, 0.7));
  REQUIRE_OK(selm_kernel_init(k, width));
  *w = malloc(sizeof **w * 3 * lat->nreal);
  for (size_t i = 0; i < 3 * lat->nreal; i++) (*w)[i] = 2 * urand() - 1;
  return 0;
}

/* <Gamma w, F> = <w, Lambda F> dx^3, and a constant field interpolates exactly. */
static int check_adjoint(int width) {
  selm_lattice lat;
  selm_kernel k;
  double *w;
  REQUIRE_OK(test_setup(width, &lat, &k, &w));
  double *f = calloc(3 * lat.nreal, sizeof *f);
  const int np = 40;
  double X[3 * 40], F[3 * 40], V[3 * 40];
  const double s = urand() - 0.5;
  for (int j = 0; j < np; j++)
    for (int c = 0; c < 3; c++) {
      /* some particles straddle the boundaries, some sit outside the primary cell */
      const double u = urand();
      X[3 * j + c] = j % 3 == 0 ? (u - 0.5) * 2 * lat.dx : (3 * u - 1) * lat.len[c];
      F[3 * j + c] = 2 * urand() - 1;
    }
  double lhs = 0, rhs = 0, cst = 0, scale = 0;
  const double one[3] = {1.0, -2.0, 0.5};
  double *ones = malloc(sizeof *ones * 3 * lat.nreal);
  for (int c = 0; c < 3; c++)
    for (size_t i = 0; i < lat.nreal; i++) ones[c * lat.nreal + i] = one[c];
  for (int j = 0; j < np; j++) {
    double Q[3], c1[3];
    selm_kernel_stencil st;
    selm_kernel_qcoords(&lat, s, X + 3 * j, Q);
    selm_kernel_stencil_at(&k, &lat, Q, &st);
    selm_kernel_interpolate(&k, &lat, &st, w, 3, V + 3 * j);
    selm_kernel_spread(&k, &lat, &st, F + 3 * j, 3, f);
    selm_kernel_interpolate(&k, &lat, &st, ones, 3, c1);
    for (int c = 0; c < 3; c++) {
      lhs += V[3 * j + c] * F[3 * j + c];
      cst = fmax(cst, fabs(c1[c] - one[c]));
    }
  }
  for (size_t i = 0; i < 3 * lat.nreal; i++) {
    rhs += w[i] * f[i];
    scale += fabs(w[i] * f[i]);
  }
  rhs *= lat.dx * lat.dx * lat.dx;
  scale *= lat.dx * lat.dx * lat.dx;
  printf(
      "width %d dx, strain %+.3f: |<Gamma w,F> - <w,Lambda F>| / scale = %.1e; constant "
      "field error %.1e\n",
      width, s, fabs(lhs - rhs) / scale, cst);
  CHECK(fabs(lhs - rhs) <= 1e-14 * scale, "Gamma is not the adjoint of Lambda: %.3e",
        fabs(lhs - rhs) / scale);
  CHECK(cst < 1e-14, "a constant field interpolates with error %.3e", cst);
  /* Lees-Edwards images share q-coordinates: X and (X1 + sL + L1, X2 - L2, X3 + L3) */
  double Qa[3], Qb[3],
      Xb[3] = {X[0] + s * lat.len[2] + lat.len[0], X[1] - lat.len[1], X[2] + lat.len[2]};
  selm_kernel_qcoords(&lat, s, X, Qa);
  selm_kernel_qcoords(&lat, s, Xb, Qb);
  double dq = 0;
  for (int c = 0; c < 3; c++) {
    double d = fabs(Qa[c] - Qb[c]);
    dq = fmax(dq, fmin(d, lat.len[c] - d));
  }
  CHECK(dq < 1e-12, "a Lees-Edwards image has other q-coordinates (%.3e)", dq);
  free(w);
  free(f);
  free(ones);
  return 0;
}

/* The stencil's weights are phi at its nodes (the width-1 closed form too, on a node
 * and just below the next), and interpolation equals the direct sum over the nodes
 * (rows inside the lattice and rows wrapping around its y boundary). */
static int check_stencil(int width) {
  selm_lattice lat;
  selm_kernel k;
  double *w;
  REQUIRE_OK(test_setup(width, &lat, &k, &w));
  const double a = width, dx = lat.dx;
  double werr = 0, verr = 0;
  for (int rep = 0; rep < 60; rep++) {
    double Q[3];
    for (int c = 0; c < 3; c++) Q[c] = urand() * lat.len[c];
    if (rep == 0) Q[1] = 0.0;                  /* on a node, f = 0 exactly (wraps) */
    if (rep == 1) Q[1] = nextafter(4 * dx, 0); /* just below one */
    if (rep == 2) Q[1] = 0.3 * dx;             /* wraps, between nodes */
    selm_kernel_stencil st;
    selm_kernel_stencil_at(&k, &lat, Q, &st);
    int first[3];
    for (int c = 0; c < 3; c++) {
      first[c] = (int)floor(Q[c] / dx) - 2 * width + 1;
      for (int i = 0; i < k.support; i++) {
        CHECK(st.node[c][i] == selm_lattice_wrap(first[c] + i, lat.n[c]),
              "stencil node %d of direction %d", i, c);
        const double phi = selm_kernel_phi((Q[c] / dx - (first[c] + i)) / a);
        werr = fmax(werr, fabs(st.w[c][i] * a * dx - phi));
      }
    }
    double V[3], D[3] = {0, 0, 0};
    selm_kernel_interpolate(&k, &lat, &st, w, 3, V);
    for (int i = 0; i < k.support; i++)
      for (int j = 0; j < k.support; j++)
        for (int l = 0; l < k.support; l++) {
          const size_t idx =
              selm_lattice_real_index(&lat, st.node[0][i], st.node[1][j], st.node[2][l]);
          const double wt = st.w[0][i] * st.w[1][j] * st.w[2][l] * dx * dx * dx;
          for (int c = 0; c < 3; c++) D[c] += wt * w[c * lat.nreal + idx];
        }
    for (int c = 0; c < 3; c++) verr = fmax(verr, fabs(V[c] - D[c]));
  }
  printf("width %d dx: stencil weights vs phi %.1e, interpolation vs direct sum %.1e\n",
         width, werr, verr);
  CHECK(werr < 1e-15, "a stencil weight differs from phi by %.3e", werr);
  CHECK(verr < 1e-14, "interpolation differs from the direct sum by %.3e", verr);
  free(w);
  return 0;
}

/* q-coordinates lie in the box for every finite position, however far (a blow-up:
 * past x/L = 2^53, x - L floor(x/L) is no longer exact, and gave -9.6 at x = 2.87e17,
 * 1.5e284 at 1e300, and then an int overflow in the stencil's node), and are exact in
 * it; non-finite ones stay NaN, so the stencil's weights report them. */
static int check_far_positions(void) {
  selm_lattice lat;
  const int n[3] = {32, 32, 32};
  REQUIRE_OK(selm_lattice_init(&lat, n, 0.7));
  const double far[] = {
      2.87e17, -2.87e17, 1.0000000000000002e300, -1e308, 1e308, 5e15, -5e15, -1e-300,
      -1e-17,  22.4};
  const int nf = (int)(sizeof far / sizeof far[0]);
  int outside = 0;
  for (int i = 0; i < nf; i++)
    for (int j = 0; j < nf; j++) {
      const double X[3] = {far[i], far[j], far[(i + j) % nf]};
      double Q[3];
      selm_kernel_qcoords(&lat, 0.3, X, Q);
      for (int c = 0; c < 3; c++) outside += !(Q[c] >= 0 && Q[c] < lat.len[c]);
    }
  const double inside[3] = {3.1, 0.0, 22.3}, bad[3] = {NAN, INFINITY, -INFINITY};
  double Qi[3], Qn[3];
  selm_kernel_qcoords(&lat, 0, inside, Qi);
  selm_kernel_qcoords(&lat, 0, bad, Qn);
  CHECK(outside == 0, "%d of %d far q-coordinates lie outside the box", outside,
        3 * nf * nf);
  CHECK(Qi[0] == 3.1 && Qi[1] == 0.0 && Qi[2] == 22.3,
        "q-coordinates inside the box are not the positions themselves");
  CHECK(isnan(Qn[0]) && isnan(Qn[1]) && isnan(Qn[2]),
        "non-finite positions give finite q-coordinates (%g %g %g)", Qn[0], Qn[1], Qn[2]);
  printf("far positions: all %d q-coordinates in the box; NaN and inf stay NaN\n",
         3 * nf * nf);
  return 0;
}

int main(void) {
  srand(11);
  check_moments();
  if (check_far_positions()) return 1;
  for (int width = 1; width <= 2; width++) {
    if (check_stencil(width)) return 1;
    for (int rep = 0; rep < 3; rep++)
      if (check_adjoint(width)) return 1;
  }
  TEST_END();
}
