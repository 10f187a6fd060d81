# The reservation store (a SQLite file or a PostgreSQL database) and running a network through the day on it.
find_package(SQLite3 REQUIRED)
find_package(PostgreSQL REQUIRED)

add_library(hp_store
  src/booker.cpp
  src/order_booking.cpp
  src/postgres_store.cpp
  src/reservation_store.cpp
  src/sqlite_store.cpp
  src/store_booking.cpp
  src/write_scope.cpp
)
target_include_directories(hp_store PUBLIC include)
target_link_libraries(hp_store PUBLIC hp_data PRIVATE SQLite::SQLite3 PostgreSQL::PostgreSQL)
target_compile_definitions(hp_store PRIVATE HANGARPLAN_VERSION="${PROJECT_VERSION}")
