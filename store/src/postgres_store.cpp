// The PostgreSQL store (libpq). Writers take transaction-scoped advisory locks first in every write
// transaction (READ COMMITTED: each statement after them sees every commit before): one on the whole
// store, shared by the writers that book within a scope and exclusive for the others, and then, in
// one ascending order (so that no two writers wait for each other), each key of the scope in its
// mode (write_scope.h): writers whose missions could meet wait for each other, the others commit
// side by side. Rows carry the
// transaction that wrote them (xid8), and a read's mark is its snapshot's xmin: every transaction
// before it had ended when the read saw the store, so whatever commits later has a later xid.
// Pad holds are also guarded by an exclusion constraint (btree_gist: the same hangar number and pad,
// overlapping [from, to + turnaround) of two missions), so that even a writer that skipped the lock
// could not double-book a pad. Times are float8 and ranges of float8 (floatrange, PostgreSQL's own
// example of a range type), exact; flights are indexed by GiST over their extent (box) and time span.
#include "postgres_store.h"

#include <libpq-fe.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

#include "hangarplan/geometry/errors.h"
#include "read_transaction.h"

namespace hp {
namespace {

// Any constant will do: every hangarplan writer on the database takes the same one.
constexpr const char* kWriteLock = "SELECT pg_advisory_xact_lock(7215937046233019341)";
constexpr const char* kSharedWriteLock = "SELECT pg_advisory_xact_lock_shared(7215937046233019341)";

// The network's hangars by number (in the order the store's scenario lists them): pad holds are
// excluded by it (btree_gist checks an int three times faster than text).
const char* const kHangarsTable = "CREATE TABLE hangars(no int PRIMARY KEY, id text NOT NULL UNIQUE)";

const char* const kSchema = R"sql(
CREATE EXTENSION IF NOT EXISTS btree_gist;
CREATE TYPE floatrange AS RANGE (subtype = float8, subtype_diff = float8mi);
CREATE TABLE meta(key text PRIMARY KEY, value text NOT NULL);
CREATE TABLE missions(
  seq bigserial PRIMARY KEY,
  id text NOT NULL UNIQUE,
  order_json text NOT NULL,
  plan_json text NOT NULL,
  takeoff_s float8 NOT NULL,
  xid xid8 NOT NULL DEFAULT pg_current_xact_id());
CREATE TABLE pad_holds(
  mission_seq bigint NOT NULL REFERENCES missions(seq) ON DELETE CASCADE,
  k int NOT NULL,
  hangar text NOT NULL,
  hangar_no int NOT NULL,
  pad int NOT NULL CHECK (pad >= 0),
  from_s float8 NOT NULL,
  to_s float8 CHECK (to_s IS NULL OR to_s >= from_s),
  span floatrange NOT NULL,
  PRIMARY KEY (mission_seq, k),
  CONSTRAINT pad_holds_no_overlap EXCLUDE USING gist (hangar_no WITH =, pad WITH =, span WITH &&, mission_seq WITH <>));
CREATE TABLE flights(
  id bigserial PRIMARY KEY,
  mission_seq bigint NOT NULL REFERENCES missions(seq) ON DELETE CASCADE,
  ax float8 NOT NULL, ay float8 NOT NULL, az float8 NOT NULL, at float8 NOT NULL,
  bx float8 NOT NULL, by float8 NOT NULL, bz float8 NOT NULL, bt float8 NOT NULL,
  extent box NOT NULL,
  span floatrange NOT NULL);
CREATE INDEX flights_mission ON flights(mission_seq);
CREATE INDEX flights_space_time ON flights USING gist (extent, span);
CREATE TABLE outages(
  seq bigserial PRIMARY KEY,
  hangar text NOT NULL,
  from_s float8 NOT NULL,
  to_s float8 NOT NULL CHECK (to_s >= from_s),
  xid xid8 NOT NULL DEFAULT pg_current_xact_id());
CREATE INDEX missions_xid ON missions(xid);
)sql";

// A store made before rows carried their transaction: its rows count as written before any read.
const char* const kAddXids = R"sql(
ALTER TABLE missions ADD COLUMN IF NOT EXISTS xid xid8 NOT NULL DEFAULT '0';
ALTER TABLE missions ALTER COLUMN xid SET DEFAULT pg_current_xact_id();
ALTER TABLE outages ADD COLUMN IF NOT EXISTS xid xid8 NOT NULL DEFAULT '0';
ALTER TABLE outages ALTER COLUMN xid SET DEFAULT pg_current_xact_id();
CREATE INDEX IF NOT EXISTS missions_xid ON missions(xid);
)sql";

