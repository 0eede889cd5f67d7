#include "engine/store/sqlite.h"

#include <unistd.h>

#include <cctype>
#include <regex>

#include <fmt/format.h>
#include <sqlite3.h>

namespace studyrun::store {

namespace {

std::string AbsolutePath(const std::string& path) {
  if (!path.empty() && path.front() == '/') return path;
  char cwd[4096];
  if (!getcwd(cwd, sizeof cwd)) return path;
  return std::string(cwd) + "/" + path;
}

std::string Folder(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// A file: URI for an absolute path (percent-encoding all but unreserved bytes).
std::string FileUri(const std::string& absolute, const char* query) {
  std::string uri = "file:";
  for (unsigned char c : absolute) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~')
      uri += static_cast<char>(c);
    else
      uri += fmt::format("%{:02X}", c);
  }
  return uri + "?" + query;
}

// The name handed to sqlite3_open_v2: always a plain file name. A name that
// starts with "file:" would be read as a URI (Debian's SQLite enables them),
// so it is made explicitly relative.
std::string PlainFileName(const std::string& path) {
  if (path.rfind("file:", 0) == 0) return "./" + path;
  return path;
}

}  // namespace

void CheckDatabasePath(const std::string& path) {
  if (path.empty()) throw StoreError("the database name is empty");
  if (path == ":memory:")
    throw StoreError(":memory: is an in-memory database that keeps nothing: give a file name");
  const size_t length = AbsolutePath(path).size();
  if (length >= kMaxDatabasePath)
    throw StoreError(fmt::format("{}: the full path is {} characters long; SQLite accepts database paths of fewer than {}",
                                 path, length, kMaxDatabasePath));
}

bool StoreError::IsDataError() const {
  const int primary = sqlite_code_ & 0xff;
  return primary == SQLITE_CONSTRAINT || primary == SQLITE_MISMATCH || primary == SQLITE_TOOBIG || primary == SQLITE_RANGE;
}

Database::Database(const std::string& path, Mode mode) : path_(path) {
  CheckDatabasePath(path);
  std::string name = PlainFileName(path);
  int flags = SQLITE_OPEN_NOMUTEX;
  if (mode == Mode::kReadWriteCreate) {
    flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  } else if (access((path + "-wal").c_str(), F_OK) == 0) {
    flags |= SQLITE_OPEN_READONLY;  // a writer is (or was) at work: read beside it
  } else if (access(path.c_str(), W_OK) == 0 && access(Folder(AbsolutePath(path)).c_str(), W_OK) == 0) {
    // No live log: a read-write connection (kept read-only by query_only)
    // removes the -wal/-shm files it needs when it closes.
    flags |= SQLITE_OPEN_READWRITE;
  } else {
    // Read-only media: nothing can change the file, and nothing may be created.
    flags |= SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
    name = FileUri(AbsolutePath(path), "immutable=1");
  }
  if (sqlite3_open_v2(name.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = fmt::format("{}: cannot open the database: {}", path, db_ ? sqlite3_errmsg(db_) : "out of memory");
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(message);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 10000);
  // Belt and braces for readers: refuse writes even through ATTACH or pragmas.
  if (mode == Mode::kReadOnly) Exec("PRAGMA query_only = ON");
}

void Database::PrepareForWriting() {
  // 16 KiB pages for a new database (an existing one keeps its own): fewer,
  // fuller pages for the appended rows; measured against 4 and 64 KiB, the
  // best at 1e5 cases (1.15 s against 1.23 s) and at 1e7 (280 s against 325
  // and 365 s), where every slice rewrites the pages of the random hash index.
  Exec("PRAGMA page_size = 16384");
  Exec("PRAGMA journal_mode = WAL");
  Exec("PRAGMA synchronous = NORMAL");
  // Checkpoint every 2,500 pages (40 MB of log at 16 KiB) rather than 1,000:
  // fewer syncs, and each index page rewritten once per checkpoint, not per
  // commit; the checkpoints run while the other workers compute.
  Exec("PRAGMA wal_autocheckpoint = 2500");
  // Large transactions (a chunk of the plan) stay in memory until commit.
  Exec("PRAGMA cache_size = -65536");
  // REFERENCES clauses document the schema; the single writer keeps them
  // true, so SQLite's per-row foreign-key lookups are left off (speed).
}

Database::~Database() { sqlite3_close(db_); }

void Database::Fail(const std::string& what) const {
  throw StoreError(fmt::format("{}: {}: {}", path_, what, db_ ? sqlite3_errmsg(db_) : "out of memory"),
                   db_ ? sqlite3_extended_errcode(db_) : SQLITE_NOMEM);
}

void Database::Exec(const std::string& sql) {
  char* message = nullptr;
  if (const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message); rc != SQLITE_OK) {
    std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    throw StoreError(fmt::format("{}: SQL error: {}", path_, text), sqlite3_extended_errcode(db_));
  }
}

int64_t Database::QueryInt(const std::string& sql) {
  Statement s(*this, sql);
  if (!s.Step()) throw StoreError(path_ + ": query returned no row: " + sql);
  return s.Int(0);
}

int64_t Database::LastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }
int64_t Database::Changes() const { return sqlite3_changes64(db_); }

