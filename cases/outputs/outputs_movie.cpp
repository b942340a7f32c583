#include "cases/outputs/outputs_movie.h"

#include "cases/input/outputs_spec.h"
#include "cases/outputs/output.h"
#include "cases/outputs/outputs_csv.h"
#include "cases/outputs/outputs_figures.h"
#include "cases/outputs/outputs_vtk.h"

#ifdef SHEARBAND_HAVE_RENDER
#include "render/colormap.h"
#endif

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace sb::cases {

namespace fs = std::filesystem;

namespace {

const char* kNoFfmpeg =
    "ffmpeg not found on PATH: `shearband movie` encodes its frames with ffmpeg (Debian: apt-get install ffmpeg)";

// A child process on PATH with one end of a pipe as its stdin (to_child)
// or its stdout (from it). posix_spawnp reports a program not found as
// ENOENT (glibc >= 2.24 passes exec's error back).
struct Child {
  pid_t pid = -1;
  int fd = -1;  // our end of the pipe
};

Child spawn(const std::vector<std::string>& args, bool to_child) {
  int p[2];
  if (pipe(p) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const int theirs = to_child ? p[0] : p[1], ours = to_child ? p[1] : p[0];
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, theirs, to_child ? 0 : 1);
  posix_spawn_file_actions_addclose(&fa, theirs);
  posix_spawn_file_actions_addclose(&fa, ours);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Child c;
  const int err = posix_spawnp(&c.pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(theirs);
  if (err != 0) {
    close(ours);
    if (err == ENOENT) throw std::runtime_error(kNoFfmpeg);
    throw std::runtime_error(args[0] + ": cannot start (" + std::strerror(err) + ")");
  }
  c.fd = ours;
  return c;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// libx264 where this ffmpeg has it (Debian's does), else ffmpeg's own
// MPEG-4 part 2 encoder, which every build has.
std::string pick_encoder() {
  Child c = spawn({"ffmpeg", "-hide_banner", "-encoders"}, false);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(c.fd, buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  close(c.fd);
  if (wait_for(c.pid) != 0) throw std::runtime_error("ffmpeg -encoders failed: is ffmpeg working?");
  return text.find(" libx264 ") != std::string::npos ? "libx264" : "mpeg4";
}

// series.csv's stress ratio at each recorded step.
std::map<std::int64_t, double> stress_ratio_by_step(const fs::path& run) {
  const CsvTable t = read_csv(run / "series.csv");
  const auto step = t.column("step"), ratio = t.column("stress_ratio");
  std::map<std::int64_t, double> m;
  for (std::size_t k = 0; k < step.size(); ++k) m[static_cast<std::int64_t>(step[k])] = ratio[k];
  return m;
}

// Writes all of bytes to fd; false when the reader has gone (ffmpeg failed).
bool write_all(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

nlohmann::json write_movie(const MovieOptions& o) {
  if (!have_renderer()) throw std::runtime_error("this build of shearband has no renderer: movies need render/");
  const auto& fields = particle_field_names();
  if (std::find(fields.begin(), fields.end(), o.field) == fields.end()) {
    std::string names;
    for (const auto& f : fields) names += (names.empty() ? "" : ", ") + f;
    throw std::runtime_error("--field " + o.field + ": not a per-grain field (" + names + ")");
  }
  if (o.width % 2 || o.height % 2)
    throw std::runtime_error("--width " + std::to_string(o.width) + " --height " + std::to_string(o.height) +
                             ": both must be even (yuv420p, the pixel format players take, halves the colour "
                             "resolution in each direction)");
  const nlohmann::json summary = read_json(o.run / "summary.json");
  const nlohmann::json states = summary.contains("outputs") ? summary["outputs"].value("states", nlohmann::json())
                                                            : nlohmann::json();
  std::vector<StateRef> frames;
  if (states.is_object())
    for (StateRef& s : state_timeline(states))
      if (s.has("fields/" + o.field + "_" + s.tag + ".csv")) frames.push_back(std::move(s));
  if (frames.empty())
    throw std::runtime_error((o.run / "summary.json").string() + ": no state saved the field " + o.field +
                             " (add it to [fields] names, with strains, every_strain, peak or end)");
  const std::string encoder = pick_encoder();  // before the frames are drawn: a missing ffmpeg fails at once

  // One box and one colour scale for every frame.
  const double sign = plotted_sign(o.field);
  std::vector<double> pooled;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const StateRef& s : frames) {
    const CsvTable v = read_csv(o.run / "fields" / (o.field + "_" + s.tag + ".csv"));
    const std::size_t cv = v.col("value"), ok = v.col("valid");
    for (const auto& row : v.rows)
      if (row[ok] != 0.0) pooled.push_back(sign * row[cv]);
    const CsvTable g = read_csv(o.run / "fields" / ("shapes_" + s.tag + ".csv"));
    const std::size_t cx = g.col("x"), cy = g.col("y"), cr = g.col("r");
    for (const auto& row : g.rows) {
      x0 = std::min(x0, row[cx] - row[cr]);
      x1 = std::max(x1, row[cx] + row[cr]);
      y0 = std::min(y0, row[cy] - row[cr]);
      y1 = std::max(y1, row[cy] + row[cr]);
    }
  }
  double lo = 0.0, hi = 1.0;
  if (o.range) {
    lo = o.range->first;
    hi = o.range->second;
  } else {
#ifdef SHEARBAND_HAVE_RENDER
    if (pooled.empty()) throw std::runtime_error("--field " + o.field + ": no grain has a value in any state");
    const render::ValueRange r = render::robust_range(pooled, 2.0, 98.0);  // the figures' default percentiles
    lo = r.lo;
    hi = r.hi;
#endif
  }
  const double m = 0.02 * std::max(x1 - x0, y1 - y0);  // as the figures' margin (outputs_figures.cpp)
  const nlohmann::json view = {x0 - m, y0 - m, x1 + m, y1 + m};
  const auto ratio = stress_ratio_by_step(o.run);

  fs::path partial = o.out;
  partial += ".partial";
  if (o.out.has_parent_path()) fs::create_directories(o.out.parent_path());
  std::vector<std::string> args = {"ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                   "-pix_fmt", "rgba", "-s", std::to_string(o.width) + "x" + std::to_string(o.height),
                                   "-framerate", std::to_string(o.fps), "-i", "pipe:0", "-c:v", encoder};
  if (encoder == "libx264")
    args.insert(args.end(), {"-crf", "18", "-preset", "medium"});  // CRF 18: visually lossless (x264's guide)
  else
    args.insert(args.end(), {"-q:v", "3"});
  args.insert(args.end(), {"-pix_fmt", "yuv420p", "-f", "mp4", partial.string()});

  // A failing ffmpeg closes the pipe: its write error is reported, not a SIGPIPE.
  struct sigaction ignore{}, old{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old);
  Child ff = spawn(args, true);
  bool fed = true;
  nlohmann::json list = nlohmann::json::array();
  try {
    for (const StateRef& s : frames) {
      const auto it = ratio.find(s.step);
      const std::string t = it != ratio.end() ? format_number("%.3f", it->second) : std::string("n/a");
      const nlohmann::json entry = {
          {"kind", "particle_field"},
          {"field", o.field},
          {"title", "axial strain " + format_number("%.2f", 100.0 * s.axial_strain) + "%   stress ratio t/s " + t},
          {"options", {{"width", o.width}, {"height", o.height}, {"supersample", o.supersample}}},
          {"range", {{"mode", "fixed"}, {"lo", lo}, {"hi", hi}}},
          {"inputs",
           {{"shapes", "fields/shapes_" + s.tag + ".csv"},
            {"walls", "fields/walls_" + s.tag + ".csv"},
            {"values", "fields/" + o.field + "_" + s.tag + ".csv"}}},
          {"view", view}};
      const FigureImage img = draw_figure(o.run, entry);
      if (img.width != o.width || img.height != o.height)
        throw std::logic_error("a frame of " + std::to_string(img.width) + " x " + std::to_string(img.height) + " px");
      if (!(fed = write_all(ff.fd, img.rgba))) break;
      list.push_back(s.tag);
    }
  } catch (...) {
    close(ff.fd);
    wait_for(ff.pid);
    sigaction(SIGPIPE, &old, nullptr);
    fs::remove(partial);
    throw;
  }
  close(ff.fd);
  const int status = wait_for(ff.pid);
  sigaction(SIGPIPE, &old, nullptr);
  if (!fed || status != 0) {
    fs::remove(partial);
    throw std::runtime_error("ffmpeg failed (exit status " + std::to_string(status) + ") writing " + o.out.string() +
                             ": its message is above");
  }
  fs::rename(partial, o.out);
  return {{"file", o.out.string()}, {"field", o.field}, {"frames", list.size()}, {"states", list},
          {"fps", o.fps}, {"width", o.width}, {"height", o.height}, {"encoder", encoder},
          {"range", {lo, hi}}, {"range_from", o.range ? "--range" : "2-98 percentile of every frame's values"}};
}

}  // namespace sb::cases
