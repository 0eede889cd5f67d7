#pragma once
// Thin RAII over sqlite3: a connection, prepared statements and transactions.
// Errors throw StoreError, whose message starts with the database's path:
// every failure of the environment (not a database, locked, disk full,
// read-only) names the file it concerns.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace studyrun::store {

/// A failure of the database or its file system (not of the input, not of a case).
class StoreError : public std::runtime_error {
 public:
  explicit StoreError(const std::string& message, int sqlite_code = 0)
      : std::runtime_error(message), sqlite_code_(sqlite_code) {}
  /// SQLite's (extended) result code, 0 when the error is not SQLite's.
  int sqlite_code() const { return sqlite_code_; }
  /// The data could not be stored as given (a NOT NULL value that is NaN, a
  /// constraint): a fault of that data, not of the database or its disk.
  bool IsDataError() const;

 private:
  int sqlite_code_;
};

/// SQLite's unix file system limit on a database's full path name.
inline constexpr size_t kMaxDatabasePath = 512;

/// Refuses (StoreError) a name that cannot be a database file: "", ":memory:",
/// or a full path at SQLite's length limit.
void CheckDatabasePath(const std::string& path);

class Database {
 public:
  enum class Mode {
    /// Open or create for writing (the caller sets it up with PrepareForWriting).
    kReadWriteCreate,
    /// Reads only, and works on read-only media: a database without a live
    /// write-ahead log is opened so that it leaves no -wal/-shm files behind
    /// (immutable where the folder cannot be written); with a live log, as a
    /// plain read-only reader beside its writer. Writes are refused.
    kReadOnly,
  };
  /// `path` is always a file name, never a URI; ":memory:" and "" are refused.
  Database(const std::string& path, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// WAL journal, NORMAL sync, a large page cache: the single writer's set-up.
  void PrepareForWriting();
  void Exec(const std::string& sql);
  int64_t QueryInt(const std::string& sql);
  int64_t LastInsertRowId() const;
  /// Rows changed by the last INSERT, UPDATE or DELETE.
  int64_t Changes() const;
  sqlite3* handle() { return db_; }
  const std::string& path() const { return path_; }
  /// Throws StoreError "<path>: <what>: <SQLite's message>".
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& Bind(int index, double value);
  Statement& Bind(int index, int64_t value);
  Statement& Bind(int index, int value) { return Bind(index, static_cast<int64_t>(value)); }
  Statement& Bind(int index, std::string_view value);
  Statement& BindNull(int index);
  /// Steps once: true while a row is available.
  bool Step();
  /// Runs a statement that returns no rows, then resets it for reuse.
  void Run();
  void Reset();
  /// True when the statement cannot change the database (sqlite3_stmt_readonly).
  bool ReadOnly() const;

  enum class Kind { kInteger, kReal, kText, kBlob, kNull };
  int ColumnCount() const;
  std::string ColumnName(int i) const;
  Kind ColumnKind(int i) const;
  double Double(int i) const;
  int64_t Int(int i) const;
  std::string Text(int i) const;

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// Prepares exactly one statement from user text; refuses text holding a
/// second statement after the first (std::invalid_argument).
std::unique_ptr<Statement> PrepareSingleStatement(Database& db, const std::string& sql);
/// PrepareSingleStatement, refusing (std::invalid_argument) a statement
/// that could write, before it runs; the pragmas that only read pass.
std::unique_ptr<Statement> PrepareReadOnlyStatement(Database& db, const std::string& sql);

/// BEGIN IMMEDIATE on construction, ROLLBACK on destruction unless committed.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  void Commit();

 private:
  Database& db_;
  bool open_ = true;
};

/// SAVEPOINT on construction, ROLLBACK TO + RELEASE on destruction unless
/// released: one case's rows inside a batch transaction.
class Savepoint {
 public:
  explicit Savepoint(Database& db);
  ~Savepoint();
  void Release();

 private:
  Database& db_;
  bool open_ = true;
};

}  // namespace studyrun::store
