#include "cases/app/sweep_pool.h"

#include "cases/input/case_reader.h"
#include "cases/outputs/output.h"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>

extern char** environ;

namespace sb::cases {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kRecord = "sweep_run.json";

volatile std::sig_atomic_t g_signals = 0;     // how many arrived
volatile std::sig_atomic_t g_last_signal = 0;  // the last one

extern "C" void on_sweep_signal(int sig) {
  g_last_signal = sig;
  g_signals = g_signals + 1;
}

// The sweep's handlers for its lifetime, the previous ones put back after.
struct SignalGuard {
  struct sigaction old_int {}, old_term {};
  SignalGuard() {
    g_signals = 0;
    struct sigaction sa {};
    sa.sa_handler = on_sweep_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: the pool's sleep wakes at once
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};

nlohmann::json record_of(const SweepRun& run) {
  return {{"name", run.name}, {"case", fs::absolute(run.case_file).lexically_normal().string()}, {"sets", run.sets}};
}

std::string eta_text(double s) {
  char b[32];
  if (s < 90)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 5400)
    std::snprintf(b, sizeof b, "%.0f min", s / 60);
  else
    std::snprintf(b, sizeof b, "%.1f h", s / 3600);
  return b;
}

// Start `exe args...` with stdin from /dev/null, stdout and stderr appended
// to `log`, in a process group of its own, the default signal dispositions.
pid_t spawn_logged(const std::string& exe, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 2, 1);
  posix_spawnattr_t at;
  posix_spawnattr_init(&at);
  sigset_t def, none;
  sigemptyset(&def);
  sigaddset(&def, SIGINT);
  sigaddset(&def, SIGTERM);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&at, &def);
  posix_spawnattr_setsigmask(&at, &none);
  posix_spawnattr_setpgroup(&at, 0);
  posix_spawnattr_setflags(&at, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, exe.c_str(), &fa, &at, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&at);
  if (err != 0) throw CaseError("cannot start " + exe + ": " + std::strerror(err));
  return pid;
}

// A line in the log saying what was started, so a log holding several
// attempts (stopped, resumed) reads in order.
void log_start(const fs::path& log, const std::string& exe, const std::vector<std::string>& args) {
  std::FILE* f = std::fopen(log.c_str(), "a");
  if (!f) throw CaseError(log.string() + ": cannot write the run's log: " + std::strerror(errno));
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  std::fprintf(f, "== sweep %s: %s", when, exe.c_str());
  for (const auto& a : args) std::fprintf(f, " %s", a.c_str());
  std::fprintf(f, "\n");
  std::fclose(f);
}

// The pool's line on stderr: rewritten in place on a terminal; elsewhere
// (a log file) a new line when the counts change, not at every new eta.
class ProgressLine {
 public:
  explicit ProgressLine(bool quiet) : quiet_(quiet), tty_(::isatty(2) != 0) {}
  void show(const std::string& counts, const std::string& eta) {
    const std::string line = counts + eta;
    if (quiet_ || line == last_ || (!tty_ && counts == last_counts_)) return;
    last_ = line;
    last_counts_ = counts;
    std::fprintf(stderr, tty_ ? "\r\033[K%s" : "%s\n", line.c_str());
    std::fflush(stderr);
  }
  // A message of its own line, the progress line drawn again after it.
  void say(const std::string& msg) {
    std::fprintf(stderr, tty_ && !quiet_ && !last_.empty() ? "\r\033[K%s\n" : "%s\n", msg.c_str());
    if (tty_ && !quiet_ && !last_.empty()) std::fprintf(stderr, "%s", last_.c_str());
    std::fflush(stderr);
  }
  void end() {
    if (tty_ && !quiet_ && !last_.empty()) std::fprintf(stderr, "\n");
  }

 private:
  bool quiet_, tty_;
  std::string last_, last_counts_;
};

// One sweep at a time in a folder: two would start the same runs twice.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& out) {
    fs::create_directories(out);
    fd_ = ::open((out / ".sweep.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw CaseError((out / ".sweep.lock").string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw CaseError("--out " + out.string() + ": another sweep is running in this folder");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Ready a run's folder for the child: its record, and a retried failure's
// failure.json out of the way (a run that then succeeds must read as done).
void prepare(const SweepRun& run, const fs::path& dir, RunStatus status) {
  claim_run_dir(run, dir);
  if (status == RunStatus::kFailed) fs::remove(dir / "failure.json");
}

}  // namespace

const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::kTodo: return "not run";
    case RunStatus::kDone: return "done";
    case RunStatus::kFailed: return "failed";
    case RunStatus::kStopped: return "stopped";
    case RunStatus::kPartial: return "partial";
  }
  return "?";
}

fs::path run_dir(const fs::path& out, const SweepRun& run) { return out / "runs" / run.name; }

