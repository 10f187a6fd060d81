// The SQLite store: one file, WAL mode (readers never wait for the writer), a busy timeout so that a
// second booker waits for the first one's commit, BEGIN IMMEDIATE for every write (the write lock is
// taken before anything is read in it, so no two writers can both decide on the same state), and
// synchronous=FULL, so that a committed booking survives a crash of the machine, not only of the
// process. Flight segments are indexed by the R*Tree module over (x, y, z, t).
#include "sqlite_store.h"

#include <sqlite3.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <utility>

#include "hangarplan/geometry/errors.h"
#include "read_transaction.h"

namespace hp {
namespace {

constexpr int kBusyTimeoutMs = 60000;

const char* const kSchema = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE missions(
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
  id TEXT NOT NULL UNIQUE,
  order_json TEXT NOT NULL,
  plan_json TEXT NOT NULL,
  takeoff_s REAL NOT NULL);
CREATE TABLE pad_holds(
  mission_seq INTEGER NOT NULL REFERENCES missions(seq) ON DELETE CASCADE,
  k INTEGER NOT NULL,
  hangar TEXT NOT NULL,
  pad INTEGER NOT NULL CHECK(pad >= 0),
  from_s REAL NOT NULL,
  to_s REAL CHECK(to_s IS NULL OR to_s >= from_s),
  PRIMARY KEY(mission_seq, k));
CREATE INDEX pad_holds_to ON pad_holds(to_s);
CREATE TABLE flights(
  id INTEGER PRIMARY KEY,
  mission_seq INTEGER NOT NULL REFERENCES missions(seq) ON DELETE CASCADE,
  ax REAL NOT NULL, ay REAL NOT NULL, az REAL NOT NULL, at REAL NOT NULL,
  bx REAL NOT NULL, by REAL NOT NULL, bz REAL NOT NULL, bt REAL NOT NULL);
CREATE INDEX flights_mission ON flights(mission_seq);
CREATE VIRTUAL TABLE flight_boxes USING rtree(id, min_x, max_x, min_y, max_y, min_z, max_z, min_t, max_t);
CREATE TABLE outages(
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
  hangar TEXT NOT NULL,
  from_s REAL NOT NULL,
  to_s REAL NOT NULL CHECK(to_s >= from_s));
)sql";

class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& where) : where_(where) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) fail(db);
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int k, double v) { return check(sqlite3_bind_double(s_, k, v)); }
  Statement& bind(int k, std::int64_t v) { return check(sqlite3_bind_int64(s_, k, v)); }
  Statement& bind(int k, int v) { return check(sqlite3_bind_int(s_, k, v)); }
  Statement& bind(int k, const std::string& v) { return check(sqlite3_bind_text(s_, k, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT)); }
  Statement& bind(int k, const std::optional<double>& v) { return v ? bind(k, *v) : check(sqlite3_bind_null(s_, k)); }
  // A row to read (true) or done (false).
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(sqlite3_db_handle(s_));
  }
  void run() {
    while (step()) {
    }
  }
  void reset() { sqlite3_reset(s_); }
  double real(int c) const { return sqlite3_column_double(s_, c); }
  std::int64_t integer(int c) const { return sqlite3_column_int64(s_, c); }
  bool null(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL; }
  std::string text(int c) const {
    const auto* p = sqlite3_column_text(s_, c);
    return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(s_, c))) : std::string();
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) fail(sqlite3_db_handle(s_));
    return *this;
  }
  [[noreturn]] void fail(sqlite3* db) const { throw InputError(where_, "", std::string("SQLite: ") + sqlite3_errmsg(db)); }
  sqlite3_stmt* s_ = nullptr;
  std::string where_;
};

