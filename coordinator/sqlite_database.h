// A thin RAII layer over the SQLite C API for the run store: one connection,
// prepared statements, and every SQLite return code turned into an
// absl::Status whose message names the database file, what was being done
// and SQLite's own explanation. Not thread-safe (one connection, one user).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

struct sqlite3;
struct sqlite3_stmt;

namespace neuroaction::coordinator {

class SqliteStatement;

class SqliteDatabase {
 public:
  enum class Mode { kCreate, kReadWrite, kReadOnly };

  // kCreate fails with AlreadyExists when `path` exists; kReadWrite and
  // kReadOnly with NotFound when it does not.
  static absl::StatusOr<std::unique_ptr<SqliteDatabase>> Open(const std::string& path, Mode mode);

  // Closes the connection; a failure to close is logged (a destructor has
  // no status to return). Statements must be destroyed first.
  ~SqliteDatabase();
  SqliteDatabase(const SqliteDatabase&) = delete;
  SqliteDatabase& operator=(const SqliteDatabase&) = delete;

  const std::string& path() const { return path_; }

  // Runs one or more statements that return no rows needed by the caller.
  absl::Status Execute(absl::string_view sql, absl::string_view what);
  absl::StatusOr<SqliteStatement> Prepare(absl::string_view sql, absl::string_view what);

  // The status for return code `code` of an operation on this connection
  // (OK for SQLITE_OK, SQLITE_ROW and SQLITE_DONE).
  absl::Status StatusOf(int code, absl::string_view what) const;

  // BEGIN IMMEDIATE ... COMMIT; `body`'s error (or COMMIT's) rolls back.
  template <typename Body>
  absl::Status Transaction(absl::string_view what, Body&& body) {
    if (absl::Status s = Execute("BEGIN IMMEDIATE", what); !s.ok()) return s;
    absl::Status status = body();
    if (status.ok()) status = Execute("COMMIT", what);
    if (!status.ok()) return RollBack(status, what);
    return status;
  }

 private:
  SqliteDatabase(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  absl::Status RollBack(const absl::Status& cause, absl::string_view what);

  friend class SqliteStatement;
  sqlite3* db_;
  std::string path_;
};

// A prepared statement of one SqliteDatabase, which must outlive it.
// Parameters are numbered from 1, result columns from 0 (SQLite's rule).
class SqliteStatement {
 public:
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&& other) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  ~SqliteStatement();

  absl::Status BindInt(int index, int64_t value);
  absl::Status BindDouble(int index, double value);
  absl::Status BindText(int index, absl::string_view value);
  absl::Status BindBlob(int index, absl::string_view bytes);
  absl::Status BindNull(int index);

  // One step: true while a row is available, false when done.
  absl::StatusOr<bool> Step();
  // Steps a statement that returns no rows, then resets it for reuse (the
  // bindings are kept until rebound).
  absl::Status Run();
  absl::Status Reset();

  bool IsNull(int column) const;
  int64_t Int(int column) const;
  double Double(int column) const;
  std::string Text(int column) const;
  std::string Blob(int column) const;

 private:
  SqliteStatement(SqliteDatabase* database, sqlite3_stmt* statement, std::string what)
      : database_(database), statement_(statement), what_(std::move(what)) {}
  absl::Status Bound(int code, int index) const;

  friend class SqliteDatabase;
  SqliteDatabase* database_;
  sqlite3_stmt* statement_;
  std::string what_;
};

}  // namespace neuroaction::coordinator
