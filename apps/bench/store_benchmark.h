#pragma once
// hangarbench --store SCENARIO: booking into a reservation store (store_booking.h), medians over
// repeated runs. The scenario's missions are planned once to get orders (their hangars and
// releases), then: all but the last --orders booked in one call; each of the last --orders booked on
// its own into that store, in this process and through `hangarplan book` (the world and legs warm);
// the whole set booked by one booker and by two at once (halves of the set), on SQLite and, with
// --postgres, on PostgreSQL. Prints Markdown, writes JSON.

#include <ostream>
#include <string>

namespace hp {

struct StoreBenchmarkOptions {
  std::string scenario;
  int runs = 3;
  int orders = 20;        // booked one at a time at the end
  std::string postgres;   // a server's URI (its postgres database): the bench makes databases there
  std::string json;
};

int run_store_benchmark(const StoreBenchmarkOptions& options, const std::string& hangarplan_cli, std::ostream& out);

}  // namespace hp
