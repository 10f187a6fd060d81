#pragma once
// The PostgreSQL back end of reservation_store.h (libpq-fe.h stays in its .cpp).

#include <memory>
#include <string>

#include "hangarplan/store/reservation_store.h"

namespace hp {

void create_postgres_store(const std::string& uri, const StoreHeader& header);
std::unique_ptr<ReservationStore> open_postgres_store(const std::string& uri);

}  // namespace hp
