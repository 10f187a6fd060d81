#pragma once
// The SQLite back end of reservation_store.h (inside the store library: sqlite3.h stays out of the
// public headers).

#include <memory>
#include <string>

#include "hangarplan/store/reservation_store.h"

namespace hp {

// Whether the file starts as a SQLite database does. It reads the file with a descriptor of its own:
// not to be called while this process has a store open on that file (closing that descriptor drops
// the process's POSIX locks on it, SQLite's included).
bool is_sqlite_file(const std::string& path);
void create_sqlite_store(const std::string& path, const StoreHeader& header);
std::unique_ptr<ReservationStore> open_sqlite_store(const std::string& path);

}  // namespace hp
