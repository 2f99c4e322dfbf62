// Trust III (issue 20), severe and lost-work families: no DOT/SVG injection in `view`, no
// shell and no temporary file for Graphviz (TMPDIR is inert), a time limit on Graphviz, no
// temporary file left by a killed run, and outputs checked before any work — the same
// file as an input or another output, an unwritable --record, a symlinked generate output,
// invalid UTF-8 in PDDL names. Table-driven where the cases share a shape.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/cli_run.hpp"
#include "tests/common/scratch.hpp"

namespace {

using quasar::test::read_file;
using quasar::test::ScratchDir;

using namespace quasar::test;
namespace fs = std::filesystem;

/// Sets an environment variable for the scope (the runs inherit it).
struct EnvVar {
  std::string name;
  std::optional<std::string> old;
  EnvVar(const std::string& n, const std::string& value) : name(n) {
    if (const char* v = std::getenv(n.c_str())) old = v;
    ::setenv(n.c_str(), value.c_str(), 1);
  }
  ~EnvVar() {
    if (old)
      ::setenv(name.c_str(), old->c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

const std::string kGame = src("examples/tests/games/minmax-2.json");

/// A strategy file of minmax-2 in `dir`.
std::string strategy_file(const ScratchDir& dir) {
  const std::string out = dir / "s.json";
  const Result r = run({"solve", kGame, "--strategy-out", out});
  EXPECT_EQ(r.code, 0) << r.err;
  return out;
}

bool has_dot() {
  return std::system("command -v dot >/dev/null 2>&1") == 0;
}

/// The <div id="graph"> part of a strategy page ("" if none).
std::string graph_part(const std::string& page) {
  const auto a = page.find("<div id=\"graph\">");
  if (a == std::string::npos) return "";
  return page.substr(a, page.find("</div>", a) - a);
}

TEST(TrustView, BackslashAtTheEndOfALabelStaysALabel) {
  if (!has_dot()) GTEST_SKIP() << "needs Graphviz (dot)";
  ScratchDir d{"trust"};
  auto j = nlohmann::json::parse(read_file(strategy_file(d)));
  // The successor label ends in a backslash; the next label carries DOT that would become
  // a javascript: link if the first one swallowed its closing quote.
  j["states"][0]["successors"][0]["human"] = "x\\";
  j["states"][1]["vars"] = {{"a", "]; n9 [URL=<javascript:alert(1)>, label=pwn]; n8 [label="}};
  const std::string in = d.file("evil.json", j.dump());
  const Result r = run({"view", in, "-o", d / "p.html"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string g = graph_part(read_file(d / "p.html"));
  ASSERT_NE(g.find("<svg"), std::string::npos) << r.err;
  EXPECT_NE(g.find(">x\\</text>"), std::string::npos) << g;  // the label, drawn as written
  EXPECT_EQ(g.find("pwn</text>"), std::string::npos) << g;   // no injected node
  EXPECT_EQ(g.find("<a "), std::string::npos);
  EXPECT_EQ(g.find("javascript:"), std::string::npos);
}

/// A fake `dot` (a shell script) first on the PATH.
std::string fake_dot(const ScratchDir& d, const std::string& body) {
  fs::create_directories(d.path / "bin");
  const std::string p = d / "bin/dot";
  std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
  fs::permissions(p, fs::perms::owner_all);
  return (d.path / "bin").string();
}

TEST(TrustView, ActiveSvgFromGraphvizIsStripped) {
  ScratchDir d{"trust"};
  const std::string s = strategy_file(d);
  const std::string bin =
      fake_dot(d,
               "cat >/dev/null; cat <<'EOF'\n"
               "<svg xmlns:xlink=\"http://www.w3.org/1999/xlink\" onload=\"alert(1)\">"
               "<script>alert(2)</script><g id=\"a_n0\"><a xlink:href=\"javascript:alert(3)\" "
               "href='javascript:alert(4)'><text ONCLICK=\"alert(5)\">n0</text></a></g>"
               "<foreignObject><div>x</div></foreignObject><text>keep</text></svg>\nEOF");
  EnvVar path("PATH", bin + ":" + std::string(std::getenv("PATH")));
  const Result r = run({"view", s, "-o", d / "p.html"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string g = graph_part(read_file(d / "p.html"));
  EXPECT_NE(g.find("<text>n0</text>"), std::string::npos) << g;
  EXPECT_NE(g.find("<text>keep</text>"), std::string::npos) << g;
  for (const char* bad : {"alert", "<script", "href", "onload", "ONCLICK", "<a ", "foreignObject"})
    EXPECT_EQ(g.find(bad), std::string::npos) << bad << " in " << g;
}

TEST(TrustView, GraphvizIsStoppedAtTheTimeLimit) {
  ScratchDir d{"trust"};
  const std::string s = strategy_file(d);
  const std::string bin = fake_dot(d, "exec sleep 600");
  EnvVar path("PATH", bin + ":" + std::string(std::getenv("PATH")));
  const Result r = run({"view", s, "-o", d / "p.html", "--graph-timeout", "0.5"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("Graphviz did not finish within 0.5 s (--graph-timeout)"), std::string::npos)
      << r.err;
  EXPECT_NE(read_file(d / "p.html").find("id=\"states\""),
            std::string::npos);  // the table is there
  const Result bad = run({"view", s, "-o", d / "q.html", "--graph-timeout", "0"});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--graph-timeout must be a positive number"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "q.html"));
}

TEST(TrustView, TmpdirWithShellCodeIsInert) {
  if (!has_dot()) GTEST_SKIP() << "needs Graphviz (dot)";
  ScratchDir d{"trust"};
  const std::string s = strategy_file(d);
  const std::string marker = d / "PWNED";
  const std::string evil = d / ("a'$(touch " + marker + ")'b");
  fs::create_directories(evil);
  EnvVar tmp("TMPDIR", evil);
  const Result r = run({"view", s, "-o", d / "p.html"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_NE(graph_part(read_file(d / "p.html")).find("<svg"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(evil));  // Graphviz reads stdin: no temporary file at all
}

/// Runs quasar with a file-size limit (a SIGXFSZ in the middle of writing); returns the
/// wait status.
int run_with_fsize_limit(const std::vector<std::string>& args, rlim_t bytes) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    rlimit lim{bytes, bytes};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    std::vector<char*> argv{const_cast<char*>(QUASAR_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(QUASAR_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(TrustFiles, KilledWhileWritingLeavesNoTemporaryFile) {
  ScratchDir d{"trust"};
  const int status = run_with_fsize_limit({"solve", kGame, "--strategy-out", d / "s.json"}, 2000);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGXFSZ);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(d.path)) left.push_back(e.path().string());
  EXPECT_TRUE(left.empty()) << left.front();
}

struct FileCase {
  const char* what;
  std::vector<std::string> args;  // "@D/" prefixes a path in the scratch folder
  const char* fragment;
  const char* unchanged;  // a file (in @D) that must keep its contents ("" = none)
};

TEST(TrustFiles, OutputsCheckedBeforeAnyWork) {
  ScratchDir d{"trust"};
  const std::string strategy = strategy_file(d);
  fs::copy_file(src("examples/tests/games/problem.pddl"), d / "prob.pddl");
  d.file("answers", "1\n1\n1\n1\n1\n1\n1\n1\n1\n1\n1\n");
  d.file("file", "not a folder");
  {
    auto g = nlohmann::json::parse(read_file(kGame));
    g["domain"] = src("domains/franka-hri.pddl");
    g["problem"] = src("examples/tests/games/problem.pddl");
    d.file("game.json", g.dump());
  }
  // Invalid UTF-8 (0xe9, Latin-1 'é') in an object name.
  std::string bad = read_file(src("examples/tests/games/problem.pddl"));
  bad.replace(bad.find("    l0 - box_loc"), 16, "    l0 - box_loc caf\xe9 - box_loc");
  d.file("latin1.pddl", bad);
  const FileCase cases[] = {
      {"--record X --html X",
       {"play", kGame, "--script", "@D/answers", "--record", "@D/x", "--html", "@D/x"},
       "--html '@D/x' is the same file as --record '@D/x'",
       ""},
      {"--strategy-out X --html X",
       {"solve", kGame, "--strategy-out", "@D/s.json", "--html", "@D/s.json"},
       "--strategy-out '@D/s.json' is the same file as --html '@D/s.json'",
       "s.json"},
      {"view p.json -o p.json",
       {"view", "@D/s.json", "-o", "@D/s.json"},
       "--output '@D/s.json' is the same file as the input file",
       "s.json"},
      {"view through another spelling",
       {"view", "@D/s.json", "-o", "@D/./s.json"},
       "is the same file as the input file",
       "s.json"},
      {"export --problem prob.pddl --out prob.pddl",
       {"export", "--problem", "@D/prob.pddl", "--task", "F(p01)", "--alias-pij", "--out",
        "@D/prob.pddl"},
       "--out '@D/prob.pddl' is the same file as the problem file",
       "prob.pddl"},
      {"solve writes over its scenario",
       {"solve", "@D/game.json", "--html", "@D/game.json"},
       "--html '@D/game.json' is the same file as the scenario file",
       "game.json"},
      {"play --record under a file",
       {"play", kGame, "--script", "@D/answers", "--record", "@D/file/r.json"},
       "--record: cannot",
       "file"},
      {"play --record in a missing folder",
       {"play", kGame, "--script", "@D/answers", "--record", "@D/missing/r.json"},
       "--record: cannot write '@D/missing/r.json': folder",
       ""},
      {"invalid UTF-8 in a PDDL name",
       {"play", "--problem", "@D/latin1.pddl", "--task", "F(p01)", "--alias-pij", "--script",
        "@D/answers", "--record", "@D/r.json"},
       "latin1.pddl:6:21: invalid UTF-8 in a name (byte 0xe9)",
       ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    auto expand = [&](std::string s) {
      for (std::size_t at; (at = s.find("@D/")) != std::string::npos;)
        s.replace(at, 3, d.path.string() + "/");
      return s;
    };
    std::vector<std::string> args;
    for (const auto& a : c.args) args.push_back(expand(a));
    const std::string before = *c.unchanged ? read_file(d / c.unchanged) : "";
    const Result r = run(args);
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find(expand(c.fragment)), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("You play the human"), std::string::npos) << "the play started";
    if (*c.unchanged) {
      EXPECT_EQ(read_file(d / c.unchanged), before);
    }
    EXPECT_FALSE(fs::exists(d / "x"));
    EXPECT_FALSE(fs::exists(d / "r.json"));
  }
}

TEST(TrustFiles, GenerateChecksEveryOutputFirst) {
  ScratchDir d{"trust"};
  fs::create_directories(d.path / "out");
  const std::string victim = d.file("victim", "precious");
  fs::create_symlink(victim, d / "out/scenario.json");
  const Result r = run({"generate", "--boxes", "1", "--robot-locations", "1", "--human-locations",
                        "1", "--seed", "1", "--out", d / "out"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("scenario.json' is a symbolic link"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out/problem.pddl"));  // nothing written
  EXPECT_EQ(read_file(victim), "precious");
}

}  // namespace
