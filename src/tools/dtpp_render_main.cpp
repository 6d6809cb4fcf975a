// dtpp_render: rviz-like pictures of a scenario and a dtpp_run trace, drawn offscreen with OSMesa
// (no display needed). One step, a range of steps as numbered PNGs, or a contact sheet.

#include <CLI/CLI.hpp>
#include <iostream>

#include "dtpp/core/error.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/render_job.hpp"
#include "tool_main.hpp"

namespace {

// Documented limits (README, "dtpp_render"): checked before the OSMesa buffer, the frames or the
// scene are allocated.
constexpr std::int64_t kMaxBufferPixels = std::int64_t{64} << 20;  // (width*ss) x (height*ss)
constexpr std::int64_t kMaxSheetPixels = std::int64_t{64} << 20;   // frames x width x height
constexpr std::int64_t kMaxGridCells = 250000;                     // cells drawn per frame

void checkRenderSizes(const dtpp::RenderJob& job) {
  const dtpp::RenderOptions& r = job.render;
  if (r.width < 1 || r.height < 1 || r.supersample < 1 || r.supersample > 4)
    return;  // the renderer names the bad option
  const std::int64_t ss = r.supersample;
  const std::int64_t buffer = std::int64_t{r.width} * r.height * ss * ss;
  if (buffer > kMaxBufferPixels)
    throw dtpp::InputError(
        "command line", "--width x --height x --supersample^2",
        std::to_string(r.width) + "x" + std::to_string(r.height) + " x" + std::to_string(ss),
        "needs a " + std::to_string(buffer) + "-pixel buffer, more than the limit of " +
            std::to_string(kMaxBufferPixels) + " (lower --supersample or the size)");
  const std::int64_t frames = job.mode == dtpp::RenderMode::kSheet ? job.steps.size() : 1;
  if (frames * r.width * r.height > kMaxSheetPixels)
    throw dtpp::InputError("command line", "--sheet", std::to_string(frames) + " frames",
                           "a sheet of " + std::to_string(frames) + " frames of " +
                               std::to_string(r.width) + "x" + std::to_string(r.height) +
                               " is larger than the limit of " + std::to_string(kMaxSheetPixels) +
                               " pixels (lower --width/--height or use --range)");
  const dtpp::Scenario sc = dtpp::loadScenario(job.scenario_path);
  const std::int64_t cells = std::int64_t{sc.world.width()} * sc.world.height();
  if (cells > kMaxGridCells)
    throw dtpp::InputError(
        job.scenario_path, "grid",
        std::to_string(sc.world.width()) + "x" + std::to_string(sc.world.height()),
        "dtpp_render draws at most " + std::to_string(kMaxGridCells) + " cells per frame");
}

// The command line's raw values, turned into a RenderJob once parsed.
struct CliValues {
  std::string step, range, sheet, view = "oblique", theme = "rviz", focus;
  double yaw = 0, pitch = 0, fov = 0, distance = 0;
  bool no_legend = false, no_labels = false, no_commitments = false, no_next = false;
  CLI::Option *o_step = nullptr, *o_range = nullptr, *o_sheet = nullptr, *o_yaw = nullptr,
              *o_pitch = nullptr, *o_fov = nullptr, *o_dist = nullptr, *o_focus = nullptr;
};

void addOptions(CLI::App& app, dtpp::RenderJob& job, CliValues& v) {
  app.add_option("--scenario", job.scenario_path, "scenario YAML file")->required();
  app.add_option("--trace", job.trace_path,
                 "trace JSONL written by dtpp_run (omit: initial state)");
  v.o_step = app.add_option("--step", v.step, "render one step T (default 0)");
  v.o_range = app.add_option("--range", v.range, "render FIRST:LAST[:STRIDE] as numbered PNGs");
  v.o_sheet = app.add_option("--sheet", v.sheet, "contact sheet of steps T1,T2,...");
  v.o_step->excludes(v.o_range)->excludes(v.o_sheet);
  v.o_range->excludes(v.o_sheet);
  app.add_option("-o,--output", job.output,
                 "PNG file (--step, --sheet) or directory for step_NNNN.png (--range)")
      ->required();
  app.add_option("--width", job.render.width, "frame width in pixels")->capture_default_str();
  app.add_option("--height", job.render.height, "frame height in pixels")->capture_default_str();
  app.add_option("--supersample", job.render.supersample, "anti-aliasing factor 1..4")
      ->capture_default_str();
  app.add_option("--view", v.view, "camera: oblique (rviz Orbit) or top (TopDownOrtho)")
      ->check(CLI::IsMember({"oblique", "top"}))
      ->capture_default_str();
  v.o_yaw = app.add_option(
      "--yaw", v.yaw, "orbit azimuth of the eye from +x, degrees (default -77.3: from the south)");
  v.o_pitch = app.add_option("--pitch", v.pitch,
                             "orbit elevation above the ground, degrees (default 51.6)");
  v.o_fov = app.add_option("--fov", v.fov, "vertical field of view, degrees (default 45)");
  v.o_dist = app.add_option("--distance", v.distance,
                            "eye distance (oblique) or half view height (top), metres; "
                            "default: fit the grid");
  v.o_focus =
      app.add_option("--focus", v.focus, "focal point X,Y[,Z] in metres (default: grid centre)");
  app.add_option("--theme", v.theme, "rviz (dark) or paper (white)")->capture_default_str();
  app.add_option("--title", job.style.title, "title text (default: t = <step>)");
  app.add_flag("--no-legend", v.no_legend, "omit the legend");
  app.add_flag("--no-labels", v.no_labels, "omit robot ids and goal times");
  app.add_flag("--belief-labels", job.style.belief_labels, "print P(blocked) on uncertain cells");
  app.add_flag("--no-commitments", v.no_commitments, "omit commitment lines");
  app.add_flag("--no-next-cells", v.no_next, "omit planned next cells");
  app.add_option("--columns", job.sheet_columns, "contact sheet columns (0: automatic)")
      ->capture_default_str();
  app.add_option("--text-scale", job.render.text_scale, "multiplies all text sizes")
      ->capture_default_str();
  app.add_option("--font", job.render.font_path, "TrueType font")->capture_default_str();
  app.add_option("--bold-font", job.render.bold_font_path, "TrueType font for titles")
      ->capture_default_str();
}

void fillJob(const CliValues& v, dtpp::RenderJob& job) {
  job.style.theme = dtpp::parseTheme(v.theme, "command line", "--theme");
  job.style.legend = job.render.legend = !v.no_legend;
  job.style.robot_labels = job.style.goal_labels = !v.no_labels;
  job.style.commitments = !v.no_commitments;
  job.style.next_cells = !v.no_next;
  job.camera.mode = v.view == "top" ? dtpp::CameraMode::kTopDown : dtpp::CameraMode::kOrbit;
  if (*v.o_yaw) job.camera.yaw_deg = v.yaw;
  if (*v.o_pitch) job.camera.pitch_deg = v.pitch;
  if (*v.o_fov) job.camera.fov_deg = v.fov;
  if (*v.o_dist) job.camera.distance = v.distance;
  if (*v.o_focus) job.camera.focal_point = dtpp::parsePoint(v.focus, "--focus");
  if (*v.o_range) {
    job.mode = dtpp::RenderMode::kRange;
    job.steps = dtpp::parseStepRange(v.range, "--range");
  } else if (*v.o_sheet) {
    job.mode = dtpp::RenderMode::kSheet;
    job.steps = dtpp::parseStepList(v.sheet, "--sheet");
  } else {
    job.mode = dtpp::RenderMode::kSingle;
    const std::vector<dtpp::Time> steps =
        v.step.empty() ? std::vector<dtpp::Time>{0} : dtpp::parseStepList(v.step, "--step");
    if (steps.size() != 1)
      throw dtpp::InputError("command line", "--step", v.step, "expected one step (use --sheet)");
    job.steps = steps;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Render rviz-like pictures of a scenario and a dtpp_run trace offscreen (see "
      "docs/render.md)."};
  dtpp::RenderJob job;
  CliValues v;
  addOptions(app, job, v);
  if (const auto status = dtpp::tool::parseCommandLine(app, argc, argv, "dtpp_render"))
    return *status;

  return dtpp::tool::runGuarded("dtpp_render", [&] {
    fillJob(v, job);
    checkRenderSizes(job);
    const dtpp::RenderJobResult result = dtpp::runRenderJob(job);
    for (const std::string& path : result.written) std::cout << path << "\n";
    return 0;
  });
}
