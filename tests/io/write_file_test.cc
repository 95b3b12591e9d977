// io::WriteFile, the one function every file NeuroAction writes goes
// through: a file appears at its name whole or not at all, a file already
// there keeps its old contents when a write fails, and a full disk is an
// error naming the file and the system's reason. The full-disk cases run on
// a 64 KiB tmpfs mounted by the test.
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "common/io/file.h"
#include "gtest/gtest.h"
#include "tests/support/tiny_tmpfs.h"

namespace neuroaction::io {
namespace {

namespace fs = std::filesystem;

std::set<std::string> Names(const fs::path& directory) {
  std::set<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory)) names.insert(entry.path().filename());
  return names;
}

class WriteFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("neuroaction_write_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    tmpfs_.reset();  // unmounted before the scratch directory goes
    fs::remove_all(dir_);
  }

  // A full 64 KiB tmpfs at dir_/disk holding `keep` ("old contents") and
  // the filler; false (the test skips) where mounting is not permitted.
  bool MountFullDisk() {
    tmpfs_.emplace(dir_ / "disk", 64 * 1024);
    if (!tmpfs_->mounted()) return false;
    EXPECT_TRUE(WriteFile((disk() / "keep.txt").string(), "old contents\n").ok());
    EXPECT_TRUE(tmpfs_->Fill());
    return true;
  }
  fs::path disk() const { return dir_ / "disk"; }

  fs::path dir_;
  std::optional<testing::TinyTmpfs> tmpfs_;
};

TEST_F(WriteFileTest, ReplacesAFileWholeAndLeavesNoTemporary) {
  const std::string path = (dir_ / "front.csv").string();
  ASSERT_TRUE(WriteFile(path, "f1,f2\n1,2\n").ok());
  ASSERT_TRUE(WriteFile(path, "f1\n3\n").ok());
  EXPECT_EQ(*ReadFile(path), "f1\n3\n");
  ASSERT_TRUE(WriteFile(path, "").ok());
  EXPECT_EQ(*ReadFile(path), "");
  EXPECT_EQ(Names(dir_), std::set<std::string>{"front.csv"});
}

// The run directory removes what a killed writer left by this test; it must
// never match a file of its own or a user's.
TEST(IsWriteFileTemporary, MatchesOnlyWriteFilesTemporaries) {
  EXPECT_TRUE(IsWriteFileTemporary("front.csv.tmp-4242-4243"));
  EXPECT_TRUE(IsWriteFileTemporary("0.safetensors.tmp-1-2"));
  for (const char* name : {"front.csv", "front.csv.tmp", "front.csv.tmp-", "front.csv.tmp-12", "front.csv.tmp-12-",
                           "front.csv.tmp--3", "front.csv.tmp-1a-2", ".tmp-1-2", "notes.tmp-old", "run.sqlite-wal"}) {
    EXPECT_FALSE(IsWriteFileTemporary(name)) << name;
  }
}

TEST_F(WriteFileTest, AMissingDirectoryIsAnErrorNamingTheFile) {
  const std::string path = (dir_ / "missing" / "front.csv").string();
  const absl::Status status = WriteFile(path, "x");
  EXPECT_EQ(status.code(), absl::StatusCode::kPermissionDenied);
  EXPECT_EQ(status.message(), "cannot write '" + path + "': No such file or directory");
  EXPECT_TRUE(Names(dir_).empty());
}

TEST_F(WriteFileTest, AFullDiskKeepsTheOldFileAndLeavesNoPartOfTheNewOne) {
  if (!MountFullDisk()) GTEST_SKIP() << "no full-disk test: cannot mount a tmpfs here (" << tmpfs_->reason() << ")";
  const std::string keep = (disk() / "keep.txt").string();
  const absl::Status status = WriteFile(keep, std::string(100000, 'n'));
  EXPECT_EQ(status.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_EQ(status.message(), "cannot write '" + keep + "': No space left on device");
  EXPECT_EQ(*ReadFile(keep), "old contents\n");
  EXPECT_EQ(Names(disk()), (std::set<std::string>{"filler", "keep.txt"}));
}

TEST_F(WriteFileTest, AFullDiskLeavesNoFileAtANewName) {
  if (!MountFullDisk()) GTEST_SKIP() << "no full-disk test: cannot mount a tmpfs here (" << tmpfs_->reason() << ")";
  // Even a few bytes need a page the disk no longer has.
  const std::string path = (disk() / "summary.json").string();
  const absl::Status status = WriteFile(path, "{}\n");
  EXPECT_EQ(status.message(), "cannot write '" + path + "': No space left on device");
  EXPECT_EQ(Names(disk()), (std::set<std::string>{"filler", "keep.txt"}));
  // Once there is room again, the same write succeeds.
  fs::remove(disk() / "filler");
  EXPECT_TRUE(WriteFile(path, "{}\n").ok());
  EXPECT_EQ(*ReadFile(path), "{}\n");
}

}  // namespace
}  // namespace neuroaction::io
