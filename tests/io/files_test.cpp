// The atomic writer never follows a planted file or symlink, and leaves no temporary file
// behind when the process dies by SIGTERM/SIGINT/SIGXFSZ; outputs that are the same file
// as each other or as an input are refused (common/files.hpp).
#include "common/files.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "tests/common/scratch.hpp"

namespace {

using quasar::test::read_file;
using quasar::test::ScratchDir;

namespace fs = std::filesystem;
using quasar::Error;
using quasar::ErrorKind;

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AtomicWrite, PlantedSymlinkAtTheOldTempNameIsNotFollowed) {
  ScratchDir s{"files"};
  const std::string victim = s / "victim.txt";
  std::ofstream(victim) << "precious";
  const std::string target = s / "out.json";
  // The name the old writer used (TARGET.tmp<pid>), planted as a symlink to the victim.
  fs::create_symlink(victim, target + ".tmp" + std::to_string(::getpid()));
  quasar::write_file_atomic(target, "new text");
  EXPECT_EQ(read_file(victim), "precious");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(target)));
  EXPECT_EQ(read_file(target), "new text");
  // Only the target and the planted link: the temporary file was renamed.
  EXPECT_EQ(entries(s.path).size(), 3u);
}

TEST(AtomicWrite, SymlinkAtTheTargetIsRefusedAndLeftAlone) {
  ScratchDir s{"files"};
  const std::string victim = s / "victim.txt";
  std::ofstream(victim) << "precious";
  const std::string target = s / "out.json";
  fs::create_symlink(victim, target);
  try {
    quasar::write_file_atomic(target, "new text");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
    EXPECT_NE(e.message().find("is a symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(victim), "precious");
  EXPECT_TRUE(fs::is_symlink(target));
  EXPECT_EQ(entries(s.path), (std::vector<std::string>{"out.json", "victim.txt"}));
}

TEST(AtomicWrite, ReplacesAFileAndLeavesNoTemporary) {
  ScratchDir s{"files"};
  const std::string target = s / "out.json";
  std::ofstream(target) << "old";
  for (int i = 0; i < 5; ++i) quasar::write_file_atomic(target, "v" + std::to_string(i));
  EXPECT_EQ(read_file(target), "v4");
  EXPECT_EQ(entries(s.path), (std::vector<std::string>{"out.json"}));
  try {
    quasar::write_file_atomic(s / "no-such-folder/out.json", "x");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
    EXPECT_NE(e.message().find("No such file or directory"), std::string::npos) << e.what();
  }
}

/// Forks a child that installs the cleanup handlers, then runs `body`; returns its status.
template <class Body>
int in_child(Body&& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    quasar::temp_files::install_signal_cleanup();
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(AtomicWrite, FatalSignalRemovesPendingTemporaries) {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    SCOPED_TRACE(sig);
    ScratchDir s{"files"};
    const std::string pending = s / "out.json.tmp-pending";
    const int status = in_child([&] {
      std::ofstream(pending) << "half";
      quasar::temp_files::add(pending.c_str());
      ::raise(sig);
    });
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), sig);  // it still dies by the signal
    EXPECT_TRUE(entries(s.path).empty());
  }
}

TEST(AtomicWrite, FileSizeLimitMidWriteLeavesNothing) {
  ScratchDir s{"files"};
  const std::string target = s / "big.json";
  const int status = in_child([&] {
    rlimit lim{1000, 1000};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    quasar::write_file_atomic(target, std::string(100000, 'x'));  // SIGXFSZ in write()
  });
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGXFSZ);
  EXPECT_TRUE(entries(s.path).empty());
}

TEST(DistinctFiles, SameFileByInodeOrByPath) {
  ScratchDir s{"files"};
  const std::string in = s / "prob.pddl";
  std::ofstream(in) << "(define)";
  fs::create_hard_link(in, s / "hard.pddl");
  auto refused = [](const std::vector<quasar::NamedPath>& outs,
                    const std::vector<quasar::NamedPath>& ins, const std::string& fragment) {
    try {
      quasar::check_distinct_files(outs, ins);
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::usage);
      EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    }
  };
  refused({{in, "--out"}}, {{in, "the problem file"}}, "--out '" + in + "' is the same file as");
  refused({{s / "hard.pddl", "--out"}}, {{in, "the problem file"}}, "the problem file");
  refused({{s.path.string() + "/./x/../prob.pddl", "--out"}}, {{in, "the problem file"}},
          "the problem file");
  // Two absent outputs with the same normalized path.
  refused({{s / "p.json", "--record"}, {s.path.string() + "//p.json", "--html"}}, {},
          "--html '" + s.path.string() + "//p.json' is the same file as --record");
  // Distinct files, stdout and empty options pass.
  quasar::check_distinct_files(
      {{s / "a.json", "--record"}, {s / "a.html", "--html"}, {"-", "x"}, {"", "y"}, {"", "z"}},
      {{in, "the problem file"}, {in, "the domain file"}});
}

TEST(OutputWritable, FolderMustExistAndBeAFolder) {
  ScratchDir s{"files"};
  std::ofstream(s / "file") << "x";
  for (const std::string& bad : {s / "file/x.json", s / "missing/x.json"}) {
    try {
      quasar::check_output_writable(bad, "--record");
      ADD_FAILURE() << "no error for " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::io);
      EXPECT_EQ(e.message().rfind("--record: cannot", 0), 0u) << e.what();
      EXPECT_NE(e.message().find("'" + bad + "'"), std::string::npos) << e.what();
    }
  }
  quasar::check_output_writable(s / "ok.json", "--record");
  quasar::check_output_writable("relative-name.json", "--record");
}

}  // namespace