// A store made before its pads were excluded by hangar number: its holds numbered (after the
// hangars table is made and filled).
const char* const kAddHangarNumbers = R"sql(
ALTER TABLE pad_holds ADD COLUMN hangar_no int;
UPDATE pad_holds h SET hangar_no = n.no FROM hangars n WHERE n.id = h.hangar;
ALTER TABLE pad_holds ALTER COLUMN hangar_no SET NOT NULL;
ALTER TABLE pad_holds DROP CONSTRAINT pad_holds_hangar_pad_span_mission_seq_excl;
ALTER TABLE pad_holds ADD CONSTRAINT pad_holds_no_overlap EXCLUDE USING gist (hangar_no WITH =, pad WITH =, span WITH &&, mission_seq WITH <>);
DROP INDEX pad_holds_span;
)sql";

// The network's hangars numbered in the order the store's scenario lists them.
const char* const kNumberHangars =
    "INSERT INTO hangars(no, id) SELECT t.ord - 1, t.h->>'id' FROM json_array_elements(($1::json)->'hangars') WITH ORDINALITY AS t(h, ord)";

std::string number(double v) {
  if (v == std::numeric_limits<double>::infinity()) return "Infinity";
  if (v == -std::numeric_limits<double>::infinity()) return "-Infinity";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);  // read back to the same double
  return buffer;
}

// Parameters as text; nullopt is SQL NULL.
using Params = std::vector<std::optional<std::string>>;

// An array parameter in PostgreSQL's text form ({a,b,...}); numbers and NULL as they are, text quoted.
class ArrayText {
 public:
  void add(const std::string& v) { (body_.empty() ? body_ : body_ += ',') += v; }
  void add_quoted(const std::string& v) {
    std::string q = "\"";
    for (char c : v) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    add(q + "\"");
  }
  std::string text() const { return "{" + body_ + "}"; }

 private:
  std::string body_;
};

class Result {
 public:
  explicit Result(PGresult* r) : r_(r) {}
  ~Result() { PQclear(r_); }
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;
  Result(Result&& o) noexcept : r_(o.r_) { o.r_ = nullptr; }
  int rows() const { return PQntuples(r_); }
  bool null(int row, int c) const { return PQgetisnull(r_, row, c); }
  std::string text(int row, int c) const { return std::string(PQgetvalue(r_, row, c), static_cast<std::size_t>(PQgetlength(r_, row, c))); }
  double real(int row, int c) const { return std::strtod(PQgetvalue(r_, row, c), nullptr); }
  std::int64_t integer(int row, int c) const { return std::strtoll(PQgetvalue(r_, row, c), nullptr, 10); }

 private:
  PGresult* r_;
};

class PostgresStore final : public ReservationStore {
 public:
  explicit PostgresStore(const std::string& uri) : uri_(uri) {
    conn_ = PQconnectdb(uri.c_str());
    if (!conn_ || PQstatus(conn_) != CONNECTION_OK) {
      const std::string why = conn_ ? PQerrorMessage(conn_) : "out of memory";
      PQfinish(conn_);
      throw InputError(uri, "", "cannot connect to the PostgreSQL server: " + trimmed(why));
    }
    run("SET client_min_messages = warning");
  }
  ~PostgresStore() override {
    if (in_write_) PQclear(PQexec(conn_, "ROLLBACK"));
    PQfinish(conn_);
  }

