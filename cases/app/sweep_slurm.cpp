#include "cases/app/sweep_slurm.h"

#include "cases/app/sweep_collect.h"
#include "cases/input/case_reader.h"
#include "cases/outputs/output.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

extern char** environ;

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

struct Captured {
  int status = 0;  // exit status; 127: could not be started
  std::string text;  // stdout and stderr
};

// Run a program found on PATH and read what it prints. No shell: the
// arguments are passed as they are.
Captured capture(const std::vector<std::string>& args) {
  int fd[2];
  if (::pipe2(fd, O_CLOEXEC) != 0) return {127, std::string("pipe: ") + std::strerror(errno)};
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fd[1], 1);
  posix_spawn_file_actions_adddup2(&fa, fd[1], 2);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fd[1]);
  Captured c;
  if (err != 0) {
    ::close(fd[0]);
    return {127, args[0] + ": " + std::strerror(err)};
  }
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd[0], buf, sizeof buf);
    if (n > 0) {
      c.text.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  ::close(fd[0]);
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  c.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  return c;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// Single quotes for sh: 'it'\''s'.
std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path slurm_dir(const fs::path& out) { return out / "slurm"; }

std::string read_job_id(const fs::path& out) {
  std::ifstream in(slurm_dir(out) / "job_id");
  std::string id;
  in >> id;
  return id;
}

// The array's tasks still in the queue, by state (PENDING, RUNNING, ...);
// false when squeue cannot say (the message in `why`).
bool queued(const std::string& job_id, std::map<std::string, std::size_t>& states, std::string& why) {
  states.clear();
  const Captured c = capture({"squeue", "-h", "-r", "-j", job_id, "-o", "%T"});
  if (c.status != 0) {
    // A job the controller has forgotten (MinJobAge) is over.
    if (c.text.find("Invalid job id") != std::string::npos) return true;
    why = trimmed(c.text);
    return false;
  }
  std::istringstream in(c.text);
  for (std::string s; in >> s;) ++states[s];
  return true;
}

volatile std::sig_atomic_t g_stop_following = 0;
extern "C" void on_follow_signal(int) { g_stop_following = 1; }

}  // namespace

std::string array_list(const std::vector<std::size_t>& ix) {
  std::string s;
  for (std::size_t i = 0; i < ix.size();) {
    std::size_t j = i;
    while (j + 1 < ix.size() && ix[j + 1] == ix[j] + 1) ++j;
    if (!s.empty()) s += ',';
    s += std::to_string(ix[i]);
    if (j > i) {
      s += '-';
      s += std::to_string(ix[j]);
    }
    i = j + 1;
  }
  return s;
}

std::string array_script(const SweepSpec& spec, const std::vector<std::size_t>& indices, const PoolOptions& o) {
  const fs::path out = fs::absolute(o.out).lexically_normal();
  const std::string file = fs::absolute(spec.file).lexically_normal().string();
  const SlurmSpec& s = spec.slurm;
  std::string t = "#!/bin/sh\n";
  t += "# Written by `shearband sweep " + spec.file + " --slurm`: one array task per run (the task id is\n";
  t += "# the run's index, " + (out / "slurm" / "runs.txt").string() + "); each task runs its run in its place.\n";
  t += "#SBATCH --job-name=sweep_" + fs::path(spec.file).stem().string() + "\n";
  t += "#SBATCH --array=" + array_list(indices) + (s.max_running > 0 ? "%" + std::to_string(s.max_running) : "") + "\n";
  t += "#SBATCH --output=" + (out / "slurm" / "task_%a.out").string() + "\n";
  t += "#SBATCH --ntasks=1\n";
  t += "#SBATCH --cpus-per-task=" + std::to_string(s.cpus) + "\n";
  if (!s.partition.empty()) t += "#SBATCH --partition=" + s.partition + "\n";
  if (!s.time.empty()) t += "#SBATCH --time=" + s.time + "\n";
  if (!s.mem.empty()) t += "#SBATCH --mem=" + s.mem + "\n";
  if (!s.account.empty()) t += "#SBATCH --account=" + s.account + "\n";
  if (!s.qos.empty()) t += "#SBATCH --qos=" + s.qos + "\n";
  for (const auto& opt : s.options) t += "#SBATCH " + opt + "\n";
  t += "exec " + sh_quote(o.exe) + " sweep " + sh_quote(file) + " --out " + sh_quote(out.string()) +
       " --task \"$SLURM_ARRAY_TASK_ID\"";
  if (!o.checkpoint_every.empty()) t += " --checkpoint-every " + sh_quote(o.checkpoint_every);
  if (o.retry_failed) t += " --retry-failed";
  return t + "\n";
}

std::vector<std::string> sacct_states(const std::string& job_id) {
  std::vector<std::string> out;
  if (job_id.empty()) return out;
  const Captured c = capture({"sacct", "-n", "-P", "-X", "-j", job_id, "-o", "JobID,State,ExitCode"});
  if (c.status != 0) return out;  // absent, or "Slurm accounting storage is disabled"
  std::istringstream in(c.text);
  for (std::string l; std::getline(in, l);) {
    // 12_3|COMPLETED|0:0
    const auto us = l.find('_'), bar = l.find('|');
    if (us == std::string::npos || bar == std::string::npos || us > bar) continue;
    std::string rest = l.substr(bar + 1);
    for (char& ch : rest)
      if (ch == '|') ch = ' ';
    out.push_back(l.substr(us + 1, bar - us - 1) + " " + rest);
  }
  return out;
}

