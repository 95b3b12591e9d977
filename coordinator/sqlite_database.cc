#include "coordinator/sqlite_database.h"

#include <sqlite3.h>

#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "spdlog/spdlog.h"

namespace neuroaction::coordinator {
namespace {

absl::StatusCode CodeOf(int code) {
  switch (code & 0xff) {  // the primary code of an extended one
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return absl::StatusCode::kUnavailable;
    case SQLITE_FULL:
    case SQLITE_NOMEM:
      return absl::StatusCode::kResourceExhausted;
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
      return absl::StatusCode::kDataLoss;
    case SQLITE_CANTOPEN:
    case SQLITE_PERM:
    case SQLITE_READONLY:
      return absl::StatusCode::kPermissionDenied;
    case SQLITE_CONSTRAINT:
    case SQLITE_MISMATCH:
    case SQLITE_RANGE:
      return absl::StatusCode::kInvalidArgument;
    default:
      return absl::StatusCode::kInternal;
  }
}

}  // namespace

absl::StatusOr<std::unique_ptr<SqliteDatabase>> SqliteDatabase::Open(const std::string& path, Mode mode) {
  std::error_code error;
  const bool exists = std::filesystem::exists(path, error);
  if (error) return absl::InternalError(absl::StrCat(path, ": cannot check whether it exists: ", error.message()));
  if (mode == Mode::kCreate && exists) {
    return absl::AlreadyExistsError(absl::StrCat(path, " exists already"));
  }
  if (mode != Mode::kCreate && !exists) return absl::NotFoundError(absl::StrCat(path, " does not exist"));
  const int flags = mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY
                    : mode == Mode::kCreate ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE
                                            : SQLITE_OPEN_READWRITE;
  sqlite3* db = nullptr;
  const int code = sqlite3_open_v2(path.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (code != SQLITE_OK) {
    absl::Status status(
        CodeOf(code), absl::StrCat(path, ": cannot open: ", db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(code)));
    // A failed open still allocates a handle (unless out of memory).
    if (db != nullptr && sqlite3_close(db) != SQLITE_OK) spdlog::error("{}: cannot close after a failed open", path);
    return status;
  }
  std::unique_ptr<SqliteDatabase> database(new SqliteDatabase(db, path));
  if (absl::Status s = database->StatusOf(sqlite3_extended_result_codes(db, 1), "enabling extended result codes");
      !s.ok()) {
    return s;
  }
  return database;
}

SqliteDatabase::~SqliteDatabase() {
  const int code = sqlite3_close(db_);
  if (code != SQLITE_OK) spdlog::error("{}: cannot close: {}", path_, sqlite3_errstr(code));
}

absl::Status SqliteDatabase::StatusOf(int code, absl::string_view what) const {
  if (code == SQLITE_OK || code == SQLITE_ROW || code == SQLITE_DONE) return absl::OkStatus();
  return absl::Status(CodeOf(code),
                      absl::StrCat(path_, ": ", what, ": ", sqlite3_errmsg(db_), " (", sqlite3_errstr(code), ")"));
}

absl::Status SqliteDatabase::Execute(absl::string_view sql, absl::string_view what) {
  char* message = nullptr;
  const int code = sqlite3_exec(db_, std::string(sql).c_str(), nullptr, nullptr, &message);
  if (code == SQLITE_OK) return absl::OkStatus();
  absl::Status status(CodeOf(code),
                      absl::StrCat(path_, ": ", what, ": ", message != nullptr ? message : sqlite3_errstr(code)));
  sqlite3_free(message);
  return status;
}

absl::StatusOr<SqliteStatement> SqliteDatabase::Prepare(absl::string_view sql, absl::string_view what) {
  sqlite3_stmt* statement = nullptr;
  const int code = sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &statement, nullptr);
  if (absl::Status s = StatusOf(code, absl::StrCat(what, " (preparing)")); !s.ok()) {
    sqlite3_finalize(statement);  // a no-op on null; its code repeats the prepare's
    return s;
  }
  return SqliteStatement(this, statement, std::string(what));
}

absl::Status SqliteDatabase::RollBack(const absl::Status& cause, absl::string_view what) {
  // SQLite may have rolled back already (e.g. after SQLITE_FULL); then
  // there is no transaction left to end and ROLLBACK would only fail.
  if (sqlite3_get_autocommit(db_) != 0) return cause;
  if (absl::Status s = Execute("ROLLBACK", what); !s.ok()) {
    return absl::Status(cause.code(), absl::StrCat(cause.message(), "; then rolling back failed: ", s.message()));
  }
  return cause;
}

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : database_(other.database_), statement_(other.statement_), what_(std::move(other.what_)) {
  other.statement_ = nullptr;
}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(statement_);
    database_ = other.database_;
    statement_ = other.statement_;
    what_ = std::move(other.what_);
    other.statement_ = nullptr;
  }
  return *this;
}

// sqlite3_finalize returns the code of the statement's last step, which the
// step itself reported already; finalizing never fails otherwise.
SqliteStatement::~SqliteStatement() { sqlite3_finalize(statement_); }

absl::Status SqliteStatement::Bound(int code, int index) const {
  return database_->StatusOf(code, absl::StrCat(what_, " (binding parameter ", index, ")"));
}

absl::Status SqliteStatement::BindInt(int index, int64_t value) {
  return Bound(sqlite3_bind_int64(statement_, index, value), index);
}

absl::Status SqliteStatement::BindDouble(int index, double value) {
  return Bound(sqlite3_bind_double(statement_, index, value), index);
}

absl::Status SqliteStatement::BindText(int index, absl::string_view value) {
  return Bound(sqlite3_bind_text64(statement_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
               index);
}

absl::Status SqliteStatement::BindBlob(int index, absl::string_view bytes) {
  return Bound(sqlite3_bind_blob64(statement_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT), index);
}

absl::Status SqliteStatement::BindNull(int index) { return Bound(sqlite3_bind_null(statement_, index), index); }

absl::StatusOr<bool> SqliteStatement::Step() {
  const int code = sqlite3_step(statement_);
  if (code == SQLITE_ROW) return true;
  if (code == SQLITE_DONE) return false;
  return database_->StatusOf(code, what_);
}

absl::Status SqliteStatement::Run() {
  absl::StatusOr<bool> row = Step();
  if (!row.ok()) {
    // Reset repeats the step's error code; the step's status says it all.
    sqlite3_reset(statement_);
    return row.status();
  }
  return Reset();
}

absl::Status SqliteStatement::Reset() {
  return database_->StatusOf(sqlite3_reset(statement_), absl::StrCat(what_, " (reset)"));
}

bool SqliteStatement::IsNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

int64_t SqliteStatement::Int(int column) const { return sqlite3_column_int64(statement_, column); }

double SqliteStatement::Double(int column) const { return sqlite3_column_double(statement_, column); }

std::string SqliteStatement::Text(int column) const {
  const unsigned char* text = sqlite3_column_text(statement_, column);
  const int bytes = sqlite3_column_bytes(statement_, column);
  return text == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(text), bytes);
}

std::string SqliteStatement::Blob(int column) const {
  const void* blob = sqlite3_column_blob(statement_, column);
  const int bytes = sqlite3_column_bytes(statement_, column);
  return blob == nullptr ? std::string() : std::string(static_cast<const char*>(blob), bytes);
}

}  // namespace neuroaction::coordinator
