/**
 * @brief   Small helpers shared by the C++ tests: checks that report and count failures,
 *          analytic volumes with known answers, and an observer that captures VTK errors.
 */
#ifndef TestHelpers_h
#define TestHelpers_h

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace testing
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline int Finish(const char* name)
{
  if (Failures() == 0)
  {
    std::cout << name << ": all checks passed" << std::endl;
    return 0;
  }
  std::cout << name << ": " << Failures() << " check(s) FAILED" << std::endl;
  return 1;
}
}

#define CHECK(cond)                                                                                \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      ++testing::Failures();                                                                       \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #cond << std::endl;           \
    }                                                                                              \
  } while (0)

#define CHECK_NEAR(a, b, tol)                                                                      \
  do                                                                                               \
  {                                                                                                \
    const double va_ = (a), vb_ = (b), tol_ = (tol);                                               \
    if (!(std::fabs(va_ - vb_) <= tol_))                                                           \
    {                                                                                              \
      ++testing::Failures();                                                                       \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK_NEAR failed: " #a " = " << va_         \
                << ", " #b " = " << vb_ << ", |diff| = " << std::fabs(va_ - vb_) << " > " << tol_ \
                << std::endl;                                                                      \
    }                                                                                              \
  } while (0)

#endif
