// `shearband sweep` (issue 15): the sweep file's expansion and validation
// (cases/app/sweep_spec.h), sweep.csv against hand-written summaries
// (sweep_collect.h), the Slurm script's text (sweep_slurm.h), and the
// local pool end to end with the real executable on tiny runs: a failing
// run reported while the others go on, a rerun that runs nothing, a
// changed sweep file refused, a bad override refused before any run, and a
// Ctrl-C at the terminal that leaves checkpoints the next sweep resumes.
// The Slurm path against a real Slurm: tests/test_sweep_slurm.sh.
#include "biaxial_fixture.h"
#include "cases/app/sweep_collect.h"
#include "cases/app/sweep_pool.h"
#include "cases/app/sweep_slurm.h"
#include "cases/app/sweep_spec.h"
#include "cases/input/case_reader.h"
#include "cases/outputs/output.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using namespace sb::cases;

namespace {

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A biaxial case that runs in well under a second: 120 discs to 1% axial
// strain (the shared test case otherwise, tests/biaxial_fixture.h).
std::string tiny_case(double axial_strain = 0.01) {
  test::CaseText t;
  t.name = "tiny_sweep";
  t.count = 120;
  t.width = 0.012;
  t.height = 0.024;
  t.expansion_steps = 500;
  t.axial_strain = axial_strain;
  t.record_every = 100;
  t.energy = false;
  return test::biaxial_text(t);
}

// The message of the CaseError f throws ("" if none).
template <class F>
std::string case_error_of(F f) {
  try {
    f();
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

// A sweep folder with the tiny case beside its sweep file.
struct SweepDir {
  fs::path dir;
  explicit SweepDir(const std::string& name, double axial_strain = 0.01) : dir(test::fresh_dir("sweep", name)) {
    write_file(dir / "tiny.toml", tiny_case(axial_strain));
  }
  ~SweepDir() { fs::remove_all(dir); }
  std::string sweep(const std::string& text, const std::string& file = "sweep.toml") const {
    write_file(dir / file, text);
    return (dir / file).string();
  }
};

// RFC 4180 rows (quoted fields may hold commas, quotes, line breaks):
// written here, not taken from the code under test.
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().push_back(field);
      field.clear();
    } else if (c == '\n') {
      rows.back().push_back(field);
      field.clear();
      rows.emplace_back();
    } else {
      field += c;
    }
  }
  if (!rows.back().empty() || !field.empty()) rows.back().push_back(field);
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

// sweep.csv as one map per row, by column name.
std::vector<std::map<std::string, std::string>> csv_maps(const fs::path& file) {
  const auto rows = csv_rows(read_file(file));
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r].size(), rows[0].size()) << "row " << r << " of " << file;
    std::map<std::string, std::string> m;
    for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c) m[rows[0][c]] = rows[r][c];
    out.push_back(m);
  }
  return out;
}

// Run the shearband executable; stderr and stdout to `log`. With
// `own_group` it leads a process group of its own (as a shell's foreground
// job is), so a signal to the group is a Ctrl-C at the terminal.
pid_t start(const std::vector<std::string>& args, const fs::path& log, bool own_group = false) {
  // The executable's report draws through OSMesa, whose own leaks the
  // sanitizer build would otherwise report at exit (tests/cli_test_env.sh).
  const char* asan = std::getenv("ASAN_OPTIONS");
  ::setenv("ASAN_OPTIONS", ((asan ? std::string(asan) : std::string()) + ":detect_leaks=0").c_str(), 1);
  std::vector<std::string> a{SHEARBAND_EXE};
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 2, 1);
  posix_spawnattr_t at;
  posix_spawnattr_init(&at);
  if (own_group) {
    posix_spawnattr_setpgroup(&at, 0);
    posix_spawnattr_setflags(&at, POSIX_SPAWN_SETPGROUP);
  }
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &fa, &at, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&at);
  if (asan)
    ::setenv("ASAN_OPTIONS", asan, 1);
  else
    ::unsetenv("ASAN_OPTIONS");
  return pid;
}

int wait_exit(pid_t pid) {
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

int shearband(const std::vector<std::string>& args, const fs::path& log) { return wait_exit(start(args, log)); }

// summary.json without the wall times (the one thing two runs of a case
// may differ in: README.md "Stopping and resuming").
nlohmann::json without_wall(nlohmann::json j) {
  j.erase("wall_s");
  if (j.contains("stages"))
    for (auto& [k, v] : j["stages"].items())
      if (v.is_object()) v.erase("seconds");
  return j;
}

}  // namespace

