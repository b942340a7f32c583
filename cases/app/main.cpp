// shearband: command-line front end.
//   shearband run <case.toml> --out <dir> [--set section.key=value ...] [--quiet]
//                 [--checkpoint-every <steps>|<N>min|<N>s] [--force] [--threads N]
//   shearband resume <out-dir> [--quiet]
//   shearband check <case.toml> [--set ...]
//   shearband render <out-dir>
//   shearband vtk <out-dir>
//   shearband movie <out-dir> --field <name> --out band.mp4 [--fps N] [--width px --height px] [--range lo,hi]
//   shearband bench [--threads N] [--n N] [--steps S] [--law none|<contact.law>]
//                   [--clumps triangle|square] [--accumulators none|ledger|all] [--record-every N]
//   shearband csl <run-dir> <run-dir> ... [--form log|power] [--p-ref Pa] [--out file.json]
//   shearband plot <run-dir> ... --y q --out fig.png [--x axial_strain] [--label a --label b ...] [--title t]
//   shearband converge <case.toml> --knob key=v1,v2,... --out <dir> [--set ...] [--reference v]
//   shearband converge --scene two_disc_impact|rolling_disc
//   shearband stability [--fast] [--out table.md]
//   shearband report <run-dir> ... --out <dir> [--title t] [--strips field ...]
//   shearband keys [--markdown]
//   shearband --version
//   shearband sweep <sweep.toml> --out <dir> [--jobs N] [--check | --slurm [--no-wait] | --collect | --task I]
//                   [--retry-failed] [--checkpoint-every ...] [--poll s] [--quiet]
#include "cases/app/bench.h"
#include "cases/app/compare_plot.h"
#include "cases/app/converge.h"
#include "cases/app/converge_scenes.h"
#include "cases/app/csl.h"
#include "cases/app/keys.h"
#include "cases/app/report.h"
#include "cases/app/run.h"
#include "cases/app/stability.h"
#include "cases/app/version.h"
#include "cases/app/sweep.h"
#include "cases/input/case_reader.h"
#include "cases/outputs/biaxial_outputs.h"
#include "cases/outputs/outputs_movie.h"
#include "cases/outputs/outputs_vtk.h"
#include "cases/outputs/output.h"
#include "cases/protocols/biaxial_run.h"
#include "cases/protocols/stop_request.h"
#include "core/errors.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace {

// --checkpoint-every: a step count, or a wall interval "<N>min" / "<N>s".
void parse_checkpoint_every(const std::string& v, sb::cases::RunOptions& o) {
  auto number = [&v](std::size_t end) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(v.substr(0, end), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != end || !(x > 0.0) || !std::isfinite(x))
      throw sb::cases::CaseError("--checkpoint-every " + v + ": give a step count (e.g. 50000) or a wall time (10min, 600s)");
    return x;
  };
  if (v.size() > 3 && v.ends_with("min")) {
    o.checkpoint_every_s = 60.0 * number(v.size() - 3);
  } else if (v.size() > 1 && v.ends_with("s")) {
    o.checkpoint_every_s = number(v.size() - 1);
  } else {
    const double steps = number(v.size());
    if (steps != std::floor(steps) || steps > 1e15)
      throw sb::cases::CaseError("--checkpoint-every " + v + ": a step count is a whole number");
    o.checkpoint_every_steps = static_cast<std::int64_t>(steps);
  }
}