RunStatus status_of(const fs::path& dir) {
  if (fs::exists(dir / "failure.json")) return RunStatus::kFailed;
  if (fs::exists(dir / "summary.json")) return RunStatus::kDone;
  if (fs::exists(dir / "checkpoint.bin")) return RunStatus::kStopped;
  if (fs::exists(dir / "series.csv") || fs::exists(dir / "series.csv.partial")) return RunStatus::kPartial;
  return RunStatus::kTodo;
}

std::string failure_of(const fs::path& dir) {
  try {
    const nlohmann::json f = read_json(dir / "failure.json");
    std::string e = f.value("error", std::string("(no error in failure.json)"));
    if (const auto nl = e.find('\n'); nl != std::string::npos) e = e.substr(0, nl) + " ...";
    return e;
  } catch (const std::exception& e) {
    return e.what();
  }
}

void check_run_dirs(const SweepSpec& spec, const fs::path& out) {
  std::vector<std::string> bad;
  for (const SweepRun& run : spec.runs) {
    const fs::path dir = run_dir(out, run);
    if (!fs::exists(dir / kRecord)) {
      if (status_of(dir) != RunStatus::kTodo)
        bad.push_back(dir.string() + " holds results that no sweep made (no " + kRecord + ")");
      continue;
    }
    nlohmann::json have;
    try {
      have = read_json(dir / kRecord);
    } catch (const std::exception& e) {
      bad.push_back(e.what());
      continue;
    }
    if (have != record_of(run))
      bad.push_back(dir.string() + " holds another run: " + have.dump() + ", where this sweep has " +
                    record_of(run).dump());
  }
  if (bad.empty()) return;
  std::string msg = "--out " + out.string() + ": " + std::to_string(bad.size()) +
                    " run folder(s) do not hold this sweep's runs (give another --out, or remove them):";
  for (const auto& b : bad) msg += "\n  " + b;
  throw CaseError(msg);
}

void claim_run_dir(const SweepRun& run, const fs::path& dir) {
  fs::create_directories(dir);
  if (!fs::exists(dir / kRecord)) write_json(dir / kRecord, record_of(run));
}

std::vector<std::string> child_args(const SweepRun& run, const fs::path& dir, RunStatus status, const PoolOptions& o) {
  if (status == RunStatus::kStopped) return {"resume", dir.string()};
  std::vector<std::string> a{"run", run.case_file, "--out", dir.string()};
  for (const auto& s : run.sets) a.insert(a.end(), {"--set", s});
  if (!o.checkpoint_every.empty()) a.insert(a.end(), {"--checkpoint-every", o.checkpoint_every});
  // Results of an earlier attempt killed outright (or failed and retried)
  // are written over: they are this run's, never another's (check_run_dirs).
  if (status == RunStatus::kPartial || status == RunStatus::kFailed) a.push_back("--force");
  return a;
}