TEST(SweepSpec, GridIsTheProductInFileOrderWithValuesAsWritten) {
  const SweepDir d("grid");
  // contact.friction is written first: it varies slowest, though toml++
  // keeps keys sorted (boundary < contact).
  const std::string file = d.sweep(R"([sweep]
base = "tiny.toml"
set = ["output.record_every=50"]
[grid]
contact.friction = [0.3, 5e-1]
boundary.pressure = [1e5, 2.0e5, 300_000]
)");
  const SweepSpec s = read_sweep(file);
  ASSERT_EQ(s.runs.size(), 6u);
  const std::vector<std::string> names{"friction_0.3_pressure_1e5",  "friction_0.3_pressure_2.0e5",
                                       "friction_0.3_pressure_300_000", "friction_5e-1_pressure_1e5",
                                       "friction_5e-1_pressure_2.0e5", "friction_5e-1_pressure_300_000"};
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(s.runs[i].name, names[i]);
  EXPECT_EQ(s.runs[4].sets,
            (std::vector<std::string>{"output.record_every=50", "contact.friction=5e-1", "boundary.pressure=2.0e5"}));
  EXPECT_EQ(s.runs[0].case_file, (d.dir / "tiny.toml").string());
  EXPECT_EQ(s.keys, (std::vector<std::string>{"output.record_every", "contact.friction", "boundary.pressure"}));
  EXPECT_NO_THROW(check_runs(s));
}

TEST(SweepSpec, RunsCrossTheGridAndNameTemplatesResolve) {
  const SweepDir d("runs");
  write_file(d.dir / "cases" / "other.toml", tiny_case());
  const std::string file = d.sweep(R"([sweep]
base = "tiny.toml"
name = "{run}-{contact.friction}-{clump}"
[grid]
contact.friction = [0.2, 0.4]
[[run]]
name = "discs"
set = ["specimen.clump=\"none\""]
[[run]]
name = "squares"
case = "cases/other.toml"
set = ["specimen.clump=square"]
)");
  const SweepSpec s = read_sweep(file);
  ASSERT_EQ(s.runs.size(), 4u);
  EXPECT_EQ(s.runs[0].name, "discs-0.2-none");
  EXPECT_EQ(s.runs[1].name, "discs-0.4-none");
  EXPECT_EQ(s.runs[3].name, "squares-0.4-square");
  EXPECT_EQ(s.runs[3].case_file, (d.dir / "cases" / "other.toml").string());
  EXPECT_EQ(s.runs[3].sets, (std::vector<std::string>{"specimen.clump=square", "contact.friction=0.4"}));
}

TEST(SweepSpec, BadKeysNameTheFileLineAndKey) {
  const SweepDir d("bad");
  auto error = [&d](const std::string& text) { return case_error_of([&] { read_sweep(d.sweep(text)); }); };
  const std::string base = "[sweep]\nbase = \"tiny.toml\"\n";
  EXPECT_NE(error(base + "[grid]\ncontact.friction = 0.3\n").find("sweep.toml:4: grid.contact.friction = 0.3: must be an array"),
            std::string::npos)
      << error(base + "[grid]\ncontact.friction = 0.3\n");
  EXPECT_NE(error(base + "[grid]\ncontact.friction = []\n").find("sweep.toml:4: grid.contact.friction"), std::string::npos);
  EXPECT_NE(error(base + "bse = 1\n[grid]\na.b = [1]\n").find("sweep.toml:3: sweep.bse: unknown key"), std::string::npos)
      << error(base + "bse = 1\n[grid]\na.b = [1]\n");
  EXPECT_NE(error(base + "[grid]\na.b = [1]\n[slurm]\ntime = \"2 hours\"\n")
                .find("sweep.toml:6: slurm.time = \"2 hours\": must be a Slurm time limit"),
            std::string::npos);
  EXPECT_NE(error(base + "[grid]\na.b = [1]\n[slurm]\ncpus = 0\n").find("slurm.cpus = 0: must be in [1, 4096]"),
            std::string::npos);
  EXPECT_NE(error("[sweep]\nbase = \"missing.toml\"\n").find("sweep.toml:2: sweep.base = \"missing.toml\": no such case file"),
            std::string::npos);
  EXPECT_NE(error(base + "set = [\"contact.friction\"]\n[grid]\na.b = [1]\n").find("is not section.key=value"),
            std::string::npos);
  EXPECT_NE(error(base).find("nothing to run"), std::string::npos);
  EXPECT_NE(error("[grid]\ncontact.friction = [1]\n").find("not a sweep file: it has no [sweep] table"),
            std::string::npos);
  EXPECT_NE(error(base + "name = \"{eta}\"\n[grid]\ncontact.friction = [1]\n").find("{eta} is neither {run} nor a key"),
            std::string::npos);
  EXPECT_NE(error(base + "name = \"same\"\n[grid]\ncontact.friction = [1, 2]\n").find("both named \"same\""),
            std::string::npos);
  EXPECT_NE(error(base + "set = [\"contact.friction=1\"]\n[grid]\ncontact.friction = [1, 2]\n").find("is set twice"),
            std::string::npos);
  EXPECT_NE(error(base + "[grid]\nspecimen.clump = [\"a b\"]\n").find("cannot name a folder"), std::string::npos);
  EXPECT_NE(error(base + "[[run]]\nset = [\"contact.friction=1\"]\n").find("run[0].name: required"), std::string::npos);
}

