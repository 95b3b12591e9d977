// Bounded file reads: only regular files, size caps from the file's size,
// gzip inflated chunk by chunk up to the decompressed cap.
#include "common/io/file.h"

#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gtest/gtest.h"

namespace neuroaction::io {
namespace {

class ReadFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("neuroaction_io_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& contents) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << contents;
    return path;
  }

  std::filesystem::path dir_;
};

// gzip of `contents`, as one member.
std::string Gzip(const std::string& contents) {
  z_stream stream{};
  EXPECT_EQ(deflateInit2(&stream, 1, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&stream, contents.size()), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(contents.data()));
  stream.avail_in = static_cast<uInt>(contents.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&stream, Z_FINISH), Z_STREAM_END);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  return out;
}

TEST_F(ReadFileTest, ReadsPlainAndGzipFiles) {
  EXPECT_EQ(*ReadFile(Write("plain.json", "{\"a\": 1}")), "{\"a\": 1}");
  EXPECT_EQ(*ReadFile(Write("packed.json.gz", Gzip("{\"b\": 2}"))), "{\"b\": 2}");
  // Two members, as `cat a.gz b.gz` makes.
  EXPECT_EQ(*ReadFile(Write("two.json.gz", Gzip("[1,") + Gzip("2]"))), "[1,2]");
}

TEST_F(ReadFileTest, RefusesDirectoriesDevicesAndFifosBeforeReading) {
  EXPECT_EQ(ReadFile(dir_.string()).status().message(), "'" + dir_.string() + "' is a directory: expected a regular file");
  EXPECT_EQ(ReadFile("/dev/zero").status().message(), "'/dev/zero' is a character device: expected a regular file");
  const std::string fifo = (dir_ / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO without a writer would block forever; it is never opened.
  EXPECT_EQ(ReadFile(fifo).status().message(), "'" + fifo + "' is a FIFO (named pipe): expected a regular file");
}

TEST_F(ReadFileTest, RefusesAFileAboveTheSizeCapFromItsSize) {
  const std::string path = Write("big.json", std::string(1001, ' '));
  const absl::StatusOr<std::string> read = ReadFile(path, ReadLimits{.max_file_bytes = 1000});
  EXPECT_EQ(read.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(read.status().message(), "'" + path + "' is 1001 bytes: at most 1000 are read");
  EXPECT_TRUE(ReadFile(path, ReadLimits{.max_file_bytes = 1001}).ok());
}

TEST_F(ReadFileTest, StopsInflatingAGzipBombAtTheCap) {
  // 64 MiB of spaces in about 64 KiB: inflating stops after the first
  // 1 MiB + one chunk, whatever the whole would be.
  const std::string bomb = Gzip(std::string(size_t{64} << 20, ' '));
  ASSERT_LT(bomb.size(), size_t{1} << 20);
  const std::string path = Write("bomb.json.gz", bomb);
  const absl::StatusOr<std::string> read = ReadFile(path, ReadLimits{.max_decompressed_bytes = 1 << 20});
  EXPECT_EQ(read.status().message(), "'" + path + "' inflates to more than 1048576 bytes: at most 1048576 are read");
}

TEST_F(ReadFileTest, NamesTruncatedAndForeignGzipFiles) {
  const std::string packed = Gzip(std::string(10000, 'x'));
  const std::string truncated = Write("cut.json.gz", packed.substr(0, packed.size() / 2));
  EXPECT_EQ(ReadFile(truncated).status().message(), "truncated gzip file '" + truncated + "'");
  const std::string plain = Write("plain.json.gz", "{}");
  EXPECT_EQ(ReadFile(plain).status().message(), "'" + plain + "' is not a gzip file (its name ends in .gz)");
  EXPECT_EQ(ReadFile((dir_ / "missing.json").string()).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace neuroaction::io