  void create(const StoreHeader& h) {
    if (has_meta()) throw InputError(uri_, "", "a store is there already: a store is made once (open it with book, or drop its tables)");
    run("BEGIN");
    run(kWriteLock);
    try {
      run(kSchema);
      run(kHangarsTable);
      run(kNumberHangars, {h.scenario_json});
      for (const auto& [k, v] : {std::pair<const char*, std::string>{"format", h.format}, {"scenario_json", h.scenario_json},
                                 {"plan_json", h.plan_json}, {"epoch_utc", h.epoch_utc}, {"created_by", h.created_by},
                                 {"pad_turnaround_s", number(h.pad_turnaround_s)}})
        run("INSERT INTO meta(key, value) VALUES ($1, $2)", {std::string(k), v});
      run("COMMIT");
    } catch (...) {
      PQclear(PQexec(conn_, "ROLLBACK"));
      throw;
    }
  }

  // A store made by an earlier hangarplan of this format is given what it lacks once (under the whole
  // store's lock: no writer is in the middle of a booking).
  void upgrade_if_old() {
    if (!has_meta()) return;
    const auto has_column = [&](const char* table, const char* column) {
      return run("SELECT 1 FROM information_schema.columns WHERE table_schema = current_schema() AND table_name = $1 AND column_name = $2",
                 {std::string(table), std::string(column)})
                 .rows() > 0;
    };
    const bool xids = has_column("missions", "xid"), numbers = has_column("pad_holds", "hangar_no");
    if (xids && numbers) return;
    begin_write({});
    try {
      if (!xids) run(kAddXids);
      if (!numbers) {
        run(kHangarsTable);
        run(kNumberHangars, {run("SELECT value FROM meta WHERE key = 'scenario_json'").text(0, 0)});
        run(kAddHangarNumbers);
      }
      commit();
    } catch (...) {
      rollback();
      throw;
    }
  }

  StoreHeader header() override {
    if (!has_meta()) throw InputError(uri_, "", "not a hangarplan store (a database without its meta table)");
    StoreHeader h;
    h.format.clear();
    const Result r = run("SELECT key, value FROM meta");
    for (int i = 0; i < r.rows(); ++i) {
      const std::string k = r.text(i, 0);
      std::string v = r.text(i, 1);
      if (k == "format") h.format = std::move(v);
      else if (k == "scenario_json") h.scenario_json = std::move(v);
      else if (k == "plan_json") h.plan_json = std::move(v);
      else if (k == "epoch_utc") h.epoch_utc = std::move(v);
      else if (k == "created_by") h.created_by = std::move(v);
      else if (k == "pad_turnaround_s") h.pad_turnaround_s = std::strtod(v.c_str(), nullptr);
    }
    turnaround_s_ = h.pad_turnaround_s;
    return h;
  }

  // Outside a write, one snapshot for the mark, the rows and the count.
  StoreContents read(double from_s, double to_s, StoreMark since, MissionRows rows, const std::unordered_set<std::int64_t>* have) override {
    return in_read_transaction(
        in_write_, [&] { run("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY"); }, [&] { run("COMMIT"); },
        [&] { PQclear(PQexec(conn_, "ROLLBACK")); }, [&] { return read_rows(from_s, to_s, since, rows, have); });
  }

