#include "slurm_launcher.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped::eval {
namespace {

namespace fs = std::filesystem;

// squeue may fail while the controller is busy; this many failures in a row end the wait.
constexpr int kMaxFailedPolls = 40;

struct CommandResult {
  int status = -1;  ///< exit status, or -1 when it did not exit normally
  std::string out;  ///< its standard output
};

// Runs argv[0] (looked up on PATH) with its standard output captured and its
// standard error to `err_path`.
CommandResult run_captured(const std::vector<std::string>& argv, const std::string& err_path) {
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) throw std::runtime_error("slurm launcher: pipe() failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("slurm launcher: fork() failed");
  if (pid == 0) {
    ::dup2(pipe_fd[1], STDOUT_FILENO);
    ::close(pipe_fd[0]);
    ::close(pipe_fd[1]);
    if (FILE* err = std::fopen(err_path.c_str(), "a")) ::dup2(fileno(err), STDERR_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  ::close(pipe_fd[1]);
  CommandResult r;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipe_fd[0], buffer, sizeof buffer)) > 0;) r.out.append(buffer, static_cast<std::size_t>(n));
  ::close(pipe_fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

bool on_path(const std::string& command) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / command).c_str(), X_OK) == 0) return true;
  return false;
}

// Single quotes for the shell, with embedded quotes closed and escaped.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int count_lines(const fs::path& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

// The array job's script: task k runs shard k/n into part-k.jsonl and leaves
// its exit status in status-k (a task Slurm kills leaves none).
std::string task_script(const SlurmLaunch& l, int tasks, const fs::path& dir) {
  std::string run = shell_quote(l.program);
  for (const std::string& a : l.run_args) run += " " + shell_quote(a);
  const std::string d = shell_quote(dir.string());
  return fmt::format(
      "#!/bin/sh\n"
      "k=$SLURM_ARRAY_TASK_ID\n"
      "{} --shard \"$k/{}\" --jobs {} --out {}/part-$k.jsonl > {}/table-$k.md 2> {}/log-$k.txt\n"
      "echo $? > {}/status-$k\n",
      run, tasks, l.cpus_per_task, d, d, d, d);
}

int submit(const SlurmLaunch& l, int tasks, const fs::path& dir) {
  std::vector<std::string> argv = {"sbatch", "--parsable", fmt::format("--array=0-{}", tasks - 1),
                                   fmt::format("--cpus-per-task={}", l.cpus_per_task),
                                   "--job-name=soccerbiped-eval", "--chdir=" + fs::current_path().string(),
                                   "--output=" + (dir / "slurm-%a.out").string()};
  argv.insert(argv.end(), l.sbatch_args.begin(), l.sbatch_args.end());
  argv.push_back((dir / "tasks.sh").string());
  const CommandResult r = run_captured(argv, (dir / "sbatch.err").string());
  const std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (r.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error(fmt::format("sbatch failed (exit {}): {}{}", r.status, r.out,
                                         read_file(dir / "sbatch.err")));
  return std::stoi(id);
}

// Slurm's squeue lists a job while any of its tasks is pending or running;
// empty when squeue itself failed (a controller busy or restarting).
std::optional<bool> still_queued(int job, const fs::path& dir) {
  const CommandResult r =
      run_captured({"squeue", "-h", "-j", std::to_string(job), "-o", "%i"}, (dir / "squeue.err").string());
  if (r.status != 0) return std::nullopt;
  return r.out.find_first_not_of(" \n") != std::string::npos;
}

std::vector<TrialRecord> collect(int tasks, const fs::path& dir, const std::vector<std::string>& backend_order) {
  std::vector<TrialRecord> records;
  for (int k = 0; k < tasks; ++k) {
    const fs::path status = dir / fmt::format("status-{}", k);
    const std::string code = fs::exists(status) ? read_file(status) : std::string("none (killed?)\n");
    if (code != "0\n")
      throw std::runtime_error(fmt::format("Slurm task {} of {} failed: exit status {}{}", k, tasks, code,
                                           read_file(dir / fmt::format("log-{}.txt", k))));
    for (TrialRecord& r : read_records((dir / fmt::format("part-{}.jsonl", k)).string()))
      records.push_back(std::move(r));
  }
  sort_records(&records, backend_order);
  return records;
}

}  // namespace

std::string this_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find this program's executable (/proc/self/exe)");
  return self.string();
}

std::vector<TrialRecord> run_on_slurm(const SlurmLaunch& l, const std::vector<std::string>& backend_order,
                                      const std::function<void(int)>& on_progress) {
  for (const char* command : {"sbatch", "squeue"})
    if (!on_path(command))
      throw DataError("--launcher", "slurm",
                      fmt::format("{} not found on PATH (install Slurm's client, e.g. Debian's slurm-client, "
                                  "or use --launcher local)",
                                  command));
  const fs::path dir = fs::absolute(l.work_dir);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw DataError("--slurm-dir", dir.string(), "cannot create directory");
  const int tasks = std::max(1, std::min(l.tasks, l.trials));
  {
    std::ofstream script(dir / "tasks.sh");
    if (!script) throw DataError("--slurm-dir", dir.string(), "cannot write the job script there");
    script << task_script(l, tasks, dir);
  }
  const int job = submit(l, tasks, dir);
  const auto interval = std::chrono::duration<double>(l.poll_interval);
  for (int failed_polls = 0;;) {  // failures in a row
    const std::optional<bool> queued = still_queued(job, dir);
    if (queued && !*queued) break;  // every task has ended
    failed_polls = queued ? 0 : failed_polls + 1;
    if (failed_polls == kMaxFailedPolls)
      throw std::runtime_error(fmt::format("squeue failed {} times in a row for job {}: {}", kMaxFailedPolls, job,
                                           read_file(dir / "squeue.err")));
    if (on_progress) {
      int done = 0;
      for (int k = 0; k < tasks; ++k) done += count_lines(dir / fmt::format("part-{}.jsonl", k));
      on_progress(done);
    }
    std::this_thread::sleep_for(interval);
  }
  return collect(tasks, dir, backend_order);
}

}  // namespace soccerbiped::eval
