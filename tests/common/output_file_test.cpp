#include "common/output_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dampsel {
namespace {

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

std::string TempFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("dampsel_output_file_test_" + name)).string();
}

TEST(OutputFile, WritesTheFile) {
  const std::string path = TempFile("ok.csv");
  WriteOutputFile("--csv", path, [](std::ostream& f) { f << "a,b\n1,2\n"; });
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  EXPECT_EQ(text.str(), "a,b\n1,2\n");
  std::filesystem::remove(path);
}

TEST(OutputFile, AFileThatCannotBeOpenedIsNamedWithTheReason) {
  const std::string path = TempFile("no_such_dir") + "/x.csv";
  EXPECT_EQ(MessageOf([&] { WriteOutputFile("--csv", path, [](std::ostream&) {}); }),
            "--csv: cannot write '" + path + "' (No such file or directory)");
}

// A device that refuses the data (a full disk) is a failure, not "written";
// the device itself is not removed.
TEST(OutputFile, AWriteTheSystemRefusesIsAFailure) {
  EXPECT_EQ(MessageOf([] { WriteOutputFile("--csv", "/dev/full", [](std::ostream& f) { f << "a,b\n"; }); }),
            "--csv: writing '/dev/full' failed (No space left on device)");
  EXPECT_TRUE(std::filesystem::exists("/dev/full"));
}

// A regular file cut short (here by a file-size limit, as a full disk or a
// quota would) is removed, so that no partial result is left to be read.
TEST(OutputFile, APartialRegularFileIsRemoved) {
  const std::string path = TempFile("partial.csv");
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);  // the write then fails with EFBIG
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = MessageOf([&] {
    WriteOutputFile("--record", path, [](std::ostream& f) {
      for (int i = 0; i < 10000; ++i) f << i << ",0.125,0.25\n";
    });
  });
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_EQ(message, "--record: writing '" + path + "' failed (File too large); the partial file was removed");
  EXPECT_FALSE(std::filesystem::exists(path));
}

// The writer's own error passes through, and what it had written is removed.
TEST(OutputFile, AWriterThatThrowsLeavesNoFile) {
  const std::string path = TempFile("thrown.html");
  EXPECT_EQ(MessageOf([&] {
              WriteOutputFile("--html", path, [](std::ostream& f) {
                f << "<html>";
                throw std::invalid_argument("no such run");
              });
            }),
            "no such run");
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace dampsel