  StoreContents read_rows(double from_s, double to_s, StoreMark since, MissionRows rows, const std::unordered_set<std::int64_t>* have) {
    StoreContents out;
    const std::string count = in_write_ ? "0" : "(SELECT count(*) FROM missions)";
    std::vector<std::int64_t> seqs;
    bool outages_since = true;
    if (since.missions == 0) {
      // A first read goes through the space-time indexes. The mark first: inside a write each
      // statement sees the store anew, so the rows read after it are at least those it promises.
      const Result mark = run(("SELECT pg_snapshot_xmin(pg_current_snapshot())::text, " + count).c_str());
      out.mark = {mark.integer(0, 0), mark.integer(0, 0)};
      out.missions_in_store = static_cast<std::size_t>(mark.integer(0, 1));
      const Result which = run(
          "SELECT seq FROM missions m WHERE EXISTS (SELECT 1 FROM pad_holds h WHERE h.mission_seq = m.seq AND h.span && floatrange($1, $2, '[]')) "
          "OR m.seq IN (SELECT f.mission_seq FROM flights f WHERE f.span && floatrange($1, $2, '[]')) ORDER BY seq",
          {number(from_s), number(to_s)});
      for (int i = 0; i < which.rows(); ++i) seqs.push_back(which.integer(i, 0));
    } else {
      // Later ones (what others committed since), in one statement with its mark: the few missions
      // from the mark on, and whether any outage came.
      const Result since_mark = run(("SELECT pg_snapshot_xmin(pg_current_snapshot())::text, " + count +
                                     ", (SELECT string_agg(seq::text, ',' ORDER BY seq) FROM missions WHERE xid >= $1::text::xid8), "
                                     "(SELECT count(*) FROM outages WHERE xid >= $1::text::xid8)")
                                        .c_str(),
                                    {std::to_string(since.missions)});
      out.mark = {since_mark.integer(0, 0), since_mark.integer(0, 0)};
      out.missions_in_store = static_cast<std::size_t>(since_mark.integer(0, 1));
      const std::string list = since_mark.null(0, 2) ? "" : since_mark.text(0, 2);
      for (std::size_t at = 0; at < list.size();) {
        const std::size_t comma = std::min(list.find(',', at), list.size());
        seqs.push_back(std::strtoll(list.substr(at, comma - at).c_str(), nullptr, 10));
        at = comma + 1;
      }
      outages_since = since_mark.integer(0, 3) > 0;
    }
    if (have) std::erase_if(seqs, [&](std::int64_t seq) { return have->count(seq) > 0; });
    out.missions = missions(seqs, rows);
    if (since.missions != 0) {
      // Read whole and tested against the window here, as the indexes' ranges would (a hold's span
      // runs to its end and the turnaround, half open). The server's planner, asked the same in SQL,
      // hashes every hold of the window first.
      if (turnaround_s_ < 0.0) header();
      std::erase_if(out.missions, [&](const StoreMission& m) {
        const bool holds = std::any_of(m.holds.begin(), m.holds.end(), [&](const StoreHold& h) {
          return h.from_s <= to_s && (h.to_s ? *h.to_s + turnaround_s_ : std::numeric_limits<double>::infinity()) > from_s;
        });
        const bool flies = std::any_of(m.flights.begin(), m.flights.end(), [&](const SegmentMotion& f) {
          return std::min(f.t0, f.t1) <= to_s && std::max(f.t0, f.t1) >= from_s;
        });
        return !holds && !flies;
      });
    }
    if (!outages_since) return out;
    const Result outages = run("SELECT seq, hangar, from_s, to_s FROM outages WHERE xid >= $3::text::xid8 AND to_s >= $1 AND from_s <= $2 ORDER BY seq",
                               {number(from_s), number(to_s), std::to_string(since.outages)});
    for (int i = 0; i < outages.rows(); ++i) out.outages.push_back({outages.integer(i, 0), outages.text(i, 1), outages.real(i, 2), outages.real(i, 3)});
    return out;
  }

  // One round trip: the statements are ours, the keys numbers. The keys in one ascending order
  // whatever their mode, so that no two writers wait for each other.
  void begin_write(const WriteScope& scope) override {
    std::string sql = "BEGIN; ";
    if (scope.whole()) {
      sql += kWriteLock;
    } else {
      std::vector<std::pair<std::int64_t, bool>> keys;  // (key, exclusive)
      for (std::int64_t k : scope.keys) keys.emplace_back(k, true);
      for (std::int64_t k : scope.shared) keys.emplace_back(k, false);
      std::sort(keys.begin(), keys.end());
      ArrayText list, exclusive;
      for (const auto& [k, x] : keys) {
        list.add(std::to_string(k));
        exclusive.add(x ? "t" : "f");
      }
      sql += std::string(kSharedWriteLock) + "; SELECT CASE WHEN x THEN pg_advisory_xact_lock(k) ELSE pg_advisory_xact_lock_shared(k) END FROM unnest('" +
             list.text() + "'::int8[], '" + exclusive.text() + "'::bool[]) AS t(k, x)";  // in the arrays' order
    }
    in_write_ = true;
    run(sql.c_str());
  }
  void commit() override {
    run("COMMIT");
    in_write_ = false;
  }
  void rollback() override {
    in_write_ = false;
    run("ROLLBACK");
  }