// Run (or resume) a case: a failure leaves failure.json beside the
// previous results; a stop on request says how to resume.
int run_and_report(sb::cases::CaseReader& r, const sb::cases::RunOptions& opts) {
  const std::string out = opts.out.string();
  try {
    sb::cases::run_case(r, opts);
    if (!opts.quiet) std::fprintf(stderr, "done: %s/series.csv, %s/summary.json\n", out.c_str(), out.c_str());
    return 0;
  } catch (const sb::cases::StopRequested& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    nlohmann::json f{{"error", e.what()}, {"case", opts.source.name}};
    try {
      sb::cases::write_json(opts.out / "failure.json", f);
    } catch (...) {
    }
    throw;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shearband: 2D DEM for biaxial shear-band studies"};
  app.require_subcommand(1);
  app.set_version_flag("--version", sb::cases::version_line(), "the version and the source revision it was built from");

  std::string case_file, out_dir;
  std::vector<std::string> sets;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "run a case file, writing series.csv and summary.json to --out");
  run->add_option("case", case_file, "case file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out,-o", out_dir, "output directory")->required();
  run->add_option("--set", sets, "override a value: section.key=value (repeatable)");
  run->add_flag("--quiet,-q", quiet, "no progress on stderr");
  std::string checkpoint_every;
  bool force = false;
  run->add_option("--checkpoint-every", checkpoint_every,
                  "write <out>/checkpoint.bin every so many shearing steps (50000) or wall time (10min, 600s), and at "
                  "each preparation stage's end; SIGINT/SIGTERM always write one");
  run->add_flag("--force", force, "write over another run's results in --out");
  int threads = 1;
  run->add_option("--threads", threads,
                  "OpenMP threads (a run repeats bit for bit at a given count; the grains move the same at any count "
                  "from 2 on, one thread sums the forces in another order (round-off); resume keeps the count)")
      ->check(CLI::Range(1, 256));

  std::string resume_dir;
  auto* resume = app.add_subcommand("resume", "continue a run stopped by a signal (or killed) from its checkpoint");
  resume->add_option("out", resume_dir, "output directory of the stopped run")->required()->check(CLI::ExistingDirectory);
  resume->add_flag("--quiet,-q", quiet, "no progress on stderr");

  auto* check = app.add_subcommand("check", "validate a case file without running it");
  check->add_option("case", case_file, "case file (TOML)")->required()->check(CLI::ExistingFile);
  check->add_option("--set", sets, "override a value: section.key=value (repeatable)");

  std::string render_dir;
  auto* render = app.add_subcommand("render", "redraw the figures of a finished run from its saved fields");
  render->add_option("out", render_dir, "output directory of a run")->required()->check(CLI::ExistingDirectory);

  std::string vtk_dir;
  auto* vtk = app.add_subcommand("vtk", "write a finished run's saved field states as VTK files for ParaView "
                                        "(<out>/vtk/states.pvd)");
  vtk->add_option("out", vtk_dir, "output directory of a run")->required()->check(CLI::ExistingDirectory);

  sb::cases::MovieOptions movie_opts;
  std::string movie_run, movie_out;
  std::vector<double> movie_range;
  auto* movie = app.add_subcommand("movie", "a per-grain field of a finished run's saved states as an MP4 (ffmpeg), "
                                            "one colour scale for all frames");
  movie->add_option("out-dir", movie_run, "output directory of a run")->required()->check(CLI::ExistingDirectory);
  movie->add_option("--field", movie_opts.field, "effective_strain, shear_strain, volumetric_strain, d2min or rotation")
      ->required();
  movie->add_option("--out,-o", movie_out, "the MP4 file to write")->required();
  movie->add_option("--fps", movie_opts.fps, "frames per second")->check(CLI::Range(1, 120));
  movie->add_option("--width", movie_opts.width, "px, even")->check(CLI::Range(200, 8000));
  movie->add_option("--height", movie_opts.height, "px, even")->check(CLI::Range(200, 8000));
  movie->add_option("--supersample", movie_opts.supersample, "anti-aliasing, 1..8")->check(CLI::Range(1, 8));
  movie->add_option("--range", movie_range, "colour range lo,hi in the plotted units (default: the 2-98 percentile "
                                            "of every frame's values)")
      ->expected(2)
      ->delimiter(',');

  sb::cases::BenchOptions bench_opts;
  auto* bench = app.add_subcommand("bench", "throughput benchmark; prints a JSON line last");
  bench->add_option("--threads", bench_opts.threads, "threads")->check(CLI::Range(1, 256));
  bench->add_option("--n", bench_opts.n, "discs")->check(CLI::Range(100, 10'000'000));
  bench->add_option("--steps", bench_opts.steps, "timed steps")->check(CLI::Range(1, 1'000'000'000));
  bench->add_option("--seed", bench_opts.seed, "random seed");
  std::vector<std::string> bench_laws = sb::law_names();
  bench_laws.insert(bench_laws.begin(), "none");
  bench->add_option("--law", bench_opts.law, "contact law (none: the plain law, linear)")->check(CLI::IsMember(bench_laws));
  bench->add_option("--clumps", bench_opts.clumps, "n clumps of this template instead of discs")
      ->check(CLI::IsMember({"none", "triangle", "square"}));
  bench->add_option("--accumulators", bench_opts.accumulators,
                    "per-step accumulators attached: none, ledger (energy) or all (ledger, dissipation map, polar)")
      ->check(CLI::IsMember({"none", "ledger", "all"}));
  bench->add_option("--record-every", bench_opts.record_every,
                    "record and analyse the contacts every N timed steps (stress, coordination, mobilisation, "
                    "fabric); 0 none; default 500 with --accumulators all, else none")
      ->check(CLI::Range(static_cast<std::int64_t>(0), static_cast<std::int64_t>(1'000'000'000)));

  sb::cases::CslOptions csl_opts;
  std::string csl_out;
  auto* csl = app.add_subcommand("csl", "fit the critical-state line across finished biaxial runs (002 Eq. 8)");
  csl->add_option("runs", csl_opts.runs, "output directories of finished runs")->required()->check(CLI::ExistingDirectory);
  csl->add_option("--form", csl_opts.form, "log: e = e_G - lambda ln(p/p_ref); power: e = e_G - lambda (p/p_ref)^xi")
      ->check(CLI::IsMember({"log", "power"}));
  csl->add_option("--p-ref", csl_opts.p_ref, "reference pressure (Pa); default 1 kPa (log), 100 kPa (power)")
      ->check(CLI::PositiveNumber);
  csl->add_option("--out,-o", csl_out, "also write the result to this JSON file");

  sb::cases::ComparePlotOptions plot_opts;
  auto* plot = app.add_subcommand("plot", "draw one series.csv column of several finished runs on shared axes (PNG)");
  plot->add_option("runs", plot_opts.runs, "output directories of finished runs")->required()->check(CLI::ExistingDirectory);
  plot->add_option("--y", plot_opts.y, "series.csv column on the vertical axis (strains in %, stresses in kPa)");
  plot->add_option("--x", plot_opts.x, "series.csv column on the horizontal axis");
  plot->add_option("--label", plot_opts.labels, "legend text, one per run in order (default: the case names)");
  plot->add_option("--title", plot_opts.title, "figure title");
  plot->add_option("--width", plot_opts.width, "px")->check(CLI::Range(200, 8000));
  plot->add_option("--height", plot_opts.height, "px")->check(CLI::Range(200, 8000));
  plot->add_option("--out,-o", plot_opts.out, "PNG file to write")->required();

  sb::cases::ConvergeOptions conv_opts;
  std::string conv_knob, conv_scene;
  auto* converge = app.add_subcommand("converge", "work-precision: run a case for each value of one key, errors against "
                                                  "the most accurate run (converge.csv, converge.png); or the "
                                                  "integrator's observed order on an analytic --scene");
  converge->add_option("case", conv_opts.case_file, "case file (TOML)")->check(CLI::ExistingFile);
  converge->add_option("--knob", conv_knob, "the case key and its ladder: key=v1,v2,...");
  converge->add_option("--out,-o", conv_opts.out, "output directory (runs/<value>/, converge.csv, converge.png)");
  converge->add_option("--set", conv_opts.sets, "override a value in every run: section.key=value (repeatable)");
  converge->add_option("--reference", conv_opts.reference, "the ladder value to measure errors against "
                                                           "(default: the knob's most accurate end)");
  converge->add_option("--scene", conv_scene, "instead of a case: the dt ladder of an analytic scene")
      ->check(CLI::IsMember(sb::cases::scene_names()));
  converge->add_flag("--quiet,-q", conv_opts.quiet, "no progress on stderr");
  sb::cases::StabilityOptions stability_opts;
  auto* stability = app.add_subcommand(
      "stability", "deliberately hard scenes at the engine's own step: stable or stopped with a diagnosis (Markdown table)");
  stability->add_flag("--fast", stability_opts.fast, "the small sizes the tests run");
  stability->add_option("--out,-o", stability_opts.out, "also write the table to this Markdown file");

  sb::cases::ReportOptions report_opts;
  auto* report = app.add_subcommand("report", "what finished runs reproduce of their papers: report.md with tables "
                                              "(paper, ours, difference, orderings, variants) and figures");
  report->add_option("runs", report_opts.runs, "output directories of finished runs")
      ->required()
      ->check(CLI::ExistingDirectory);
  report->add_option("--out,-o", report_opts.out, "directory for report.md and the sets' figures")->required();
  report->add_option("--title", report_opts.title, "the report's title");
  report->add_option("--strips", report_opts.strip_fields,
                     "fields whose strips (<field>_strip.png) are copied beside report.md (default: effective_strain; none: no copies)");

  sb::cases::SweepOptions sweep_opts;
  std::size_t sweep_task = 0;
  auto* sweep = app.add_subcommand("sweep", "a parameter study: the runs of a sweep file on a local pool (--jobs) or "
                                            "as a Slurm job array (--slurm), gathered into <out>/sweep.csv, report, csl");
  sweep->add_option("sweep", sweep_opts.file, "sweep file (TOML)")->required()->check(CLI::ExistingFile);
  sweep->add_option("--out,-o", sweep_opts.out, "the sweep's folder (runs/<name>/, sweep.csv, report/, csl.json)")
      ->required();
  sweep->add_option("--jobs,-j", sweep_opts.jobs, "runs at once on this machine")->check(CLI::Range(1, 1024));
  auto* sweep_check = sweep->add_flag("--check", sweep_opts.check, "validate every run and list them; run nothing");
  auto* sweep_slurm = sweep->add_flag("--slurm", sweep_opts.slurm, "submit the runs not done as a Slurm job array "
                                                                   "(<out>/slurm/array.sh), follow it, collect");
  sweep->add_flag("!--no-wait", sweep_opts.wait, "with --slurm: return once submitted")->needs(sweep_slurm);
  sweep->add_option("--poll", sweep_opts.poll_s, "with --slurm: seconds between squeue calls")
      ->check(CLI::Range(0.1, 3600.0));
  auto* sweep_collect = sweep->add_flag("--collect", sweep_opts.collect,
                                        "gather the finished runs into sweep.csv, report and csl; run nothing");
  auto* sweep_task_opt = sweep->add_option("--task", sweep_task, "run only run <i> of the sweep, in place (a Slurm "
                                                                 "array task: $SLURM_ARRAY_TASK_ID)");
  sweep_check->excludes(sweep_slurm, sweep_collect, sweep_task_opt);
  sweep_slurm->excludes(sweep_collect, sweep_task_opt);
  sweep_collect->excludes(sweep_task_opt);
  sweep->add_flag("--retry-failed", sweep_opts.retry_failed, "run the runs that failed before again");
  sweep->add_option("--checkpoint-every", sweep_opts.checkpoint_every, "passed on to each run (see run)");
  sweep->add_flag("--quiet,-q", sweep_opts.quiet, "no progress line on stderr");

  bool keys_as_markdown = false;
  auto* keys = app.add_subcommand("keys", "every case key: type, default, allowed range, unit, when it is read and "
                                          "the paper it comes from");
  keys->add_flag("--markdown", keys_as_markdown, "as Markdown tables (README.md's key tables are this output)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run) {
      sb::cases::RunOptions opts{out_dir, quiet};
      opts.source = sb::cases::case_source(case_file, sets);
      auto r = sb::cases::reader_of(opts.source);
      if (!checkpoint_every.empty()) parse_checkpoint_every(checkpoint_every, opts);
      opts.threads = threads;
      sb::cases::refuse_used_out(out_dir, force);
      sb::cases::install_stop_handlers();
      return run_and_report(r, opts);
    } else if (*resume) {
      const sb::cases::ResumeSource src = sb::cases::read_checkpoint_source(resume_dir);
      auto r = sb::cases::reader_of(src.source);
      sb::cases::RunOptions opts{resume_dir, quiet};
      opts.checkpoint_every_steps = src.checkpoint_every_steps;
      opts.checkpoint_every_s = src.checkpoint_every_s;
      opts.threads = src.threads;
      opts.source = src.source;
      opts.resume_from = sb::cases::checkpoint_file(resume_dir);
      sb::cases::install_stop_handlers();
      return run_and_report(r, opts);
    } else if (*check) {
      auto r = sb::cases::reader_of(sb::cases::case_source(case_file, sets));
      sb::cases::check_case(r);
      std::printf("%s: ok\n", case_file.c_str());
    } else if (*render) {
      sb::cases::render_outputs(render_dir);
    } else if (*vtk) {
      std::printf("%s\n", sb::cases::vtk_outputs(vtk_dir).c_str());
    } else if (*movie) {
      movie_opts.run = movie_run;
      movie_opts.out = movie_out;
      if (!movie_range.empty()) {
        if (!(movie_range[0] < movie_range[1])) throw sb::cases::CaseError("--range lo,hi: needs lo < hi");
        movie_opts.range = std::make_pair(movie_range[0], movie_range[1]);
      }
      std::printf("%s\n", sb::cases::write_movie(movie_opts).dump().c_str());
    } else if (*csl) {
      const auto j = sb::cases::fit_csl_runs(csl_opts);
      if (!csl_out.empty()) sb::cases::write_json(csl_out, j);
      std::printf("%s\n", j.dump(1).c_str());
    } else if (*plot) {
      sb::cases::draw_compare_plot(plot_opts);
      std::printf("%s\n", plot_opts.out.c_str());
    } else if (*report) {
      std::printf("%s\n", sb::cases::write_report(report_opts).c_str());
    } else if (*converge) {
      if (!conv_scene.empty()) {
        if (!conv_opts.case_file.empty() || !conv_knob.empty())
          throw sb::cases::CaseError("converge: give either --scene or a case with --knob, not both");
        std::printf("%s", sb::cases::scene_table(sb::cases::run_scene_ladder(conv_scene)).c_str());
      } else {
        if (conv_opts.case_file.empty() || conv_knob.empty() || conv_opts.out.empty())
          throw sb::cases::CaseError("converge: needs <case.toml> --knob key=v1,v2,... --out <dir> (or --scene)");
        conv_opts.knob = sb::cases::parse_knob(conv_knob);
        const auto r = sb::cases::run_converge(conv_opts);
        std::printf("%s", sb::cases::converge_table(conv_opts.knob.key, r).c_str());
        std::printf("%s\n", (conv_opts.out / "converge.csv").c_str());
      }
    } else if (*keys) {
      const auto rows = sb::cases::key_reference();
      std::fputs((keys_as_markdown ? sb::cases::keys_markdown(rows) : sb::cases::keys_text(rows)).c_str(), stdout);
    } else if (*stability) {
      return sb::cases::stability_command(stability_opts);
    } else if (*sweep) {
      if (!sweep_opts.checkpoint_every.empty()) {
        sb::cases::RunOptions probe;  // the runs' own check, once here rather than in every run
        parse_checkpoint_every(sweep_opts.checkpoint_every, probe);
      }
      if (*sweep_task_opt) sweep_opts.task = sweep_task;
      // The runs are started with this very executable.
      std::error_code ec;
      sweep_opts.exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
      if (ec) sweep_opts.exe = std::filesystem::absolute(argv[0]).string();
      return sb::cases::sweep_command(sweep_opts);
    } else if (*bench) {
      bench_opts.quiet = quiet;
      const auto j = sb::cases::run_bench(bench_opts);
      std::printf("%s\n", j.dump().c_str());
    }
  } catch (const sb::cases::CaseError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const sb::InputError& e) {
    std::fprintf(stderr, "error: invalid input: %s\n", e.what());
    return 2;
  } catch (const sb::InstabilityError& e) {
    std::fprintf(stderr, "error: the run was stopped: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
