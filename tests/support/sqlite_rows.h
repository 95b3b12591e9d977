// The rows of a query on a SQLite file as comparable strings, for tests that
// compare run stores (DIR/run.sqlite) without trusting the code that wrote them.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace neuroaction::testing {

// One value of every column of every row of `sql`, typed and exact (REALs
// by their bits), so two databases compare equal only if their rows do. For
// a finished store (its writer closed it).
inline std::vector<std::string> Rows(const std::filesystem::path& database, const std::string& sql) {
  sqlite3* db = nullptr;
  std::vector<std::string> rows;
  // immutable: for a store no process writes any more; unlike a plain
  // read-only open it leaves no -wal or -shm file behind in the run directory.
  const std::string uri = "file:" + database.string() + "?immutable=1";
  if (sqlite3_open_v2(uri.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << database << ": " << sqlite3_errmsg(db);
    sqlite3_close(db);
    return rows;
  }
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db);
  } else {
    int code = SQLITE_ROW;
    while ((code = sqlite3_step(statement)) == SQLITE_ROW) {
      std::ostringstream row;
      for (int c = 0; c < sqlite3_column_count(statement); ++c) {
        switch (sqlite3_column_type(statement, c)) {
          case SQLITE_INTEGER:
            row << "i" << sqlite3_column_int64(statement, c);
            break;
          case SQLITE_FLOAT: {
            const double value = sqlite3_column_double(statement, c);
            uint64_t bits = 0;
            std::memcpy(&bits, &value, sizeof bits);
            row << "f" << bits;
            break;
          }
          case SQLITE_NULL:
            row << "null";
            break;
          default:  // text and blobs, by their bytes
            row << "b"
                << std::string(static_cast<const char*>(sqlite3_column_blob(statement, c)),
                               static_cast<size_t>(sqlite3_column_bytes(statement, c)));
        }
        row << "|";
      }
      rows.push_back(row.str());
    }
    if (code != SQLITE_DONE) ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db);
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return rows;
}

}  // namespace neuroaction::testing