int submit_sweep(const SweepSpec& spec, const PoolOptions& o, const SlurmOptions& so) {
  check_run_dirs(spec, o.out);
  const fs::path dir = slurm_dir(o.out);
  fs::create_directories(dir);
  // An array of this sweep still in the queue would run the same runs twice.
  if (const std::string old = read_job_id(o.out); !old.empty()) {
    std::map<std::string, std::size_t> states;
    std::string why;
    if (queued(old, states, why) && !states.empty())
      throw CaseError("sweep --slurm: array " + old + " of this sweep is still queued or running; wait for it (then " +
                      "--collect), or scancel " + old);
  }
  std::vector<std::size_t> todo;
  std::string runs_txt;
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    runs_txt += std::to_string(i) + " " + spec.runs[i].name + "\n";
    const RunStatus s = status_of(run_dir(o.out, spec.runs[i]));
    if (s != RunStatus::kDone && (s != RunStatus::kFailed || o.retry_failed)) todo.push_back(i);
  }
  write_atomic(dir / "runs.txt", runs_txt);
  if (todo.empty()) {
    std::fprintf(stderr, "sweep: every run is done or failed before: nothing to submit\n");
    const CollectResult c = collect_sweep(spec, o.out);
    return c.failed == 0 && c.other == 0 && c.ok ? 0 : 1;
  }
  write_atomic(dir / "array.sh", array_script(spec, todo, o));
  const Captured sb = capture({"sbatch", "--parsable", (dir / "array.sh").string()});
  if (sb.status != 0)
    throw CaseError("sweep --slurm: sbatch " + (dir / "array.sh").string() + " failed: " + trimmed(sb.text));
  std::string job_id = trimmed(sb.text);
  if (const auto nl = job_id.rfind('\n'); nl != std::string::npos) job_id = job_id.substr(nl + 1);  // after warnings
  job_id = job_id.substr(0, job_id.find(';'));  // "<id>;<cluster>"
  write_atomic(dir / "job_id", job_id + "\n");
  std::printf("%s\n", job_id.c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "sweep: submitted %zu run(s) as Slurm array %s (%s)\n", todo.size(), job_id.c_str(),
               (dir / "array.sh").c_str());
  if (!so.wait) {
    std::fprintf(stderr, "sweep: follow with squeue -j %s; then: shearband sweep %s --out %s --collect\n",
                 job_id.c_str(), spec.file.c_str(), o.out.c_str());
    return 0;
  }

  // Follow until no task is queued; Ctrl-C stops following, not the array.
  g_stop_following = 0;
  struct sigaction sa {}, old_int {};
  sa.sa_handler = on_follow_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int);
  const bool tty = ::isatty(2) != 0;
  std::string last, why;
  int failures = 0;
  for (;;) {
    std::map<std::string, std::size_t> states;
    if (!queued(job_id, states, why)) {
      if (++failures >= 5) {
        std::fprintf(stderr, "\nsweep: cannot follow array %s: %s\n", job_id.c_str(), why.c_str());
        break;
      }
    } else {
      failures = 0;
      std::size_t done = 0, failed = 0;
      for (std::size_t i : todo) {
        const RunStatus s = status_of(run_dir(o.out, spec.runs[i]));
        done += s == RunStatus::kDone;
        failed += s == RunStatus::kFailed;
      }
      auto count = [&states](const char* state) {
        const auto it = states.find(state);
        return std::to_string(it == states.end() ? 0 : it->second);
      };
      std::string line = "sweep: slurm array " + job_id + ": " + std::to_string(done) + "/" +
                         std::to_string(todo.size()) + " done, " + count("RUNNING") + " running, " + count("PENDING") +
                         " pending, " + std::to_string(failed) + " failed";
      if (line != last) std::fprintf(stderr, tty ? "\r\033[K%s" : "%s\n", line.c_str());
      last = line;
      if (states.empty()) break;
    }
    for (double t = 0; t < so.poll_s && !g_stop_following; t += 0.1)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (g_stop_following) break;
  }
  sigaction(SIGINT, &old_int, nullptr);
  if (tty && !last.empty()) std::fprintf(stderr, "\n");
  if (g_stop_following) {
    std::fprintf(stderr, "sweep: stopped following; array %s goes on (scancel %s stops it); then: shearband sweep %s "
                 "--out %s --collect\n", job_id.c_str(), job_id.c_str(), spec.file.c_str(), o.out.c_str());
    return 4;
  }
  const std::vector<std::string> ends = sacct_states(job_id);
  for (std::size_t i : todo) {
    const RunStatus s = status_of(run_dir(o.out, spec.runs[i]));
    if (s == RunStatus::kDone) continue;
    std::string slurm_end;
    for (const auto& e : ends)
      if (e.starts_with(std::to_string(i) + " ")) slurm_end = ", Slurm: " + e.substr(e.find(' ') + 1);
    const std::string error = s == RunStatus::kFailed ? ": " + failure_of(run_dir(o.out, spec.runs[i])) : "";
    std::fprintf(stderr, "sweep: %s %s%s%s; log: %s\n", spec.runs[i].name.c_str(), status_name(s), slurm_end.c_str(),
                 error.c_str(), (run_dir(o.out, spec.runs[i]) / "log.txt").c_str());
  }
  const CollectResult c = collect_sweep(spec, o.out);
  return c.failed == 0 && c.other == 0 && c.ok ? 0 : 1;
}

}  // namespace sb::cases
