// ReadInputFile refuses what is not a regular file (FIFO, device, directory) at once and
// bounds the size; WriteFileAtomically never leaves a partial file at the target path.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/util/file_io.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

class FileIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("wbp_file_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string ErrorOf(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes) {
    try {
      ReadInputFile(path, "test file", max_bytes);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(FileIo, ReadsARegularFile) {
  const fs::path path = dir_ / "a.txt";
  std::ofstream(path) << "hello\nworld";
  EXPECT_EQ(ReadInputFile(path.string(), "test file"), "hello\nworld");
}

TEST_F(FileIo, MissingFileIsNamed) {
  const std::string error = ErrorOf((dir_ / "none.txt").string());
  EXPECT_NE(error.find("none.txt: no such file; expected a test file"), std::string::npos) << error;
}

TEST_F(FileIo, FifoIsRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  const std::string error = ErrorOf(fifo.string());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(error.find("is a FIFO (named pipe), not a regular file"), std::string::npos) << error;
  EXPECT_LT(seconds, 1.0);
}

TEST_F(FileIo, DeviceIsRefusedWithoutReading) {
  const std::string error = ErrorOf("/dev/zero");
  EXPECT_NE(error.find("/dev/zero: is a character device, not a regular file"), std::string::npos)
      << error;
}

TEST_F(FileIo, DirectoryIsRefused) {
  const std::string error = ErrorOf(dir_.string());
  EXPECT_NE(error.find("is a directory, not a regular file"), std::string::npos) << error;
  EXPECT_THROW(RequireRegularFile(dir_.string(), "test file"), std::runtime_error);
}

TEST_F(FileIo, SizeLimit) {
  const fs::path path = dir_ / "big.txt";
  std::ofstream(path) << std::string(1000, 'x');
  EXPECT_EQ(ErrorOf(path.string(), 1000), "");
  const std::string error = ErrorOf(path.string(), 999);
  EXPECT_NE(error.find("is 1000 bytes, over the limit of 999 bytes"), std::string::npos) << error;
}

TEST_F(FileIo, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  const fs::path path = dir_ / "out.json";
  std::ofstream(path) << "old";
  WriteFileAtomically(path.string(), "new contents\n", "test output");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "new contents\n");
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "out.json");
  }
  EXPECT_EQ(entries, 1);
}

TEST_F(FileIo, AtomicWriteFailureKeepsTheOldFile) {
  // The target is a directory: rename fails, the temporary is removed, nothing else changes.
  const fs::path target = dir_ / "taken";
  fs::create_directories(target / "inside");
  EXPECT_THROW(WriteFileAtomically(target.string(), "x", "test output"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "taken");
  }
  EXPECT_EQ(entries, 1);
  // A folder that does not exist: a clear error naming the path.
  try {
    WriteFileAtomically((dir_ / "no" / "such" / "dir" / "p.json").string(), "x", "plan file");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("p.json: cannot write the plan file"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wbp
