/* A minimal test harness: CHECK records a failure with its location and keeps going;
 * a test's main() ends with TEST_END, whose exit code tells ctest. */
#ifndef SELM_TESTING_H
#define SELM_TESTING_H

#include <stdio.h>

static int test_failures = 0;

#define CHECK(cond, ...)                                                                 \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      fprintf(stderr, "FAIL %s:%d: (%s) ", __FILE__, __LINE__, #cond);                   \
      fprintf(stderr, __VA_ARGS__);                                                      \
      fputc('\n', stderr);                                                               \
      test_failures++;                                                                   \
    }                                                                                    \
  } while (0)

#define REQUIRE_OK(expr)                                                                 \
  do {                                                                                   \
    int rc_ = (expr);                                                                    \
    if (rc_) {                                                                           \
      fprintf(stderr, "FAIL %s:%d: %s returned %d: %s\n", __FILE__, __LINE__, #expr,     \
              rc_, selm_last_error());                                                   \
      return 1;                                                                          \
    }                                                                                    \
  } while (0)

#define TEST_END()                                                                       \
  do {                                                                                   \
    if (test_failures)                                                                   \
      fprintf(stderr, "%d check(s) failed\n", test_failures);                            \
    else                                                                                 \
      printf("all checks passed\n");                                                     \
    return test_failures ? 1 : 0;                                                        \
  } while (0)

#endif
