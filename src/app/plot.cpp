#include "app/plot.hpp"

#include "app/plot_script.hpp"
#include "core/error.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <vector>

extern char** environ;

namespace crumple::app {
namespace {

/// Debian's Python, where python3-matplotlib installs; another python3 on the PATH may lack it.
std::string python() {
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

} // namespace

int plot_histories(const std::string& outdir, const std::string& title) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(outdir))
    throw InputError(fmt::format("plot: {} is not a folder (give a run's output folder)", outdir));
  if (!fs::exists(fs::path(outdir) / "glstat.csv") &&
      !fs::exists(fs::path(outdir) / "glstat.partial.csv"))
    throw InputError(
        fmt::format("plot: {} holds no glstat.csv (not the output folder of a run)", outdir));
  // python3 - OUTDIR TITLE, the script on its standard input.
  const std::string exe = python();
  std::vector<std::string> args = {exe, "-", outdir};
  if (!title.empty()) args.push_back(title);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int in[2];
  if (pipe(in) != 0) throw RunError(fmt::format("plot: no pipe: {}", std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_addclose(&actions, in[1]);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  if (spawned != 0) {
    close(in[1]);
    throw RunError(fmt::format("plot: cannot start {}: {} (install python3 and "
                               "python3-matplotlib)",
                               exe, std::strerror(spawned)));
  }
  // Python may stop before it has read the script (a missing module): no SIGPIPE for that.
  const auto old = std::signal(SIGPIPE, SIG_IGN);
  const std::string_view script = kPlotScript;
  for (std::size_t done = 0; done < script.size();) {
    const ssize_t n = write(in[1], script.data() + done, script.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  close(in[1]);
  std::signal(SIGPIPE, old);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw RunError(fmt::format("plot: {} failed (it needs matplotlib: Debian's "
                               "python3-matplotlib)",
                               exe));
  return 0;
}

} // namespace crumple::app
