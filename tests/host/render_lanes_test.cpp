// The render's spans in lanes (HardwareOptions::lanes): the default scene's
// pixels, clocks and counts are those of one levelised instance a thread,
// exactly, whatever the number of lanes and threads.
#include "host/render/hardware_shader.hpp"
#include "host/render/raster.hpp"
#include "host/render/reference.hpp"
#include "host/render/scene.hpp"

#include <doctest/doctest.h>

#include <memory>

namespace r = hwsim::render;

namespace {

struct Run {
  r::Frame frame;
  r::HardwareStats stats;
};

Run render(const r::Scene& scene, int lanes, int threads) {
  r::HardwareOptions o;
  o.lanes = lanes;
  o.scheduling = hwsim::Scheduling::levelised; // (lanes: the template's)
  auto shared = std::make_shared<r::HardwareFrame>();
  r::RenderOptions ro;
  ro.viewer = r::ViewerMode::distant;
  Run run;
  run.frame = r::render_frame(scene, r::hardware_factory(o, shared), threads, ro);
  run.stats = shared->stats;
  return run;
}

} // namespace

TEST_CASE("the default scene rendered in lanes has the pixels and clocks of one levelised instance") {
  r::Scene scene = r::load_scene("default");
  // A quarter of the frame's pixels (the same triangles, fewer spans): the
  // comparison covers every kind of span the full frame has.
  scene.camera.width /= 2;
  scene.camera.height /= 2;
  const Run one = render(scene, 0, 1);
  REQUIRE(one.stats.pixels > 10000);
  REQUIRE(one.stats.runs > one.stats.segments); // two lights: runs chained on a lane
  for (const std::pair<int, int>& lt : {std::pair{8, 1}, std::pair{3, 2}}) {
    const int lanes = lt.first, threads = lt.second; // (no structured binding: clang 14 cannot capture one)
    CAPTURE(lanes);
    CAPTURE(threads);
    const Run batch = render(scene, lanes, threads);
    CHECK(batch.frame.image.pixels == one.frame.image.pixels);
    CHECK(batch.frame.coverage.covered == one.frame.coverage.covered);
    CHECK(batch.stats.clocks == one.stats.clocks);
    CHECK(batch.stats.suspended == one.stats.suspended);
    CHECK(batch.stats.segments == one.stats.segments);
    CHECK(batch.stats.runs == one.stats.runs);
    CHECK(batch.stats.pixels == one.stats.pixels);
  }
}
