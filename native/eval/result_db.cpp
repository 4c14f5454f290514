#include "result_db.hpp"

#include <nlohmann/json.hpp>
#include <sqlite3.h>
#include <utility>

namespace lnslab::native {
namespace {

using json = nlohmann::json;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS cells (
  key TEXT PRIMARY KEY,
  ordinal INTEGER NOT NULL,      -- position in the plan (initial states first)
  kind TEXT NOT NULL,            -- 'initial' or 'lns'
  map TEXT NOT NULL,
  agents INTEGER NOT NULL,
  scenario INTEGER NOT NULL,
  seed INTEGER NOT NULL,
  init_solver TEXT NOT NULL,
  method TEXT,
  strategy TEXT,
  replan TEXT,
  size INTEGER,                  -- NULL: the strategy's own sizes
  time_limit_s REAL NOT NULL,
  variant TEXT,
  initial_key TEXT,
  settings TEXT NOT NULL,
  status TEXT NOT NULL,
  attempts INTEGER NOT NULL DEFAULT 0,
  exit_code INTEGER,
  signal INTEGER,
  message TEXT,
  command TEXT,
  started_at TEXT,
  finished_at TEXT,
  wall_s REAL,
  final_delay INTEGER,
  initial_delay INTEGER,
  auc_1e4 REAL,
  iterations INTEGER,
  solution_hash TEXT,
  result TEXT                    -- the full result JSON of the last attempt
);
CREATE TABLE IF NOT EXISTS collected (file TEXT PRIMARY KEY, lines INTEGER NOT NULL);
)sql";

// A prepared statement, finalized on destruction.
class Statement {
public:
    Statement(sqlite3* db, const char* sql) : db_(db) {
        if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) stmt_ = nullptr;
    }
    ~Statement() { sqlite3_finalize(stmt_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    bool ok() const { return stmt_ != nullptr; }
    void bind(int i, const std::string& text) { sqlite3_bind_text(stmt_, i, text.c_str(), -1, SQLITE_TRANSIENT); }
    void bind(int i, long long x) { sqlite3_bind_int64(stmt_, i, x); }
    void bind(int i, double x) { sqlite3_bind_double(stmt_, i, x); }
    template <class T>
    void bind(int i, const std::optional<T>& x) {
        if (x) {
            bind(i, *x);
        } else {
            sqlite3_bind_null(stmt_, i);
        }
    }
    void bind_text_or_null(int i, const std::string& text) {
        if (text.empty()) {
            sqlite3_bind_null(stmt_, i);
        } else {
            bind(i, text);
        }
    }
    /// Makes the statement ready to run again with new bindings.
    void reset() {
        sqlite3_reset(stmt_);
        sqlite3_clear_bindings(stmt_);
    }
    /// SQLITE_ROW, SQLITE_DONE or an error code.
    int step() { return sqlite3_step(stmt_); }
    std::string text(int column) const {
        const unsigned char* t = sqlite3_column_text(stmt_, column);
        return t == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(t));
    }
    bool is_null(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
    long long integer(int column) const { return sqlite3_column_int64(stmt_, column); }
    double real(int column) const { return sqlite3_column_double(stmt_, column); }
    Status error(const std::string& what) const { return Status::error(what + ": " + sqlite3_errmsg(db_)); }

private:
    sqlite3* db_;
    sqlite3_stmt* stmt_ = nullptr;
};

Status run(Statement& s, const std::string& what) {
    if (!s.ok()) return s.error(what);
    const int rc = s.step();
    if (rc != SQLITE_DONE && rc != SQLITE_ROW) return s.error(what);
    return Status::ok();
}

std::string kind_name(CellKind kind) { return kind == CellKind::kInitial ? "initial" : "lns"; }

// The result as stored: compact JSON (solve writes it indented).
std::string compact(const std::string& result) {
    if (result.empty()) return result;
    const json j = json::parse(result, nullptr, false);
    return j.is_discarded() ? result : j.dump();
}

// Binds the outcome to ?1..?14 of kSetOutcome (?15 is the key).
void bind_outcome(Statement& s, const AttemptOutcome& o) {
    const Headline h = headline_of(o.result);
    s.bind(1, std::string(status_name(o.status)));
    s.bind(2, o.exit_code ? std::optional<long long>(*o.exit_code) : std::nullopt);
    s.bind(3, o.signal ? std::optional<long long>(*o.signal) : std::nullopt);
    s.bind_text_or_null(4, o.message);
    s.bind_text_or_null(5, o.command);
    s.bind_text_or_null(6, o.started_at);
    s.bind_text_or_null(7, o.finished_at);
    s.bind(8, o.wall_s);
    s.bind(9, h.final_delay);
    s.bind(10, h.initial_delay);
    s.bind(11, h.auc_1e4);
    s.bind(12, h.iterations);
    s.bind_text_or_null(13, h.solution_hash);
    s.bind_text_or_null(14, compact(o.result));
}

constexpr const char* kSetOutcome =
    "status = ?1, exit_code = ?2, signal = ?3, message = ?4, command = coalesce(?5, command), "
    "started_at = coalesce(?6, started_at), finished_at = ?7, wall_s = ?8, final_delay = ?9, initial_delay = ?10, "
    "auc_1e4 = ?11, iterations = ?12, solution_hash = ?13, result = ?14";

}  // namespace

Headline headline_of(const std::string& result) {
    Headline h;
    if (result.empty()) return h;
    const json j = json::parse(result, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return h;
    auto integer = [&j](const char* a, const char* b) -> std::optional<long long> {
        if (!j.contains(a)) return std::nullopt;
        const json& v = b == nullptr ? j[a] : (j[a].is_object() && j[a].contains(b) ? j[a][b] : json());
        return v.is_number_integer() ? std::optional<long long>(v.get<long long>()) : std::nullopt;
    };
    h.final_delay = integer("final", "delay");
    h.initial_delay = integer("initial", "delay");
    h.iterations = integer("iterations", nullptr);
    if (j.contains("auc_1e4") && j["auc_1e4"].is_number()) h.auc_1e4 = j["auc_1e4"].get<double>();
    if (j.contains("solution_hash") && j["solution_hash"].is_string()) h.solution_hash = j["solution_hash"].get<std::string>();
    return h;
}

Result<ResultDb> ResultDb::open(const std::string& path, bool read_only) {
    sqlite3* handle = nullptr;
    const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    if (sqlite3_open_v2(path.c_str(), &handle, flags, nullptr) != SQLITE_OK) {
        std::string message = handle != nullptr ? sqlite3_errmsg(handle) : "out of memory";
        sqlite3_close(handle);
        return Status::error("cannot open database '" + path + "': " + message);
    }
    ResultDb db(handle);
    sqlite3_busy_timeout(handle, 10000);
    if (!read_only) {
        if (Status s = db.exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;"); !s.is_ok()) return s;
        if (Status s = db.exec(kSchema); !s.is_ok()) return s;
    } else {
        Statement probe(handle, "SELECT count(*) FROM cells");
        if (!probe.ok()) return Status::error("'" + path + "' is not an lnslab eval database: " + sqlite3_errmsg(handle));
    }
    return db;
}

ResultDb::ResultDb(ResultDb&& other) noexcept : db_(std::exchange(other.db_, nullptr)) {}

ResultDb& ResultDb::operator=(ResultDb&& other) noexcept {
    if (this != &other) {
        sqlite3_close(db_);
        db_ = std::exchange(other.db_, nullptr);
    }
    return *this;
}

ResultDb::~ResultDb() { sqlite3_close(db_); }

Status ResultDb::exec(const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
        const std::string message = error != nullptr ? error : sqlite3_errmsg(db_);
        sqlite3_free(error);
        return Status::error("database: " + message);
    }
    return Status::ok();
}

Status ResultDb::transaction(const std::function<Status()>& body) {
    if (Status s = exec("BEGIN IMMEDIATE"); !s.is_ok()) return s;
    Status result = body();
    if (!result.is_ok()) {
        (void)exec("ROLLBACK");
        return result;
    }
    if (Status s = exec("COMMIT"); !s.is_ok()) {
        (void)exec("ROLLBACK");
        return s;
    }
    return Status::ok();
}

Status ResultDb::sync_cells(const std::vector<Cell>& cells) {
    return transaction([&]() -> Status {
        Statement insert(db_,
                         "INSERT INTO cells (key, kind, map, agents, scenario, seed, init_solver, method, strategy, replan, "
                         "size, time_limit_s, variant, initial_key, settings, ordinal, status) "
                         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, 'pending') "
                         "ON CONFLICT(key) DO UPDATE SET status = 'pending', attempts = 0, exit_code = NULL, signal = NULL, "
                         "message = 'the plan changed', final_delay = NULL, initial_delay = NULL, auc_1e4 = NULL, "
                         "iterations = NULL, solution_hash = NULL, result = NULL, settings = excluded.settings, "
                         "method = excluded.method, strategy = excluded.strategy, replan = excluded.replan, "
                         "variant = excluded.variant WHERE cells.settings != excluded.settings");
        // Positions follow the current plan (no row changes status for that).
        Statement order(db_, "UPDATE cells SET ordinal = ?1 WHERE key = ?2 AND ordinal != ?1");
        for (const Cell& c : cells) {
            if (!insert.ok()) return insert.error("database");
            Statement& s = insert;
            s.bind(1, c.key);
            s.bind(2, kind_name(c.kind));
            s.bind(3, c.map);
            s.bind(4, static_cast<long long>(c.agents));
            s.bind(5, static_cast<long long>(c.scenario));
            s.bind(6, static_cast<long long>(c.seed));
            s.bind(7, c.init_solver);
            s.bind_text_or_null(8, c.method);
            s.bind_text_or_null(9, c.strategy);
            s.bind_text_or_null(10, c.replan);
            s.bind(11, c.size ? std::optional<long long>(*c.size) : std::nullopt);
            s.bind(12, c.time_limit_s);
            s.bind_text_or_null(13, c.variant);
            s.bind_text_or_null(14, c.initial_key);
            s.bind(15, c.settings);
            s.bind(16, static_cast<long long>(c.ordinal));
            if (Status st = run(s, "database: storing cell " + c.key); !st.is_ok()) return st;
            s.reset();
            if (!order.ok()) return order.error("database");
            order.bind(1, static_cast<long long>(c.ordinal));
            order.bind(2, c.key);
            if (Status st = run(order, "database: ordering cell " + c.key); !st.is_ok()) return st;
            order.reset();
        }
        return exec("UPDATE cells SET status = 'interrupted', attempts = max(attempts - 1, 0), "
                    "message = 'its runner was killed' WHERE status = 'running'");
    });
}

Result<long long> ResultDb::grant_fresh_attempts() {
    if (Status s = exec("UPDATE cells SET attempts = 0 WHERE status IN ('failed', 'crashed', 'timeout', 'oom')"); !s.is_ok()) {
        return s;
    }
    return static_cast<long long>(sqlite3_changes(db_));
}

Result<std::vector<CellRow>> ResultDb::rows(bool with_results) const {
    const std::string sql = std::string(
                                "SELECT key, kind, map, agents, scenario, seed, init_solver, method, strategy, replan, size, "
                                "time_limit_s, variant, initial_key, settings, status, attempts, exit_code, signal, message, "
                                "command, started_at, finished_at, wall_s, ") +
                            (with_results ? "result" : "NULL") +
                            ", ordinal, final_delay, initial_delay, auc_1e4, iterations, solution_hash FROM cells ORDER BY ordinal, key";
    Statement s(db_, sql.c_str());
    if (!s.ok()) return s.error("database");
    std::vector<CellRow> rows;
    int rc = SQLITE_ROW;
    while ((rc = s.step()) == SQLITE_ROW) {
        CellRow r;
        Cell& c = r.cell;
        c.key = s.text(0);
        c.kind = s.text(1) == "initial" ? CellKind::kInitial : CellKind::kLns;
        c.map = s.text(2);
        c.agents = static_cast<int>(s.integer(3));
        c.scenario = static_cast<int>(s.integer(4));
        c.seed = static_cast<std::uint64_t>(s.integer(5));
        c.init_solver = s.text(6);
        c.method = s.text(7);
        c.strategy = s.text(8);
        c.replan = s.text(9);
        if (!s.is_null(10)) c.size = static_cast<int>(s.integer(10));
        c.time_limit_s = s.real(11);
        c.variant = s.text(12);
        c.initial_key = s.text(13);
        c.settings = s.text(14);
        r.status = parse_status(s.text(15)).value_or(CellStatus::kPending);
        r.attempts = static_cast<int>(s.integer(16));
        AttemptOutcome& o = r.last;
        o.status = r.status;
        if (!s.is_null(17)) o.exit_code = static_cast<int>(s.integer(17));
        if (!s.is_null(18)) o.signal = static_cast<int>(s.integer(18));
        o.message = s.text(19);
        o.command = s.text(20);
        o.started_at = s.text(21);
        o.finished_at = s.text(22);
        o.wall_s = s.real(23);
        o.result = s.text(24);
        c.ordinal = static_cast<int>(s.integer(25));
        Headline& h = r.headline;
        if (!s.is_null(26)) h.final_delay = s.integer(26);
        if (!s.is_null(27)) h.initial_delay = s.integer(27);
        if (!s.is_null(28)) h.auc_1e4 = s.real(28);
        if (!s.is_null(29)) h.iterations = s.integer(29);
        h.solution_hash = s.text(30);
        rows.push_back(std::move(r));
    }
    if (rc != SQLITE_DONE) return s.error("database");
    return rows;
}

Result<std::string> ResultDb::result(const std::string& key) const {
    Statement s(db_, "SELECT result FROM cells WHERE key = ?1");
    if (!s.ok()) return s.error("database");
    s.bind(1, key);
    const int rc = s.step();
    if (rc == SQLITE_ROW) return s.text(0);
    if (rc == SQLITE_DONE) return std::string();
    return s.error("database");
}

Status ResultDb::mark_running(const std::string& key, const std::string& command, const std::string& started_at) {
    Statement s(db_,
                "UPDATE cells SET status = 'running', attempts = attempts + 1, command = ?1, started_at = ?2, "
                "finished_at = NULL, message = NULL WHERE key = ?3");
    if (!s.ok()) return s.error("database");
    s.bind(1, command);
    s.bind(2, started_at);
    s.bind(3, key);
    return run(s, "database: starting " + key);
}

Status ResultDb::finish_attempt(const std::string& key, const AttemptOutcome& outcome) {
    const std::string sql = std::string("UPDATE cells SET ") + kSetOutcome +
                            (outcome.status == CellStatus::kInterrupted ? ", attempts = max(attempts - 1, 0)" : "") +
                            " WHERE key = ?15";
    Statement s(db_, sql.c_str());
    if (!s.ok()) return s.error("database");
    bind_outcome(s, outcome);
    s.bind(15, key);
    return run(s, "database: finishing " + key);
}

Status ResultDb::add_attempt(const std::string& key, const AttemptOutcome& outcome) {
    const std::string sql = std::string("UPDATE cells SET ") + kSetOutcome +
                            (outcome.status == CellStatus::kInterrupted || outcome.status == CellStatus::kNoInitial
                                 ? ""
                                 : ", attempts = attempts + 1") +
                            " WHERE key = ?15 AND status != 'done'";
    Statement s(db_, sql.c_str());
    if (!s.ok()) return s.error("database");
    bind_outcome(s, outcome);
    s.bind(15, key);
    return run(s, "database: storing " + key);
}

Status ResultDb::set_status(const std::string& key, CellStatus status, const std::string& message) {
    Statement s(db_, "UPDATE cells SET status = ?1, message = ?2 WHERE key = ?3");
    if (!s.ok()) return s.error("database");
    s.bind(1, std::string(status_name(status)));
    s.bind(2, message);
    s.bind(3, key);
    return run(s, "database: updating " + key);
}

Result<long long> ResultDb::collected_lines(const std::string& file) const {
    Statement s(db_, "SELECT lines FROM collected WHERE file = ?1");
    if (!s.ok()) return s.error("database");
    s.bind(1, file);
    const int rc = s.step();
    if (rc == SQLITE_ROW) return s.integer(0);
    if (rc == SQLITE_DONE) return 0LL;
    return s.error("database");
}

Status ResultDb::set_collected_lines(const std::string& file, long long lines) {
    Statement s(db_, "INSERT INTO collected (file, lines) VALUES (?1, ?2) ON CONFLICT(file) DO UPDATE SET lines = excluded.lines");
    if (!s.ok()) return s.error("database");
    s.bind(1, file);
    s.bind(2, lines);
    return run(s, "database: collecting " + file);
}

}  // namespace lnslab::native
