// Time per frame of the OSMesa software renderer (target: under 200 ms at 1280x720).
//
//   bench_render [--frames N] [--scenario FILE --trace FILE]
//
// Renders the steps of a trace in turn (default: the two render test worlds, 7x5 with a Segway
// and a turtlebot, and 10x8 with three Segways), for supersampling 1, 2 and 3, and prints the
// median and spread of the time per frame: scene building, the 3D pass, text and legend. PNG
// encoding is timed separately.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/offscreen_renderer.hpp"
#include "dtpp/render/trace_scene.hpp"

namespace {

using dtpp::bench::quantile;

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

void benchWorld(const std::string& scenario_path, const std::string& trace_path, int frames) {
  const dtpp::Scenario sc = dtpp::loadScenario(scenario_path);
  const dtpp::Trace trace = dtpp::loadTrace(trace_path);
  std::printf(
      "\nscenario %s (%dx%d, %zu robots), %zu trace steps, %d frames per setting, "
      "1280x720\n",
      sc.name.c_str(), sc.world.width(), sc.world.height(), sc.agents.size(), trace.records.size(),
      frames);
  std::printf("| supersample | median ms/frame | p10 | p90 | PNG encode median ms |\n");
  std::printf("|---|---|---|---|---|\n");
  for (int ss : {1, 2, 3}) {
    dtpp::RenderOptions opt;
    opt.width = 1280;
    opt.height = 720;
    opt.supersample = ss;
    dtpp::OffscreenRenderer renderer(opt);
    std::vector<double> frame_ms, png_ms;
    for (int f = -2; f < frames; ++f) {  // two warm-up frames
      const size_t index = static_cast<size_t>(std::abs(f)) % trace.records.size();
      const auto t0 = std::chrono::steady_clock::now();
      const dtpp::GridSceneState st = dtpp::sceneStateFromTrace(sc, trace, index);
      const dtpp::Scene scene = dtpp::buildGridScene(st);
      const dtpp::RenderResult res =
          renderer.render(scene, dtpp::defaultGridCamera(st, dtpp::CameraMode::kOrbit));
      const auto t1 = std::chrono::steady_clock::now();
      dtpp::writePng("/tmp/dtpp_bench_render.png", res.image);
      const auto t2 = std::chrono::steady_clock::now();
      if (f < 0) continue;
      frame_ms.push_back(1e3 * seconds(t1 - t0));
      png_ms.push_back(1e3 * seconds(t2 - t1));
    }
    std::printf("| %d | %.1f | %.1f | %.1f | %.1f |\n", ss, quantile(frame_ms, 0.5),
                quantile(frame_ms, 0.1), quantile(frame_ms, 0.9), quantile(png_ms, 0.5));
  }
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 40;
  const std::string data = std::string(DTPP_SOURCE_DIR) + "/test/data/render/";
  std::vector<std::pair<std::string, std::string>> worlds = {
      {data + "two_robots.yaml", data + "two_robots.jsonl"},
      {data + "three_segways.yaml", data + "three_segways.jsonl"}};
  std::string scenario_path, trace_path;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::max(1, std::atoi(argv[i + 1]));
    if (a == "--scenario") scenario_path = argv[i + 1];
    if (a == "--trace") trace_path = argv[i + 1];
  }
  if (!scenario_path.empty() && !trace_path.empty()) worlds = {{scenario_path, trace_path}};
  std::printf("GL_RENDERER: %s\n", dtpp::OffscreenRenderer().glRenderer().c_str());
  for (const auto& [scenario, trace] : worlds) benchWorld(scenario, trace, frames);
  std::remove("/tmp/dtpp_bench_render.png");
  return 0;
}
