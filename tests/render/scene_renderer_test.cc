// A rendered frame must show what the scene holds where the highway-env
// viewer geometry puts it: the ego at 30% of the width, vehicles in their
// colours, lane markings on the lane boundaries with highway-env's line types.
#include "common/render/scene_renderer.h"

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "common/highway/env.h"
#include "common/render/surface.h"
#include "gtest/gtest.h"
#include "tests/render/pixel_checks.h"

namespace neuroaction::render {

// Parameterised test names and failure messages print options by framing.
void PrintTo(const RenderOptions& options, std::ostream* out) {
  *out << options.screen_width << "x" << options.screen_height << " px at " << options.scaling << " px/m, "
       << (options.lateral_framing == LateralFraming::kCentreRoad ? "road centred" : "following the ego");
}

namespace {

using testing::Describe;
using testing::IsMarking;
using testing::Near;

highway::Vehicle MakeVehicle(double x, double y, double heading = 0, bool crashed = false) {
  highway::Vehicle vehicle;
  vehicle.x = x;
  vehicle.y = y;
  vehicle.heading = heading;
  vehicle.speed = 25;
  vehicle.lane = static_cast<int>(std::lround(y / highway::Road::kLaneWidth));
  vehicle.target_lane = vehicle.lane;
  vehicle.crashed = crashed;
  vehicle.RefreshDirection();
  return vehicle;
}

highway::Scene SceneOf(std::vector<highway::Vehicle> vehicles) {
  highway::Scene scene;
  scene.vehicles = std::move(vehicles);
  scene.vehicles.front().is_ego = true;
  return scene;
}

// The viewer geometry written out independently of the renderer's Viewport:
// the ego's x at centering_position[0] of the width; laterally the road's
// middle (kCentreRoad) or the ego (kFollowEgo) at centering_position[1] of the
// viewport, which starts below the header.
struct ExpectedGeometry {
  const RenderOptions& options;
  double ego_x;
  double focus_y;