class SqliteStore final : public ReservationStore {
 public:
  SqliteStore(const std::string& path, bool create) : path_(path) {
    const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_NOMUTEX;
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw InputError(path, "", "cannot open the store: " + why);
    }
    sqlite3_busy_timeout(db_, kBusyTimeoutMs);
    // Whether it is a database at all, asked of SQLite: reading the file's header with a descriptor of
    // our own would drop this process's POSIX locks on it when that descriptor is closed (every
    // connection's, another store open on the same file included).
    if (sqlite3_exec(db_, "PRAGMA schema_version", nullptr, nullptr, nullptr) == SQLITE_NOTADB) {
      sqlite3_close(db_);
      throw InputError(path, "", "not a hangarplan store: not a SQLite file");
    }
    exec("PRAGMA foreign_keys = ON");
    exec("PRAGMA journal_mode = WAL");
    exec("PRAGMA synchronous = FULL");
  }
  ~SqliteStore() override {
    if (in_write_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_close(db_);
  }

  void exec(const char* sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string why = message ? message : sqlite3_errmsg(db_);
      sqlite3_free(message);
      throw InputError(path_, "", "SQLite: " + why);
    }
  }

  void create(const StoreHeader& h) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", h.pad_turnaround_s);
    const std::string turnaround = buffer;
    exec("BEGIN IMMEDIATE");
    exec(kSchema);
    Statement put(db_, "INSERT INTO meta(key, value) VALUES (?1, ?2)", path_);
    for (const auto& [k, v] : {std::pair<const char*, const std::string&>{"format", h.format}, {"scenario_json", h.scenario_json},
                               {"plan_json", h.plan_json}, {"epoch_utc", h.epoch_utc}, {"created_by", h.created_by},
                               {"pad_turnaround_s", turnaround}}) {
      put.bind(1, std::string(k)).bind(2, v).run();
      put.reset();
    }
    exec("COMMIT");
  }

  StoreHeader header() override {
    StoreHeader h;
    h.format.clear();
    bool has_meta = false;
    {
      Statement tables(db_, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'", path_);
      has_meta = tables.step() && tables.integer(0) == 1;
    }
    if (!has_meta) throw InputError(path_, "", "not a hangarplan store (a SQLite file without its meta table)");
    Statement get(db_, "SELECT key, value FROM meta", path_);
    while (get.step()) {
      const std::string k = get.text(0);
      std::string v = get.text(1);
      if (k == "format") h.format = std::move(v);
      else if (k == "scenario_json") h.scenario_json = std::move(v);
      else if (k == "plan_json") h.plan_json = std::move(v);
      else if (k == "epoch_utc") h.epoch_utc = std::move(v);
      else if (k == "created_by") h.created_by = std::move(v);
      else if (k == "pad_turnaround_s") h.pad_turnaround_s = std::strtod(v.c_str(), nullptr);
    }
    return h;
  }

  // SQLite has one writer at a time, which gives the seqs in commit order: the mark is the highest
  // seqs, taken before the rows in the same read transaction.
  StoreContents read(double from_s, double to_s, StoreMark since, MissionRows rows, const std::unordered_set<std::int64_t>* have) override {
    return in_read_transaction(
        in_write_, [&] { exec("BEGIN"); }, [&] { exec("COMMIT"); }, [&] { sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr); },
        [&] { return read_rows(from_s, to_s, since, rows, have); });
  }

  StoreContents read_rows(double from_s, double to_s, StoreMark since, MissionRows rows, const std::unordered_set<std::int64_t>* have) {
    const std::int64_t after_mission_seq = since.missions, after_outage_seq = since.outages;
    StoreContents out;
    {
      Statement last(db_,
                     in_write_ ? "SELECT (SELECT coalesce(max(seq), 0) FROM missions), (SELECT coalesce(max(seq), 0) FROM outages), 0"
                               : "SELECT (SELECT coalesce(max(seq), 0) FROM missions), (SELECT coalesce(max(seq), 0) FROM outages), (SELECT count(*) FROM missions)",
                     path_);
      last.step();
      out.mark = {std::max(since.missions, last.integer(0)), std::max(since.outages, last.integer(1))};
      out.missions_in_store = static_cast<std::size_t>(last.integer(2));
    }
    // The first read of a booker goes through the index; later ones (what others committed since)
    // look at the few missions after the last seen, each tested against the window.
    Statement which(db_,
                    after_mission_seq == 0
                        ? "SELECT seq FROM missions WHERE seq IN (SELECT f.mission_seq FROM flight_boxes b JOIN flights f ON f.id = b.id "
                          "WHERE b.min_t <= ?2 AND b.max_t >= ?1) OR seq IN (SELECT mission_seq FROM pad_holds WHERE (to_s IS NULL OR to_s >= ?1) "
                          "AND from_s <= ?2) ORDER BY seq"
                        : "SELECT seq FROM missions m WHERE seq > ?3 AND (EXISTS (SELECT 1 FROM pad_holds h WHERE h.mission_seq = m.seq AND "
                          "(h.to_s IS NULL OR h.to_s >= ?1) AND h.from_s <= ?2) OR EXISTS (SELECT 1 FROM flights f JOIN flight_boxes b ON b.id = f.id "
                          "WHERE f.mission_seq = m.seq AND b.min_t <= ?2 AND b.max_t >= ?1)) ORDER BY seq",
                    path_);
    which.bind(1, from_s).bind(2, to_s);
    if (after_mission_seq != 0) which.bind(3, after_mission_seq);
    std::vector<std::int64_t> seqs;
    while (which.step()) seqs.push_back(which.integer(0));
    if (have) std::erase_if(seqs, [&](std::int64_t seq) { return have->count(seq) > 0; });
    out.missions = missions(seqs, rows);
    Statement outages(db_, "SELECT seq, hangar, from_s, to_s FROM outages WHERE seq > ?3 AND to_s >= ?1 AND from_s <= ?2 ORDER BY seq", path_);
    outages.bind(1, from_s).bind(2, to_s).bind(3, after_outage_seq);
    while (outages.step()) out.outages.push_back({outages.integer(0), outages.text(1), outages.real(2), outages.real(3)});
    return out;
  }

  void begin_write(const WriteScope&) override {
    exec("BEGIN IMMEDIATE");
    in_write_ = true;
  }
  void commit() override {
    exec("COMMIT");
    in_write_ = false;
  }
  void rollback() override {
    in_write_ = false;
    exec("ROLLBACK");
  }

  bool contains(const std::string& id) override {
    Statement s(db_, "SELECT 1 FROM missions WHERE id = ?1", path_);
    s.bind(1, id);
    return s.step();
  }

  std::int64_t insert(const StoreMission& m) override {
    Statement row(db_, "INSERT INTO missions(id, order_json, plan_json, takeoff_s) VALUES (?1, ?2, ?3, ?4)", path_);
    row.bind(1, m.id).bind(2, m.order_json).bind(3, m.plan_json).bind(4, m.takeoff_s).run();
    const std::int64_t seq = sqlite3_last_insert_rowid(db_);
    Statement hold(db_, "INSERT INTO pad_holds(mission_seq, k, hangar, pad, from_s, to_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6)", path_);
    for (std::size_t k = 0; k < m.holds.size(); ++k) {
      const StoreHold& h = m.holds[k];
      hold.bind(1, seq).bind(2, static_cast<std::int64_t>(k)).bind(3, h.hangar).bind(4, h.pad).bind(5, h.from_s).bind(6, h.to_s).run();
      hold.reset();
    }
    Statement flight(db_, "INSERT INTO flights(mission_seq, ax, ay, az, at, bx, by, bz, bt) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)", path_);
    Statement box(db_, "INSERT INTO flight_boxes VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)", path_);
    for (const SegmentMotion& f : m.flights) {
      flight.bind(1, seq).bind(2, f.a.x).bind(3, f.a.y).bind(4, f.a.z).bind(5, f.t0).bind(6, f.b.x).bind(7, f.b.y).bind(8, f.b.z).bind(9, f.t1).run();
      flight.reset();
      // R*Tree boxes are 32-bit floats rounded outwards (min down, max up): a box may grow, never shrink.
      box.bind(1, static_cast<std::int64_t>(sqlite3_last_insert_rowid(db_)))
          .bind(2, std::min(f.a.x, f.b.x)).bind(3, std::max(f.a.x, f.b.x))
          .bind(4, std::min(f.a.y, f.b.y)).bind(5, std::max(f.a.y, f.b.y))
          .bind(6, std::min(f.a.z, f.b.z)).bind(7, std::max(f.a.z, f.b.z))
          .bind(8, std::min(f.t0, f.t1)).bind(9, std::max(f.t0, f.t1))
          .run();
      box.reset();
    }
    return seq;
  }

  bool remove(const std::string& id) override {
    Statement boxes(db_, "DELETE FROM flight_boxes WHERE id IN (SELECT f.id FROM flights f JOIN missions m ON f.mission_seq = m.seq WHERE m.id = ?1)", path_);
    boxes.bind(1, id).run();
    Statement row(db_, "DELETE FROM missions WHERE id = ?1", path_);
    row.bind(1, id).run();
    return sqlite3_changes(db_) > 0;
  }

  std::int64_t insert(const StoreOutage& o) override {
    Statement row(db_, "INSERT INTO outages(hangar, from_s, to_s) VALUES (?1, ?2, ?3)", path_);
    row.bind(1, o.hangar).bind(2, o.from_s).bind(3, o.to_s).run();
    return sqlite3_last_insert_rowid(db_);
  }

 private:
  // The missions of the given seqs (ascending), three statements in all.
  std::vector<StoreMission> missions(const std::vector<std::int64_t>& seqs, MissionRows what) {
    std::vector<StoreMission> out;
    if (seqs.empty()) return out;
    std::string list;
    for (std::int64_t seq : seqs) list += (list.empty() ? "" : ",") + std::to_string(seq);
    std::map<std::int64_t, std::size_t> at;
    Statement rows(db_, ("SELECT seq, id, " + std::string(what == MissionRows::whole ? "order_json, plan_json" : "'', ''") + ", takeoff_s FROM missions WHERE seq IN (" + list + ") ORDER BY seq").c_str(), path_);
    while (rows.step()) {
      at[rows.integer(0)] = out.size();
      out.push_back({rows.integer(0), rows.text(1), rows.text(2), rows.text(3), rows.real(4), {}, {}});
    }
    Statement holds(db_, ("SELECT mission_seq, hangar, pad, from_s, to_s FROM pad_holds WHERE mission_seq IN (" + list + ") ORDER BY mission_seq, k").c_str(), path_);
    while (holds.step())
      out[at.at(holds.integer(0))].holds.push_back(
          {holds.text(1), static_cast<int>(holds.integer(2)), holds.real(3), holds.null(4) ? std::nullopt : std::optional<double>(holds.real(4))});
    Statement flights(db_, ("SELECT mission_seq, ax, ay, az, at, bx, by, bz, bt FROM flights WHERE mission_seq IN (" + list + ") ORDER BY mission_seq, id").c_str(), path_);
    while (flights.step())
      out[at.at(flights.integer(0))].flights.push_back(
          {{flights.real(1), flights.real(2), flights.real(3)}, {flights.real(5), flights.real(6), flights.real(7)}, flights.real(4), flights.real(8)});
    if (out.size() != seqs.size()) throw InputError(path_, "", "a mission vanished while it was read");
    return out;
  }

  std::string path_;
  sqlite3* db_ = nullptr;
  bool in_write_ = false;
};

}  // namespace

bool is_sqlite_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[16] = {};
  return in.read(magic, sizeof magic) && std::string(magic, sizeof magic) == std::string("SQLite format 3\0", 16);
}

void create_sqlite_store(const std::string& path, const StoreHeader& header) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) throw InputError(path, "", "a file is there already: a store is made once (open it with book, or remove it)");
  try {
    SqliteStore(path, true).create(header);
  } catch (...) {
    for (const char* tail : {"", "-wal", "-shm", "-journal"}) std::filesystem::remove(path + tail, ec);
    throw;
  }
}

std::unique_ptr<ReservationStore> open_sqlite_store(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "", "no store here (make one with hangarplan store init)");
  return std::make_unique<SqliteStore>(path, false);
}

}  // namespace hp
