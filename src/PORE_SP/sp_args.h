// sp_args.h - strict parsing of deck values, host-independent (shared by the PORE_SP styles).
// "1e5" is a number, "1e5x", "", "nan", "inf" and out-of-range values are not; each style
// turns a false into an ERROR that names its keyword and the value.
#ifndef PORESP_SP_ARGS_H
#define PORESP_SP_ARGS_H

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace PoreSP {

inline bool parse_number(const char *val, double &v)
{
  char *end = nullptr;
  errno = 0;
  v = std::strtod(val, &end);
  return end != val && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

inline bool parse_positive_int(const char *val, int &v, long vmax = 1000000000L)
{
  char *end = nullptr;
  errno = 0;
  const long l = std::strtol(val, &end, 10);
  if (end == val || *end != '\0' || errno == ERANGE || l < 1 || l > vmax) return false;
  v = static_cast<int>(l);
  return true;
}

}  // namespace PoreSP

#endif