  double Column(double x) const {
    return (x - ego_x) * options.scaling + options.centering_position[0] * options.screen_width;
  }
  double Row(double y) const {
    return options.header_height + (y - focus_y) * options.scaling +
           options.centering_position[1] * options.screen_height;
  }
};

ExpectedGeometry GeometryFor(const highway::Scene& scene, const highway::Road& road, const RenderOptions& options) {
  const highway::Vehicle& ego = scene.vehicles.front();
  const double road_middle = 0.5 * ((0 - road.lane(0).width / 2) +
                                    ((road.lanes_count() - 1) * highway::Road::kLaneWidth + road.lane(0).width / 2));
  return {options, ego.x, options.lateral_framing == LateralFraming::kCentreRoad ? road_middle : ego.y};
}

Pixel PixelAtWorld(cairo_surface_t* image, const ExpectedGeometry& geometry, double x, double y) {
  return PixelAt(image, static_cast<int>(std::floor(geometry.Column(x))),
                 static_cast<int>(std::floor(geometry.Row(y))));
}

SurfacePtr RenderOrDie(const highway::Scene& scene, const highway::Road& road, const RenderOptions& options,
                       const FrameAnnotation& annotation = {}) {
  absl::StatusOr<SurfacePtr> image = RenderScene(scene, road, options, annotation);
  EXPECT_TRUE(image.ok()) << image.status();
  return image.ok() ? *std::move(image) : nullptr;
}

// Round trip through a PNG file, as a user of the frames would see them.
SurfacePtr RenderThroughPng(const highway::Scene& scene, const highway::Road& road, const RenderOptions& options,
                            const std::string& name) {
  const std::string path = testing::FreshDirectory(name) + ".png";
  const absl::Status written = RenderSceneToPng(scene, road, path, options);
  EXPECT_TRUE(written.ok()) << written;
  absl::StatusOr<SurfacePtr> image = ReadPng(path);
  EXPECT_TRUE(image.ok()) << image.status();
  return image.ok() ? *std::move(image) : nullptr;
}

TEST(RenderScene, ResetSceneImageHasTheRequestedSize) {
  highway::Env env = highway::Env::Create(highway::EnvConfig{}).value();
  env.Reset(0);
  RenderOptions custom;
  custom.screen_width = 640;
  custom.screen_height = 300;
  custom.header_height = 30;
  const std::vector<std::pair<RenderOptions, std::pair<int, int>>> cases = {
      {RenderOptions{}, {900, 40 + 225}},
      {RenderOptions::HighwayEnvViewer(), {600, 150}},
      {custom, {640, 330}},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SurfacePtr image = RenderThroughPng(env.scene(), env.road(), cases[i].first, "size_" + std::to_string(i));
    ASSERT_NE(image, nullptr);
    EXPECT_EQ(cairo_image_surface_get_width(image.get()), cases[i].second.first) << "case " << i;
    EXPECT_EQ(cairo_image_surface_get_height(image.get()), cases[i].second.second) << "case " << i;
  }
}

class BothFramings : public ::testing::TestWithParam<RenderOptions> {};

TEST_P(BothFramings, EgoAndTrafficHaveTheirColoursAtTheirScreenPositions) {
  const RenderOptions& options = GetParam();
  highway::Env env = highway::Env::Create(highway::EnvConfig{}).value();
  env.Reset(0);
  SurfacePtr image = RenderThroughPng(env.scene(), env.road(), options,
                                      options.lateral_framing == LateralFraming::kCentreRoad ? "ego_c" : "ego_f");
  ASSERT_NE(image, nullptr);
  const ExpectedGeometry geometry = GeometryFor(env.scene(), env.road(), options);
  const highway::Vehicle& ego = env.scene().vehicles.front();
  EXPECT_NEAR(geometry.Column(ego.x), 0.3 * options.screen_width, 1e-9);
  const Pixel at_ego = PixelAtWorld(image.get(), geometry, ego.x, ego.y);
  EXPECT_TRUE(Near(at_ego, options.ego_color)) << Describe(at_ego);

  // Every other vehicle whose centre is in view and clear of all others
  // shows the traffic colour there.
  int checked = 0;
  const auto& vehicles = env.scene().vehicles;
  for (size_t i = 1; i < vehicles.size(); ++i) {
    const double column = geometry.Column(vehicles[i].x);
    const double row = geometry.Row(vehicles[i].y);
    if (column < 0 || column >= options.screen_width || row < options.header_height ||
        row >= options.header_height + options.screen_height) {
      continue;
    }
    bool overlapped = false;
    for (size_t j = 0; j < vehicles.size(); ++j) {
      overlapped |= j != i && std::abs(vehicles[j].x - vehicles[i].x) < 6 && std::abs(vehicles[j].y - vehicles[i].y) < 3;
    }
    if (overlapped) continue;
    const Pixel pixel = PixelAtWorld(image.get(), geometry, vehicles[i].x, vehicles[i].y);
    EXPECT_TRUE(Near(pixel, options.vehicle_color)) << "vehicle " << i << ": " << Describe(pixel);
    ++checked;
  }
  EXPECT_GE(checked, 2) << "seed 0's reset scene has traffic in view";
}

std::string FramingName(const ::testing::TestParamInfo<RenderOptions>& info) {
  return info.param.lateral_framing == LateralFraming::kCentreRoad ? "Default" : "HighwayEnvViewer";
}

INSTANTIATE_TEST_SUITE_P(RenderFramings, BothFramings,
                         ::testing::Values(RenderOptions{}, RenderOptions::HighwayEnvViewer()), FramingName);

TEST(RenderScene, CrashedVehiclesAreRedWithAnX) {
  const highway::Road road(4);
  // Ego and a second vehicle crashed into each other in lane 1, an intact
  // vehicle in lane 3.
  const highway::Scene scene = SceneOf({MakeVehicle(200, 4, 0, true), MakeVehicle(205.5, 4, 0.05, true),
                                        MakeVehicle(215, 12)});
  const RenderOptions options;
  SurfacePtr image = RenderOrDie(scene, road, options);
  ASSERT_NE(image, nullptr);
  const ExpectedGeometry geometry = GeometryFor(scene, road, options);
  for (int i = 0; i < 2; ++i) {
    const highway::Vehicle& v = scene.vehicles[static_cast<size_t>(i)];
    // Body points clear of the X's strokes and of the windows.
    for (const double lateral : {-0.6, 0.6}) {
      const double x = v.x - lateral * std::sin(v.heading);
      const double y = v.y + lateral * std::cos(v.heading);
      const Pixel body = PixelAtWorld(image.get(), geometry, x, y);
      EXPECT_TRUE(Near(body, options.crashed_color)) << "vehicle " << i << " at lateral " << lateral << ": "
                                                      << Describe(body);
    }
    const Pixel centre = PixelAtWorld(image.get(), geometry, v.x, v.y);
    EXPECT_TRUE(Near(centre, options.crash_mark_color, 40)) << "X at vehicle " << i << ": " << Describe(centre);
  }
  const Pixel intact = PixelAtWorld(image.get(), geometry, 215, 12);
  EXPECT_TRUE(Near(intact, options.vehicle_color)) << Describe(intact);
}

TEST(RenderScene, EgoThatCrashedInTheSimulatorIsDrawnCrashed) {
  // Seed 0 with this drive rear-ends traffic at step 7 (the simulator is
  // bit-identical to highway-env, so this is a fixed fact of the seed).
  highway::Env env = highway::Env::Create(highway::EnvConfig{}).value();
  env.Reset(0);
  for (const int action : {1, 3, 3, 0, 1, 2, 2}) env.Step(action);
  ASSERT_TRUE(env.scene().vehicles.front().crashed);
  const RenderOptions options;
  SurfacePtr image = RenderOrDie(env.scene(), env.road(), options);
  ASSERT_NE(image, nullptr);
  const ExpectedGeometry geometry = GeometryFor(env.scene(), env.road(), options);
  const highway::Vehicle& ego = env.scene().vehicles.front();
  const Pixel body = PixelAtWorld(image.get(), geometry, ego.x - 0.6 * std::sin(ego.heading),
                                  ego.y + 0.6 * std::cos(ego.heading));
  EXPECT_TRUE(Near(body, options.crashed_color)) << Describe(body);
}

class LaneMarkings : public ::testing::TestWithParam<RenderOptions> {};

TEST_P(LaneMarkings, LieOnLaneBoundariesWithHighwayEnvLineTypes) {
  const RenderOptions& options = GetParam();
  const highway::Road road(4);
  // The ego in lane 1 keeps the whole road in view even when the window
  // follows it (27 m of height at highway-env's scale).
  const highway::Scene scene = SceneOf({MakeVehicle(300, 4)});
  SurfacePtr image = RenderOrDie(scene, road, options);
  ASSERT_NE(image, nullptr);
  const ExpectedGeometry geometry = GeometryFor(scene, road, options);
  const int width = options.screen_width;
  ASSERT_GE(geometry.Row(-2), options.header_height);
  ASSERT_LT(geometry.Row(14), options.header_height + options.screen_height);

  const auto marking_fraction = [&](double y) {
    const int row = static_cast<int>(std::floor(geometry.Row(y)));
    int marking = 0;
    for (int column = 0; column < width; ++column) marking += IsMarking(PixelAt(image.get(), column, row));
    return static_cast<double>(marking) / width;
  };
  // Outer edges (y = -2 and y = 14): continuous lines across the window.
  EXPECT_GT(marking_fraction(-2), 0.99);
  EXPECT_GT(marking_fraction(14), 0.99);
  // Between lanes (y = 2, 6, 10): 3 m stripes every 4.33 m.
  for (const double y : {2.0, 6.0, 10.0}) {
    const double fraction = marking_fraction(y);
    EXPECT_NEAR(fraction, options.stripe_length / options.stripe_spacing, 0.05) << "boundary y = " << y;
    // Stripes start at multiples of the spacing along the road.
    const double stripe = std::floor(300 / options.stripe_spacing) * options.stripe_spacing;
    const Pixel in_stripe = PixelAtWorld(image.get(), geometry, stripe + 0.5 * options.stripe_length, y);
    const Pixel in_gap = PixelAtWorld(
        image.get(), geometry, stripe + 0.5 * (options.stripe_length + options.stripe_spacing), y);
    EXPECT_TRUE(IsMarking(in_stripe)) << "y = " << y << ": " << Describe(in_stripe);
    EXPECT_TRUE(Near(in_gap, options.road_color)) << "y = " << y << ": " << Describe(in_gap);
  }
  // Lane centres carry no markings, and the asphalt is grey there (away
  // from the ego at x = 300 in lane 1).
  for (const double y : {0.0, 4.0, 8.0, 12.0}) {
    const Pixel centre = PixelAtWorld(image.get(), geometry, 300 + 20, y);
    EXPECT_TRUE(Near(centre, options.road_color)) << "lane centre y = " << y << ": " << Describe(centre);
    EXPECT_LT(marking_fraction(y), 0.01) << "lane centre y = " << y;
  }
}

INSTANTIATE_TEST_SUITE_P(RenderFramings, LaneMarkings,
                         ::testing::Values(RenderOptions{}, RenderOptions::HighwayEnvViewer()), FramingName);

TEST(RenderScene, OffRoadIsVergeWhenTheWholeRoadIsInView) {
  const highway::Road road(4);
  const highway::Scene scene = SceneOf({MakeVehicle(300, 8)});
  const RenderOptions options;
  SurfacePtr image = RenderOrDie(scene, road, options);
  ASSERT_NE(image, nullptr);
  const ExpectedGeometry geometry = GeometryFor(scene, road, options);
  // The road is centred, so its 16 m fit in the 27 m window with verge on
  // both sides; far from distance posts, which stand at multiples of 50 m.
  EXPECT_TRUE(Near(PixelAtWorld(image.get(), geometry, 320, -4), options.verge_color));
  EXPECT_TRUE(Near(PixelAtWorld(image.get(), geometry, 320, 16), options.verge_color));
  EXPECT_TRUE(Near(PixelAtWorld(image.get(), geometry, 320, -1.5), options.road_color));
}

TEST(RenderScene, HeadingRotatesTheBodyWithTheWindscreenAtTheFront) {
  const highway::Road road(4);
  // Heading pi/2 on a y-down road: the car points down the screen.
  const highway::Scene scene = SceneOf({MakeVehicle(300, 6, M_PI / 2)});
  const RenderOptions options;
  SurfacePtr image = RenderOrDie(scene, road, options);
  ASSERT_NE(image, nullptr);
  const ExpectedGeometry geometry = GeometryFor(scene, road, options);
  const Pixel along = PixelAtWorld(image.get(), geometry, 300, 6 - 1.2);
  const Pixel across = PixelAtWorld(image.get(), geometry, 300 + 2.0, 6);
  EXPECT_TRUE(Near(along, options.ego_color)) << "1.2 m behind, inside the rotated body: " << Describe(along);
  EXPECT_TRUE(Near(across, options.road_color)) << "2 m to the side, outside it: " << Describe(across);
  const Pixel windscreen = PixelAtWorld(image.get(), geometry, 300, 6 + 0.9);
  const Pixel roof = PixelAtWorld(image.get(), geometry, 300, 6 - 0.9);
  EXPECT_TRUE(Near(roof, options.ego_color)) << Describe(roof);
  EXPECT_LT(windscreen.g, 120) << "the dark windscreen is ahead of the centre: " << Describe(windscreen);
}

// Rows of the header band whose pixels include the header's text colour.
std::vector<int> TextRows(cairo_surface_t* image, const RenderOptions& options) {
  std::vector<int> rows;
  for (int row = 0; row < options.header_height; ++row) {
    for (int column = 0; column < options.screen_width; ++column) {
      if (Near(PixelAt(image, column, row), options.header_text_color, 12)) {
        rows.push_back(row);
        break;
      }
    }
  }
  return rows;
}

TEST(RenderScene, HeaderCarriesOneLineOfStateAndASecondForRewards) {
  highway::Env env = highway::Env::Create(highway::EnvConfig{}).value();
  env.Reset(0);
  const RenderOptions options;
  SurfacePtr plain = RenderOrDie(env.scene(), env.road(), options);
  FrameAnnotation annotation;
  annotation.policy_step = 1;
  annotation.action_name = "FASTER";
  annotation.rewards = env.Rewards();
  annotation.reward = 0.5;
  SurfacePtr annotated = RenderOrDie(env.scene(), env.road(), options, annotation);
  ASSERT_NE(plain, nullptr);
  ASSERT_NE(annotated, nullptr);
  EXPECT_TRUE(Near(PixelAt(plain.get(), options.screen_width - 1, 0), options.header_color));

  const std::vector<int> plain_rows = TextRows(plain.get(), options);
  const std::vector<int> annotated_rows = TextRows(annotated.get(), options);
  ASSERT_FALSE(plain_rows.empty()) << "no header text was drawn (fonts missing?)";
  ASSERT_FALSE(annotated_rows.empty());
  const int middle = options.header_height / 2;
  // One line, vertically centred: text on both sides of the middle row.
  EXPECT_LT(plain_rows.front(), middle);
  EXPECT_GT(plain_rows.back(), middle);
  // Two lines: the reward line occupies the lower half, the state line the upper.
  EXPECT_LT(annotated_rows.front(), middle - 4);
  EXPECT_GT(annotated_rows.back(), middle + 4);
  int gap_rows = 0;  // rows without text between the two lines
  for (size_t i = 1; i < annotated_rows.size(); ++i) gap_rows += annotated_rows[i] - annotated_rows[i - 1] - 1;
  EXPECT_GT(gap_rows, 0);
}

TEST(RenderScene, NoHeaderMeansTheViewportStartsAtTheTop) {
  const highway::Road road(4);
  const highway::Scene scene = SceneOf({MakeVehicle(300, 6)});
  RenderOptions options;
  options.header_height = 0;
  SurfacePtr image = RenderOrDie(scene, road, options);
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(cairo_image_surface_get_height(image.get()), options.screen_height);
  EXPECT_TRUE(Near(PixelAt(image.get(), 5, 0), options.verge_color));
}

TEST(RenderScene, RejectsUnusableOptionsNamingThem) {
  const highway::Road road(4);
  const highway::Scene scene = SceneOf({MakeVehicle(300, 6)});
  RenderOptions options;
  options.scaling = 0;
  absl::StatusOr<SurfacePtr> image = RenderScene(scene, road, options);
  ASSERT_FALSE(image.ok());
  EXPECT_EQ(image.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(std::string(image.status().message()).find("scaling"), std::string::npos) << image.status();

  options = RenderOptions{};
  options.centering_position = {1.5, 0.5};
  EXPECT_EQ(ValidateRenderOptions(options).code(), absl::StatusCode::kInvalidArgument);
}

TEST(RenderScene, UnwritablePngPathIsAnErrorNamingIt) {
  const highway::Road road(4);
  const highway::Scene scene = SceneOf({MakeVehicle(300, 6)});
  const std::string path = testing::FreshDirectory("missing_parent") + "/no/such/dir/frame.png";
  const absl::Status status = RenderSceneToPng(scene, road, path);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(std::string(status.message()).find(path), std::string::npos) << status;
}

}  // namespace
}  // namespace neuroaction::render