Statement::Statement(Database& db, std::string_view sql) : db_(db) {
  if (sqlite3_prepare_v2(db_.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr) != SQLITE_OK)
    db_.Fail("SQL error");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::Bind(int i, double v) {
  if (sqlite3_bind_double(stmt_, i, v) != SQLITE_OK) db_.Fail("bind");
  return *this;
}
Statement& Statement::Bind(int i, int64_t v) {
  if (sqlite3_bind_int64(stmt_, i, v) != SQLITE_OK) db_.Fail("bind");
  return *this;
}
Statement& Statement::Bind(int i, std::string_view v) {
  if (sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT) != SQLITE_OK) db_.Fail("bind");
  return *this;
}
Statement& Statement::BindNull(int i) {
  if (sqlite3_bind_null(stmt_, i) != SQLITE_OK) db_.Fail("bind");
  return *this;
}

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const std::string message = sqlite3_errmsg(db_.handle());
  const int code = sqlite3_extended_errcode(db_.handle());
  sqlite3_reset(stmt_);  // leave the statement reusable after an error
  throw StoreError(fmt::format("{}: SQL error: {}", db_.path(), message), code);
}

void Statement::Run() {
  while (Step()) {
  }
  Reset();
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::ReadOnly() const { return sqlite3_stmt_readonly(stmt_) != 0; }

int Statement::ColumnCount() const { return sqlite3_column_count(stmt_); }
std::string Statement::ColumnName(int i) const { return sqlite3_column_name(stmt_, i); }
Statement::Kind Statement::ColumnKind(int i) const {
  switch (sqlite3_column_type(stmt_, i)) {
    case SQLITE_INTEGER: return Kind::kInteger;
    case SQLITE_FLOAT: return Kind::kReal;
    case SQLITE_TEXT: return Kind::kText;
    case SQLITE_BLOB: return Kind::kBlob;
    default: return Kind::kNull;
  }
}
double Statement::Double(int i) const { return sqlite3_column_double(stmt_, i); }
int64_t Statement::Int(int i) const { return sqlite3_column_int64(stmt_, i); }
std::string Statement::Text(int i) const {
  const auto* t = sqlite3_column_text(stmt_, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

std::unique_ptr<Statement> PrepareSingleStatement(Database& db, const std::string& sql) {
  // What follows the first statement may be blank or comments, nothing else.
  const char* tail = nullptr;
  sqlite3_stmt* first = nullptr;
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), static_cast<int>(sql.size()), &first, &tail) != SQLITE_OK)
    db.Fail("SQL error");
  sqlite3_finalize(first);
  if (!first) throw std::invalid_argument("the query holds no SQL statement");
  while (tail && *tail) {
    sqlite3_stmt* next = nullptr;
    const char* rest = nullptr;
    if (sqlite3_prepare_v2(db.handle(), tail, -1, &next, &rest) != SQLITE_OK || next) {
      sqlite3_finalize(next);
      std::string second(tail);
      second.erase(0, std::min(second.size(), second.find_first_not_of(" \t\r\n;")));
      throw std::invalid_argument(fmt::format(
          "the query holds more than one SQL statement (the second starts '{:.40}'); give one statement", second));
    }
    if (rest == tail) break;
    tail = rest;
  }
  return std::make_unique<Statement>(db, sql);
}

namespace {

// sqlite3_stmt_readonly() counts `PRAGMA journal_mode` as a write even in
// its query form (no value), which only reports the mode: that form, and only
// that form, reads. Every other read-only pragma passes the general check;
// `journal_mode = X`, wal_checkpoint and incremental_vacuum stay refused.
bool JournalModeQuery(const std::string& sql) {
  static const std::regex form(R"(\s*pragma\s+(?:(?:\w+|"[^"]*")\s*\.\s*)?journal_mode\s*;?\s*)", std::regex::icase);
  return std::regex_match(sql, form);
}

}  // namespace

std::unique_ptr<Statement> PrepareReadOnlyStatement(Database& db, const std::string& sql) {
  auto s = PrepareSingleStatement(db, sql);
  // Refused before it runs: a statement that could write (VACUUM INTO
  // would create its file even when query_only stops the rest).
  if (!s->ReadOnly() && !JournalModeQuery(sql)) throw std::invalid_argument("query is read-only: the statement would write");
  return s;
}

Transaction::Transaction(Database& db) : db_(db) { db_.Exec("BEGIN IMMEDIATE"); }
Transaction::~Transaction() {
  if (open_) {
    try {
      db_.Exec("ROLLBACK");
    } catch (...) {
    }
  }
}
void Transaction::Commit() {
  db_.Exec("COMMIT");
  open_ = false;
}

Savepoint::Savepoint(Database& db) : db_(db) { db_.Exec("SAVEPOINT one_case"); }
Savepoint::~Savepoint() {
  if (open_) {
    try {
      db_.Exec("ROLLBACK TO one_case");
      db_.Exec("RELEASE one_case");
    } catch (...) {
    }
  }
}
void Savepoint::Release() {
  db_.Exec("RELEASE one_case");
  open_ = false;
}

}  // namespace studyrun::store
