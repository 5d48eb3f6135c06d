// One 1024 x 768 anti-aliased frame of the SCOLE laboratory model (data/models/scole.yaml): one
// tube per beam element (45), the plate mesh (data/models/shuttle-plate.obj), 11 small solids
// and 2 labels, drawn by OSMesa (llvmpipe). Argument: the supersampling factor (default 3).
// Run on one core (results in docs/performance.md):
//   LP_NUM_THREADS=1 taskset -c 0 build/bench/scole_render_bench
// With SCOLE_RENDER_BENCH_PNG=<file> the frame (supersampling 3) is also written there.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>

#include "scole/io/model_file.hpp"
#include "scole/render/mesh_file.hpp"
#include "scole/render/renderer.hpp"

namespace {

using scole::Vec3;
namespace render = scole::render;

render::Scene ScoleScene() {
  const std::string src = SCOLE_SOURCE_DIR;
  const scole::model::ModelSpec spec = scole::io::LoadModel(src + "/data/models/scole.yaml");
  std::map<std::string, Vec3> at;
  for (const auto& p : spec.points) at[p.name] = p.x;

  render::Scene scene;
  render::TriangleMesh plate = render::LoadMesh(src + "/data/models/shuttle-plate.obj");
  plate.color = {0.55f, 0.6f, 0.7f, 1};
  scene.meshes.push_back(plate);
  // Tubes 0.08 ft in radius (the real ones are about 0.03 ft: too thin to see at this size).
  for (const auto& m : spec.members) {
    const Vec3 a = at.at(m.from), b = at.at(m.to);
    const render::Color c = m.group == "cable" ? render::Color{0.3f, 0.3f, 0.3f, 1}
                            : m.group == "mast" ? render::Color{0.75f, 0.45f, 0.2f, 1}
                                                : render::Color{0.2f, 0.5f, 0.8f, 1};
    for (int e = 0; e < m.elements; ++e)
      scene.tubes.push_back({a + (b - a) * (double(e) / m.elements),
                             a + (b - a) * (double(e + 1) / m.elements), 0.08, c});
  }
  for (const auto& lm : spec.lumped_masses)
    scene.solids.push_back({render::Solid::Shape::kCube, at.at(lm.point), 0.2, {0.8f, 0.2f, 0.2f, 1}});
  scene.solids.push_back({render::Solid::Shape::kSphere, at.at("B"), 0.15, {0.1f, 0.1f, 0.1f, 1}});
  for (const char* v : {"T", "V1", "V2", "V3", "V4", "V5"})
    scene.solids.push_back({render::Solid::Shape::kSphere, at.at(v), 0.12, {0.2f, 0.5f, 0.8f, 1}});
  scene.labels.push_back({"SCOLE laboratory article", 20, 16, 22, render::Label::Align::kLeft, {}});
  scene.labels.push_back({"x0 y0 z0 [ft], t = 0 s", 1004, 16, 16, render::Label::Align::kRight, {}});
  scene.camera = render::Camera::Perspective({14, -20, 6}, {0, 0, 0}, Vec3::UnitZ(), 30);
  scene.image.width = 1024;
  scene.image.height = 768;
  render::FitCamera(scene, 0.04);
  return scene;
}

void BM_ScoleFrame(benchmark::State& state) {
  render::Scene scene = ScoleScene();
  scene.image.supersampling = static_cast<int>(state.range(0));
  render::Renderer renderer;
  renderer.Render(scene);  // context creation and shader compilation are not timed
  for (auto _ : state) {
    const render::Image image = renderer.Render(scene);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["tubes"] = static_cast<double>(scene.tubes.size());
  state.counters["solids"] = static_cast<double>(scene.solids.size());
  if (const char* png = std::getenv("SCOLE_RENDER_BENCH_PNG"); png && state.range(0) == 3)
    render::WritePng(renderer.Render(scene), png);
}
BENCHMARK(BM_ScoleFrame)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);

// A fresh Renderer each time: context creation and llvmpipe's shader compilation included.
void BM_ScoleFirstFrame(benchmark::State& state) {
  const render::Scene scene = ScoleScene();
  for (auto _ : state) {
    const render::Image image = render::Render(scene);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_ScoleFirstFrame)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
