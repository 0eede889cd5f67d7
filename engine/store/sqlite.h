#pragma once
// Thin RAII over sqlite3: a connection, prepared statements and transactions.
// Errors throw std::runtime_error with SQLite's message.
#include <cstdint>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace studyrun::store {

class Database {
 public:
  enum class Mode { kReadWriteCreate, kReadOnly };
  Database(const std::string& path, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void Exec(const std::string& sql);
  int64_t QueryInt(const std::string& sql);
  int64_t LastInsertRowId() const;
  sqlite3* handle() { return db_; }

 private:
  sqlite3* db_ = nullptr;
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

  enum class Kind { kInteger, kReal, kText, kBlob, kNull };
  int ColumnCount() const;
  std::string ColumnName(int i) const;
  Kind ColumnKind(int i) const;
  double Double(int i) const;
  int64_t Int(int i) const;
  std::string Text(int i) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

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

}  // namespace studyrun::store
