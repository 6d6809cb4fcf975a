#include "dtpp/render/render_job.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "dtpp/core/error.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/contact_sheet.hpp"
#include "dtpp/render/trace_scene.hpp"

namespace dtpp {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
const char* kCli = "command line";

int parseNonNegative(const std::string& s, const std::string& option, const std::string& whole) {
  size_t used = 0;
  long v = -1;
  try {
    v = std::stol(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || s.empty() || v < 0 || v > 100000000)
    throw InputError(kCli, option, whole, "'" + s + "' is not a non-negative integer");
  return static_cast<int>(v);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

CameraParams resolveCamera(const GridSceneState& st, const CameraOverrides& o) {
  CameraParams c = defaultGridCamera(st, o.mode);
  if (o.yaw_deg) c.yaw = *o.yaw_deg * kDegToRad;
  if (o.pitch_deg) {
    if (!(*o.pitch_deg > 0.0 && *o.pitch_deg <= 90.0))
      throw InputError(kCli, "--pitch", std::to_string(*o.pitch_deg), "must be in (0, 90] degrees");
    c.pitch = *o.pitch_deg * kDegToRad;
  }
  if (o.fov_deg) {
    if (!(*o.fov_deg >= 5.0 && *o.fov_deg <= 150.0))
      throw InputError(kCli, "--fov", std::to_string(*o.fov_deg), "must be in [5, 150] degrees");
    c.fov_y = *o.fov_deg * kDegToRad;
  }
  if (o.focal_point) c.focal_point = *o.focal_point;
  if (o.distance) {
    if (!(*o.distance > 0.0))
      throw InputError(kCli, "--distance", std::to_string(*o.distance), "must be > 0 metres");
    // A fixed distance (or ortho half height) means the user frames the view.
    c.distance = *o.distance;
    c.ortho_half_height = *o.distance;
    c.auto_fit = false;
  }
  return c;
}

}  // namespace

std::vector<Time> parseStepRange(const std::string& text, const std::string& option) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() < 2 || parts.size() > 3)
    throw InputError(kCli, option, text, "expected FIRST:LAST or FIRST:LAST:STRIDE");
  const int a = parseNonNegative(parts[0], option, text);
  const int b = parseNonNegative(parts[1], option, text);
  const int stride = parts.size() == 3 ? parseNonNegative(parts[2], option, text) : 1;
  if (b < a) throw InputError(kCli, option, text, "LAST must not be smaller than FIRST");
  if (stride < 1) throw InputError(kCli, option, text, "STRIDE must be at least 1");
  if ((b - a) / stride + 1 > 100000)
    throw InputError(kCli, option, text, "more than 100000 frames");
  std::vector<Time> steps;
  for (int t = a; t <= b; t += stride) steps.push_back(t);
  return steps;
}

std::vector<Time> parseStepList(const std::string& text, const std::string& option) {
  std::vector<Time> steps;
  for (const std::string& p : split(text, ',')) steps.push_back(parseNonNegative(p, option, text));
  if (steps.empty()) throw InputError(kCli, option, text, "expected T1,T2,...");
  if (steps.size() > 64) throw InputError(kCli, option, text, "at most 64 frames in a sheet");
  return steps;
}

Eigen::Vector3d parsePoint(const std::string& text, const std::string& option) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() < 2 || parts.size() > 3)
    throw InputError(kCli, option, text, "expected X,Y or X,Y,Z in metres");
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < parts.size(); ++i) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(parts[i], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != parts[i].size() || !std::isfinite(v))
      throw InputError(kCli, option, text, "'" + parts[i] + "' is not a number");
    p[static_cast<int>(i)] = v;
  }
  return p;
}

namespace {

// The scene states of the job's steps; every step is checked before anything is rendered, so a
// typo does not leave half the frames.
std::vector<GridSceneState> jobStates(const RenderJob& job, const Scenario& scenario) {
  std::optional<Trace> trace;
  if (!job.trace_path.empty()) trace = loadTrace(job.trace_path);
  std::vector<int> indices;
  for (Time t : job.steps) {
    if (trace) {
      const int i = trace->indexOf(t);
      if (i < 0)
        throw InputError(kCli, "step", std::to_string(t),
                         "the trace '" + job.trace_path + "' has steps " +
                             std::to_string(trace->records.front().t) + " to " +
                             std::to_string(trace->records.back().t));
      indices.push_back(i);
    } else if (t != 0) {
      throw InputError(kCli, "step", std::to_string(t),
                       "without --trace only step 0 (the scenario's initial state) exists");
    } else {
      indices.push_back(0);
    }
  }
  std::vector<GridSceneState> states;
  for (int i : indices)
    states.push_back(trace ? sceneStateFromTrace(scenario, *trace, static_cast<size_t>(i))
                           : initialSceneState(scenario));
  return states;
}

// The output directory (a range) or the output file's directory must exist or be creatable.
void checkOutput(const RenderJob& job) {
  namespace fs = std::filesystem;
  if (job.mode == RenderMode::kRange) {
    std::error_code ec;
    fs::create_directories(job.output, ec);
    if (ec || !fs::is_directory(job.output))
      throw InputError(kCli, "--output", job.output, "cannot create the output directory");
  } else {
    const fs::path parent = fs::path(job.output).parent_path();
    if (!parent.empty() && !fs::is_directory(parent))
      throw InputError(kCli, "--output", job.output, "the directory does not exist");
  }
}

void writeOutput(const std::string& path, const Image& image) {
  try {
    writePng(path, image);
  } catch (const std::runtime_error& e) {
    throw InputError(kCli, "--output", path, e.what());
  }
}

}  // namespace

RenderJobResult runRenderJob(const RenderJob& job) {
  if (job.output.empty()) throw InputError(kCli, "--output", "", "an output path is required");
  if (job.steps.empty()) throw InputError(kCli, "--step", "", "no step to render");
  if (job.sheet_columns < 0)
    throw InputError(kCli, "--columns", std::to_string(job.sheet_columns), "must be >= 0");
  const Scenario scenario = loadScenario(job.scenario_path);
  const std::vector<GridSceneState> states = jobStates(job, scenario);
  checkOutput(job);

  namespace fs = std::filesystem;
  RenderJobResult result;
  OffscreenRenderer renderer(job.render);
  std::vector<Image> frames;
  for (size_t k = 0; k < states.size(); ++k) {
    const Scene scene = buildGridScene(states[k], job.style);
    const CameraParams camera = resolveCamera(states[k], job.camera);
    Image image = renderer.render(scene, camera).image;
    result.steps.push_back(states[k].t);
    if (job.mode == RenderMode::kSheet) {
      frames.push_back(std::move(image));
      continue;
    }
    std::string path = job.output;
    if (job.mode == RenderMode::kRange) {
      char name[32];
      std::snprintf(name, sizeof(name), "step_%04d.png", states[k].t);
      path = (fs::path(job.output) / name).string();
    }
    writeOutput(path, image);
    result.written.push_back(path);
  }
  if (job.mode == RenderMode::kSheet) {
    // Gaps a little darker than the frames' background, so frames stay apart on paper too.
    const Rgba bg = job.style.theme == Theme::kPaper ? rgba8(200, 200, 204) : rgba8(20, 20, 22);
    writeOutput(job.output, composeContactSheet(frames, job.sheet_columns, job.sheet_gap_px, bg));
    result.written.push_back(job.output);
  }
  return result;
}

}  // namespace dtpp
