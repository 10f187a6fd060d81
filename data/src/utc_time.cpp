#include "hangarplan/data/utc_time.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace hp {
namespace {

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

void civil_from_days(long long z, long long& y, unsigned& m, unsigned& d) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = doy - (153 * mp + 2) / 5 + 1;
  m = mp < 10 ? mp + 3 : mp - 9;
  y = static_cast<long long>(yoe) + era * 400 + (m <= 2);
}

int field(const std::string& t, std::size_t at, std::size_t n) {
  if (at + n > t.size()) throw std::invalid_argument("not an RFC 3339 time: " + t);
  return std::atoi(t.substr(at, n).c_str());
}

// Milliseconds since 1970-01-01T00:00:00Z.
long long epoch_ms(const std::string& t) {
  if (t.size() < 20) throw std::invalid_argument("not an RFC 3339 time: " + t);
  double seconds = days_from_civil(field(t, 0, 4), static_cast<unsigned>(field(t, 5, 2)), static_cast<unsigned>(field(t, 8, 2))) * 86400.0 +
                   field(t, 11, 2) * 3600.0 + field(t, 14, 2) * 60.0 + field(t, 17, 2);
  std::size_t k = 19;
  if (t[k] == '.') {
    const std::size_t start = k;
    while (++k < t.size() && t[k] >= '0' && t[k] <= '9') {
    }
    seconds += std::atof(t.substr(start, k - start).c_str());
  }
  if (k < t.size() && (t[k] == '+' || t[k] == '-')) seconds -= (t[k] == '+' ? 1 : -1) * (field(t, k + 1, 2) * 3600.0 + field(t, k + 4, 2) * 60.0);
  return std::llround(seconds * 1000.0);
}

struct Utc {
  long long year;
  unsigned month, day, hour, minute, second, ms;
};

Utc utc(const std::string& epoch, double seconds) {
  const long long total = epoch_ms(epoch) + std::llround(seconds * 1000.0);
  long long days = total / 86400000, rest = total % 86400000;
  if (rest < 0) {
    rest += 86400000;
    --days;
  }
  Utc u{};
  civil_from_days(days, u.year, u.month, u.day);
  u.hour = static_cast<unsigned>(rest / 3600000);
  u.minute = static_cast<unsigned>(rest / 60000 % 60);
  u.second = static_cast<unsigned>(rest / 1000 % 60);
  u.ms = static_cast<unsigned>(rest % 1000);
  return u;
}

}  // namespace

bool is_rfc3339(const std::string& t) {
  auto digits = [&](std::size_t at, std::size_t n, int lo, int hi) {
    if (at + n > t.size()) return false;
    int v = 0;
    for (std::size_t k = at; k < at + n; ++k) {
      if (t[k] < '0' || t[k] > '9') return false;
      v = 10 * v + (t[k] - '0');
    }
    return v >= lo && v <= hi;
  };
  if (!(digits(0, 4, 0, 9999) && t.size() > 19 && t[4] == '-' && digits(5, 2, 1, 12) && t[7] == '-' && digits(8, 2, 1, 31) &&
        (t[10] == 'T' || t[10] == 't') && digits(11, 2, 0, 23) && t[13] == ':' && digits(14, 2, 0, 59) && t[16] == ':' &&
        digits(17, 2, 0, 60)))
    return false;
  // The day within its month (February 29 in leap years only).
  const int year = std::atoi(t.substr(0, 4).c_str()), month = std::atoi(t.substr(5, 2).c_str()), day = std::atoi(t.substr(8, 2).c_str());
  static const int days_in[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  if (day > days_in[month - 1] + (month == 2 && leap ? 1 : 0)) return false;
  std::size_t k = 19;
  if (t[k] == '.') {
    const std::size_t start = ++k;
    while (k < t.size() && t[k] >= '0' && t[k] <= '9') ++k;
    if (k == start) return false;
  }
  if (k < t.size() && (t[k] == 'Z' || t[k] == 'z')) return k + 1 == t.size();
  return k + 6 == t.size() && (t[k] == '+' || t[k] == '-') && digits(k + 1, 2, 0, 23) && t[k + 3] == ':' && digits(k + 4, 2, 0, 59);
}


std::string utc_after(const std::string& epoch, double seconds) {
  const Utc u = utc(epoch, seconds);
  char b[40];
  std::snprintf(b, sizeof b, "%04lld-%02u-%02uT%02u:%02u:%02u.%03uZ", u.year, u.month, u.day, u.hour, u.minute, u.second, u.ms);
  return b;
}

std::string utc_compact_after(const std::string& epoch, double seconds) {
  const Utc u = utc(epoch, seconds);
  char b[32];
  std::snprintf(b, sizeof b, "%04lld%02u%02uT%02u%02u%02uZ", u.year, u.month, u.day, u.hour, u.minute, u.second);
  return b;
}

}  // namespace hp
