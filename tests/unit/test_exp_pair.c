/* The exp scheme's amplitudes for a mode with particles (integrators/splitting.c,
 * DESIGN.md §5): the velocity's and its integral's gains on the path increment and on
 * the extra draw, against 50-digit values (mpmath, from the defining variances
 * Var I1 = (1 - e^{-2A})/2a and Cov(I1, dB) = (1 - e^{-A})/a, h = 0.01, C0 = 2.9).
 * The decay exponents A span the slow modes of a fine step (1e-9), the switch of the
 * series at A = 2 and the modes an unresolved step resamples (40). Each amplitude must
 * lie within 4e-15 of its value relative (a few roundings of double precision; the
 * differences the formulas avoid would lose up to all digits as A -> 0). The variances
 * and the covariance they imply are also checked against DESIGN.md §5's closed forms,
 * evaluated here independently of the 50-digit table. */
#include <math.h>

#include "splitting.h"
#include "testing.h"

static const struct {
  double A, amp[4];
} ref[] = {
    {1.0e-9,
     {0.00007615773102056021734, 2.198484325279577699e-14, 3.8078865516626586255e-7,
      -2.198484325279577699e-7}},
    {1.0e-5,
     {0.0076157350271253082006, 2.1984733339919972204e-8, 0.000038078738600085100275,
      -0.000021984733339919972204}},
    {0.01,
     {0.23963173596820005164, 0.00069175665987485685513, 0.0012001556076458579612,
      -0.00069175665987485685513}},
    {0.5,
     {1.3401082837799472027, 0.19302696274661155346, 0.0072566070562538582782,
      -0.0038605392549322310691}},
    {1.999,
     {1.4726085690926233266, 0.82353039558387351586, 0.0096669191011209558044,
      -0.0041197118338362857221}},
    {2.0,
     {1.4724709538748041158, 0.82384096597443815587, 0.0096670315965523805872,
      -0.0041192048298721907794}},
    {7.5,
     {0.87890735162395389922, 1.4586024064647082591, 0.007622060836683340915,
      -0.0019448032086196110122}},
    {40.0,
     {0.38078865529319541267, 1.6598192672697832017, 0.0037126893891086552897,
      -0.00041495481681744580042}},
};

int main(void) {
  double worst = 0;
  for (size_t i = 0; i < sizeof ref / sizeof ref[0]; i++) {
    double amp[4];
    selm_splitting_exp_pair(ref[i].A, 0.01, 2.9, amp);
    for (int k = 0; k < 4; k++) {
      const double rel = fabs(amp[k] - ref[i].amp[k]) / fabs(ref[i].amp[k]);
      worst = fmax(worst, rel);
      CHECK(rel <= 4e-15, "A = %g, amplitude %d: %.17g against %.17g (relative %.1e)",
            ref[i].A, k, amp[k], ref[i].amp[k], rel);
    }
  }
  printf("largest relative error %.1e\n", worst);
  /* The covariances the amplitudes imply against DESIGN.md §5's closed forms, written
   * out here in long double (direct, so only where they keep 1e-11: A >= 0.01):
   * Var w = C0 (1 - e^{-2A}), Var W = C0 (2A - 3 + 4e^{-A} - e^{-2A}) / a^2,
   * Cov(w, W) = C0 (1 - e^{-A})^2 / a, with a = A / h. */
  const double h = 0.01, C0 = 2.9, As[5] = {0.01, 0.5, 2.0, 7.5, 40.0};
  double worst_cov = 0;
  for (int i = 0; i < 5; i++) {
    double amp[4];
    selm_splitting_exp_pair(As[i], h, C0, amp);
    const long double A = As[i], a = A / h, e1 = expl(-A), e2 = expl(-2 * A);
    const long double want[3] = {C0 * (1 - e2), C0 * (2 * A - 3 + 4 * e1 - e2) / (a * a),
                                 C0 * (1 - e1) * (1 - e1) / a};
    const double have[3] = {amp[0] * amp[0] + amp[1] * amp[1],
                            amp[2] * amp[2] + amp[3] * amp[3],
                            amp[0] * amp[2] + amp[1] * amp[3]};
    for (int k = 0; k < 3; k++) {
      const double rel = (double)fabsl((have[k] - want[k]) / want[k]);
      worst_cov = fmax(worst_cov, rel);
      CHECK(rel <= 1e-11, "A = %g: %s = %.17g, DESIGN's formula %.17Lg", As[i],
            k == 0   ? "Var w"
            : k == 1 ? "Var W"
                     : "Cov(w, W)",
            have[k], want[k]);
    }
  }
  printf("covariances against DESIGN.md's closed forms: largest relative error %.1e\n",
         worst_cov);
  TEST_END();
}
