#include "hangarplan/store/reservation_store.h"

#include <algorithm>

#include "hangarplan/geometry/errors.h"
#include "postgres_store.h"
#include "sqlite_store.h"

namespace hp {
namespace {

bool is_postgres_uri(const std::string& where) { return where.rfind("postgresql://", 0) == 0 || where.rfind("postgres://", 0) == 0; }

}  // namespace

bool is_store(const std::string& where) { return is_postgres_uri(where) || is_sqlite_file(where); }

void create_store(const std::string& where, const StoreHeader& header) {
  if (is_postgres_uri(where)) create_postgres_store(where, header);
  else create_sqlite_store(where, header);
}

std::unique_ptr<ReservationStore> open_store(const std::string& where) {
  std::unique_ptr<ReservationStore> store = is_postgres_uri(where) ? open_postgres_store(where) : open_sqlite_store(where);
  const StoreHeader h = store->header();
  if (h.format != kStoreFormat)
    throw InputError(where, "meta.format", "a store of format \"" + h.format + "\" (made by " + (h.created_by.empty() ? "an unknown program" : h.created_by) +
                                               "); this hangarplan reads " + kStoreFormat + " only");
  return store;
}

}  // namespace hp
