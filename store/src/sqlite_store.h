#pragma once
// The SQLite back end of reservation_store.h (inside the store library: sqlite3.h stays out of the
// public headers).

#include <memory>
#include <string>

#include "hangarplan/store/reservation_store.h"

namespace hp {

bool is_sqlite_file(const std::string& path);
void create_sqlite_store(const std::string& path, const StoreHeader& header);
std::unique_ptr<ReservationStore> open_sqlite_store(const std::string& path);

}  // namespace hp