  bool contains(const std::string& id) override { return run("SELECT 1 FROM missions WHERE id = $1", {id}).rows() > 0; }

  // One statement, one round trip: the mission's row, its holds and its flights (data-modifying CTEs
  // over arrays, one text whatever the mission, so it is prepared once per connection: parsing and
  // planning a VALUES list of every segment cost the server more than the inserts). Flights go in
  // their flight order (ORDER BY the array position: ids follow it, and reads order by id).
  std::int64_t insert(const StoreMission& m) override {
    if (turnaround_s_ < 0.0) header();
    static const char* const kInsertMission =
        "WITH m AS (INSERT INTO missions(id, order_json, plan_json, takeoff_s) VALUES ($1, $2, $3, $4::float8) RETURNING seq), "
        "h AS (INSERT INTO pad_holds(mission_seq, k, hangar, hangar_no, pad, from_s, to_s, span) "
        "SELECT m.seq, v.k - 1, v.hangar, (SELECT no FROM hangars WHERE id = v.hangar), v.pad, v.from_s, v.to_s, "
        "floatrange(v.from_s, coalesce(v.to_s + $9::float8, 'Infinity'), '[)') "
        "FROM m, unnest($5::text[], $6::int[], $7::float8[], $8::float8[]) WITH ORDINALITY AS v(hangar, pad, from_s, to_s, k)), "
        "f AS (INSERT INTO flights(mission_seq, ax, ay, az, at, bx, by, bz, bt, extent, span) "
        "SELECT m.seq, v.ax, v.ay, v.az, v.at, v.bx, v.by, v.bz, v.bt, box(point(v.ax, v.ay), point(v.bx, v.by)), "
        "floatrange(least(v.at, v.bt), greatest(v.at, v.bt), '[]') "
        "FROM m, unnest($10::float8[], $11::float8[], $12::float8[], $13::float8[], $14::float8[], $15::float8[], $16::float8[], $17::float8[]) "
        "WITH ORDINALITY AS v(ax, ay, az, at, bx, by, bz, bt, k) ORDER BY v.k) "
        "SELECT seq FROM m";
    ArrayText hangar, pad, from_s, to_s;
    for (const StoreHold& h : m.holds) {
      hangar.add_quoted(h.hangar);
      pad.add(std::to_string(h.pad));
      from_s.add(number(h.from_s));
      to_s.add(h.to_s ? number(*h.to_s) : "NULL");
    }
    ArrayText f[8];
    for (const SegmentMotion& s : m.flights) {
      int i = 0;
      for (double v : {s.a.x, s.a.y, s.a.z, s.t0, s.b.x, s.b.y, s.b.z, s.t1}) f[i++].add(number(v));
    }
    Params p{m.id, m.order_json, m.plan_json, number(m.takeoff_s), hangar.text(), pad.text(), from_s.text(), to_s.text(), number(turnaround_s_)};
    for (ArrayText& a : f) p.push_back(a.text());
    return run(kInsertMission, p).integer(0, 0);
  }

  bool remove(const std::string& id) override { return run("DELETE FROM missions WHERE id = $1 RETURNING seq", {id}).rows() > 0; }

  std::int64_t insert(const StoreOutage& o) override {
    const Result r = run("INSERT INTO outages(hangar, from_s, to_s) VALUES ($1, $2, $3) RETURNING seq", {o.hangar, number(o.from_s), number(o.to_s)});
    return r.integer(0, 0);
  }