TEST(SweepSpec, EveryRunIsCheckedAndEachBadOneNamed) {
  const SweepDir d("check");
  const SweepSpec s = read_sweep(d.sweep("[sweep]\nbase = \"tiny.toml\"\n[grid]\ncontact.friction = [0.5, -1, -2]\n"));
  const std::string e = case_error_of([&] { check_runs(s); });
  EXPECT_NE(e.find("2 of 3 runs are invalid (nothing was run)"), std::string::npos) << e;
  EXPECT_NE(e.find("run friction_-1 (" + (d.dir / "tiny.toml").string() + " --set contact.friction=-1): "),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("--set contact.friction = -2: must be >= 0"), std::string::npos) << e;
  EXPECT_EQ(e.find("friction_0.5"), std::string::npos) << e;
}

// cases/seed001/study.toml runs what cases/report/runs.txt lists for 001:
// the same run names on the same case files, no overrides; all valid.
TEST(SweepSpec, TheSeed001StudyIsTheReportsFiveRuns) {
  const std::string src = SHEARBAND_SOURCE_DIR;
  std::map<std::string, std::string> listed;  // name -> case file
  std::ifstream runs(src + "/cases/report/runs.txt");
  for (std::string line; std::getline(runs, line);) {
    if (!line.starts_with("seed001_")) continue;
    const auto a = line.find('|'), b = line.find('|', a + 1);
    EXPECT_EQ(line.substr(b + 1), "") << line;  // as shipped
    listed[line.substr(0, a)] = line.substr(a + 1, b - a - 1);
  }
  ASSERT_EQ(listed.size(), 5u);
  const SweepSpec s = read_sweep(src + "/cases/seed001/study.toml");
  ASSERT_EQ(s.runs.size(), 5u);
  for (const SweepRun& r : s.runs) {
    ASSERT_TRUE(listed.count(r.name)) << r.name;
    EXPECT_EQ(fs::path(r.case_file), fs::path(src) / listed[r.name]) << r.name;
    EXPECT_TRUE(r.sets.empty()) << r.name;
  }
  EXPECT_EQ(s.csl_form, "none");
  EXPECT_NO_THROW(check_runs(s));
}