PoolResult run_pool(const SweepSpec& spec, const PoolOptions& o) {
  const FolderLock lock(o.out);
  check_run_dirs(spec, o.out);
  PoolResult res;
  std::deque<std::size_t> queue;
  std::vector<RunStatus> start(spec.runs.size());
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    start[i] = status_of(run_dir(o.out, spec.runs[i]));
    if (start[i] == RunStatus::kDone)
      ++res.done;
    else if (start[i] == RunStatus::kFailed && !o.retry_failed)
      ++res.failed;
    else
      queue.push_back(i);
  }
  const std::size_t total = spec.runs.size();
  struct Child {
    pid_t pid;
    std::size_t index;
  };
  std::vector<Child> children;
  ProgressLine line(o.quiet);
  if (res.done + res.failed > 0)
    line.say("sweep: " + std::to_string(res.done) + " runs done and " + std::to_string(res.failed) +
             " failed before: skipped" + (res.failed > 0 && !o.retry_failed ? " (--retry-failed runs the failed again)" : ""));
  const SignalGuard guard;
  int forwarded = 0;
  bool stopping = false;
  std::size_t finished_here = 0;
  const auto t0 = Clock::now();
  auto draw = [&] {
    std::string s = "sweep: " + std::to_string(res.done) + "/" + std::to_string(total) + " done, " +
                    std::to_string(children.size()) + " running, " + std::to_string(res.failed) + " failed";
    if (res.stopped > 0) s += ", " + std::to_string(res.stopped) + " stopped";
    if (stopping) s += ", stopping";
    std::string eta;
    if (!stopping && finished_here > 0 && !(queue.empty() && children.empty())) {
      // Wall time per run at this concurrency, over this session's runs.
      const double per_run = std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(finished_here);
      eta = ", eta " + eta_text(per_run * static_cast<double>(queue.size() + children.size()));
    }
    line.show(s, eta);
  };
  for (;;) {
    // Each signal goes on to the children once (they checkpoint and exit 4).
    if (g_signals > forwarded) {
      forwarded = g_signals;
      stopping = res.interrupted = true;
      for (const Child& c : children) ::kill(c.pid, g_last_signal);
    }
    while (!stopping && static_cast<int>(children.size()) < o.jobs && !queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      const SweepRun& run = spec.runs[i];
      const fs::path dir = run_dir(o.out, run);
      prepare(run, dir, start[i]);
      const auto args = child_args(run, dir, start[i], o);
      log_start(dir / "log.txt", o.exe, args);
      children.push_back({spawn_logged(o.exe, args, dir / "log.txt"), i});
    }
    draw();
    if (children.empty() && (queue.empty() || stopping)) break;
    bool reaped = false;
    for (std::size_t k = 0; k < children.size();) {
      int st = 0;
      const pid_t p = ::waitpid(children[k].pid, &st, WNOHANG);
      if (p == 0 || (p < 0 && errno == EINTR)) {
        ++k;
        continue;
      }
      reaped = true;
      const SweepRun& run = spec.runs[children[k].index];
      const fs::path dir = run_dir(o.out, run);
      children.erase(children.begin() + static_cast<std::ptrdiff_t>(k));
      ++finished_here;
      const bool exited = p > 0 && WIFEXITED(st);
      const int code = exited ? WEXITSTATUS(st) : -1;
      if (exited && code == 4 && status_of(dir) == RunStatus::kStopped) {
        ++res.stopped;
      } else if (exited && code == 0 && status_of(dir) == RunStatus::kDone) {
        ++res.done;
      } else if (stopping && p > 0 && WIFSIGNALED(st) && (WTERMSIG(st) == SIGINT || WTERMSIG(st) == SIGTERM)) {
        // Ended at once by a second signal, as asked: not a failure. The
        // next sweep resumes its last checkpoint, or runs it again.
        ++res.stopped;
        line.say("sweep: " + run.name + " ended at once by a second signal (" + status_name(status_of(dir)) + ")");
      } else {
        ++res.failed;
        // A run that died without its own diagnosis (a crash, a kill) gets
        // one, so the next sweep and the report see it as failed.
        std::string why = p < 0                ? std::string("lost: ") + std::strerror(errno)
                          : WIFSIGNALED(st)    ? "ended by signal " + std::to_string(WTERMSIG(st))
                          : exited && code == 0 ? std::string("exited 0 without summary.json")
                                               : "exited " + std::to_string(code);
        if (!fs::exists(dir / "failure.json"))
          write_json(dir / "failure.json",
                     {{"error", "the run " + why + " (see log.txt)"}, {"case", run.case_file}});
        line.say("sweep: " + run.name + " failed (" + why + "): " + failure_of(dir) + "; log: " +
                 (dir / "log.txt").string());
      }
    }
    if (!reaped) {
      // nanosleep, not sleep_for (which sleeps on after a signal): a
      // signal cuts the wait short and is passed on at once.
      const timespec wait{0, 200'000'000};
      ::nanosleep(&wait, nullptr);
    }
  }
  draw();
  line.end();
  res.not_run = queue.size();
  if (res.interrupted)
    std::fprintf(stderr, "sweep: stopped on request (%zu run(s) left a checkpoint, %zu not started); continue with: %s\n",
                 res.stopped, res.not_run, o.again.c_str());
  return res;
}

int exec_task(const SweepSpec& spec, std::size_t index, const PoolOptions& o) {
  if (index >= spec.runs.size())
    throw CaseError("sweep --task " + std::to_string(index) + ": the sweep has runs 0 to " +
                    std::to_string(spec.runs.size() - 1));
  const SweepRun& run = spec.runs[index];
  const fs::path dir = run_dir(o.out, run);
  SweepSpec one = spec;
  one.runs = {run};
  check_run_dirs(one, o.out);
  const RunStatus status = status_of(dir);
  if (status == RunStatus::kDone) {
    std::fprintf(stderr, "sweep task %zu: %s is done already\n", index, run.name.c_str());
    return 0;
  }
  if (status == RunStatus::kFailed && !o.retry_failed) {
    std::fprintf(stderr, "sweep task %zu: %s failed before: %s (--retry-failed runs it again)\n", index,
                 run.name.c_str(), failure_of(dir).c_str());
    return 1;
  }
  prepare(run, dir, status);
  const auto args = child_args(run, dir, status, o);
  log_start(dir / "log.txt", o.exe, args);
  std::fprintf(stderr, "sweep task %zu: %s -> %s\n", index, run.name.c_str(), (dir / "log.txt").c_str());
  std::fflush(stderr);
  std::fflush(stdout);
  const int log = ::open((dir / "log.txt").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (log < 0) throw CaseError((dir / "log.txt").string() + ": " + std::strerror(errno));
  std::vector<std::string> argv_s{o.exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::dup2(log, 1);
  ::dup2(log, 2);
  ::close(log);
  ::execv(o.exe.c_str(), argv.data());
  std::fprintf(stderr, "sweep task %zu: cannot start %s: %s\n", index, o.exe.c_str(), std::strerror(errno));
  return 127;
}

}  // namespace sb::cases
