#pragma once
// What the dtpp_render command does, as a library function so it can be tested without a
// process: render one step, a range of steps as numbered PNGs, or a contact sheet of several
// steps side by side (the paper's multi-frame figures).

#include <optional>
#include <string>
#include <vector>

#include "dtpp/core/types.hpp"
#include "dtpp/render/camera.hpp"
#include "dtpp/render/grid_scene.hpp"
#include "dtpp/render/offscreen_renderer.hpp"

namespace dtpp {

enum class RenderMode {
  kSingle,  ///< One PNG at `output`.
  kRange,   ///< `output` is a directory; one step_NNNN.png per step.
  kSheet,   ///< One PNG at `output` with the steps side by side.
};

/// Camera overrides on top of the automatic view; unset fields keep the defaults.
struct CameraOverrides {
  CameraMode mode = CameraMode::kOrbit;
  std::optional<double> yaw_deg, pitch_deg, fov_deg, distance;
  std::optional<Eigen::Vector3d> focal_point;
};

struct RenderJob {
  std::string scenario_path;
  std::string trace_path;  ///< Empty: the scenario's initial state (only step 0).
  RenderMode mode = RenderMode::kSingle;
  std::vector<Time> steps = {0};
  std::string output;
  RenderOptions render;  ///< Size of one frame, supersampling, fonts.
  CameraOverrides camera;
  SceneStyle style;
  int sheet_columns = 0;  ///< 0: all frames in one row up to 4, else a near-square layout.
  int sheet_gap_px = 8;
};

struct RenderJobResult {
  std::vector<std::string> written;  ///< PNG paths, in order.
  std::vector<Time> steps;           ///< Steps rendered.
};

/// Runs the job. Throws InputError naming the file / option, the field and the value for bad
/// input (unknown step, malformed trace, unwritable output) and RenderError if OSMesa fails.
RenderJobResult runRenderJob(const RenderJob& job);

/// "A:B" or "A:B:STRIDE" (inclusive, A <= B, STRIDE >= 1) -> the steps. Throws
/// InputError("command line", option, value, ...).
std::vector<Time> parseStepRange(const std::string& text, const std::string& option);
/// "T1,T2,..." (non-negative integers) -> the steps.
std::vector<Time> parseStepList(const std::string& text, const std::string& option);
/// "X,Y" or "X,Y,Z" (metres).
Eigen::Vector3d parsePoint(const std::string& text, const std::string& option);

}  // namespace dtpp