TEST(SweepCollect, RowsHoldTheSummariesValuesAndQuoteWhatNeedsIt) {
  const SweepDir d("collect");
  const std::string file = d.sweep(R"([sweep]
base = "tiny.toml"
[[run]]
name = "a"
set = ["specimen.centre=[1, 2]"]
[[run]]
name = "b"
[[run]]
name = "c"
)");
  const SweepSpec s = read_sweep(file);
  const fs::path out = d.dir / "out";
  // Hand-written results: a done run, a failed one, one never run.
  write_file(out / "runs" / "a" / "summary.json",
             R"({"peak": {"q": 123456.789, "stress_ratio": 0.1}, "final": {"p": 1e5}, "steps": 42,
                 "quasi_static": {"ok": false}, "dt": null, "state_hash": "abc",
                 "shear_band": {"bands": [{"angle_deg": 51.5}]}})");
  write_file(out / "runs" / "b" / "failure.json", R"({"error": "it broke, \"badly\"\nsecond line"})");
  const auto rows = csv_rows(sweep_csv(s, out));
  ASSERT_EQ(rows.size(), 4u);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < rows[0].size(); ++i) col[rows[0][i]] = i;
  const auto& a = rows[1];
  EXPECT_EQ(a[col["name"]], "a");
  EXPECT_EQ(a[col["status"]], "done");
  EXPECT_EQ(a[col["specimen.centre"]], "[1, 2]");
  EXPECT_EQ(a[col["peak_q"]], "123456.789");
  EXPECT_EQ(a[col["peak_stress_ratio"]], "0.1");
  EXPECT_EQ(a[col["final_p"]], "100000");
  EXPECT_EQ(a[col["steps"]], "42");
  EXPECT_EQ(a[col["quasi_static_ok"]], "0");
  EXPECT_EQ(a[col["dt"]], "nan");
  EXPECT_EQ(a[col["state_hash"]], "abc");
  EXPECT_EQ(a[col["band_angle_deg"]], "51.5");
  EXPECT_EQ(a[col["residual_q"]], "");
  EXPECT_EQ(rows[2][col["status"]], "failed");
  EXPECT_EQ(rows[2][col["error"]], "it broke, \"badly\"\nsecond line");
  EXPECT_EQ(rows[2][col["specimen.centre"]], "");
  EXPECT_EQ(rows[3][col["status"]], "not run");
}

