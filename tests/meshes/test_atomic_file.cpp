// The atomic writer (atomic_file.hpp): a failed write throws WriteError naming the path and
// leaves neither the target nor a temporary file, whatever stage fails: a writer that throws,
// a path that is a directory, a parent that is a file, and the fault-injection hook that
// fails the write as a full disk does.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cellbreak/meshes/atomic_file.hpp"

namespace cellbreak {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cellbreak_atomic_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    ::unsetenv("CELLBREAK_FAIL_WRITES");
    fs::remove_all(dir_);
  }
  int files() const {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) n += e.is_regular_file();
    return n;
  }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesWholeAndLeavesNoTemporary) {
  write_file_atomically(dir_ / "a" / "b.txt", "hello\n");
  std::ifstream in(dir_ / "a" / "b.txt");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "hello\n");
  EXPECT_EQ(files(), 1);
}

TEST_F(AtomicFile, InjectedFullDiskThrowsNamingThePathAndLeavesNothing) {
  ::setenv("CELLBREAK_FAIL_WRITES", "frame_0005", 1);
  write_file_atomically(dir_ / "frame_0004.vtp", "x");
  try {
    write_file_atomically(dir_ / "frame_0005.vtp", "x");
    FAIL() << "no WriteError";
  } catch (const WriteError& e) {
    EXPECT_EQ(e.path(), dir_ / "frame_0005.vtp");
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_EQ(files(), 1);  // frame 4 only, no .tmp
}

TEST_F(AtomicFile, ThrowingWriterLeavesNothing) {
  EXPECT_THROW(write_file_atomically(dir_ / "c.txt",
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(files(), 0);
}

TEST_F(AtomicFile, DirectoryOrFileInThePathIsAWriteError) {
  fs::create_directories(dir_ / "adir");
  EXPECT_THROW(write_file_atomically(dir_ / "adir", "x"), WriteError);
  std::ofstream(dir_ / "afile") << "x";
  EXPECT_THROW(write_file_atomically(dir_ / "afile" / "b.txt", "x"), WriteError);
  EXPECT_EQ(files(), 1);  // afile
}

}  // namespace
}  // namespace cellbreak
