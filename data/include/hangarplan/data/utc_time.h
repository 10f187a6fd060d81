#pragma once
// Times of a plan as the outside world writes them: the plan's epoch (RFC 3339, any offset) plus
// seconds, in UTC.

#include <string>

namespace hp {

// YYYY-MM-DDTHH:MM:SS[.fraction](Z|+HH:MM|-HH:MM), with every field in range (the day within its month).
bool is_rfc3339(const std::string& time);

// "2026-01-01T00:27:30.250Z": epoch + seconds, to the millisecond. The epoch must be RFC 3339 (the
// scenario reader checks it); throws std::invalid_argument otherwise.
std::string utc_after(const std::string& epoch_rfc3339, double seconds);
// "20260101T002730Z": the same to the second, for file names.
std::string utc_compact_after(const std::string& epoch_rfc3339, double seconds);

}  // namespace hp