 private:
  static std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  }

  bool has_meta() { return run("SELECT 1 FROM pg_catalog.pg_tables WHERE tablename = 'meta' AND schemaname = current_schema()").rows() > 0; }

  // prepare: keep the statement prepared on this connection (a text that recurs, not one built per call).
  Result run(const char* sql, const Params& params = {}, bool prepare = true) {
    std::vector<const char*> values;
    for (const auto& p : params) values.push_back(p ? p->c_str() : nullptr);
    if (params.empty()) return checked(PQexec(conn_, sql));
    if (!prepare) return checked(PQexecParams(conn_, sql, static_cast<int>(values.size()), nullptr, values.data(), nullptr, nullptr, 0));
    // A statement with parameters is prepared the first time on this connection (the server parses
    // it once, not for every booking).
    auto named = prepared_.find(sql);
    if (named == prepared_.end()) {
      const std::string name = "hp" + std::to_string(prepared_.size());
      checked(PQprepare(conn_, name.c_str(), sql, static_cast<int>(values.size()), nullptr));
      named = prepared_.emplace(sql, name).first;
    }
    return checked(PQexecPrepared(conn_, named->second.c_str(), static_cast<int>(values.size()), values.data(), nullptr, nullptr, 0));
  }

  Result checked(PGresult* r) {
    const ExecStatusType status = PQresultStatus(r);
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK) {
      const char* state = PQresultErrorField(r, PG_DIAG_SQLSTATE);
      const std::string why = trimmed(PQresultErrorMessage(r)) + (state ? " (SQLSTATE " + std::string(state) + ")" : "");
      PQclear(r);
      if (PQstatus(conn_) != CONNECTION_OK) throw InputError(uri_, "", "the PostgreSQL server went away: " + why);
      throw std::runtime_error(uri_ + ": PostgreSQL: " + why);
    }
    return Result(r);
  }

  // The missions of the given seqs (ascending), three prepared statements in all (a booker reads
  // the others' few missions before every booking: parsing and planning a list each time cost the
  // server more than reading it).
  std::vector<StoreMission> missions(const std::vector<std::int64_t>& seqs, MissionRows what) {
    std::vector<StoreMission> out;
    if (seqs.empty()) return out;
    ArrayText list;
    for (std::int64_t seq : seqs) list.add(std::to_string(seq));
    const Params p{list.text()};
    std::map<std::int64_t, std::size_t> at;
    const Result rows = run(what == MissionRows::whole ? "SELECT seq, id, order_json, plan_json, takeoff_s FROM missions WHERE seq = ANY($1::int8[]) ORDER BY seq"
                                                       : "SELECT seq, id, '', '', takeoff_s FROM missions WHERE seq = ANY($1::int8[]) ORDER BY seq",
                            p);
    for (int i = 0; i < rows.rows(); ++i) {
      at[rows.integer(i, 0)] = out.size();
      out.push_back({rows.integer(i, 0), rows.text(i, 1), rows.text(i, 2), rows.text(i, 3), rows.real(i, 4), {}, {}});
    }
    const Result holds = run("SELECT mission_seq, hangar, pad, from_s, to_s FROM pad_holds WHERE mission_seq = ANY($1::int8[]) ORDER BY mission_seq, k", p);
    for (int i = 0; i < holds.rows(); ++i)
      out[at.at(holds.integer(i, 0))].holds.push_back({holds.text(i, 1), static_cast<int>(holds.integer(i, 2)), holds.real(i, 3),
                                                       holds.null(i, 4) ? std::nullopt : std::optional<double>(holds.real(i, 4))});
    const Result flights = run("SELECT mission_seq, ax, ay, az, at, bx, by, bz, bt FROM flights WHERE mission_seq = ANY($1::int8[]) ORDER BY mission_seq, id", p);
    for (int i = 0; i < flights.rows(); ++i)
      out[at.at(flights.integer(i, 0))].flights.push_back({{flights.real(i, 1), flights.real(i, 2), flights.real(i, 3)},
                                                           {flights.real(i, 5), flights.real(i, 6), flights.real(i, 7)},
                                                           flights.real(i, 4),
                                                           flights.real(i, 8)});
    if (out.size() != seqs.size()) throw InputError(uri_, "", "a mission vanished while it was read");
    return out;
  }

  std::string uri_;
  PGconn* conn_ = nullptr;
  bool in_write_ = false;
  std::map<std::string, std::string> prepared_;  // statement text -> its name on this connection
  double turnaround_s_ = -1.0;  // read from meta with the header
};

}  // namespace

void create_postgres_store(const std::string& uri, const StoreHeader& header) { PostgresStore(uri).create(header); }

std::unique_ptr<ReservationStore> open_postgres_store(const std::string& uri) {
  auto store = std::make_unique<PostgresStore>(uri);
  store->upgrade_if_old();
  return store;
}

}  // namespace hp
