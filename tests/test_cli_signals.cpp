// Interrupting `zipit make` (SIGINT as Ctrl-C sends it, SIGTERM as kill and timeout send it)
// leaves nothing of the run: no staging folder, no parent folder it created, no partial output.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

#include "cli_support.hpp"
#include "test_support.hpp"

#ifdef ZIPIT_CLI_PATH

extern char** environ;

namespace fs = std::filesystem;
namespace test = zipit::test;

namespace {

struct Spawned {
  pid_t pid = -1;
};

// Starts `zipit ARGS...` with stdout and stderr going to files in `dir`.
Spawned spawn_zipit(const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> all{ZIPIT_CLI_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Spawned s;
  const int rc = posix_spawn(&s.pid, all[0].c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  REQUIRE(rc == 0);
  return s;
}

// Waits (up to 60 s) until `path` exists; false if the process ended first.
bool wait_for(const fs::path& path, pid_t pid) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < until) {
    if (fs::exists(path)) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

int exit_code_after(pid_t pid, int signal) {
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

} // namespace

TEST_CASE("cli make: SIGINT and SIGTERM remove the staging folder and exit 130 / 143", "[cli][make][signals]") {
  const int signal = GENERATE(SIGINT, SIGTERM);
  INFO("signal " << signal);
  test::ScratchDir dir;
  const fs::path mesh = dir / "t40.off";
  REQUIRE(test::zipit_cli("shape t --resolution 40 -o " + test::quoted(mesh), dir).exit_code == 0);
  // --force: the folder below holds a file zipit did not write.
  const std::vector<std::string> make{"make", mesh.string(), "--labels", (dir / "t40.labels").string(), "--quiet", "--force", "--out"};
  SECTION("a new folder under new parents: nothing of either remains") {
    std::vector<std::string> args = make;
    args.push_back((dir / "nested" / "deeper" / "out").string());
    const Spawned run = spawn_zipit(args, dir.path());
    REQUIRE(wait_for(dir / "nested" / "deeper" / (".out.tmp-" + std::to_string(run.pid)), run.pid));
    CHECK(exit_code_after(run.pid, signal) == 128 + signal);
    CHECK_FALSE(fs::exists(dir / "nested"));
    CHECK_THAT(text_of(dir / "stderr.txt"), Catch::Matchers::Contains("interrupted"));
  }
  SECTION("an existing folder keeps what it held, and gets nothing half-written") {
    fs::create_directories(dir / "out");
    test::write_text(dir / "out" / "keep.txt", "mine\n");
    std::vector<std::string> args = make;
    args.push_back((dir / "out").string());
    const Spawned run = spawn_zipit(args, dir.path());
    REQUIRE(wait_for(dir / (".out.tmp-" + std::to_string(run.pid)), run.pid));
    CHECK(exit_code_after(run.pid, signal) == 128 + signal);
    CHECK(test::entries(dir / "out") == std::set<std::string>{"keep.txt"});
    CHECK(test::entries(dir.path()) == std::set<std::string>{"out", "stderr.txt", "stdout.txt", "t40.labels", "t40.off"});
  }
}

#endif // ZIPIT_CLI_PATH