TEST(SweepSlurm, TheArrayScriptHoldsTheResourcesAndRunsEachTaskInPlace) {
  EXPECT_EQ(array_list({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(array_list({3}), "3");
  const SweepDir d("slurm");
  const SweepSpec s = read_sweep(d.sweep(R"([sweep]
base = "tiny.toml"
[grid]
contact.friction = [0.1, 0.2, 0.3]
[slurm]
partition = "short"
time = "1-02:00:00"
cpus = 2
mem = "2G"
max_running = 2
options = ["--constraint=amd"]
)"));
  PoolOptions o;
  o.out = d.dir / "out";
  o.exe = "/opt/sb/shearband";
  o.checkpoint_every = "10min";
  const std::string t = array_script(s, {0, 2}, o);
  for (const std::string& line : std::vector<std::string>{
           "#SBATCH --array=0,2%2\n", "#SBATCH --partition=short\n", "#SBATCH --time=1-02:00:00\n",
        "#SBATCH --cpus-per-task=2\n", "#SBATCH --mem=2G\n", "#SBATCH --constraint=amd\n",
        "#SBATCH --output=" + (d.dir / "out" / "slurm" / "task_%a.out").string() + "\n",
        "exec '/opt/sb/shearband' sweep '" + (d.dir / "sweep.toml").string() + "' --out '" +
            (d.dir / "out").string() + "' --task \"$SLURM_ARRAY_TASK_ID\" --checkpoint-every '10min'\n"})
    EXPECT_NE(t.find(line), std::string::npos) << line << " not in:\n" << t;
}

// 3 runs and one that fails at run time (its preparation cannot converge
// in 10 steps: valid, so the check lets it through), 2 at a time.
TEST(SweepPool, AFailedRunIsReportedTheOthersGoOnAndARerunRunsNothing) {
  const SweepDir d("pool");
  const std::string text = R"([sweep]
base = "tiny.toml"
name = "{run}"
[[run]]
name = "p1"
set = ["boundary.pressure=1e5"]
[[run]]
name = "p2"
set = ["boundary.pressure=2e5"]
[[run]]
name = "bad"
set = ["preparation.max_steps=10"]
[[run]]
name = "p3"
set = ["boundary.pressure=3e5"]
[csl]
form = "log"
)";
  const std::string file = d.sweep(text);
  const fs::path out = d.dir / "out";
  EXPECT_EQ(shearband({"sweep", file, "--out", out.string(), "--jobs", "2"}, d.dir / "first.log"), 1)
      << read_file(d.dir / "first.log");
  const std::string log = read_file(d.dir / "first.log");
  EXPECT_NE(log.find("sweep: bad failed (exited 3): stage consolidation did not converge"), std::string::npos) << log;
  // One progress line per change (stderr is a file): never more than 2 at once, and 2 at some point.
  EXPECT_NE(log.find(", 2 running,"), std::string::npos) << log;
  for (const char* n : {", 3 running,", ", 4 running,"}) EXPECT_EQ(log.find(n), std::string::npos) << log;
  EXPECT_NE(log.find("sweep: 3/4 done, 0 running, 1 failed"), std::string::npos) << log;

  // sweep.csv's rows against each run's own summary.json, value by value.
  const auto rows = csv_maps(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::map<std::string, std::string> pressure{{"p1", "1e5"}, {"p2", "2e5"}, {"p3", "3e5"}};
  for (const auto& row : rows) {
    const std::string name = row.at("name");
    if (name == "bad") {
      EXPECT_EQ(row.at("status"), "failed");
      EXPECT_NE(row.at("error").find("did not converge in preparation.max_steps = 10"), std::string::npos);
      EXPECT_EQ(row.at("preparation.max_steps"), "10");
      EXPECT_EQ(row.at("peak_q"), "");
      EXPECT_TRUE(fs::exists(out / "runs" / "bad" / "failure.json"));
      continue;
    }
    EXPECT_EQ(row.at("status"), "done") << name;
    EXPECT_EQ(row.at("boundary.pressure"), pressure.at(name));
    const nlohmann::json j = sb::cases::read_json(out / "runs" / name / "summary.json");
    EXPECT_EQ(std::stod(row.at("peak_q")), j["peak"]["q"].get<double>()) << name;
    EXPECT_EQ(std::stod(row.at("peak_stress_ratio")), j["peak"]["stress_ratio"].get<double>()) << name;
    EXPECT_EQ(std::stod(row.at("axial_strain_at_peak_stress_ratio")),
              j["peak"]["axial_strain_at_peak_stress_ratio"].get<double>());
    EXPECT_EQ(std::stod(row.at("residual_stress_ratio")), j["residual"]["stress_ratio"].get<double>()) << name;
    EXPECT_EQ(std::stod(row.at("final_void_ratio")), j["final"]["void_ratio"].get<double>()) << name;
    EXPECT_EQ(std::stod(row.at("wall_s")), j["wall_s"].get<double>()) << name;
    EXPECT_EQ(std::stoll(row.at("steps")), j["steps"].get<long long>()) << name;
    EXPECT_EQ(row.at("state_hash"), j["state_hash"].get<std::string>()) << name;
    // The confining pressure the run was given is the one it reached.
    EXPECT_NEAR(j["initial"]["p"].get<double>(), std::stod(pressure.at(name)), 0.05 * std::stod(pressure.at(name)));
  }
  // The sweep's run is the plain run of the case with those overrides.
  ASSERT_EQ(shearband({"run", (d.dir / "tiny.toml").string(), "--out", (d.dir / "alone").string(), "--quiet", "--set",
                       "boundary.pressure=2e5"},
                      d.dir / "alone.log"),
            0);
  EXPECT_EQ(without_wall(sb::cases::read_json(out / "runs" / "p2" / "summary.json")),
            without_wall(sb::cases::read_json(d.dir / "alone" / "summary.json")));
  // report and csl over the finished runs.
  EXPECT_TRUE(fs::exists(out / "report" / "report.md"));
  const nlohmann::json csl = sb::cases::read_json(out / "csl.json");
  EXPECT_EQ(csl["runs"].size(), 3u);

  // Again: every run is done or failed, so nothing starts (the logs and
  // summaries are untouched), and the table is the same.
  std::map<std::string, std::string> logs;
  std::map<std::string, fs::file_time_type> times;
  for (const char* n : {"p1", "p2", "p3", "bad"}) logs[n] = read_file(out / "runs" / n / "log.txt");
  for (const char* n : {"p1", "p2", "p3"}) times[n] = fs::last_write_time(out / "runs" / n / "summary.json");
  const std::string csv = read_file(out / "sweep.csv");
  EXPECT_EQ(shearband({"sweep", file, "--out", out.string(), "--jobs", "2"}, d.dir / "again.log"), 1);
  const std::string again = read_file(d.dir / "again.log");
  EXPECT_NE(again.find("3 runs done and 1 failed before: skipped"), std::string::npos) << again;
  EXPECT_EQ(again.find("running, 0 failed"), std::string::npos) << again;
  for (const auto& [n, l] : logs) EXPECT_EQ(read_file(out / "runs" / n / "log.txt"), l) << n;
  for (const auto& [n, t] : times) EXPECT_EQ(fs::last_write_time(out / "runs" / n / "summary.json"), t) << n;
  EXPECT_EQ(read_file(out / "sweep.csv"), csv);

  // The sweep file changed under the same --out: refused, naming the run.
  d.sweep(std::string(text).replace(text.find("max_steps=10"), 12, "max_steps=11"));
  EXPECT_EQ(shearband({"sweep", file, "--out", out.string()}, d.dir / "changed.log"), 2);
  const std::string changed = read_file(d.dir / "changed.log");
  EXPECT_NE(changed.find((out / "runs" / "bad").string() + " holds another run"), std::string::npos) << changed;
}

TEST(SweepPool, AnInvalidRunStopsTheSweepBeforeAnyRunStarts) {
  const SweepDir d("invalid");
  const std::string file = d.sweep("[sweep]\nbase = \"tiny.toml\"\n[grid]\ncontact.friction = [0.5, -1]\n");
  EXPECT_EQ(shearband({"sweep", file, "--out", (d.dir / "out").string()}, d.dir / "log"), 2);
  const std::string log = read_file(d.dir / "log");
  EXPECT_NE(log.find("1 of 2 runs are invalid (nothing was run)"), std::string::npos) << log;
  EXPECT_NE(log.find("--set contact.friction = -1: must be >= 0"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d.dir / "out"));
}

// A Ctrl-C at the terminal (SIGINT to the sweep's whole process group):
// the running run gets it once, from the sweep, writes its checkpoint and
// exits 4; nothing new starts; the next sweep resumes it and runs the rest.
TEST(SweepPool, ACtrlCLeavesACheckpointTheNextSweepResumes) {
  const SweepDir d("stop", 0.1);  // to 10% axial strain: a few seconds of shearing
  const std::string file =
      d.sweep("[sweep]\nbase = \"tiny.toml\"\n[grid]\nboundary.pressure = [1e5, 2e5]\n[report]\nenabled = false\n");
  const fs::path out = d.dir / "out", first = out / "runs" / "pressure_1e5";
  const pid_t pid = start({"sweep", file, "--out", out.string(), "--jobs", "1"}, d.dir / "stop.log", true);
  // Signal once the first run is shearing (its records have begun).
  const auto t0 = std::chrono::steady_clock::now();
  auto rows = [&first] {
    std::ifstream in(first / "series.csv.partial");
    return std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
  };
  while (rows() < 4 && !fs::exists(first / "summary.json") &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (fs::exists(first / "summary.json")) {
    ::kill(-pid, SIGKILL);
    wait_exit(pid);
    GTEST_SKIP() << "the run finished before the signal: nothing tested";
  }
  // The run is in a process group of its own, not the sweep's (else it
  // would get the terminal's signal and the sweep's, and the second ends
  // it before its checkpoint).
  std::ifstream kids("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  pid_t child = 0;
  if (kids >> child) {
    EXPECT_EQ(::getpgid(child), child);
    EXPECT_EQ(::getpgid(pid), pid);
  }
  ASSERT_EQ(::kill(-pid, SIGINT), 0);
  EXPECT_EQ(wait_exit(pid), 4) << read_file(d.dir / "stop.log");
  const std::string log = read_file(d.dir / "stop.log");
  EXPECT_NE(log.find("continue with: shearband sweep " + file + " --out " + out.string()), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(first / "checkpoint.bin")) << read_file(first / "log.txt");
  EXPECT_NE(read_file(first / "log.txt").find("continue with: shearband resume"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "runs" / "pressure_2e5"));  // nothing new started
  EXPECT_EQ(status_of(first), RunStatus::kStopped);

  EXPECT_EQ(shearband({"sweep", file, "--out", out.string(), "--jobs", "2"}, d.dir / "resume.log"), 0)
      << read_file(d.dir / "resume.log");
  EXPECT_NE(read_file(first / "log.txt").find(" resume " + first.string()), std::string::npos);
  const auto table = csv_maps(out / "sweep.csv");
  ASSERT_EQ(table.size(), 2u);
  for (const auto& row : table) EXPECT_EQ(row.at("status"), "done") << row.at("name");
  EXPECT_FALSE(fs::exists(first / "checkpoint.bin"));
}
