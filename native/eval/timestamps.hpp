#pragma once
// Times for the database (wall-clock, ISO 8601 UTC) and for guards and ETAs (monotonic).

#include <string>

namespace lnslab::native {

/// Now as "2025-06-01T12:34:56.789Z".
std::string utc_timestamp();

/// Seconds on the monotonic clock (only differences mean anything).
double monotonic_seconds();

}  // namespace lnslab::native
